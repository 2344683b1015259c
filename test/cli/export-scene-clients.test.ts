/**
 * The scene stage in the tools people finish in: usd-core (every validator,
 * then what a renderer traversing it finds) and Blender (bpy: what its USD
 * importer makes). Nothing is rendered. They run in the Python of
 * .venv-clients (npm run setup:clients) or COIF_PYTHON; without one they skip
 * with a notice, and under CI=true that fails.
 */
import { existsSync, mkdtempSync, writeFileSync } from 'node:fs';
import { execFile } from 'node:child_process';
import { promisify } from 'node:util';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { coif } from './run-coif.ts';
import { LIGHT_PRESETS } from '../../src/render/render-settings.ts';
import { exportScene } from '../../src/io/scene-export.ts';
import { createMannequin } from '../../src/core/mannequin.ts';
import { growHair, prepareHead } from '../../src/core/hair-model.ts';
import { resolveParams } from '../../src/core/params.ts';
import type { Vec3 } from '../../src/core/vec3.ts';

const run = promisify(execFile);
const PYTHON = process.env.COIF_PYTHON ?? (existsSync('.venv-clients/bin/python') ? '.venv-clients/bin/python' : '');
if (!PYTHON) {
  if (process.env.CI === 'true') throw new Error('no Python with usd-core and bpy: .ci/run makes .venv-clients (npm run setup:clients)');
  console.warn('notice: no .venv-clients (npm run setup:clients): the scene checks with usd-core and Blender are skipped');
}
/** The JSON object a check script prints last. */
const check = async (script: string, file: string) => {
  const { stdout } = await run(PYTHON, [join('test/clients', script), file], { timeout: 120_000, maxBuffer: 1 << 24 });
  return JSON.parse(stdout.trim().split('\n').at(-1)!);
};

type V = number[];
const unit = (v: V) => { const l = Math.hypot(...v); return v.map((x) => x / l); };
/** Head frame (y up, cm) to the z-up frame the stage is written in: (x, y, z) is (x, -z, y). */
const zUp = ([x, y, z]: V) => [x, -z, y];
const angle = (a: V, b: V) => Math.acos(Math.min(1, a.reduce((s, v, i) => s + v * unit(b)[i], 0) / Math.hypot(...a))) * 180 / Math.PI;

describe.skipIf(!PYTHON)('the scene stage in usd-core and Blender', () => {
  const dir = mkdtempSync(join(tmpdir(), 'coif-scene-clients-'));
  const stage = join(dir, 'scene.usda');
  const camera = [30, 5, 70], target = [0, -2, 0], fov = 32, lights = LIGHT_PRESETS.studio;
  const view = unit(zUp(camera.map((v, i) => target[i] - v)));
  beforeAll(async () => {
    // z up and metres: Blender's own frame, so its world directions are the stage's.
    await coif('export', 'examples/braid.coif.json', '--scene', stage, '--hairs', '1500', '--up', 'z', '--units', 'm',
      '--lights', 'studio', '--camera', camera.join(','), '--target', target.join(','), '--fov', String(fov), '--size', '640x480');
  }, 120_000);

  it('usd-core validates it and finds one camera, the lights toward their directions, and the hair with its look', async () => {
    const s = await check('check_scene_usd.py', stage);
    expect(s.errors).toEqual([]);
    expect(s.validators).toBeGreaterThan(0);
    expect([s.upAxis, s.metersPerUnit]).toEqual(['Z', 1]);
    expect(s.cameras).toHaveLength(1);
    const [cam] = s.cameras;
    expect(angle(cam.view, view)).toBeLessThan(1e-3);
    cam.position.forEach((v: number, i: number) => expect(v).toBeCloseTo(zUp(camera)[i] / 100, 6));
    expect(cam.fov).toBeCloseTo(fov, 4);
    expect(cam.aspect).toBeCloseTo(4 / 3, 5);
    expect(s.renderSettings).toEqual({ camera: [cam.path], resolution: [640, 480] });
    expect(s.lights).toHaveLength(lights.length);
    s.lights.forEach((l: { toward: V; intensity: number; color: V; normalize: boolean; shadow: boolean }, i: number) => {
      expect(angle(l.toward, zUp(lights[i].direction))).toBeLessThan(1e-3);
      expect(l.intensity).toBeCloseTo(lights[i].intensity * Math.PI, 5);
      l.color.forEach((c, k) => expect(c).toBeCloseTo(lights[i].color[k], 6));
      expect([l.normalize, l.shadow]).toEqual([true, lights[i].shadows]);
    });
    // One curves prim: the hair is drawn once.
    expect(s.curves).toHaveLength(1);
    const [hair] = s.curves;
    expect(hair).toMatchObject({ path: '/Scene/Groom/Strands', purpose: 'default' });
    expect(hair.widths).toBe(hair.points);
    for (const name of ['roughness', 'radialRoughness', 'cuticleTilt', 'ior']) expect(hair.primvars[name], name).toBeDefined();
    for (const name of ['rootUV', 'region', 'wisp']) expect(hair.primvars[name]).toMatchObject({ interpolation: 'uniform', count: hair.curves });
    expect(hair.primvars.displayColor).toMatchObject({ interpolation: 'vertex', count: hair.points });
    expect(s.meshes).toEqual([expect.objectContaining({ path: '/Scene/Head' })]);
    expect(s.meshes[0].normals).toBe(s.meshes[0].points);
  });

  it('Blender imports the camera looking the same way with the same vertical angle, the lights as suns, the hair and the head', async () => {
    const b = await check('check_scene_blender.py', stage);
    expect(b.cameras).toHaveLength(1);
    const [cam] = b.cameras;
    expect(angle(cam.view, view)).toBeLessThan(1e-3);
    expect(cam.angleY * 180 / Math.PI).toBeCloseTo(fov, 3);
    // The sensor has the image's shape: with the resolution set to 640 × 480 the framing is the renderer's.
    expect(cam.sensor[0] / cam.sensor[1]).toBeCloseTo(4 / 3, 5);
    expect(b.lights.map((l: { type: string }) => l.type)).toEqual(lights.map(() => 'SUN'));
    b.lights.forEach((l: { toward: V; energy: number }, i: number) => {
      expect(angle(l.toward, zUp(lights[i].direction))).toBeLessThan(1e-3);
      // A sun's strength is the irradiance it gives: π × ours, whose Lambert shading has no 1/π.
      expect(l.energy).toBeCloseTo(lights[i].intensity * Math.PI, 4);
    });
    expect(b.curves).toHaveLength(1);
    expect(b.curves[0].curves).toBe(1500);
    expect(b.curves[0].attributes).toEqual(expect.arrayContaining(['radius', 'displayColor', 'roughness', 'radialRoughness']));
    expect(b.meshes).toEqual([expect.objectContaining({ name: 'Head' })]);
  });

  it('Blender turns a stage written y up in cm (the defaults) into its z-up metres, the camera and lights with it', async () => {
    const yUp = join(dir, 'y-up.usda');
    await coif('export', 'examples/braid.coif.json', '--scene', yUp, '--hairs', '1500', '--lights', 'backlit', '--camera', camera.join(','), '--target', target.join(','));
    const b = await check('check_scene_blender.py', yUp);
    const [cam] = b.cameras;
    expect(angle(cam.view, view)).toBeLessThan(1e-3);
    cam.location.forEach((v: number, i: number) => expect(v).toBeCloseTo(zUp(camera)[i] / 100, 5));
    b.lights.forEach((l: { toward: V }, i: number) => expect(angle(l.toward, zUp(LIGHT_PRESETS.backlit[i].direction))).toBeLessThan(1e-3));
  });

  it('carries a melanin varied per strand to usd-core and into Blender as a curve attribute', async () => {
    const head = createMannequin();
    const { model } = growHair(prepareHead(head, 48), resolveParams({ density: 2 }));
    const file = join(dir, 'melanin.usda');
    writeFileSync(file, exportScene(model, head, {
      width: 256, height: 256, hairBase: [0.1, 0.05, 0.02], hairTip: [0.3, 0.2, 0.1], melanin: 0.3, melaninVariation: 0.2, roughness: 0.4,
      lights: [{ direction: [0, 0.25, -1] as Vec3, color: [1, 1, 1], intensity: 1, shadows: true }], camera: { position: [0, 0, 80], target: [0, 0, 0], fov: 30 },
    }, { units: 'cm', up: 'y', curves: 'strands' }));
    const [hair] = (await check('check_scene_usd.py', file)).curves;
    const strands = model.strands.strandCount;
    expect(hair.primvars.melanin).toMatchObject({ interpolation: 'uniform', count: strands });
    expect(hair.primvars.melaninRedness).toMatchObject({ interpolation: 'constant', count: 1 });
    expect(hair.primvars.roughness).toMatchObject({ interpolation: 'constant', first: expect.closeTo(0.4, 6) });
    const b = await check('check_scene_blender.py', file);
    expect(b.curves[0].attributes).toContain('melanin');
  });
});
