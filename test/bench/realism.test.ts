/**
 * The pieces of npm run bench:realism (bench/realism/) that its numbers rest
 * on: the display curve Cycles' light goes through is ours, and the hair mask
 * that flipHair averages over holds the hair and not the whole frame. They run
 * in the Python of .venv-clients (npm run setup:clients) or COIF_PYTHON;
 * without one they skip with a notice, and under CI=true that fails.
 */
import { existsSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { execFile } from 'node:child_process';
import { promisify } from 'node:util';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { coif } from '../cli/run-coif.ts';
import { undisplay } from '../../src/render/render-look.ts';

const run = promisify(execFile);
const PYTHON = process.env.COIF_PYTHON ?? (existsSync('.venv-clients/bin/python') ? '.venv-clients/bin/python' : '');
if (!PYTHON) {
  if (process.env.CI === 'true') throw new Error('no Python with bpy and flip-evaluator: .ci/run makes .venv-clients (npm run setup:clients)');
  console.warn('notice: no .venv-clients (npm run setup:clients): the checks of bench:realism\'s pieces are skipped');
}
const python = async (...args: string[]) => JSON.parse((await run(PYTHON, args, { timeout: 120_000, maxBuffer: 1 << 26 })).stdout.trim().split('\n').at(-1)!);

describe.skipIf(!PYTHON)('bench:realism\'s pieces', () => {
  const dir = mkdtempSync(join(tmpdir(), 'coif-realism-test-'));
  afterAll(() => rmSync(dir, { recursive: true, force: true }));

  it('displays light through the curve our renderers end with, and undoes it for the backdrop as they do', async () => {
    const shown = [0.02, 0.2, 0.5, 0.8, 0.95];
    // Our renderers' light for each display value, shown back through the Python curve.
    const back: number[] = await python('bench/realism/display.py', 'display', ...shown.map((c) => String(undisplay(c))));
    back.forEach((c, i) => expect(c).toBeCloseTo(shown[i], 6));
    const light: number[] = await python('bench/realism/display.py', 'undisplay', ...shown.map(String));
    light.forEach((l, i) => expect(l).toBeCloseTo(undisplay(shown[i]), 6));
    // Light beyond 1 is compressed, never clipped.
    const [one, four] = await python('bench/realism/display.py', 'display', '1', '4');
    expect(one).toBeLessThan(four);
    expect(four).toBeLessThan(1);
  });

  it('masks the hair of a Cycles render: some of the frame, not all of it, and the mask check refuses either', async () => {
    const scene = join(dir, 'scene.usda'), look = join(dir, 'look.json');
    await coif('export', 'examples/braid.coif.json', '--scene', scene, '--hairs', '6000', '--size', '64x64', '--up', 'z', '--units', 'm');
    writeFileSync(look, JSON.stringify({ width: 64, height: 64, background: [0.16, 0.17, 0.2], cuticleTilt: 2, ior: 1.55, redness: 1, melaninVariation: 0.1, roughness: 0.3, radialRoughness: 0.3 }));
    await run(PYTHON, ['bench/realism/cycles_render.py', scene, look, dir, '1', '--mask'], { timeout: 240_000, maxBuffer: 1 << 26 });
    const share = await python('-c', `import sys, json, numpy as np; sys.path.insert(0, "bench/realism"); from compare import hair_mask
m = hair_mask(np.load(${JSON.stringify(join(dir, 'hair-mask.npy'))}))
print(json.dumps([float(m.mean()), float(m[:32].mean()), float(m[56:].mean())]))`);
    const [frame, top, bottom] = share;
    expect(frame).toBeGreaterThan(0.01);
    expect(frame).toBeLessThan(0.5);
    // The hair is on the head, in the top half; the bottom rows are the shoulders.
    expect(top).toBeGreaterThan(frame);
    expect(bottom).toBe(0);
    for (const coverage of ['np.zeros((8, 8))', 'np.ones((8, 8))']) {
      await expect(run(PYTHON, ['-c', `import sys, numpy as np; sys.path.insert(0, "bench/realism"); from compare import hair_mask; hair_mask(${coverage})`]))
        .rejects.toMatchObject({ stderr: expect.stringContaining('the hair mask covers') });
    }
  }, 300_000);
});
