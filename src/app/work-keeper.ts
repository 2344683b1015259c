/**
 * Never losing the user's work: this tab's autosave (only the tab that holds
 * the slot writes), the restore at start, and what happens when it fails.
 *
 * Saved work that cannot be restored (a file gone from storage, a replay that
 * fails, a worker crash) is set aside whole before anything is written over
 * it, and offered (style, head, hair) for download, another try or discarding
 * until the user decides, on every start; a record set aside goes only once
 * the work it holds is autosaved again, or when the user discards it. Storage
 * that cannot be read pauses autosave, so that whatever it holds is not
 * overwritten. Every failed write is reported, and the warning goes once each
 * kind of write that failed has succeeded again.
 */
import type { SlAlert } from '@shoelace-style/shoelace';
import {
  autosaveHair, autosaveHead, autosaveReference, autosaveStyle, discardUnrestored, keepUnrestored, loadWork, unrestoredWork,
  type HeadFile, type ReferenceFile, type SavedWork, type UnrestoredWork,
} from './autosave.ts';
import type { ReferenceView } from '../style/style-document.ts';
import { claimAutosave } from './autosave-tab.ts';
import { downloadLink, noticeButton, type Notify } from './notice.ts';
import type { HairFileText } from '../editor/editor-protocol.ts';

/** The work as it is now, for the writes a tab makes when it takes the slot over. */
export interface CurrentWork {
  style?: string; operations: number; head?: HeadFile; hair?: HairFileText; savedToFile: boolean;
  /** The reference photos by view (undefined: none there). */
  references: Record<ReferenceView, ReferenceFile | undefined>;
}

export interface WorkKeeperHost {
  notify: Notify;
  /** Starts with fresh hair on the mannequin. */
  startFresh(): void;
  /**
   * Replays saved work; the app answers with restored() or restoreFailed().
   * `stored`: its head and hair files are in storage already (at start), else they are written once it is back.
   */
  restore(work: SavedWork, stored: boolean): void;
  current(): CurrentWork;
  /** Asks before the current work is replaced (false: the user kept it). */
  mayReplace(what: string): Promise<boolean>;
}

export interface KeeperState {
  writer: boolean; paused: string | null; failing: string | null; failures: number; unrestored: number;
  /** Writes not yet answered by storage: a reload now may lose them. */
  writing: number;
}

type WriteKind = 'style' | 'head' | 'hair' | 'reference' | 'set aside';

/** The files of work set aside, as links to download. */
function downloads(work: { style: string; head?: HeadFile; hair?: HairFileText }): HTMLElement[] {
  const links = [downloadLink('Download the style', 'unrestored.coif.json', work.style, 'application/json')];
  if (work.head) links.push(downloadLink(`the head (${work.head.name})`, work.head.name, work.head.bytes));
  if (work.hair) links.push(downloadLink(`the hair (${work.hair.name})`, work.hair.name, work.hair.bytes));
  if (work.hair?.madeOn) links.push(downloadLink(`the head it was made on (${work.hair.madeOn.name})`, work.hair.madeOn.name, work.hair.madeOn.bytes));
  return links;
}

export function createWorkKeeper(host: WorkKeeperHost) {
  let writer = false;
  let starting = true;
  /** Why autosave must not write now (storage unread, or work not yet set aside). */
  let paused: string | null = null;
  /** The writes failing now, by kind, and the one warning about them. */
  const failed = new Map<WriteKind, string>();
  let warning: { alert: SlAlert; count: number } | null = null;
  /** The saved work being replayed, and the record it is kept under if it was set aside before. */
  let restoring: { work: SavedWork; kept?: UnrestoredWork } | null = null;
  const kept = new Map<string, SlAlert>();
  let tabAlert: SlAlert | null = null;
  let writing = 0;

  function wrote(kind: WriteKind, write: Promise<void>): Promise<void> {
    writing++;
    return write.finally(() => { writing--; }).then(() => {
      if (!failed.delete(kind) || failed.size || !warning) return;
      void warning.alert.hide();
      warning = null;
      host.notify('success', 'Autosave works again', 'Your work is kept in this browser again.');
    }, (e: Error) => {
      const reason = e?.message || String(e);
      failed.set(kind, reason);
      const text = `The browser refused to store your work (${reason}). A reload would lose what you did since; save your style with Ctrl+S.`;
      if (warning) {
        warning.count++;
        warning.alert.querySelector('.failure')!.textContent = `${text} (${warning.count} saves in a row)`;
        if (!warning.alert.open) void warning.alert.toast();
      } else {
        const alert = host.notify('warning', 'Autosave failed', '');
        alert.duration = Infinity;
        alert.append(Object.assign(document.createElement('span'), { className: 'failure', textContent: text }));
        warning = { alert, count: 1 };
      }
      throw e;
    });
  }
  const mayWrite = () => writer && paused === null;

  /** Everything this tab has, written again: resolves once all of it is stored. */
  function writeAll(): Promise<unknown> {
    const now = host.current();
    return Promise.all([
      wrote('head', autosaveHead(now.head)),
      wrote('hair', autosaveHair(now.hair)),
      ...Object.entries(now.references).map(([view, file]) => wrote('reference', autosaveReference(view as ReferenceView, file))),
      ...(now.style === undefined ? [] : [wrote('style', autosaveStyle(now.style, now.operations, now.head?.name, now.hair?.name, now.savedToFile))]),
    ]);
  }

  function lost(): void {
    writer = false;
    tabAlert = host.notify('warning', 'Another tab autosaves now', 'Coif was opened in another tab, which took over the autosave: this tab’s work is no longer kept over a reload. Save it with Ctrl+S, or ', takeOverButton());
  }
  function takeOverButton(): HTMLElement {
    return noticeButton('autosave-here', 'Autosave this tab instead', async () => {
      if (tabAlert) void tabAlert.hide();
      writer = await claimAutosave(true, lost);
      writeAll().catch(() => undefined);
      host.notify('primary', 'This tab autosaves', 'Its work is kept over a reload; the other tab’s is not.');
    });
  }

  /** A notice for work set aside: its files to download, another try, or discarding it. */
  function offer(work: UnrestoredWork, title: string): void {
    const close = () => { void kept.get(work.key)?.hide(); kept.delete(work.key); };
    const buttons = [
      noticeButton('unrestored-retry', 'Try again', async () => {
        // Only a tab that autosaves can keep it once it is back.
        if (!writer) { host.notify('warning', 'This tab does not autosave', 'Make it the one that autosaves first (Autosave this tab instead), or download the files.'); return; }
        if (!(await host.mayReplace('Restoring the saved work'))) return;
        close();
        const saved: SavedWork = { style: work.style, head: work.head, hair: work.hair, savedAt: work.savedAt, operations: 0, savedToFile: false, missing: [] };
        restoring = { work: saved, kept: work };
        host.restore(saved, false);
      }),
      noticeButton('unrestored-discard', 'Discard it', () => {
        close();
        wrote('set aside', discardUnrestored(work.key)).catch(() => undefined);
      }),
    ];
    const alert = host.notify('warning', title, `${work.reason}. It is kept in this browser until you decide: `, ...downloads(work), ...buttons);
    alert.classList.add('unrestored');
    kept.set(work.key, alert);
  }

  /** Sets the work aside (autosave waits meanwhile), offers it, and starts fresh. */
  function setAside(work: SavedWork, reason: string): void {
    paused = 'the saved work is being set aside';
    keepUnrestored(work, reason).then((k) => {
      paused = null;
      offer(k, 'Your saved work could not be restored');
      writeAll().catch(() => undefined);
    }, (e: Error) => {
      paused = `the saved work could not be set aside (${e.message})`;
      // Nothing is written over it; the user can still take every file.
      host.notify('danger', 'Your saved work could not be restored', `${reason}. Autosave is paused so that it is not overwritten: `, ...downloads(work));
    });
    host.startFresh();
  }

  async function begin(): Promise<void> {
    writer = await claimAutosave(false, lost);
    for (const k of await unrestoredWork()) offer(k, 'Saved work that could not be restored');
    if (!writer) {
      tabAlert = host.notify('warning', 'Coif is open in another tab', 'That tab autosaves its work; this one’s is not kept over a reload. Save it with Ctrl+S, or ', takeOverButton());
      host.startFresh();
      return;
    }
    const stored = await loadWork();
    if (stored.kind === 'none') { host.startFresh(); return; }
    if (stored.kind === 'unreadable') {
      paused = `the saved work could not be read (${stored.reason})`;
      host.notify('danger', 'Your saved work could not be read', `The browser’s storage refused (${stored.reason}). Autosave is paused so that it is not overwritten; save your style with Ctrl+S, and reload to try again.`);
      host.startFresh();
      return;
    }
    const { work } = stored;
    if (work.missing.length) { setAside(work, `storage no longer holds its ${work.missing.join(' and ')}`); return; }
    restoring = { work };
    host.restore(work, true);
  }

  return {
    /** Claims the slot and restores the saved work (or starts fresh): requests to the editor wait for this. */
    start: () => begin().finally(() => { starting = false; }),
    /** The saved work is on its way back (or the app has not decided yet): replacing it would lose it. */
    get restoring(): boolean { return starting || restoring !== null; },
    /** The saved work is back. */
    restored(operations: number): void {
      if (!restoring) return;
      const { work, kept: k } = restoring;
      restoring = null;
      // Work set aside is let go only once all of it is stored again.
      if (k) writeAll().then(() => wrote('set aside', discardUnrestored(k.key))).catch(() => undefined);
      host.notify('primary', 'Your work is back', `Restored the style you were working on (${operations} operations${work.head ? `, head ${work.head.name}` : ''}). File → New starts over.`);
    },
    /** Whether a failure was the restore's (it is then handled here). */
    restoreFailed(message: string): boolean {
      if (!restoring) return false;
      const { work, kept: k } = restoring;
      restoring = null;
      // A retry of work set aside: it stays set aside, and the work the user had stays too.
      if (k) offer(k, 'Your saved work could not be restored'); else setAside(work, message);
      return true;
    },
    /** The saved style was the one restored: it counts as saved to a file if it was then. */
    get restoredSavedToFile(): boolean { return restoring?.work.savedToFile ?? false; },
    saveStyle(style: string, operations: number, head: string | undefined, hair: string | undefined, savedToFile: boolean): void {
      if (mayWrite()) wrote('style', autosaveStyle(style, operations, head, hair, savedToFile)).catch(() => undefined);
    },
    saveHead(head: HeadFile | undefined): void { if (mayWrite()) wrote('head', autosaveHead(head)).catch(() => undefined); },
    saveHair(hair: HairFileText | undefined): void { if (mayWrite()) wrote('hair', autosaveHair(hair)).catch(() => undefined); },
    saveReference(view: ReferenceView, file: ReferenceFile | undefined): void { if (mayWrite()) wrote('reference', autosaveReference(view, file)).catch(() => undefined); },
    state: (): KeeperState => ({ writer, paused, failing: [...failed.values()].at(-1) ?? null, failures: warning?.count ?? 0, unrestored: kept.size, writing }),
    /** A few words for the status bar while the work is not being kept. */
    status(): string {
      if (!writer) return starting ? '' : 'not autosaved (another tab)';
      if (paused !== null) return 'autosave paused';
      return failed.size ? 'autosave failing' : '';
    },
  };
}
