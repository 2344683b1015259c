import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { spawn } from 'node:child_process';
import { createHash } from 'node:crypto';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { datasetCommand } from '../../src/cli/dataset-command.ts';
import type { SampleRecord } from '../../src/cli/dataset-sample.ts';
import { readUscData } from '../../src/io/usc-data.ts';
import { parseStyleDocument } from '../../src/style/read-style.ts';
import { StyleSession } from '../../src/style/style-session.ts';
import { createMannequin } from '../../src/core/mannequin.ts';
import { prepareHead } from '../../src/core/hair-model.ts';
import { orientationPng, strandMaps } from '../../src/render/strand-maps.ts';
import { loadHead, loadStyle } from '../../src/cli/load-head.ts';
import { hasShared, LEE_PERRY_SMITH } from '../shared-assets.ts';

const dir = mkdtempSync(join(tmpdir(), 'coif-dataset-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

/** A light recipe: a few thousand strands, every kind of strand output and the per-view maps. */
const RECIPE = {
  format: 'coif-recipe', version: 1, seed: 11,
  params: { density: 12, segments: 12, length: [10, 26], wispSize: [8, 24], settleSteps: 10 },
  operations: [
    { op: 'comb', odds: 0.5, direction: { choice: ['back', 'down'] } },
    { op: 'cut', odds: 0.6, height: [-14, -4], slope: [-3, 3] },
    { op: 'curls', odds: 0.5, count: 2 },
  ],
  modifiers: [{ kind: 'frizz', odds: 0.5, params: { amount: [0.02, 0.1] } }],
  colour: { melanin: [0.1, 0.9], redness: [0, 0.5] },
  views: [{ name: 'front', distance: 60, azimuth: [-15, 15] }],
  render: { size: 64 },
  outputs: ['style', 'data', 'ply', 'abc', 'orientation', 'depth', 'mask'],
};

function write(name: string, recipe: unknown): string {
  const file = join(dir, name);
  writeFileSync(file, JSON.stringify(recipe));
  return file;
}

const quiet = () => undefined;
const run = (...args: string[]) => datasetCommand(args, quiet, quiet);
const records = (out: string): SampleRecord[] => readFileSync(join(out, 'manifest.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l));
/** Each sample's files by their hashes, computed from the bytes on disk. */
function hashes(out: string, id: string): Record<string, string> {
  const folder = join(out, 'samples', id);
  return Object.fromEntries(readdirSync(folder).filter((f) => f !== 'sample.json').sort().map((f) => [f, createHash('sha256').update(readFileSync(join(folder, f))).digest('hex')]));
}

/** `coif dataset …` in a child process, stopped with `signal` once `after` samples are complete. */
function interrupted(signal: NodeJS.Signals, after: number, ...args: string[]): Promise<{ code: number | null; signal: NodeJS.Signals | null; stdout: string }> {
  const out = args[args.indexOf('-o') + 1];
  return new Promise((resolve) => {
    const child = spawn(process.execPath, ['bin/coif.mjs', 'dataset', ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
    let stdout = '';
    child.stdout.on('data', (d) => { stdout += d; });
    const poll = setInterval(() => {
      const done = existsSync(join(out, 'samples')) ? readdirSync(join(out, 'samples')).filter((s) => existsSync(join(out, 'samples', s, 'sample.json'))).length : 0;
      if (done >= after) { clearInterval(poll); child.kill(signal); }
    }, 50);
    child.on('exit', (code, sig) => { clearInterval(poll); resolve({ code, signal: sig, stdout }); });
  });
}

describe('coif dataset', () => {
  const recipe = write('light.coif-recipe.json', RECIPE);
  const whole = join(dir, 'whole');
  beforeAll(async () => {
    // Two worker processes.
    expect(await run(recipe, '-o', whole, '--count', '5', '--workers', '2')).toBe(0);
  });

  it('writes every output of every sample, with a record per sample in the manifest', () => {
    const rs = records(whole);
    expect(rs.map((r) => r.id)).toEqual(['s000000', 's000001', 's000002', 's000003', 's000004']);
    for (const r of rs) {
      expect(r.error).toBeUndefined();
      expect(r.files.map((f) => f.name).sort()).toEqual(['depth-front.png', 'mask-front.png', 'orientation-front.png', 'strands.abc', 'strands.data', 'strands.ply', 'style.coif.json']);
      // The record's hashes are the files'.
      expect(Object.fromEntries(r.files.map((f) => [f.name, f.sha256]))).toEqual(hashes(whole, r.id));
      expect(r.drawn?.params.seed).toBe(r.seed);
    }
    // The draws differ from sample to sample.
    expect(new Set(rs.map((r) => r.drawn?.params.length)).size).toBe(5);
  });

  it('makes sample i bit for bit the same alone as in a run of several', async () => {
    const alone = join(dir, 'alone');
    expect(await run(recipe, '-o', alone, '--start', '3', '--count', '1', '--workers', '1')).toBe(0);
    expect(records(alone).map((r) => r.id)).toEqual(['s000003']);
    expect(hashes(alone, 's000003')).toEqual(hashes(whole, 's000003'));
  });

  it('makes sample 57 of a run of 100 as it makes it alone', async () => {
    // Hair as light as it gets: the samples' independence, not their detail, is checked.
    const tiny = write('tiny.coif-recipe.json', { ...RECIPE, params: { density: 1, wispSize: 4, segments: 4, length: [10, 26], settleSteps: 2 }, outputs: ['style', 'data'] });
    const hundred = join(dir, 'hundred'), one = join(dir, 'one');
    expect(await run(tiny, '-o', hundred, '--count', '100', '--workers', '2')).toBe(0);
    expect(records(hundred)).toHaveLength(100);
    expect(await run(tiny, '-o', one, '--start', '57', '--count', '1', '--workers', '1')).toBe(0);
    expect(hashes(one, 's000057')).toEqual(hashes(hundred, 's000057'));
    expect(hashes(hundred, 's000057')).not.toEqual(hashes(hundred, 's000056'));
  });

  it("writes .data strands that read back as the sample's style document replays, and its orientation map", () => {
    const id = 's000001', folder = join(whole, 'samples', id);
    const doc = parseStyleDocument(readFileSync(join(folder, 'style.coif.json'), 'utf8'), 'style.coif.json');
    const head = createMannequin();
    const strands = StyleSession.replay(prepareHead(head, doc.params.collisionResolution), doc, { limit: 1, strandBudget: 0 }).shownModel().strands;
    const data = readUscData(readFileSync(join(folder, 'strands.data')), 'strands.data');
    expect(data.offsets.length - 1).toBe(strands.strandCount);
    expect(Array.from(data.offsets)).toEqual(Array.from(strands.offsets()));
    const p = strands.positions();
    let worst = 0;
    // .data is in metres.
    for (let i = 0; i < p.length; i++) worst = Math.max(worst, Math.abs(data.points[i] * 100 - p[i]));
    expect(worst).toBeLessThan(1e-4);
    const view = records(whole)[1].drawn!.views[0];
    expect(readFileSync(join(folder, 'orientation-front.png')).equals(orientationPng(strandMaps(head, strands, view.camera, 64, 64)))).toBe(true);
  });

  it.skipIf(!hasShared)('grows samples on the heads the recipe names, by weight, and their documents name the head file', async () => {
    const heads = write('heads.coif-recipe.json', { ...RECIPE, heads: ['mannequin', { head: LEE_PERRY_SMITH, weight: 2 }], operations: [], modifiers: [], outputs: ['style', 'mask'] });
    const out = join(dir, 'heads');
    expect(await run(heads, '-o', out, '--count', '4', '--workers', '1')).toBe(0);
    const rs = records(out);
    expect(new Set(rs.map((r) => r.head))).toEqual(new Set(['mannequin', LEE_PERRY_SMITH]));
    for (const r of rs.filter((x) => x.head !== 'mannequin')) {
      const { doc, headFile } = await loadStyle(join(out, 'samples', r.id, 'style.coif.json'));
      expect(headFile).toBe(LEE_PERRY_SMITH);
      const head = await loadHead(headFile);
      expect(doc.head).toMatchObject({ vertices: head.positions.length / 3, triangles: head.indices.length / 3 });
      // The map shows this head's hair: it differs from the mannequin's sample's.
      expect(r.files.find((f) => f.name === 'mask-front.png')!.sha256).not.toBe(rs.find((x) => x.head === 'mannequin')!.files.find((f) => f.name === 'mask-front.png')!.sha256);
    }
  });

  it('records a sample whose groom fails and makes the others', async () => {
    // Cuts up to 30 cm: above the crown (about 13 cm), above every root.
    const cutting = write('cutting.coif-recipe.json', { ...RECIPE, seed: 4, operations: [{ op: 'cut', height: [-10, 30] }], outputs: ['style', 'data'] });
    const out = join(dir, 'cutting');
    expect(await run(cutting, '-o', out, '--count', '6', '--workers', '1')).toBe(0);
    const rs = records(out);
    expect(rs).toHaveLength(6);
    const failed = rs.filter((r) => r.error);
    expect(failed.length).toBeGreaterThan(0);
    expect(failed.length).toBeLessThan(6);
    for (const r of failed) {
      expect(r.error).toMatch(/^the cut at [\d.]+ cm is above every root: it would cut no hair$/);
      expect(r.transient).toBeUndefined();
    }
    for (const r of rs.filter((x) => !x.error)) expect(r.files.map((f) => f.name)).toEqual(['style.coif.json', 'strands.data']);
    // A rerun finds them all done, failures included: the same draw fails the same way.
    const lines: string[] = [];
    expect(await datasetCommand([cutting, '-o', out, '--count', '6', '--json'], (l) => lines.push(l), quiet)).toBe(0);
    expect(JSON.parse(lines[0])).toMatchObject({ made: 0, skipped: 6, failed: failed.length });
  });

  it('refuses a bad recipe, a missing head or another recipe\'s folder before making anything', async () => {
    const bad = write('bad.coif-recipe.json', { ...RECIPE, operations: [{ op: 'cut', height: [5, -5] }] });
    await expect(run(bad, '-o', join(dir, 'bad'), '--count', '2')).rejects.toThrow(/^operations\[0\]\.height: a range must go from low to high \(got 5 to -5\) \(in .*bad\.coif-recipe\.json\)$/);
    expect(existsSync(join(dir, 'bad'))).toBe(false);
    const headless = write('headless.coif-recipe.json', { ...RECIPE, heads: ['no-such-head.glb'] });
    await expect(run(headless, '-o', join(dir, 'headless'), '--count', '2')).rejects.toThrow(/no-such-head\.glb/);
    expect(existsSync(join(dir, 'headless'))).toBe(false);
    const other = write('other.coif-recipe.json', { ...RECIPE, seed: 12 });
    await expect(run(other, '-o', whole, '--count', '2')).rejects.toThrow(/holds samples of another recipe/);
    await expect(run(recipe, '-o', join(dir, 'x'))).rejects.toThrow(/--count is needed/);
    await expect(run(recipe, '-o', join(dir, 'x'), '--count', '2.5')).rejects.toThrow(/--count must be a whole number/);
  });

  it('resumes a run killed partway, or stopped with Ctrl+C, to the files of an uninterrupted one', async () => {
    const killed = join(dir, 'killed');
    const k = await interrupted('SIGKILL', 2, recipe, '-o', killed, '--count', '5', '--workers', '1');
    expect(k.signal).toBe('SIGKILL');
    const left = readdirSync(join(killed, 'samples')).filter((s) => existsSync(join(killed, 'samples', s, 'sample.json')));
    expect(left.length).toBeGreaterThanOrEqual(2);
    expect(left.length).toBeLessThan(5);
    expect(await run(recipe, '-o', killed, '--count', '5')).toBe(0);
    expect(records(killed).map((r) => r.id)).toEqual(records(whole).map((r) => r.id));
    for (const r of records(whole)) expect(hashes(killed, r.id)).toEqual(hashes(whole, r.id));
    // Nothing half-written is left behind.
    for (const s of readdirSync(join(killed, 'samples'))) expect(readdirSync(join(killed, 'samples', s)).filter((f) => f.endsWith('.tmp'))).toEqual([]);

    const stopped = join(dir, 'stopped');
    const c = await interrupted('SIGINT', 1, recipe, '-o', stopped, '--count', '5', '--workers', '2');
    expect(c.code).toBe(130);
    expect(c.stdout).toMatch(/^stopped \d of 5 samples/m);
    const kept = records(stopped);
    expect(kept.length).toBeGreaterThanOrEqual(1);
    expect(kept.length).toBeLessThan(5);
    expect(await run(recipe, '-o', stopped, '--count', '5')).toBe(0);
    for (const r of records(whole)) expect(hashes(stopped, r.id)).toEqual(hashes(whole, r.id));
  });
});
