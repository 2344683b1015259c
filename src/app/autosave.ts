/**
 * The work in progress, kept in the browser's IndexedDB after every operation:
 * the style document and, for a loaded head, the head file itself, so a reload
 * or a crash restores the work.
 */
import { createStore, del, get, set } from 'idb-keyval';

export interface SavedWork {
  style: string;
  /** The head file, absent for the mannequin. */
  head?: { name: string; bytes: ArrayBuffer };
  savedAt: number;
  operations: number;
}

const store = createStore('coif', 'autosave');
const KEY = 'work';

export async function loadWork(): Promise<SavedWork | undefined> {
  try {
    const w = await get<SavedWork>(KEY, store);
    return w && typeof w.style === 'string' ? w : undefined;
  } catch {
    // Storage refused (private mode, quota): the app still works, without autosave.
    return undefined;
  }
}

/** Saves in order: a slow write is overtaken by no later one. */
let chain: Promise<unknown> = Promise.resolve();
export function saveWork(w: SavedWork): Promise<void> {
  const next = chain.then(() => set(KEY, w, store));
  chain = next.catch(() => undefined);
  return next;
}

export function forgetWork(): Promise<void> {
  return del(KEY, store);
}
