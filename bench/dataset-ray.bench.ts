/**
 * Benchmark of `coif dataset --ray` on this machine: the same samples of the
 * example recipe (examples/hairstyles.coif-recipe.json, 80,100-strand grooms,
 * strands only: the style document and USC-HairSalon .data) made by the local
 * pool with one worker, by a local Ray cluster of one one-CPU node, and by the
 * cluster once a second one-CPU node has joined, each a child `coif` into a
 * fresh folder. One JSON object per line: "case", "ms" (the command's wall
 * time per sample, Ray's connection and process starts included), "cpuMs"
 * (CPU time per sample of every process that took part: the command and its
 * children, the cluster's daemons, and Ray's workers and the coif each one
 * keeps, which coif_ray reports), "perMinute", "samples", the load average over the
 * last minute before and after ("load": this machine is shared, so wall times
 * move with what else runs; CPU times much less). The Ray cases also give
 * "overhead" (one node against the local pool, in wall and in CPU time; goal
 * ≤ 0.10) or "scaling" (the wall time of one node over two; goal ≥ 1.8, which
 * takes two idle cores), and "identical" (every file's sha256 as the local pool's).
 * Run: npx tsx bench/dataset-ray.bench.ts (BENCH_SAMPLES: samples a case, default 24)
 */
import { execFile } from 'node:child_process';
import { createHash } from 'node:crypto';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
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

/** CPU seconds a process and its reaped children have used (Linux /proc), or 0 once it is gone. */
function cpuSeconds(pid: number): number {
  const file = `/proc/${pid}/stat`;
  if (!existsSync(file)) return 0;
  try {
    // After the command's name (in parentheses, maybe with spaces): utime, stime, cutime and cstime are fields 14-17.
    const stat = readFileSync(file, 'utf8');
    const fields = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
    return fields.slice(11, 15).reduce((a, f) => a + Number(f), 0) / TICKS;
  } catch {
    return 0;
  }
}
const TICKS = 100; // USER_HZ on Linux

/** CPU seconds used by the cluster's processes since `before` (their CPU seconds then). */
async function clusterCpu(before: Map<number, number>): Promise<number> {
  let s = 0;
  for (const pid of await cluster!.pids()) s += cpuSeconds(pid) - (before.get(pid) ?? 0);
  return s;
}
const clusterCpuNow = async () => new Map((await cluster?.pids() ?? []).map((pid) => [pid, cpuSeconds(pid)]));

/** `coif dataset` into a fresh folder with `how`; its wall and CPU time per sample, and the files' hash. */
async function dataset(name: string, how: string[]) {
  const out = join(dir, name), load = loadavg()[0];
  const before = await clusterCpuNow();
  const t0 = performance.now();
  // bash's `times` gives the CPU time of the children it waited for: coif, and the processes coif waited for.
  const { stdout, stderr } = await run('bash', ['-c', '"$@" > "$0"; times', join(dir, 'summary.json'), process.execPath, 'bin/coif.mjs', 'dataset', recipe, '-o', out, '--count', String(count), ...how, '--json'], { maxBuffer: 1 << 24 });
  const ms = performance.now() - t0;
  // The job's workers end as it does: they and their coif count in the raylet's time once reaped.
  await new Promise((r) => setTimeout(r, 3000));
  const [m, ss, m2, ss2] = stdout.trim().split('\n')[1].match(/[\d.]+/g)!.map(Number);
  // What the cluster's processes took while the run went on, and what its workers and their coifs took (Ray reaps neither).
  const workers = /CPU: ([\d.]+) s in coif, ([\d.]+) s in Ray's workers/.exec(stderr);
  if (cluster && !workers) throw new Error(`${name}: coif_ray gave no CPU times:\n${stderr}`);
  const cpu = m * 60 + ss + m2 * 60 + ss2 + (cluster ? await clusterCpu(before) + Number(workers![1]) + Number(workers![2]) : 0);
  const summary = JSON.parse(readFileSync(join(dir, 'summary.json'), 'utf8').trim().split('\n').at(-1)!);
  if (summary.made !== count) throw new Error(`${name}: made ${summary.made} of ${count} samples`);
  const files = hashes(out);
  rmSync(out, { recursive: true, force: true });
  const row = { ms: Math.round(ms / count), cpuMs: Math.round(cpu * 1000 / count), perMinute: Math.round(count / (ms / 60_000) * 10) / 10, samples: count, failed: summary.failed, load: [load, loadavg()[0]].map((l) => Math.round(l * 10) / 10) };
  return { ms, cpu, files, row };
}

const ratio = (x: number) => Math.round(x * 1000) / 1000;

let cluster: RayCluster | undefined;
try {
  const python = rayPython();
  const local = await dataset('local', ['--workers', '1']);
  emit({ case: 'dataset strands only, 80,100-strand grooms, local pool, 1 worker', ...local.row });
  cluster = await startRayCluster(python, 1);
  const one = await dataset('ray-1', ['--ray', cluster.address]);
  emit({ case: 'dataset strands only, 80,100-strand grooms, Ray, 1 node of 1 CPU', ...one.row, overhead: { wall: ratio(one.ms / local.ms - 1), cpu: ratio(one.cpu / local.cpu - 1) }, identical: one.files === local.files });
  await cluster.addNode();
  const two = await dataset('ray-2', ['--ray', cluster.address]);
  emit({ case: 'dataset strands only, 80,100-strand grooms, Ray, 2 nodes of 1 CPU', ...two.row, scaling: Math.round(one.ms / two.ms * 100) / 100, identical: two.files === local.files });
} finally {
  await cluster?.stop();
  rmSync(dir, { recursive: true, force: true });
}
