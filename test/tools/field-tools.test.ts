import { describe, expect, it } from 'vitest';
import { Stroke } from '../../src/tools/stroke.ts';
import { defaultToolParams } from '../../src/tools/tool-params.ts';
import { dryerField } from '../../src/tools/dryer.ts';
import { vortexField } from '../../src/tools/circular-brush.ts';
import { noiseVector } from '../../src/tools/fluffing.ts';
import { isInside } from '../../src/core/contour-buffers.ts';
import type { Vec3 } from '../../src/core/vec3.ts';
import { firstDifference, headGroom, keyNode, keySegments, snapshot, straightGroom } from './fixtures.ts';

const X = 60;
/** A row of wisps along z at x = X, hanging from y = 0. */
const row = (n: number, spacing = 1): Vec3[] => Array.from({ length: n }, (_, k) => [X, 0, (k - (n - 1) / 2) * spacing]);
const sample = (position: Vec3, direction: Vec3 = [0, 0, 1]) => ({ position, direction });

describe('comb', () => {
  it('moves key nodes inside its reach along the stroke and leaves hair outside it untouched', () => {
    const g = straightGroom(row(11), { perWisp: 4 });
    const before = snapshot(g);
    const params = { ...defaultToolParams('comb'), radius: 2, strength: 0.8 };
    // A 1 cm stroke in +x through the middle wisp, 8 cm below the roots.
    const stroke = new Stroke(g, { tool: 'comb', params, symmetry: false });
    stroke.add(sample([X - 0.5, -8, 0]));
    stroke.add(sample([X + 0.5, -8, 0]));
    const ko = g.model.keys.offsets(), nodes = ko[1];
    for (let w = 0; w < 11; w++) {
      const z = (w - 5);
      let reached = false;
      for (let j = 1; j < nodes; j++) {
        const old = [before.keys[(ko[w] + j) * 3], before.keys[(ko[w] + j) * 3 + 1], before.keys[(ko[w] + j) * 3 + 2]];
        const dist = Math.hypot(Math.max(0, Math.abs(old[0] - X) - 0.5), old[1] + 8, old[2]);
        if (dist < 2) {
          reached = true;
          const now = keyNode(g, w, j);
          expect(now[0] - old[0]).toBeGreaterThan(0.01);
        }
      }
      const keys = [before.keys.subarray(ko[w] * 3, ko[w + 1] * 3), g.model.keys.positions().subarray(ko[w] * 3, ko[w + 1] * 3)];
      if (!reached) {
        expect(Math.abs(z)).toBeGreaterThanOrEqual(2);
        expect(firstDifference(keys[0], keys[1])).toBe(-1);
        const so = g.model.strands.offsets();
        expect(firstDifference(before.strands.subarray(so[w * 4] * 3, so[w * 4 + 4] * 3), g.model.strands.positions().subarray(so[w * 4] * 3, so[w * 4 + 4] * 3))).toBe(-1);
      } else {
        // Nodes above the reach stay where they were, bit for bit.
        for (let j = 0; j < 5; j++) expect(keyNode(g, w, j)).toEqual([before.keys[(ko[w] + j) * 3], before.keys[(ko[w] + j) * 3 + 1], before.keys[(ko[w] + j) * 3 + 2]]);
      }
    }
    // The middle wisps were reached, the outer ones not.
    expect(firstDifference(before.keys.subarray(ko[5] * 3, ko[6] * 3), g.model.keys.positions().subarray(ko[5] * 3, ko[6] * 3))).toBeGreaterThan(0);
  });

  it('lays hair along the stroke when combed repeatedly, keeping every segment length', () => {
    const g = straightGroom(row(5), { perWisp: 4 });
    const params = { ...defaultToolParams('comb'), radius: 4, strength: 1, falloff: 'constant' as const };
    // Comb outward and down at 45 degrees, again and again from the roots to the tips.
    const dir = [Math.SQRT1_2, -Math.SQRT1_2, 0];
    for (let pass = 0; pass < 6; pass++) {
      const stroke = new Stroke(g, { tool: 'comb', params, symmetry: false });
      for (let s = 0; s <= 30; s++) stroke.add(sample([X + dir[0] * s, -1 + dir[1] * s, 0]));
    }
    const p = g.model.keys.positions(), ko = g.model.keys.offsets();
    let cos = 0, n = 0;
    for (let w = 0; w < 5; w++) {
      for (let j = ko[w] + 1; j < ko[w] + 10; j++) {
        const d = [p[j * 3] - p[j * 3 - 3], p[j * 3 + 1] - p[j * 3 - 2], p[j * 3 + 2] - p[j * 3 - 1]];
        cos += (d[0] * dir[0] + d[1] * dir[1]) / Math.hypot(...d); n++;
      }
      for (const s of keySegments(g, w)) expect(s).toBeCloseTo(1, 5);
    }
    // Straight down had cos 0.707 with the stroke; combed hair lies along it.
    expect(cos / n).toBeGreaterThan(0.97);
    for (let i = 0; i < g.model.strands.strandCount; i++) expect(g.model.strands.strandLength(i)).toBeCloseTo(20, 3);
  });

  it('combs the same whether the stroke is sampled every centimetre or seldom', () => {
    const from: Vec3 = [X - 3, -6, -5], to: Vec3 = [X + 3, -8, 4];
    const comb = (samples: number) => {
      const g = straightGroom(row(7), { perWisp: 2 });
      const stroke = new Stroke(g, { tool: 'comb', params: { ...defaultToolParams('comb'), radius: 2 }, symmetry: false });
      for (let k = 0; k <= samples; k++) stroke.add(sample(from.map((v, i) => v + (to[i] - v) * k / samples) as Vec3));
      return g.model.strands.positions();
    };
    // 11 samples 1 cm apart (the path is 11 cm long); then only the two ends, which the comb splits into the same 1 cm pieces.
    const dense = comb(11), sparse = comb(1);
    expect(firstDifference(dense, sparse)).toBe(-1);
    expect(firstDifference(dense, straightGroom(row(7), { perWisp: 2 }).model.strands.positions())).toBeGreaterThanOrEqual(0);
  });

  it('keeps roots on the scalp and nodes out of the head on real hair', () => {
    const g = headGroom();
    const roots = Array.from({ length: g.model.strands.strandCount }, (_, i) => g.model.strands.offsets()[i]);
    const before = g.model.strands.positions().slice();
    // Comb the back of the head toward the face: into the head, which collision must stop.
    const stroke = new Stroke(g, { tool: 'comb', params: { ...defaultToolParams('comb'), radius: 5 }, symmetry: false });
    for (let k = 0; k <= 12; k++) stroke.add(sample([0, 4 - k, -14 + k * 0.8]));
    const p = g.model.strands.positions(), off = g.model.strands.offsets();
    for (const r of roots) for (let c = 0; c < 3; c++) expect(p[r * 3 + c]).toBe(before[r * 3 + c]);
    let inside = 0, total = 0, moved = 0;
    for (let i = 0; i < g.model.strands.strandCount; i++) {
      for (let j = off[i] + 1; j < off[i + 1]; j++) {
        total++;
        if (isInside(g.prepared.buffers, p[j * 3], p[j * 3 + 1], p[j * 3 + 2])) inside++;
        if (p[j * 3 + 2] !== before[j * 3 + 2]) moved++;
      }
    }
    expect(moved).toBeGreaterThan(1000);
    expect(inside / total).toBeLessThan(1e-3);
  });
});

describe('hair dryer', () => {
  const s = sample([0, 0, 0], [0, 0, 1]);
  const out = new Float64Array(3);
  it('blows away from the nozzle, weaker with distance (1/d²), nothing outside the cone', () => {
    let last = Infinity;
    for (const d of [1, 2, 4, 8, 16]) {
      expect(dryerField(s, 4, 25, 20, 'smooth', 0, 0, d, out)).toBe(true);
      const m = Math.hypot(out[0], out[1], out[2]);
      expect(m).toBeLessThan(last);
      expect(m).toBeCloseTo(4 / (d * d), 9);
      expect(out[2]).toBeGreaterThan(0);
      last = m;
    }
    // 30 degrees off the axis, outside a 20-degree cone; behind the nozzle; beyond the reach.
    expect(dryerField(s, 4, 25, 20, 'smooth', Math.sin(Math.PI / 6) * 5, 0, Math.cos(Math.PI / 6) * 5, out)).toBe(false);
    expect(dryerField(s, 4, 25, 20, 'smooth', 0, 0, -5, out)).toBe(false);
    expect(dryerField(s, 4, 25, 20, 'smooth', 0, 0, 26, out)).toBe(false);
  });

  it('moves hair in the cone away from it and leaves the rest alone', () => {
    const g = straightGroom(row(9, 2), { perWisp: 1 });
    const before = snapshot(g);
    // The nozzle 10 cm beside the row, blowing at its middle in +x.
    const stroke = new Stroke(g, { tool: 'dryer', params: { ...defaultToolParams('dryer'), cone: 15, strength: 20 }, symmetry: false });
    stroke.add(sample([X - 10, -10, 0], [1, 0, 0]));
    const ko = g.model.keys.offsets();
    const tan = Math.tan(15 * Math.PI / 180) * 10;
    for (let w = 0; w < 9; w++) {
      const z = (w - 4) * 2;
      const same = firstDifference(before.keys.subarray(ko[w] * 3, ko[w + 1] * 3), g.model.keys.positions().subarray(ko[w] * 3, ko[w + 1] * 3)) === -1;
      if (Math.abs(z) > tan) expect(same).toBe(true);
      if (z === 0) {
        expect(same).toBe(false);
        expect(keyNode(g, w, 10)[0]).toBeGreaterThan(X + 0.1);
      }
      for (const len of keySegments(g, w)) expect(len).toBeCloseTo(1, 5);
    }
  });
});

describe('circular brush', () => {
  const s = sample([0, 0, 0], [0, 1, 0]);
  const out = new Float64Array(3);
  it('gives a tangential displacement of magnitude kappa / r (the paper Eq. 3)', () => {
    for (const [x, z] of [[1, 0], [0, 2], [-1.5, 1.5], [0.7, -2.2]]) {
      const r = Math.hypot(x, z);
      expect(vortexField(s, 0.5, 3, 0.6, 'constant', 1, x, 0.4, z, out)).toBe(true);
      expect(Math.hypot(out[0], out[1], out[2])).toBeCloseTo(0.5 / r, 9);
      expect(out[1]).toBeCloseTo(0, 12);
      expect(out[0] * x + out[2] * z).toBeCloseTo(0, 12);
      // Right-handed about +y: from +x toward -z.
      expect(out[0] * -z + out[2] * x).toBeLessThan(0);
    }
    // Inside the barrel the magnitude stays kappa / core; outside the reach nothing.
    vortexField(s, 0.5, 3, 0.6, 'constant', 1, 0.3, 0, 0, out);
    expect(Math.hypot(out[0], out[1], out[2])).toBeCloseTo(0.5 / 0.6, 9);
    expect(vortexField(s, 0.5, 3, 0.6, 'constant', 1, 3.5, 0, 0, out)).toBe(false);
    expect(vortexField(s, 0.5, 3, 0.6, 'constant', 1, 1, 3.5, 0, out)).toBe(false);
  });

  it('turns hair about the barrel', () => {
    const g = straightGroom([[X + 1.5, 0, 0]], { perWisp: 1 });
    const stroke = new Stroke(g, { tool: 'brush', params: { ...defaultToolParams('brush'), radius: 4, strength: 0.5 }, symmetry: false });
    for (let k = 0; k < 10; k++) stroke.add(sample([X, -10, 0], [0, 1, 0]));
    // About +y, a node at +x relative to the axis swings toward -z.
    const p = keyNode(g, 0, 10);
    expect(p[2]).toBeLessThan(-0.3);
    for (const len of keySegments(g, 0)) expect(len).toBeCloseTo(1, 5);
  });
});

describe('fluffing', () => {
  it('draws noise vectors bounded by min and max, the same for the same seed', () => {
    const out = new Float64Array(3), again = new Float64Array(3);
    let lo = Infinity, hi = 0;
    for (let k = 0; k < 5000; k++) {
      noiseVector(7, 0, k, k % 31, 0.1, 0.4, out);
      const m = Math.hypot(out[0], out[1], out[2]);
      lo = Math.min(lo, m); hi = Math.max(hi, m);
      expect(noiseVector(7, 0, k, k % 31, 0.1, 0.4, again)).toEqual(out);
    }
    expect(lo).toBeGreaterThanOrEqual(0.1);
    expect(hi).toBeLessThanOrEqual(0.4);
    expect(hi - lo).toBeGreaterThan(0.25);
  });

  it('disturbs the hair in reach within the bounds; same seed, same hair; other seed, other hair', () => {
    const run = (seed: number) => {
      const g = straightGroom(row(7), { perWisp: 3 });
      const stroke = new Stroke(g, { tool: 'fluff', params: { ...defaultToolParams('fluff'), radius: 30, min: 0.1, max: 0.3, seed }, symmetry: false });
      stroke.add(sample([X, -10, 0]));
      return g;
    };
    const a = run(3), b = run(3), c = run(4);
    expect(firstDifference(a.model.strands.positions(), b.model.strands.positions())).toBe(-1);
    expect(firstDifference(a.model.strands.positions(), c.model.strands.positions())).toBeGreaterThanOrEqual(0);
    // The first node moves by at most max (follow-the-leader only shortens a move).
    for (let w = 0; w < 7; w++) {
      const p = keyNode(a, w, 1), z = (w - 3);
      const moved = Math.hypot(p[0] - X, p[1] + 1, p[2] - z);
      expect(moved).toBeGreaterThan(0);
      expect(moved).toBeLessThanOrEqual(0.3 + 1e-6);
      for (const len of keySegments(a, w)) expect(len).toBeCloseTo(1, 5);
    }
  });
});
