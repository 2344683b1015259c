/**
 * Proof with real clients: files that `coif export` writes, opened by Pixar's
 * usd-core (every validator it has), the Alembic library (alembic3d), and
 * Blender (bpy), which must make Curves objects with the right counts; and
 * animated Alembic grooms (one written directly, one by `coif simulate`),
 * whose frames both must play back.
 * They run in the Python of .venv-clients (npm run setup:clients, which
 * .ci/run does), or COIF_PYTHON; without one they skip with a notice, and
 * under CI=true that fails.
 */
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { execFile } from 'node:child_process';
import { promisify } from 'node:util';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { coif } from '../cli/run-coif.ts';
import { readUsdCurves } from '../../src/io/usd-curves.ts';
import { readAlembicCurves, writeAlembicCurves, type AlembicCurvesObject } from '../../src/io/alembic-curves.ts';

const run = promisify(execFile);
const PYTHON = process.env.COIF_PYTHON ?? (existsSync('.venv-clients/bin/python') ? '.venv-clients/bin/python' : '');
if (!PYTHON) {
  if (process.env.CI === 'true') throw new Error('no Python with usd-core, alembic3d and bpy: .ci/run makes .venv-clients (npm run setup:clients)');
  console.warn('notice: no .venv-clients (npm run setup:clients): the checks with usd-core, alembic3d and Blender are skipped');
}
const check = (script: string, ...args: (string | number)[]) => run(PYTHON, [join('test/clients', script), ...args.map(String)], { timeout: 120_000 });

describe.skipIf(!PYTHON)('exported files in the tools people use', () => {
  const dir = mkdtempSync(join(tmpdir(), 'coif-clients-'));
  const usda = join(dir, 'groom.usda'), abc = join(dir, 'groom.abc');
  const counts = (sets: { data: { offsets: Uint32Array }; guide: boolean }[], guide: boolean) => {
    const s = sets.filter((x) => x.guide === guide);
    return { curves: s.reduce((n, x) => n + x.data.offsets.length - 1, 0), points: s.reduce((n, x) => n + x.data.offsets[x.data.offsets.length - 1], 0) };
  };
  beforeAll(async () => {
    await coif('export', 'examples/braid.coif.json', '-o', usda, '--all', '--up', 'z', '--units', 'm', '--hairs', '1500');
    await coif('export', 'examples/braid.coif.json', '-o', abc, '--all', '--hairs', '1500');
  }, 120_000);

  it('USD: usd-core opens and validates it, with the strands and guides as BasisCurves', async () => {
    const sets = readUsdCurves(new Uint8Array(readFileSync(usda)), usda);
    const strands = counts(sets, false), guides = counts(sets, true);
    const { stdout } = await check('check_usd.py', usda, strands.curves, strands.points, guides.curves);
    expect(stdout).toContain('up axis Z, 1.0 m per unit');
    expect(stdout.trim().endsWith('ok')).toBe(true);
  });

  it('Alembic: the Alembic library reads the curves, the widths and Unreal\'s groom attributes', async () => {
    const all = counts(readAlembicCurves(new Uint8Array(readFileSync(abc)), abc).map((o) => ({ ...o, guide: false })), false);
    const { stdout } = await check('check_alembic.py', abc, all.curves, all.points);
    expect(stdout).toContain('groom attributes present');
  });

  it('Blender imports both as a Curves (hair) object with the right counts and the widths as radius', async () => {
    for (const file of [usda, abc]) {
      const strands = counts(file === usda ? readUsdCurves(new Uint8Array(readFileSync(file)), file) : readAlembicCurves(new Uint8Array(readFileSync(file)), file), false);
      const { stdout } = await check('check_blender.py', file, strands.curves, strands.points);
      expect(stdout.trim().endsWith('ok'), stdout).toBe(true);
    }
  });
});

describe.skipIf(!PYTHON)('an animated Alembic groom in the tools people use', () => {
  const file = join(mkdtempSync(join(tmpdir(), 'coif-clients-')), 'motion.abc');
  const fps = 30, startFrame = 3, frames = 5, strands = 40, per = 6;
  // Strands hanging in a row, swaying a little more each frame; the guides stand still.
  const offsets = Uint32Array.from({ length: strands + 1 }, (_, i) => i * per);
  const rest = Float32Array.from({ length: strands * per * 3 }, (_, i) => {
    const s = Math.floor(i / 3 / per), p = (i / 3) % per;
    return [s * 0.5, 30 - p * 2, 0][i % 3];
  });
  const motion = Array.from({ length: frames }, (_, k) => Float32Array.from(rest, (v, i) => (i % 3 === 0 ? v + Math.sin(k * 0.7 + Math.floor(i / 3)) * 0.3 * k : v)));
  const objects: AlembicCurvesObject[] = [
    { name: 'strands', data: { points: rest, offsets, widths: new Float32Array(strands * per).fill(0.01) }, guide: false, frames: motion },
    { name: 'guides', data: { points: rest.slice(0, 2 * per * 3), offsets: offsets.slice(0, 3) }, guide: true },
  ];
  writeFileSync(file, writeAlembicCurves(objects, { units: 'cm', fps, startFrame }));
  const lastLine = (stdout: string) => JSON.parse(stdout.trim().split('\n').at(-1)!);

  it('Alembic: the library reads every frame at its time, on a time sampling of 1/fps holding all the frames', async () => {
    const got = lastLine((await check('check_alembic_motion.py', file)).stdout);
    expect(got.samplings).toEqual([{ timePerCycle: 1, startTime: 0, maxSamples: 1 }, { timePerCycle: 1 / fps, startTime: startFrame / fps, maxSamples: frames }]);
    expect(got.start).toBe(startFrame / fps);
    expect(got.end).toBeCloseTo((startFrame + frames - 1) / fps, 12);
    expect(got.objects.strands.samples).toBe(frames);
    expect(got.objects.strands.constant).toBe(false);
    got.objects.strands.frames.forEach((f: { points: number; first: number[]; boundsHold: boolean }, k: number) => {
      expect(f.points).toBe(strands * per);
      expect(f.first, `frame ${k}`).toEqual(Array.from(motion[k].subarray(0, 3)));
      expect(f.boundsHold, `frame ${k}'s .selfBnds`).toBe(true);
    });
    expect(got.objects.guides.samples).toBe(frames);
    expect(got.objects.guides.constant).toBe(true);
  });

  it('Blender plays it back: the frame range from the file, a Mesh Sequence Cache, each frame\'s points', async () => {
    const got = lastLine((await check('check_blender_motion.py', file, fps)).stdout);
    expect([got.frameStart, got.frameEnd]).toEqual([startFrame, startFrame + frames - 1]);
    expect(got.objects.strands.modifiers).toEqual([['MESH_SEQUENCE_CACHE', got.cacheFiles[0]]]);
    expect(got.objects.strands.points).toBe(strands * per);
    expect(got.objects.guides.modifiers).toEqual([]); // it stands still: no cache to read
    for (let k = 0; k < frames; k++) {
      const [x, y, z] = motion[k].subarray(0, 3), at = got.objects.strands.first[startFrame + k];
      // Blender turns Alembic's Y up into its Z up: (x, y, z) becomes (x, -z, y).
      [x, -z, y].forEach((v, a) => expect(at[a], `frame ${startFrame + k}`).toBeCloseTo(v, 5));
    }
    expect(got.objects.strands.first[startFrame + 1][0]).not.toBeCloseTo(got.objects.strands.first[startFrame][0], 3);
  });
});

describe.skipIf(!PYTHON)('a `coif simulate` bake in the tools people use', () => {
  const file = join(mkdtempSync(join(tmpdir(), 'coif-clients-')), 'turntable.abc');
  const fps = 12, frames = 6;
  let baked: { strands: number; points: number };
  beforeAll(async () => {
    baked = JSON.parse((await coif('simulate', 'examples/braid.coif.json', '--motion', 'turntable', '--seconds', String(frames / fps), '--fps', String(fps), '--hairs', '1500', '-o', file, '--json')).stdout);
  }, 120_000);
  const lastLine = (stdout: string) => JSON.parse(stdout.trim().split('\n').at(-1)!);

  it('Alembic: the library reads a time sample a frame, each with every point', async () => {
    const got = lastLine((await check('check_alembic_motion.py', file)).stdout);
    expect(got.samplings[1]).toEqual({ timePerCycle: 1 / fps, startTime: 1 / fps, maxSamples: frames });
    expect(got.objects.Strands.samples).toBe(frames);
    expect(got.objects.Strands.constant).toBe(false);
    got.objects.Strands.frames.forEach((f: { points: number; boundsHold: boolean }, k: number) => {
      expect(f.points, `frame ${k}`).toBe(baked.points);
      expect(f.boundsHold, `frame ${k}'s .selfBnds`).toBe(true);
    });
  });

  it('Blender imports the animation with the frame range of the bake', async () => {
    const got = lastLine((await check('check_blender_motion.py', file, fps)).stdout);
    expect([got.frameStart, got.frameEnd]).toEqual([1, frames]);
    expect(got.objects.Strands.modifiers).toEqual([['MESH_SEQUENCE_CACHE', got.cacheFiles[0]]]);
    expect(got.objects.Strands.points).toBe(baked.points);
    // The head turns: the first strand's root goes round with it.
    expect(got.objects.Strands.first[frames]).not.toEqual(got.objects.Strands.first[1]);
  });
});

describe.skipIf(!PYTHON)('a coloured groom in the tools people use', () => {
  const dir = mkdtempSync(join(tmpdir(), 'coif-clients-'));
  const style = join(dir, 'coloured.coif.json'), usda = join(dir, 'coloured.usda'), abc = join(dir, 'coloured.abc');
  beforeAll(async () => {
    const doc = JSON.parse(readFileSync('examples/braid.coif.json', 'utf8'));
    doc.colour = { melanin: 0.7, redness: 0.4, tipMelanin: 0.3, variation: 0.2, seed: 5, paint: [{ centre: [0, 12, 2], radius: 3, melanin: 0.1, redness: 0.8, strength: 0.9 }] };
    writeFileSync(style, JSON.stringify(doc));
    await coif('export', style, '-o', usda, '--hairs', '1500');
    await coif('export', style, '-o', abc, '--hairs', '1500');
  }, 120_000);

  it('USD: displayColor per vertex and the melanin primvars per curve, as usd-core reads them', async () => {
    const [strands] = readUsdCurves(new Uint8Array(readFileSync(usda)), usda);
    const { stdout } = await check('check_usd.py', usda, strands.data.offsets.length - 1, strands.data.points.length / 3, '--colour');
    expect(stdout.trim().endsWith('ok')).toBe(true);
  });

  it('Alembic: groom_color per vertex, as the Alembic library reads it', async () => {
    const [strands] = readAlembicCurves(new Uint8Array(readFileSync(abc)), abc);
    const { stdout } = await check('check_alembic.py', abc, strands.data.offsets.length - 1, strands.data.points.length / 3, '--colour');
    expect(stdout).toContain('groom attributes present');
  });
});
