/**
 * coif dataset --ray on a Ray cluster of two one-CPU nodes on this machine
 * (one cluster for the file: starting Ray is slow). The Python with Ray is
 * .venv-ray, made here when it is missing (npm run setup:ray), or COIF_RAY_PYTHON.
 */
import { execFile, execFileSync, spawn } from 'node:child_process';
import { createHash } from 'node:crypto';
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { findRayPython } from '../../src/cli/dataset-ray.ts';
import { coif, coifHere, failsHereWith, failureLine } from '../cli/run-coif.ts';
import { freePort, processes, rayPython, startRayCluster, type RayCluster } from './ray-cluster.ts';

const run = promisify(execFile);
const COUNT = 4;
// Small grooms (density 6: about 3,500 strands), strands only, with cuts and curls drawn.
const RECIPE = {
  format: 'coif-recipe', version: 1, seed: 7, heads: ['mannequin'],
  params: { density: 6, length: [10, 40] },
  operations: [
    { op: 'cut', odds: 0.5, height: [-20, -6] },
    { op: 'curls', odds: 0.5, count: [2, 4], along: [0.5, 0.8], params: { radius: [2, 4] } },
  ],
  outputs: ['style', 'data', 'ply'],
};

let dir: string, recipe: string, python: string, cluster: RayCluster | undefined;

/** Every sample's files, by sample and name, with the sha256 of what is on disk. */
function hashes(out: string): Record<string, string> {
  const all: Record<string, string> = {};
  for (const id of readdirSync(join(out, 'samples')).sort()) {
    for (const name of readdirSync(join(out, 'samples', id)).filter((n) => n !== 'sample.json').sort()) {
      all[`${id}/${name}`] = createHash('sha256').update(readFileSync(join(out, 'samples', id, name))).digest('hex');
    }
  }
  return all;
}

let local: Record<string, string>;

beforeAll(async () => {
  dir = mkdtempSync(join(tmpdir(), 'coif-dataset-ray-'));
  recipe = join(dir, 'small.coif-recipe.json');
  writeFileSync(recipe, JSON.stringify(RECIPE));
  python = rayPython();
  // The same samples made by the local pool, while the cluster starts.
  const [c] = await Promise.all([startRayCluster(python, 2), coifHere('dataset', recipe, '-o', join(dir, 'local'), '--count', String(COUNT), '--workers', '1')]);
  cluster = c;
  local = hashes(join(dir, 'local'));
}, 600_000); // making .venv-ray (once) takes minutes on a loaded machine

afterAll(async () => {
  await cluster?.stop();
  if (dir) rmSync(dir, { recursive: true, force: true });
}, 60_000);

describe('coif dataset --ray', () => {
  it('cuts the samples into about two shards a CPU, at most 32 samples each, covering every sample once', () => {
    const cut = (start: number, count: number, cpus: number) => JSON.parse(execFileSync(python, ['-c',
      `import json, coif_ray; print(json.dumps(coif_ray.shard_ranges(${start}, ${count}, coif_ray.shard_size(${count}, ${cpus}))))`],
    { env: { ...process.env, PYTHONPATH: 'python' }, encoding: 'utf8' })) as [number, number][];
    expect(cut(0, 4, 2)).toEqual([[0, 1], [1, 1], [2, 1], [3, 1]]);
    expect(cut(10, 25, 2)).toEqual([[10, 7], [17, 7], [24, 7], [31, 4]]);
    const big = cut(5, 10_000, 16);
    expect(big).toHaveLength(313);
    expect(big.every(([, n]) => n <= 32)).toBe(true);
    expect(big.flatMap(([k, n]) => Array.from({ length: n }, (_, i) => k + i))).toEqual(Array.from({ length: 10_000 }, (_, i) => 5 + i));
  });

  // One run for both (each Ray run costs tens of seconds here): samples made by a Ray worker that was
  // killed (and restarted), by a coif that was killed, and by workers left alone, all as the local pool makes them.
  it('makes the local pool\'s very files, though a Ray worker and then a coif it runs are killed', async () => {
    const out = join(dir, 'ray');
    const making = coif('dataset', recipe, '-o', out, '--count', String(COUNT), '--ray', cluster!.address, '--json');
    let finished = false;
    making.then(() => { finished = true; }, () => { finished = true; });
    // A worker's coif: `coif dataset … -o OUT --stdin-shards` (its parent is the Ray worker, which gives it shards).
    const shardCoif = async (not: Set<number>) => {
      while (!finished) {
        const all = await processes();
        const p = all.find((q) => q.args.includes(`-o ${out} --stdin-shards`) && !not.has(q.pid));
        if (p) return { coif: p, worker: all.find((q) => q.pid === p.ppid) };
        await new Promise((r) => setTimeout(r, 50));
      }
      throw new Error('the run ended before a shard could be killed');
    };
    const first = await shardCoif(new Set());
    expect(first.worker?.args).toMatch(/^ray::/);
    process.kill(first.worker!.pid, 'SIGKILL');
    const second = await shardCoif(new Set([first.coif.pid]));
    process.kill(second.coif.pid, 'SIGKILL');
    const { stdout } = await making;
    // The killed worker's coif died with it (a retry never races an orphan on the same samples).
    expect((await processes()).some((p) => p.pid === first.coif.pid)).toBe(false);
    expect(Object.keys(local)).toHaveLength(COUNT * 3);
    expect(hashes(out)).toEqual(local);
    const manifest = readFileSync(join(out, 'manifest.jsonl'), 'utf8').trimEnd().split('\n').map((l) => JSON.parse(l));
    expect(manifest.map((r) => [r.id, r.error])).toEqual(['s000000', 's000001', 's000002', 's000003'].map((id) => [id, undefined]));
    expect(JSON.parse(stdout.trimEnd().split('\n').at(-1)!)).toMatchObject({ count: COUNT, made: COUNT, failed: 0, missing: 0 });
  });

  it('stops on Ctrl+C, its workers on the cluster ended', async () => {
    const out = join(dir, 'stopped');
    const child = spawn(process.execPath, ['bin/coif.mjs', 'dataset', recipe, '-o', out, '--count', String(COUNT), '--ray', cluster!.address], { stdio: ['ignore', 'pipe', 'ignore'] });
    let stdout = '';
    child.stdout.setEncoding('utf8').on('data', (t: string) => { stdout += t; });
    const exited = new Promise<number | null>((done) => child.once('close', done));
    const shards = async () => (await processes()).filter((p) => p.args.includes(`-o ${out} --stdin-shards`));
    while (!(await shards()).length) await new Promise((r) => setTimeout(r, 50));
    child.kill('SIGINT');
    expect(await exited).toBe(130);
    expect(stdout).toMatch(new RegExp(`^stopped \\d of ${COUNT} samples in .*; manifest ${out}/manifest.jsonl\n`));
    for (let t = 0; t < 100 && (await shards()).length; t++) await new Promise((r) => setTimeout(r, 100));
    expect(await shards()).toEqual([]);
  });

  it('ends with the reason when a shard still fails after its retries, and at once when coif refuses its options', async () => {
    // coif_ray itself, with a "coif" that fails as coif does: its attempts counted in a file.
    const shard = async (exit: number) => {
      const tries = join(dir, `tries-${exit}`);
      const coifThatFails = ['sh', '-c', `echo try >> ${tries}; echo "coif: no space left" >&2; exit ${exit}`];
      const error = await run(python, ['-m', 'coif_ray', '--address', cluster!.address, '--recipe', recipe, '--out', join(dir, `failing-${exit}`),
        '--count', '2', '--shard-size', '2', '--max-retries', '1', '--', ...coifThatFails], { env: { ...process.env, PYTHONPATH: 'python' } })
        .then(() => { throw new Error('coif_ray succeeded'); }, (e: { code: number; stderr: string }) => e);
      return { code: error.code, last: error.stderr.trimEnd().split('\n').at(-1), tries: readFileSync(tries, 'utf8').split('\n').length - 1 };
    };
    const [failing, refused] = await Promise.all([shard(1), shard(2)]);
    expect(failing).toEqual({ code: 1, tries: 2, last: 'coif-ray: 1 of 1 task failed after 1 retry; the first: samples 0-1: coif dataset failed (exit code 1): coif: no space left' });
    expect(refused).toEqual({ code: 1, tries: 1, last: 'coif-ray: samples 0-1: coif dataset refused its options (exit code 2): coif: no space left' });
  });

  it('names the address it cannot reach, and the Python it cannot run', async () => {
    const port = await freePort();
    const unreachable = await failsHereWith({}, 'dataset', recipe, '-o', join(dir, 'bad'), '--count', '1', '--ray', `127.0.0.1:${port}`);
    expect(unreachable.code).toBe(1);
    expect(failureLine(unreachable.stderr)).toMatch(new RegExp(`^coif: on Ray: cannot reach the Ray cluster at 127\\.0\\.0\\.1:${port}: `));
    const missing = await failsHereWith({ COIF_RAY_PYTHON: join(dir, 'no-python') }, 'dataset', recipe, '-o', join(dir, 'bad'), '--count', '1', '--ray', 'auto');
    expect(missing.code).toBe(1);
    expect(failureLine(missing.stderr)).toContain(`cannot run ${join(dir, 'no-python')} for --ray (ENOENT) (COIF_RAY_PYTHON): npm run setup:ray makes .venv-ray`);
    expect(() => findRayPython({}, dir)).toThrow('no Python with Ray for --ray: run npm run setup:ray');
  });

  it('says when the Python has no Ray', async () => {
    const bare = join(dir, 'bare-python');
    // A Python without Ray: the same interpreter with its site-packages hidden.
    writeFileSync(bare, `#!/bin/sh\nexec ${JSON.stringify(python)} -S "$@"\n`, { mode: 0o755 });
    const { code, stderr } = await failsHereWith({ COIF_RAY_PYTHON: bare }, 'dataset', recipe, '-o', join(dir, 'bad'), '--count', '1', '--ray', 'auto');
    expect(code).toBe(1);
    expect(failureLine(stderr)).toMatch(/^coif: on Ray: this Python \(.*\) has no Ray: npm run setup:ray makes \.venv-ray with it/);
  });
});
