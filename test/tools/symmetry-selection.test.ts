import { describe, expect, it } from 'vitest';
import { Stroke, type StrokeSettings } from '../../src/tools/stroke.ts';
import { defaultToolParams } from '../../src/tools/tool-params.ts';
import { mirrorSelection, selectedWisps, selectionMask } from '../../src/tools/selection.ts';
import { mirrorSample, type ToolSample } from '../../src/tools/tool-sample.ts';
import { applyOperation } from '../../src/style/operation.ts';
import { REGION_NAMES } from '../../src/core/hair-area.ts';
import type { Vec3 } from '../../src/core/vec3.ts';
import { firstDifference, headGroom, snapshot, straightGroom } from './fixtures.ts';

/** Wisps in mirror pairs far in front of the head: wisp 2k at +x, 2k + 1 at -x. */
const pairs = () => straightGroom([[2, 0, 60], [-2, 0, 60], [4, 0, 61], [-4, 0, 61], [3, 0, 58], [-3, 0, 58]], { perWisp: 3 });
const path = (points: Vec3[], direction: Vec3): ToolSample[] => points.map((position) => ({ position, direction }));

function expectMirrored(g: ReturnType<typeof pairs>): void {
  const p = g.model.keys.positions(), ko = g.model.keys.offsets();
  let worst = 0;
  for (let w = 0; w < 6; w += 2) {
    for (let j = 0; j < ko[1]; j++) {
      const a = (ko[w] + j) * 3, b = (ko[w + 1] + j) * 3;
      worst = Math.max(worst, Math.abs(p[a] + p[b]), Math.abs(p[a + 1] - p[b + 1]), Math.abs(p[a + 2] - p[b + 2]));
    }
  }
  expect(worst).toBeLessThan(1e-5);
  // Strands too (their roots lie mirrored, in another order within the wisp), with the wisps' lengths and clumps.
  const sp = g.model.strands.positions(), so = g.model.strands.offsets(), wo = g.model.wispOffsets;
  for (let w = 0; w < 6; w += 2) {
    expect(g.model.lengthScale[w]).toBe(g.model.lengthScale[w + 1]);
    expect(g.model.clump[w]).toBe(g.model.clump[w + 1]);
    for (let i = wo[w]; i < wo[w + 1]; i++) {
      const m = Array.from({ length: wo[w + 2] - wo[w + 1] }, (_, k) => wo[w + 1] + k)
        .find((k) => Math.abs(sp[so[i] * 3] + sp[so[k] * 3]) < 1e-5 && Math.abs(sp[so[i] * 3 + 2] - sp[so[k] * 3 + 2]) < 1e-5)!;
      expect(so[i + 1] - so[i]).toBe(so[m + 1] - so[m]);
      for (let j = 0; j < so[i + 1] - so[i]; j++) {
        const a = (so[i] + j) * 3, b = (so[m] + j) * 3;
        worst = Math.max(worst, Math.abs(sp[a] + sp[b]), Math.abs(sp[a + 1] - sp[b + 1]), Math.abs(sp[a + 2] - sp[b + 2]));
      }
    }
  }
  expect(worst).toBeLessThan(1e-5);
}

/** Scalp normals leaning out from the mid plane, mirrored (the straight groom has none). */
function leaningNormals(g: ReturnType<typeof pairs>): void {
  const n = g.model.growth.normals, p = g.model.growth.positions;
  for (let i = 0; i < n.length / 3; i++) n.set([Math.sign(p[i * 3]) * 0.6, 0.8, 0], i * 3);
}

describe('symmetry', () => {
  const cases: [string, StrokeSettings, ToolSample[], ((g: ReturnType<typeof pairs>) => void)?][] = [
    ['comb', { tool: 'comb', params: { ...defaultToolParams('comb'), radius: 2 }, symmetry: true }, path([[1, -5, 60], [3, -6, 60.5], [4, -8, 61]], [0, 0, 1])],
    ['circular brush', { tool: 'brush', params: { ...defaultToolParams('brush'), radius: 3 }, symmetry: true }, path([[3, -8, 60], [3, -8, 60], [3, -8, 60]], [0.3, 1, 0.2])],
    ['curler', { tool: 'curler', params: { ...defaultToolParams('curler'), radius: 3 }, symmetry: true }, path([[3, -6, 60]], [0.5, 0, 1])],
    ['dryer', { tool: 'dryer', params: defaultToolParams('dryer'), symmetry: true }, path([[8, -8, 60]], [-1, 0, 0.1])],
    // The brushes' reach meets both sides of the mid plane.
    ['grab', { tool: 'grab', params: { ...defaultToolParams('grab'), radius: 4 }, symmetry: true }, path([[1, -16, 60], [2, -17, 61], [4, -17, 63]], [0, 0, 1])],
    ['grow', { tool: 'length', params: { ...defaultToolParams('length'), radius: 4, rate: 1 }, symmetry: true }, path([[1, -10, 60], [2, -10, 60]], [0, 0, 1])],
    ['shrink', { tool: 'length', params: { ...defaultToolParams('length'), radius: 4, rate: -1, shrink: 'scale' }, symmetry: true }, path([[1, -10, 60], [2, -10, 60]], [0, 0, 1])],
    ['puff', { tool: 'puff', params: { ...defaultToolParams('puff'), radius: 4, strength: 0.5 }, symmetry: true }, path([[1, -2, 60], [2, -3, 60]], [0, 0, 1]), leaningNormals],
    ['smooth', { tool: 'smooth', params: { ...defaultToolParams('smooth'), radius: 4 }, symmetry: true }, path([[1, -8, 60], [2, -10, 60]], [0, 0, 1]), (g) => {
      // Kinked hair to smooth: curls, mirrored.
      new Stroke(g, { tool: 'curler', params: { ...defaultToolParams('curler'), radius: 3 }, symmetry: true }).add({ position: [3, -6, 60], direction: normalize([0.5, 0, 1]) });
    }],
    ['clump to the key hair', { tool: 'clump', params: { ...defaultToolParams('clump'), radius: 4, strength: 0.5 }, symmetry: true }, path([[1, -10, 60], [2, -10, 60]], [0, 0, 1])],
    ['clump to the centre', { tool: 'clump', params: { ...defaultToolParams('clump'), radius: 4, mode: 'centre' }, symmetry: true }, path([[1, -10, 60], [3, -12, 60]], [0.2, 0, 1])],
  ];
  for (const [name, settings, samples, prepare] of cases) {
    it(`${name}: a mirrored stroke gives the mirrored result`, () => {
      const g = pairs();
      prepare?.(g);
      const before = snapshot(g);
      const stroke = new Stroke(g, settings);
      for (const s of samples) stroke.add({ position: s.position, direction: normalize(s.direction) });
      expect(firstDifference(before.keys, g.model.keys.positions()) >= 0 || firstDifference(before.strands, g.model.strands.positions()) >= 0).toBe(true);
      expectMirrored(g);
    });
  }

  it('is the same as the stroke followed by its mirror image, where the two do not meet', () => {
    const samples = path([[3, -4, 60], [3.5, -6, 60], [4, -8, 60]], [0, 0, 1]);
    const settings = { tool: 'comb' as const, params: { ...defaultToolParams('comb'), radius: 1.5 }, symmetry: false };
    const a = pairs(), b = pairs();
    const both = new Stroke(a, { ...settings, symmetry: true });
    for (const s of samples) both.add(s);
    const one = new Stroke(b, settings), other = new Stroke(b, settings);
    for (const s of samples) one.add(s);
    for (const s of samples) other.add(mirrorSample(s));
    expect(firstDifference(a.model.keys.positions(), b.model.keys.positions())).toBe(-1);
    expect(firstDifference(a.model.strands.positions(), b.model.strands.positions())).toBe(-1);
  });
});

function normalize(v: Vec3): Vec3 { const l = Math.hypot(...v); return [v[0] / l, v[1] / l, v[2] / l]; }

describe('selection and locking', () => {
  const everywhere = path(Array.from({ length: 16 }, (_, k) => [0, 14 - 2 * k, -2] as Vec3), [0, 0, 1]);
  const combAll = (selection?: object) => ({ tool: 'comb' as const, params: { ...defaultToolParams('comb'), radius: 40, falloff: 'constant' as const }, path: everywhere, symmetry: false, selection });
  const changedWisps = (g: ReturnType<typeof headGroom>, before: Float32Array) => {
    const ko = g.model.keys.offsets(), p = g.model.keys.positions(), out = new Set<number>();
    for (let w = 0; w + 1 < ko.length; w++) if (firstDifference(before.subarray(ko[w] * 3, ko[w + 1] * 3), p.subarray(ko[w] * 3, ko[w + 1] * 3)) >= 0) out.add(w);
    return out;
  };
  const regionOfWisp = (g: ReturnType<typeof headGroom>, w: number) => REGION_NAMES[g.model.region[g.model.wispOffsets[w]]];

  it('changes only the selected regions', () => {
    const g = headGroom();
    const before = g.model.keys.positions().slice();
    applyOperation(g, combAll({ regions: ['crown', 'nape'] }));
    const changed = changedWisps(g, before);
    expect(changed.size).toBeGreaterThan(20);
    for (const w of changed) expect(['crown', 'nape']).toContain(regionOfWisp(g, w));
  });

  it('leaves locked hair alone, and unlocking frees it again', () => {
    const g = headGroom();
    applyOperation(g, { tool: 'lock', selection: { regions: ['side left', 'back left'] }, locked: true, symmetry: true });
    const before = g.model.keys.positions().slice();
    applyOperation(g, combAll());
    const changed = changedWisps(g, before);
    expect(changed.size).toBeGreaterThan(20);
    for (const w of changed) expect(['side left', 'back left', 'side right', 'back right']).not.toContain(regionOfWisp(g, w));
    applyOperation(g, { tool: 'lock', selection: { regions: ['side left'] }, locked: false, symmetry: false });
    const again = g.model.keys.positions().slice();
    applyOperation(g, combAll());
    expect([...changedWisps(g, again)].some((w) => regionOfWisp(g, w) === 'side left')).toBe(true);
  });

  it('saves selection sets by name, selects by balls on the scalp, and mirrors both', () => {
    const g = headGroom();
    applyOperation(g, { tool: 'set', name: 'fringe', selection: { regions: ['fringe left'], spheres: [{ centre: [6, 4, -8], radius: 2 }] } });
    const set = selectionMask(g, { set: 'fringe' });
    const mirrored = selectionMask(g, mirrorSelection(g, { set: 'fringe' }));
    const kp = g.model.keys.positions(), ko = g.model.keys.offsets();
    let inSet = 0, inMirror = 0;
    for (let w = 0; w < set.length; w++) {
      const region = regionOfWisp(g, w);
      const r = ko[w] * 3, nearBall = (x: number) => Math.hypot(kp[r] - x, kp[r + 1] - 4, kp[r + 2] + 8) <= 2;
      expect(set[w] === 1).toBe(region === 'fringe left' || nearBall(6));
      expect(mirrored[w] === 1).toBe(region === 'fringe right' || nearBall(-6));
      inSet += set[w]; inMirror += mirrored[w];
    }
    expect(inSet).toBeGreaterThan(5);
    expect(inMirror).toBeGreaterThan(5);
    expect(selectedWisps(g, { set: 'fringe', invert: true }).length).toBe(set.length - inSet);
    expect(() => selectionMask(g, { set: 'nothing' })).toThrow(/no selection set named "nothing"/);
  });
});
