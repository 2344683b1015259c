/**
 * Regrowth over worker_threads (core/regrowth-pool.ts) for the CLI and the
 * benchmarks.
 */
import { Worker } from 'node:worker_threads';
import { availableParallelism } from 'node:os';
import { RegrowthPool } from '../core/regrowth-pool.ts';

/**
 * Starts `workers` regrowth threads (default: one per core besides this one)
 * and installs the pool; resolves once every worker is ready. The workers do
 * not keep the process alive.
 */
export async function startRegrowthThreads(workers = availableParallelism() - 1): Promise<RegrowthPool> {
  const threads = Array.from({ length: Math.max(0, workers) }, () => new Worker(new URL('./regrowth-thread.mjs', import.meta.url)));
  await Promise.all(threads.map((t) => new Promise<void>((resolve, reject) => {
    t.once('message', () => resolve());
    t.once('error', reject);
  })));
  for (const t of threads) t.unref();
  return new RegrowthPool(threads).install();
}
