/**
 * The files the work is made of, besides its style document: the head (absent
 * for the mannequin) and the strand file an imported style starts from. A file
 * is "on its way" from the moment it is sent to the editor until the editor's
 * answer shows it took (it is then kept, and autosaved once) or failed (the
 * files kept with the current work stay as they were).
 */
import type { HeadFile } from './autosave.ts';
import type { HairFileText } from '../editor/editor-protocol.ts';

/** A copy that may be sent (transferred) to the worker while this one is kept. */
export function copyHairFile(h: HairFileText): HairFileText {
  return { ...h, bytes: h.bytes.slice(0), ...(h.madeOn ? { madeOn: { ...h.madeOn, bytes: h.madeOn.bytes.slice(0) } } : {}) };
}

export class LoadedFiles {
  /** Kept with the work now. */
  head: HeadFile | undefined;
  hair: HairFileText | undefined;
  private nextHead: HeadFile | undefined;
  private nextHair: HairFileText | undefined;

  /** `save` autosaves a file once it is kept (undefined: the work no longer has one). */
  constructor(private readonly save: { head(h: HeadFile | undefined): void; hair(h: HairFileText | undefined): void }) {}

  /** Fresh hair on the mannequin is on its way: no head file, no strand file. */
  fresh(): void { this.nextHead = this.nextHair = undefined; }
  /** Fresh hair on the current head is on its way: no strand file. */
  freshOnThisHead(): void { this.nextHair = undefined; }
  /** A head is on its way (its hair grown fresh on it). */
  headSent(head: HeadFile): void { this.nextHead = head; this.nextHair = undefined; }
  /** A strand file is on its way, to start a fresh style on this head. */
  hairSent(hair: HairFileText): void { this.nextHair = hair; }
  /** Saved work is on its way back; `stored`: its files are in storage already, and are not written again. */
  restoring(head: HeadFile | undefined, hair: HairFileText | undefined, stored: boolean): void {
    this.nextHead = head;
    this.nextHair = hair;
    if (stored) { this.head = head; this.hair = hair; }
  }

  /** The editor has a head: the one on its way. */
  headArrived(): void {
    if (this.head === this.nextHead) return;
    this.head = this.nextHead;
    this.save.head(this.head);
  }
  /** The editor has hair: an import or a restore keeps its strand file; other hair that is not imported lets it go. */
  hairArrived(cause: string, imported: boolean): void {
    if ((cause === 'import' || cause === 'restore') && this.hair !== this.nextHair) {
      this.hair = this.nextHair;
      this.save.hair(this.hair);
    } else if (!imported && this.hair) {
      this.hair = undefined;
      this.save.hair(undefined);
    }
  }
  /** The request failed: the editor kept the hair it had, and so do its files. */
  failed(): void {
    this.nextHead = this.head;
    this.nextHair = this.hair;
  }
}
