/**
 * Which tab autosaves: there is one save slot per browser profile, so one tab
 * holds a Web Lock for as long as it is open and only that tab writes. A
 * second tab is told, and may take the slot over (the lock is stolen, and the
 * first tab is told in turn). Where the browser has no Web Locks, or refuses
 * the request, the tab writes.
 */
const LOCK = 'coif-autosave';

/**
 * Asks for the slot: resolves true when this tab now holds it (always, with `takeOver`).
 * `lost` is called if another tab takes it over later.
 */
export function claimAutosave(takeOver: boolean, lost: () => void): Promise<boolean> {
  const locks = (navigator as Navigator & { locks?: LockManager }).locks;
  if (!locks) return Promise.resolve(true);
  return new Promise((resolve) => {
    let granted = false;
    locks.request(LOCK, takeOver ? { steal: true } : { ifAvailable: true }, (lock) => {
      granted = lock !== null;
      resolve(granted);
      // Held until the tab closes (or another steals it).
      return granted ? new Promise<void>(() => undefined) : undefined;
    }).catch(() => {
      // Stolen once held; refused before (a sandboxed frame): this tab writes as without locks.
      if (granted) lost();
      else resolve(true);
    });
  });
}
