/**
 * The work in progress, kept in the browser's IndexedDB: the style document
 * after every operation and, for a loaded head or imported hair, the file itself
 * (written once per file, not per operation), so a reload or a crash restores the work.
 * Saved work that could not be restored is set aside whole (style, head and
 * hair in one record) until the user downloads or discards it.
 */
import { createStore, del, entries, get, set } from 'idb-keyval';
import type { HairFileText } from '../editor/editor-protocol.ts';
import type { ReferenceView } from '../style/style-document.ts';

export interface HeadFile { name: string; bytes: ArrayBuffer }

export interface SavedWork {
  style: string;
  /** The head file, absent for the mannequin (or when storage lost it: see `missing`). */
  head?: HeadFile;
  /** The strand file the style starts from, absent for grown hair. */
  hair?: HairFileText;
  savedAt: number;
  operations: number;
  /** The style was, when autosaved, the one last saved to (or opened from) a file. */
  savedToFile: boolean;
  /** Files the style needs that storage no longer holds, e.g. `head file bust.glb`. */
  missing: string[];
}

/** What storage holds: nothing, work to restore, or a refusal (the work may be there, unread). */
export type StoredWork = { kind: 'none' } | { kind: 'work'; work: SavedWork } | { kind: 'unreadable'; reason: string };

/** Work that could not be restored, kept aside under `key`. */
export interface UnrestoredWork { key: string; style: string; head?: HeadFile; hair?: HairFileText; reason: string; savedAt: number }

interface SavedStyle { style: string; head?: string; hair?: string; savedAt: number; operations: number; savedToFile?: boolean }

const store = createStore('coif', 'autosave');
const UNRESTORED = 'unrestored:';

export async function loadWork(): Promise<StoredWork> {
  try {
    const w = await get<SavedStyle>('style', store);
    if (!w || typeof w.style !== 'string') return { kind: 'none' };
    const head = w.head === undefined ? undefined : await get<HeadFile>('head', store);
    const hair = w.hair === undefined ? undefined : await get<HairFileText>('hair', store);
    const missing = [
      ...(w.head !== undefined && head?.name !== w.head ? [`head file ${w.head}`] : []),
      ...(w.hair !== undefined && hair?.name !== w.hair ? [`strand file ${w.hair}`] : []),
    ];
    return {
      kind: 'work',
      work: {
        style: w.style, savedAt: w.savedAt, operations: w.operations, savedToFile: w.savedToFile === true, missing,
        ...(head && head.name === w.head ? { head } : {}),
        ...(hair && hair.name === w.hair ? { hair } : {}),
      },
    };
  } catch (e) {
    // Storage refused (private mode, quota, a broken database): the work may still be there.
    return { kind: 'unreadable', reason: (e as Error).message || String(e) };
  }
}

/** Writes in order: a slow write is overtaken by no later one. */
let chain: Promise<unknown> = Promise.resolve();
function inOrder(write: () => Promise<void>): Promise<void> {
  const next = chain.then(write);
  chain = next.catch(() => undefined);
  return next;
}

export function autosaveStyle(style: string, operations: number, head: string | undefined, hair: string | undefined, savedToFile: boolean): Promise<void> {
  return inOrder(() => set('style', { style, head, hair, savedAt: Date.now(), operations, savedToFile } satisfies SavedStyle, store));
}

/** The strand file the style starts from (undefined: grown hair). */
export function autosaveHair(hair: HairFileText | undefined): Promise<void> {
  return inOrder(() => (hair ? set('hair', hair, store) : del('hair', store)));
}

/** The head the style is made on (undefined: the mannequin). */
export function autosaveHead(head: HeadFile | undefined): Promise<void> {
  return inOrder(() => (head ? set('head', head, store) : del('head', store)));
}

/** A reference photo as it was loaded (the style document names it by `name`). */
export interface ReferenceFile { name: string; type: string; bytes: ArrayBuffer }

const referenceKey = (view: ReferenceView) => `reference ${view}`;

/** The photo shown behind the head in `view` (undefined: none). */
export function autosaveReference(view: ReferenceView, file: ReferenceFile | undefined): Promise<void> {
  return inOrder(() => (file ? set(referenceKey(view), file, store) : del(referenceKey(view), store)));
}

/** The reference photos kept, by view; none where storage refuses (the style still names them: they show as missing). */
export async function loadReferences(views: readonly ReferenceView[]): Promise<Partial<Record<ReferenceView, ReferenceFile>>> {
  try {
    const out: Partial<Record<ReferenceView, ReferenceFile>> = {};
    for (const view of views) {
      const f = await get<ReferenceFile>(referenceKey(view), store);
      if (f && typeof f.name === 'string' && f.bytes instanceof ArrayBuffer) out[view] = f;
    }
    return out;
  } catch {
    return {};
  }
}

/** Sets saved work aside, with why it could not be restored, before anything is autosaved over it. */
export function keepUnrestored(work: SavedWork, reason: string): Promise<UnrestoredWork> {
  const kept: UnrestoredWork = { key: `${UNRESTORED}${work.savedAt}-${Date.now()}`, style: work.style, head: work.head, hair: work.hair, reason, savedAt: work.savedAt };
  return inOrder(() => set(kept.key, kept, store)).then(() => kept);
}

/** Every piece of work set aside, oldest first. */
export async function unrestoredWork(): Promise<UnrestoredWork[]> {
  try {
    const all = await entries<IDBValidKey, UnrestoredWork>(store);
    return all.filter(([k]) => typeof k === 'string' && k.startsWith(UNRESTORED)).map(([, v]) => v).sort((a, b) => a.savedAt - b.savedAt);
  } catch {
    return [];
  }
}

export function discardUnrestored(key: string): Promise<void> {
  return inOrder(() => del(key, store));
}
