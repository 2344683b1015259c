/**
 * Regrowth over worker_threads (core/regrowth-pool.ts) for the CLI and the
 * benchmarks.
 */
import { Worker } from 'node:worker_threads';
import { availableParallelism } from 'node:os';
import { RegrowthPool } from '../core/regrowth-pool.ts';
import { setWispRegrower } from '../core/strand-regrowth.ts';

/**
 * Starts `workers` regrowth threads (default: one per core besides this one)
 * and installs the pool. It regrows at once: workers still starting just take
 * no part yet, and none keeps the process alive (a command that fails at once
 * exits at once). `ready()` waits until every worker has started, holding the
 * process meanwhile, and rejects if one fails to (its share goes to the others).
 */
export function startRegrowthThreads(workers = availableParallelism() - 1): { pool: RegrowthPool; ready: () => Promise<void> } {
  const threads = Array.from({ length: Math.max(0, workers) }, () => new Worker(new URL('./regrowth-thread.mjs', import.meta.url)));
  // A worker is held (ref) only while ready() waits for it to start.
  const waiting = new Set(threads);
  const started = threads.map((t) => {
    t.unref();
    const done = () => { waiting.delete(t); t.unref(); };
    const up = new Promise<void>((resolve, reject) => {
      t.once('message', () => { done(); resolve(); });
      t.once('error', (e) => { done(); reject(e); });
    });
    // Unless ready() is asked, a worker that fails to start is only left out.
    up.catch(() => {});
    return up;
  });
  const ready = () => {
    for (const t of waiting) t.ref();
    return Promise.all(started).then(() => {});
  };
  return { pool: new RegrowthPool(threads).install(), ready };
}

let asked = false;

/**
 * For the commands that grow or style hair: the threads start with the first
 * regrowth (which runs here while they start), so a command that regrows
 * nothing, or fails first, starts none.
 */
export function regrowOverThreads(): void {
  if (asked) return;
  asked = true;
  setWispRegrower((...call) => startRegrowthThreads().pool.regrow(...call));
}
