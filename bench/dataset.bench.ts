/**
 * Benchmark of `coif dataset` on this machine: samples of the example recipe
 * (examples/hairstyles.coif-recipe.json, 80,100-strand grooms on the
 * mannequin) made by the local pool, as a user runs it (a child `coif`
 * process, its workers one per core unless BENCH_WORKERS says), into a fresh
 * folder each case: strands only (the style document and USC-HairSalon .data),
 * every strand format (also PLY and Alembic), and two 512² views rendered with
 * their orientation maps. One JSON object per line: "case", "ms" (wall time per
 * sample, the run's time over its samples), "perMinute", "samples", "workers",
 * and "sampleMs" (the median of one sample's stages, in its worker).
 * Run: npm run bench:dataset (BENCH_SAMPLES scales the counts)
 */
import { execFile } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { availableParallelism, tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { promisify } from 'node:util';

const run = promisify(execFile);
const emit = (o: Record<string, unknown>) => process.stdout.write(JSON.stringify(o) + '\n');
const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const workers = Number(process.env.BENCH_WORKERS ?? availableParallelism());
const scale = Number(process.env.BENCH_SAMPLES ?? 1);
const example = JSON.parse(readFileSync('examples/hairstyles.coif-recipe.json', 'utf8'));
const dir = mkdtempSync(join(tmpdir(), 'coif-dataset-bench-'));

const cases = [
  { name: 'samples, strands only (style + .data), 80,100-strand grooms', outputs: ['style', 'data'], count: 32 },
  { name: 'samples, every strand format (style, .data, PLY, Alembic), 80,100-strand grooms', outputs: ['style', 'data', 'ply', 'abc'], count: 16 },
  { name: 'samples, 2 views at 512² rendered, with orientation maps, 80,100-strand grooms', outputs: ['style', 'render', 'orientation'], count: 4 },
];

try {
  for (const c of cases) {
    const recipe = join(dir, `${c.outputs.join('-')}.coif-recipe.json`), out = join(dir, c.outputs.join('-'));
    // The example's heads are relative to it: the copy names them from its own folder.
    writeFileSync(recipe, JSON.stringify({ ...example, heads: example.heads.map((h: string) => (h === 'mannequin' ? h : resolve('examples', h))), outputs: c.outputs }));
    const count = Math.max(1, Math.round(c.count * scale));
    const { stdout } = await run(process.execPath, ['bin/coif.mjs', 'dataset', recipe, '-o', out, '--count', String(count), '--workers', String(workers), '--json'], { maxBuffer: 1 << 24 });
    const summary = JSON.parse(stdout.trim().split('\n').at(-1)!);
    const records = readFileSync(join(out, 'manifest.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l) as { ms: Record<string, number>; error?: string });
    emit({
      case: `dataset ${c.name}, ${workers} workers`, ms: Math.round(summary.ms / summary.made), perMinute: summary.perMinute, samples: summary.made, failed: summary.failed, workers,
      sampleMs: median(records.filter((r) => !r.error).map((r) => Object.values(r.ms).reduce((a, b) => a + b, 0))),
    });
    rmSync(out, { recursive: true, force: true });
  }
} finally {
  rmSync(dir, { recursive: true, force: true });
}
