import { describe, expect, it } from 'vitest';
import { Stroke } from '../../src/tools/stroke.ts';
import { defaultToolParams } from '../../src/tools/tool-params.ts';
import { curlStep } from '../../src/tools/curler.ts';
import type { Vec3 } from '../../src/core/vec3.ts';
import { headGroom, keyNode, keySegments, snapshot, straightGroom } from './fixtures.ts';

const X = 60;
const sample = (position: Vec3, direction: Vec3) => ({ position, direction });

describe('curler', () => {
  it('winds the hair from the curler to the tip on circles of the given radius, a progressive angle per node', () => {
    const g = straightGroom([[X, 0, 0]], { perWisp: 5 });
    const before = snapshot(g);
    const radius = 1, angle = 40;
    const stroke = new Stroke(g, { tool: 'curler', params: { ...defaultToolParams('curler'), curlRadius: radius, angle }, symmetry: false });
    stroke.add(sample([X, -6, 0], [0, 0, 1]));
    // Nodes before the curler stay; from node 6 on they circle the roller's axis x = X, z = radius.
    for (let j = 0; j <= 6; j++) expect(keyNode(g, 0, j)).toEqual(Array.from(before.keys.subarray(j * 3, j * 3 + 3)));
    let last: number | null = null;
    for (let j = 6; j <= 20; j++) {
      const [x, , z] = keyNode(g, 0, j);
      expect(Math.hypot(x - X, z - radius)).toBeCloseTo(radius, 4);
      const a = Math.atan2(x - X, z - radius);
      if (last !== null) {
        let step = (a - last) * 180 / Math.PI;
        step = ((step % 360) + 540) % 360 - 180;
        expect(Math.abs(step)).toBeCloseTo(angle, 2);
      }
      last = a;
    }
    for (const len of keySegments(g, 0)) expect(len).toBeCloseTo(1, 5);
    // The curl springs up: 14 segments now span less height than 14 cm.
    expect(keyNode(g, 0, 20)[1]).toBeGreaterThan(-6 - 14 * curlStep(radius, angle * Math.PI / 180, 1).advance - 1e-3);
    expect(keyNode(g, 0, 20)[1]).toBeLessThan(-6 - 14 * curlStep(radius, angle * Math.PI / 180, 1).advance + 1e-3);
    // The wisp's strands curl with it and keep their lengths.
    for (let i = 0; i < 5; i++) expect(g.model.strands.strandLength(i)).toBeCloseTo(20, 3);
  });

  it('keeps the radius when the angle is too large for a segment, and makes planar waves', () => {
    const g = straightGroom([[X, 0, 0]]);
    new Stroke(g, { tool: 'curler', params: { ...defaultToolParams('curler'), curlRadius: 3, angle: 90 }, symmetry: false }).add(sample([X, -4, 0], [0, 0, 1]));
    for (let j = 4; j <= 20; j++) { const [x, , z] = keyNode(g, 0, j); expect(Math.hypot(x - X, z - 3)).toBeCloseTo(3, 4); }
    const w = straightGroom([[X, 0, 0]]);
    new Stroke(w, { tool: 'curler', params: { ...defaultToolParams('curler'), curlRadius: 1.5, angle: 30, shape: 'wave' }, symmetry: false }).add(sample([X, -2, 0], [0, 0, 1]));
    let signs = 0, prev = 0;
    for (let j = 2; j <= 20; j++) {
      const [x, , z] = keyNode(w, 0, j);
      expect(x).toBeCloseTo(X, 5);
      expect(Math.abs(z)).toBeLessThanOrEqual(1.5 + 1e-5);
      if (Math.sign(z) !== 0 && Math.sign(z) !== prev) { signs++; prev = Math.sign(z); }
    }
    expect(signs).toBeGreaterThanOrEqual(3);
    for (const len of keySegments(w, 0)) expect(len).toBeCloseTo(1, 5);
  });

  it('makes ringlets that narrow toward the tip', () => {
    const g = straightGroom([[X, 0, 0]], { length: 30, segments: 30 });
    new Stroke(g, { tool: 'curler', params: { ...defaultToolParams('curler'), curlRadius: 1.2, angle: 60, shape: 'ringlet' }, symmetry: false }).add(sample([X, -3, 0], [0, 0, 1]));
    // The corkscrew's width: the spread in x of the nodes over one turn (6 nodes at 60 degrees).
    const width = (from: number) => { const xs = Array.from({ length: 6 }, (_, k) => keyNode(g, 0, from + k)[0]); return Math.max(...xs) - Math.min(...xs); };
    expect(width(4)).toBeGreaterThan(2 * 1.2 * 0.8);
    expect(width(24)).toBeLessThan(width(4) * 0.75);
    for (const len of keySegments(g, 0)) expect(len).toBeCloseTo(1, 5);
  });
});

describe('scissors', () => {
  it('cuts every strand where it crosses the blade: no node beyond, a node exactly on it', () => {
    const g = straightGroom([[X, 0, 0], [X, 0, 3]], { perWisp: 6 });
    // A slanted cutting plane, so strands with different roots are cut at different lengths.
    const n = [0, Math.SQRT1_2, Math.SQRT1_2] as Vec3;
    const c = [X, -7.3, 1.5] as Vec3;
    new Stroke(g, { tool: 'scissors', params: { radius: 10, blade: 'plane' }, symmetry: false }).add(sample(c, n));
    const p = g.model.strands.positions(), off = g.model.strands.offsets();
    const side = (j: number) => (p[j * 3] - c[0]) * n[0] + (p[j * 3 + 1] - c[1]) * n[1] + (p[j * 3 + 2] - c[2]) * n[2];
    const lengths = new Set<number>();
    for (let i = 0; i < 12; i++) {
      for (let j = off[i]; j < off[i + 1] - 1; j++) expect(side(j)).toBeGreaterThan(0);
      expect(Math.abs(side(off[i + 1] - 1))).toBeLessThan(1e-4);
      const len = g.model.strands.strandLength(i);
      expect(len).toBeCloseTo(g.model.cut[i], 4);
      expect(len).toBeLessThan(20);
      lengths.add(Math.round(len * 100));
    }
    expect(lengths.size).toBeGreaterThan(4);
    // Cutting again at the same place changes nothing; a blade lower down cannot make hair longer.
    const cut = g.model.cut.slice();
    new Stroke(g, { tool: 'scissors', params: { radius: 10, blade: 'plane' }, symmetry: false }).add(sample([X, -12, 0], [0, 1, 0]));
    expect(Array.from(g.model.cut)).toEqual(Array.from(cut));
  });

  it('cuts hair of few, long segments where the blade lies between two nodes', () => {
    for (const segments of [2, 4]) {
      const g = straightGroom([[X, 0, 0]], { segments, perWisp: 3 });
      new Stroke(g, { tool: 'scissors', params: { radius: 10, blade: 'plane' }, symmetry: false }).add(sample([X, -7.5, 0], [0, 1, 0]));
      for (let i = 0; i < 3; i++) expect(g.model.strands.strandLength(i)).toBeCloseTo(7.5, 4);
    }
  });

  it('cuts real hair with a swept blade, never makes it longer, and the cut survives combing', () => {
    const g = headGroom();
    const before = Array.from({ length: g.model.strands.strandCount }, (_, i) => g.model.strands.strandLength(i));
    // A horizontal blade 30 cm wide swept from the back to the front at y = -12.
    const stroke = new Stroke(g, { tool: 'scissors', params: { radius: 15, blade: 'sweep' }, symmetry: false });
    stroke.add(sample([0, -12, -16], [1, 0, 0]));
    stroke.add(sample([0, -12, 16], [1, 0, 0]));
    const p = g.model.strands.positions(), off = g.model.strands.offsets();
    let cut = 0, longer = 0, beyond = 0, offBlade = 0;
    for (let i = 0; i < g.model.strands.strandCount; i++) {
      if (g.model.strands.strandLength(i) > before[i] + 1e-4) longer++;
      if (g.model.cut[i] < g.model.length[i]) {
        cut++;
        for (let j = off[i]; j < off[i + 1]; j++) if (p[j * 3 + 1] < -12 - 1e-3) beyond++;
        if (Math.abs(p[(off[i + 1] - 1) * 3 + 1] + 12) > 1e-3) offBlade++;
      }
    }
    expect({ longer, beyond, offBlade }).toEqual({ longer: 0, beyond: 0, offBlade: 0 });
    expect(cut).toBeGreaterThan(g.model.strands.strandCount * 0.3);
    const kept = Array.from({ length: g.model.strands.strandCount }, (_, i) => g.model.strands.strandLength(i));
    const comb = new Stroke(g, { tool: 'comb', params: defaultToolParams('comb'), symmetry: true });
    for (let k = 0; k <= 8; k++) comb.add(sample([6, 2 - k, -9], [0, 0, 1]));
    for (let i = 0; i < kept.length; i += 13) expect(g.model.strands.strandLength(i)).toBeCloseTo(kept[i], 3);
  });
});
