/**
 * Benchmark of `coif dataset --ray` on this machine: the same samples of the
 * example recipe (examples/hairstyles.coif-recipe.json, 80,100-strand grooms,
 * strands only: the style document and USC-HairSalon .data) made by the local
 * pool with one worker, by a local Ray cluster of one one-CPU node, and by the
 * cluster once a second one-CPU node has joined, each a child `coif` into a
 * fresh folder. One JSON object per line: "case", "ms" (the command's wall
 * time per sample, Ray's connection and process starts included), "perMinute",
 * "samples", the load average over the last minute before and after
 * ("load": this machine is shared); the Ray cases also give "overhead" (one
 * node against the local pool; goal ≤ 0.10) or "scaling" (two nodes against
 * one; goal ≥ 1.8), and "identical" (every file's sha256 as the local pool's).
 * Run: npx tsx bench/dataset-ray.bench.ts (BENCH_SAMPLES: samples a case, default 24)
 */
import { execFile } from 'node:child_process';
import { createHash } from 'node:crypto';
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { loadavg, tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { promisify } from 'node:util';
import { rayPython, startRayCluster, type RayCluster } from '../test/dataset/ray-cluster.ts';

const run = promisify(execFile);
const emit = (o: Record<string, unknown>) => process.stdout.write(JSON.stringify(o) + '\n');
const count = Number(process.env.BENCH_SAMPLES ?? 24);
const example = JSON.parse(readFileSync('examples/hairstyles.coif-recipe.json', 'utf8'));
const dir = mkdtempSync(join(tmpdir(), 'coif-dataset-ray-bench-'));
const recipe = join(dir, 'strands.coif-recipe.json');
// The example's heads are relative to it: the copy names them from its own folder.
writeFileSync(recipe, JSON.stringify({ ...example, heads: example.heads.map((h: string) => (h === 'mannequin' ? h : resolve('examples', h))), outputs: ['style', 'data'] }));

/** Every sample's files, by sample and name, with their sha256. */
function hashes(out: string): string {
  const h = createHash('sha256');
  for (const id of readdirSync(join(out, 'samples')).sort()) {
    for (const name of readdirSync(join(out, 'samples', id)).filter((n) => n !== 'sample.json').sort()) {
      h.update(`${id}/${name}:`).update(readFileSync(join(out, 'samples', id, name)));
    }
  }
  return h.digest('hex');
}

/** `coif dataset` into a fresh folder with `how`; its time per sample, and the files' hash. */
async function dataset(name: string, how: string[]) {
  const out = join(dir, name), load = loadavg()[0];
  const t0 = performance.now();
  const { stdout } = await run(process.execPath, ['bin/coif.mjs', 'dataset', recipe, '-o', out, '--count', String(count), ...how, '--json'], { maxBuffer: 1 << 24 });
  const ms = performance.now() - t0;
  const summary = JSON.parse(stdout.trim().split('\n').at(-1)!);
  if (summary.made !== count) throw new Error(`${name}: made ${summary.made} of ${count} samples`);
  const files = hashes(out);
  rmSync(out, { recursive: true, force: true });
  return { ms, files, row: { ms: Math.round(ms / count), perMinute: Math.round(count / (ms / 60_000) * 10) / 10, samples: count, failed: summary.failed, load: [load, loadavg()[0]].map((l) => Math.round(l * 10) / 10) } };
}

let cluster: RayCluster | undefined;
try {
  const python = rayPython();
  const local = await dataset('local', ['--workers', '1']);
  emit({ case: 'dataset strands only, 80,100-strand grooms, local pool, 1 worker', ...local.row });
  cluster = await startRayCluster(python, 1);
  const one = await dataset('ray-1', ['--ray', cluster.address]);
  emit({ case: 'dataset strands only, 80,100-strand grooms, Ray, 1 node of 1 CPU', ...one.row, overhead: Math.round((one.ms / local.ms - 1) * 1000) / 1000, identical: one.files === local.files });
  await cluster.addNode();
  const two = await dataset('ray-2', ['--ray', cluster.address]);
  emit({ case: 'dataset strands only, 80,100-strand grooms, Ray, 2 nodes of 1 CPU', ...two.row, scaling: Math.round(one.ms / two.ms * 100) / 100, identical: two.files === local.files });
} finally {
  await cluster?.stop();
  rmSync(dir, { recursive: true, force: true });
}
