/**
 * The scene stage's text (usd-scene.ts, scene-export.ts): one camera framed as
 * asked, one DistantLight per light turned toward it, the groom's curves with
 * the look primvars added to them, the head with normals; and the per-strand look.
 * Opening it in usd-core and Blender is test/cli/export-scene-clients.test.ts.
 */
import { describe, expect, it } from 'vitest';
import { cameraAxes, writeUsdScene, type UsdScene } from '../../src/io/usd-scene.ts';
import { hairLook, HAIR_LOOK_DEFAULTS, strandLook } from '../../src/io/strand-look.ts';
import { readUsdCurves, UsdText, writeCurvesPrim, writeUsdCurves } from '../../src/io/usd-curves.ts';
import { exportScene } from '../../src/io/scene-export.ts';
import { createMannequin } from '../../src/core/mannequin.ts';
import { growHair, prepareHead } from '../../src/core/hair-model.ts';
import { resolveParams } from '../../src/core/params.ts';
import type { Vec3 } from '../../src/core/vec3.ts';
import { hairShadingFromSettings, melaninQuantity, strandMaterial } from '../../src/render/hair-bsdf.ts';
import { FINAL } from '../../src/render/render-settings.ts';
import { resolveRenderSettings } from '../../src/render/render-settings.ts';

const unit = (v: number[]) => { const l = Math.hypot(...v); return v.map((x) => x / l); };
const close = (a: number[], b: number[], eps = 1e-6) => a.forEach((v, i) => expect(Math.abs(v - b[i]), `${a} vs ${b}`).toBeLessThan(eps));

/** Two curves (3 and 2 points), a one-triangle head, a camera and `lights`. */
function tinyScene(lights: UsdScene['lights'], melaninVariation = 0): UsdScene {
  const data = { points: Float32Array.from([0, 0, 0, 0, 1, 0, 0, 2, 0, 1, 0, 0, 1, 1, 0]), offsets: Uint32Array.from([0, 3, 5]), widths: new Float32Array(5).fill(0.008) };
  return {
    curves: [{ name: 'Strands', data, guide: false }],
    looks: [strandLook({ ...HAIR_LOOK_DEFAULTS, melaninVariation }, 2)],
    head: { name: 'tri', positions: Float32Array.from([0, 0, 0, 1, 0, 0, 0, 1, 0]), normals: Float32Array.from([0, 0, 1, 0, 0, 1, 0, 0, 1]), indices: Uint32Array.from([0, 1, 2]) },
    camera: { position: [42, 4, 78], target: [0, -3, 0], up: [0, 1, 0], fov: 35, aspect: 4 / 3, clip: [1, 2000] },
    lights, resolution: [640, 480],
  };
}

const text = (s: UsdScene, metersPerUnit = 0.01) => new TextDecoder().decode(writeUsdScene(s, { metersPerUnit, upAxis: 'Y' }));
/** The body of the prim `def TYPE "NAME"` (up to its closing brace at the same indent). */
function prim(t: string, type: string, name: string): string {
  const m = new RegExp(`^( *)def ${type} "${name}"[^]*?^\\1}`, 'm').exec(t);
  if (!m) throw new Error(`no ${type} ${name}`);
  return m[0];
}
const matrix = (body: string) => [...(/xformOp:transform = \( (.*) \)$/m.exec(body)![1]).matchAll(/\(([^()]*)\)/g)].map((r) => r[1].split(',').map(Number));
const value = (body: string, decl: string) => Number(new RegExp(`${decl} = ([-\\d.e]+)`).exec(body)![1]);

describe('the USD scene stage', () => {
  const lights = [
    { direction: [-0.5, 0.8, 0.6] as Vec3, color: [1, 0.97, 0.92] as Vec3, intensity: 1.1, shadows: true },
    { direction: [0, 0, -3] as Vec3, color: [0.5, 0.5, 1] as Vec3, intensity: 0.3, shadows: false },
    { direction: [0, 1, 0] as Vec3, color: [1, 1, 1] as Vec3, intensity: 2, shadows: true },
  ];
  const t = text(tinyScene(lights));

  it('has one camera, looking from its position at its target with the vertical field of view asked for', () => {
    expect(t.match(/def Camera /g)).toHaveLength(1);
    const cam = prim(t, 'Camera', 'Camera');
    const [x, y, z, at] = matrix(cam);
    close(at, [42, 4, 78, 1]);
    // USD cameras look down their -z: +z is the way back from the target.
    close(z.slice(0, 3), unit([42, 7, 78]));
    expect(y[1]).toBeGreaterThan(0.9);
    close([x[0] * y[0] + x[1] * y[1] + x[2] * y[2], x[3], y[3], z[3]], [0, 0, 0, 0]);
    const focal = value(cam, 'float focalLength'), vertical = value(cam, 'float verticalAperture');
    expect(2 * Math.atan(vertical / 2 / focal) * 180 / Math.PI).toBeCloseTo(35, 4);
    expect(value(cam, 'float horizontalAperture') / vertical).toBeCloseTo(4 / 3, 6);
    // Apertures are in tenths of a stage unit: 24 mm is 24 tenths of a cm, 0.24 tenths of a metre.
    expect(vertical).toBe(24);
    expect(value(prim(text(tinyScene(lights), 1), 'Camera', 'Camera'), 'float verticalAperture')).toBeCloseTo(0.24, 9);
    expect(t).toMatch(/rel camera = <\/Scene\/Camera>\n\s*uniform int2 resolution = \(640, 480\)/);
  });

  it('has a DistantLight per light, each turned to shine from its direction, with its colour and intensity', () => {
    expect(t.match(/def DistantLight /g)).toHaveLength(3);
    lights.forEach((l, i) => {
      const body = prim(t, 'DistantLight', `Light${i + 1}`);
      const [x, y, z] = matrix(body);
      // A distant light shines down its -z: its +z points toward the light.
      close(z.slice(0, 3), unit(l.direction));
      close([x[0] * z[0] + x[1] * z[1] + x[2] * z[2], y[0] * z[0] + y[1] * z[1] + y[2] * z[2], Math.hypot(...x.slice(0, 3))], [0, 0, 1]);
      expect(body).toContain(`color3f inputs:color = (${l.color.join(', ')})`);
      expect(value(body, 'float inputs:intensity')).toBeCloseTo(l.intensity * Math.PI, 5);
      expect(body).toContain(`bool inputs:shadow:enable = ${l.shadows ? 1 : 0}`);
    });
  });

  it('holds the curves once, in /Scene/Groom, as usd-curves writes them with the look primvars added', () => {
    expect(t.match(/def BasisCurves /g)).toHaveLength(1);
    // No class, over or reference: the prims are where they are drawn.
    expect(t).not.toMatch(/^\s*(class|over) |references/m);
    const groom = prim(t, 'Xform', 'Groom'), curves = prim(groom, 'BasisCurves', 'Strands');
    expect(prim(t, 'Xform', 'Scene')).toContain(groom);
    expect(groom).toMatch(/^ {4}def Xform "Groom" \(\n {8}kind = "component"\n {4}\)\n {4}\{\n {8}def BasisCurves "Strands"\n/);
    // The prim of `coif export`'s curves, four spaces deeper, then the look.
    const alone = prim(new TextDecoder().decode(writeUsdCurves(tinyScene([]).curves, { metersPerUnit: 0.01, upAxis: 'Y' })), 'BasisCurves', 'Strands');
    const shifted = alone.replace(/^(?=.)/gm, '    '), close = shifted.lastIndexOf('\n') + 1, end = curves.lastIndexOf('\n') + 1;
    expect(curves.slice(0, close)).toBe(shifted.slice(0, close));
    expect(curves.slice(end)).toBe(shifted.slice(close));
    const look = curves.slice(close, end);
    for (const [name, v] of [['melanin', 0.8], ['melaninRedness', 1], ['roughness', 0.3], ['radialRoughness', 0.3], ['cuticleTilt', 2], ['ior', 1.55]] as const) {
      expect(look).toMatch(new RegExp(`^ {12}float primvars:${name} = ${v} \\(\\n {16}interpolation = "constant"\\n {12}\\)$`, 'm'));
    }
    // Our own reader finds the curves too, so `coif import` takes a scene.
    const [read] = readUsdCurves(new TextEncoder().encode(t), 'scene.usda');
    expect(read.data.offsets).toEqual(Uint32Array.from([0, 3, 5]));
  });

  it('writes a varied melanin as one value per curve', () => {
    const curves = prim(text(tinyScene(lights, 0.5)), 'BasisCurves', 'Strands');
    const m = /float\[\] primvars:melanin = \[([^\]]*)\] \(\s*interpolation = "uniform"/.exec(curves)!;
    expect(m[1].split(',').map(Number)).toHaveLength(2);
  });

  it('refuses a per-curve primvar that does not hold one value a curve, or a bad primvar name', () => {
    const curves = tinyScene([]).curves[0];
    expect(() => writeCurvesPrim(new UsdText(), curves, '', [{ name: 'melanin', value: [0.1, 0.2, 0.3] }])).toThrow('primvar melanin of Strands holds 3 values for 2 curves');
    expect(() => writeCurvesPrim(new UsdText(), curves, '', [{ name: 'a b', value: 1 }])).toThrow('"a b" is not a primvar name');
  });

  it('writes the head as a mesh of triangles with vertex normals and no subdivision', () => {
    const head = prim(t, 'Mesh', 'Head');
    expect(head).toContain('int[] faceVertexCounts = [3]');
    expect(head).toContain('int[] faceVertexIndices = [0, 1, 2]');
    expect(head).toMatch(/normal3f\[\] normals = \[\(0, 0, 1\), \(0, 0, 1\), \(0, 0, 1\)\] \(\s*interpolation = "vertex"/);
    expect(head).toContain('uniform token subdivisionScheme = "none"');
  });

  it('refuses a camera at its target or looking along its up', () => {
    expect(() => cameraAxes([0, 0, 5], [0, 0, 5], [0, 1, 0])).toThrow('the camera is at its target');
    expect(() => cameraAxes([0, 9, 0], [0, 0, 0], [0, 1, 0])).toThrow('the camera looks straight along its up direction');
  });
});

describe('the hair look', () => {
  it('takes the settings\' fields and Blender\'s defaults for the rest; without melanin the hair is its colour', () => {
    expect(hairLook({ roughness: 0.5, melanin: 0.2 })).toEqual({ ...HAIR_LOOK_DEFAULTS, roughness: 0.5, melanin: 0.2 });
    expect(hairLook({}).melanin).toBeUndefined();
    expect(strandLook(hairLook({}), 3).melanin).toBeUndefined();
    expect(text({ ...tinyScene([{ direction: [0, 1, 0], color: [1, 1, 1], intensity: 1, shadows: true }]), looks: [strandLook(hairLook({}), 2)] })).not.toContain('primvars:melanin');
  });

  it('carries the melanin at the tip, varied per strand by the root\'s own factor, as the renderer draws it', () => {
    const look = hairLook({ melanin: 0.6, tipMelanin: 0.2, melaninVariation: 0.3 });
    expect(look.tipMelanin).toBe(0.2);
    // No tip without a root's melanin (the settings refuse it; the look leaves it out).
    expect(hairLook({ tipMelanin: 0.2 }).tipMelanin).toBeUndefined();
    const strands = strandLook(look, 50);
    const root = strands.melanin as Float32Array, tip = strands.tipMelanin as Float32Array;
    const shading = hairShadingFromSettings({ ...FINAL, melanin: 0.6, tipMelanin: 0.2, melaninVariation: 0.3 });
    for (let s = 0; s < 50; s++) {
      expect(tip[s] / root[s]).toBeCloseTo(0.2 / 0.6, 5);
      // The engine's strand s at its tip has that melanin.
      const m = strandMaterial(shading, s, 1);
      expect(m.absorption[1] / shading.tipPigment[1]).toBeCloseTo(melaninQuantity(tip[s]), 4);
    }
    const curves = prim(text({ ...tinyScene([]), looks: [strandLook(hairLook({ melanin: 0.6, tipMelanin: 0.2 }), 2)] }), 'BasisCurves', 'Strands');
    expect(curves).toMatch(/float primvars:tipMelanin = 0\.2 \(\n\s*interpolation = "constant"/);
  });

  it('varies melanin and both roughnesses per strand within 1 ± the variation, the same on every export', () => {
    const look = { ...HAIR_LOOK_DEFAULTS, melanin: 0.5, melaninVariation: 0.2, roughnessVariation: 0.4 };
    const a = strandLook(look, 2000), b = strandLook(look, 2000);
    const m = a.melanin as Float32Array, r = a.roughness as Float32Array, rr = a.radialRoughness as Float32Array;
    expect(Math.min(...m)).toBeGreaterThanOrEqual(Math.fround(0.4));
    expect(Math.max(...m)).toBeLessThanOrEqual(Math.fround(0.6));
    // Spread over the whole range, centred on the value.
    expect(Math.max(...m) - Math.min(...m)).toBeGreaterThan(0.19);
    expect(m.reduce((s, v) => s + v, 0) / m.length).toBeCloseTo(0.5, 2);
    expect(Math.min(...r)).toBeGreaterThanOrEqual(Math.fround(0.3 * 0.6));
    // One factor a strand for both roughnesses, as Cycles' Random Roughness.
    close(Array.from(rr), Array.from(r));
    expect(b.melanin).toEqual(a.melanin);
    expect(strandLook({ ...look, melaninVariation: 0 }, 5).melanin).toBe(0.5);
  });

  it('clamps a varied value to [0, 1]', () => {
    const m = strandLook({ ...HAIR_LOOK_DEFAULTS, melanin: 0.95, melaninVariation: 1 }, 500).melanin as Float32Array;
    expect(Math.max(...m)).toBe(1);
  });
});

describe('exportScene', () => {
  const head = createMannequin();
  const prepared = prepareHead(head, 48);
  const { model } = growHair(prepared, resolveParams({ density: 2 }));
  const settings = {
    width: 512, height: 512, hairBase: [0.1, 0.05, 0.02] as Vec3, hairTip: [0.3, 0.2, 0.1] as Vec3,
    lights: [{ direction: [0, 0.25, -1] as Vec3, color: [1, 1, 1] as Vec3, intensity: 1, shadows: true }],
    camera: { position: [0, 0, 80] as Vec3, target: [0, 0, 0] as Vec3, fov: 30 },
  };

  it('turns the camera and lights with the hair into a z-up frame, in its units', () => {
    const t = new TextDecoder().decode(exportScene(model, head, settings, { units: 'm', up: 'z', curves: 'strands' }));
    expect(t).toMatch(/metersPerUnit = 1\n\s*upAxis = "Z"/);
    const [, , z, at] = matrix(prim(t, 'Camera', 'Camera'));
    // Head frame (x, y, z) cm is (x, -z, y) m with z up.
    close(at, [0, -0.8, 0, 1]);
    close(z.slice(0, 3), [0, -1, 0]);
    close(matrix(prim(t, 'DistantLight', 'Light1'))[2].slice(0, 3), unit([0, 1, 0.25]));
    expect(t).toContain('float2 clippingRange = (0.01, 20)');
  });

  it('colours each strand from the root\'s colour to the tip\'s', () => {
    const t = new TextEncoder().encode(new TextDecoder().decode(exportScene(model, head, settings, { units: 'cm', up: 'y', curves: 'all' })));
    const sets = readUsdCurves(t, 'scene.usda');
    expect(sets.map((s) => s.name)).toEqual(['Strands', 'Guides']);
    const { colors, offsets } = sets[0].data;
    close(Array.from(colors!.subarray(0, 3)), settings.hairBase);
    close(Array.from(colors!.subarray(offsets[1] * 3 - 3, offsets[1] * 3)), settings.hairTip);
    expect(prim(new TextDecoder().decode(t), 'BasisCurves', 'Guides')).toContain('float primvars:roughness = ');
  });

  it('gives curve i the melanin and roughnesses the renderer\'s strandMaterial gives strand i (seed i)', () => {
    const render = resolveRenderSettings({ melanin: 0.5, melaninVariation: 0.6, roughness: 0.35, radialRoughness: 0.25, roughnessVariation: 0.5 });
    const curves = prim(new TextDecoder().decode(exportScene(model, head, render, { units: 'cm', up: 'y', curves: 'strands' })), 'BasisCurves', 'Strands');
    const values = (name: string) => new RegExp(`float\\[\\] primvars:${name} = \\[([^\\]]*)\\]`).exec(curves)![1].split(', ').map(Number);
    const melanin = values('melanin'), roughness = values('roughness'), radial = values('radialRoughness');
    const shading = hairShadingFromSettings(render), n = model.strands.strandCount;
    expect(melanin).toHaveLength(n);
    for (const i of [0, 1, 2, 37, 500, n - 1]) {
      const m = strandMaterial(shading, i, 0);
      // The text's 9 digits give back the float32 exactly: the renderer's number, rounded to a float32.
      expect([roughness[i], radial[i]].map(Math.fround)).toEqual([Math.fround(m.roughness), Math.fround(m.radialRoughness)]);
      m.absorption.forEach((a, k) => expect(shading.rootPigment[k] * melaninQuantity(melanin[i]) / a).toBeCloseTo(1, 6));
    }
  });
});
