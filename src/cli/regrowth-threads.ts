/**
 * Regrowth over worker_threads (core/regrowth-pool.ts) for the CLI and the
 * benchmarks.
 */
import { Worker } from 'node:worker_threads';
import { availableParallelism } from 'node:os';
import { RegrowthPool } from '../core/regrowth-pool.ts';

/**
 * Starts `workers` regrowth threads (default: one per core besides this one)
 * and installs the pool. It regrows at once: workers still starting just take
 * no part yet. `ready` resolves once every worker has started (and rejects if
 * one fails to, which leaves its share to the others). Once started, the
 * workers do not keep the process alive.
 */
export function startRegrowthThreads(workers = availableParallelism() - 1): { pool: RegrowthPool; ready: Promise<void> } {
  const threads = Array.from({ length: Math.max(0, workers) }, () => new Worker(new URL('./regrowth-thread.mjs', import.meta.url)));
  // A worker holds the process only until it has started, so that `ready` can be awaited.
  const ready = Promise.all(threads.map((t) => new Promise<void>((resolve, reject) => {
    t.once('message', () => { t.unref(); resolve(); });
    t.once('error', (e) => { t.unref(); reject(e); });
  }))).then(() => {});
  return { pool: new RegrowthPool(threads).install(), ready };
}

let started: RegrowthPool | null = null;

/** startRegrowthThreads once per process, for the commands that grow or style hair; a thread that fails to start is left out. */
export function regrowOverThreads(): void {
  if (started) return;
  const s = startRegrowthThreads();
  s.ready.catch(() => {});
  started = s.pool;
}
