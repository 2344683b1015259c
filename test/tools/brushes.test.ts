import { describe, expect, it } from 'vitest';
import { Stroke, type StrokeSettings } from '../../src/tools/stroke.ts';
import { defaultToolParams } from '../../src/tools/tool-params.ts';
import type { ToolSample } from '../../src/tools/tool-sample.ts';
import { applyOperation, type Operation, type StrokeOperation } from '../../src/style/operation.ts';
import { StyleSession } from '../../src/style/style-session.ts';
import { headReference, writeStyleDocument } from '../../src/style/style-document.ts';
import { parseStyleDocument } from '../../src/style/read-style.ts';
import { resolveParams } from '../../src/core/params.ts';
import type { Vec3 } from '../../src/core/vec3.ts';
import type { Groom } from '../../src/tools/groom.ts';
import { REGION_NAMES } from '../../src/core/hair-area.ts';
import { expectSameHair, firstDifference, headGroom, keyNode, keySegments, mannequinPrepared, RESOLUTION, snapshot, straightGroom } from './fixtures.ts';

const line = (from: Vec3, to: Vec3, n: number, direction: Vec3 = [0, 0, 1]): ToolSample[] =>
  Array.from({ length: n + 1 }, (_, k) => ({ position: from.map((v, i) => v + (to[i] - v) * k / n) as Vec3, direction }));
const at = (position: Vec3, n: number, direction: Vec3 = [0, 0, 1]): ToolSample[] => Array.from({ length: n }, () => ({ position, direction }));

function run(g: Groom, settings: StrokeSettings, path: ToolSample[]): void {
  const stroke = new Stroke(g, settings);
  for (const s of path) stroke.add(s);
}

/** Arc length of strand i. */
function strandLength(g: Groom, i: number): number {
  const p = g.model.strands.positions(), o = g.model.strands.offsets();
  let len = 0;
  for (let j = o[i] + 1; j < o[i + 1]; j++) len += Math.hypot(p[j * 3] - p[j * 3 - 3], p[j * 3 + 1] - p[j * 3 - 2], p[j * 3 + 2] - p[j * 3 - 1]);
  return len;
}

/** Every strand segment of g is as long as its strand's segment length (length scale included). */
function expectStrandSegmentsKept(g: Groom): void {
  const m = g.model, p = m.strands.positions(), o = m.strands.offsets();
  let worst = 0;
  for (let i = 0; i < m.strands.strandCount; i++) {
    const segment = m.length[i] / g.params.segments * m.lengthScale[m.wisp[i]];
    // The last segment of a cut strand is shorter.
    const full = o[i + 1] - o[i] === g.params.segments + 1 ? o[i + 1] : o[i + 1] - 1;
    for (let j = o[i] + 1; j < full; j++) worst = Math.max(worst, Math.abs(Math.hypot(p[j * 3] - p[j * 3 - 3], p[j * 3 + 1] - p[j * 3 - 2], p[j * 3 + 2] - p[j * 3 - 1]) - segment));
  }
  expect(worst).toBeLessThan(1e-4);
}

/** Sum of the turning angles along the key hair of wisp w, radians. */
function turning(g: Groom, w: number): number {
  const p = g.model.keys.positions(), o = g.model.keys.offsets();
  let sum = 0;
  for (let j = o[w] + 1; j + 1 < o[w + 1]; j++) {
    const a = [0, 1, 2].map((c) => p[j * 3 + c] - p[j * 3 - 3 + c]), b = [0, 1, 2].map((c) => p[j * 3 + 3 + c] - p[j * 3 + c]);
    const cos = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / Math.hypot(...a) / Math.hypot(...b);
    sum += Math.acos(Math.min(1, Math.max(-1, cos)));
  }
  return sum;
}

/** Mean distance of the strand nodes of wisp w to the key hair's node at the same index. */
function spread(g: Groom, w: number): number {
  const m = g.model, sp = m.strands.positions(), so = m.strands.offsets(), kp = m.keys.positions(), ko = m.keys.offsets();
  let sum = 0, n = 0;
  for (let i = m.wispOffsets[w]; i < m.wispOffsets[w + 1]; i++) {
    for (let j = 0; j < so[i + 1] - so[i]; j++) {
      const a = (so[i] + j) * 3, b = (ko[w] + j) * 3;
      sum += Math.hypot(sp[a] - kp[b], sp[a + 1] - kp[b + 1], sp[a + 2] - kp[b + 2]); n++;
    }
  }
  return sum / n;
}

describe('grab', () => {
  it('moves the tips toward the pointer and keeps the lengths', () => {
    const g = straightGroom([[0, 0, 60], [10, 0, 60]], { perWisp: 3 });
    const before = snapshot(g);
    const pointer: Vec3 = [6, -20, 60];
    run(g, { tool: 'grab', params: { ...defaultToolParams('grab'), radius: 3 }, symmetry: false }, line([0, -20, 60], pointer, 6));
    const tip = keyNode(g, 0, 20);
    expect(Math.hypot(tip[0] - pointer[0], tip[1] - pointer[1], tip[2] - pointer[2])).toBeLessThan(3);
    expect(tip[0]).toBeGreaterThan(3);
    // Stronger toward the tip: the middle moved less.
    expect(keyNode(g, 0, 10)[0]).toBeLessThan(tip[0]);
    for (const d of keySegments(g, 0)) expect(d).toBeCloseTo(1, 5);
    expectStrandSegmentsKept(g);
    // Held from the first sample: the wisp 10 cm away, never within the reach there, stays.
    expect(firstDifference(before.keys.subarray(21 * 3), g.model.keys.positions().subarray(21 * 3))).toBe(-1);
  });

  it('holds only what was within the reach at the first sample', () => {
    const g = straightGroom([[0, 0, 60], [6, 0, 60]]);
    // The drag passes over the second wisp, which was not grabbed.
    run(g, { tool: 'grab', params: { ...defaultToolParams('grab'), radius: 2 }, symmetry: false }, line([0, -20, 60], [12, -20, 60], 12));
    expect(keyNode(g, 1, 20)).toEqual([6, -20, 60]);
    expect(keyNode(g, 0, 20)[0]).toBeGreaterThan(5);
  });
});

describe('length', () => {
  const grow = (rate: number, shrink: 'trim' | 'scale' = 'trim') =>
    ({ tool: 'length' as const, params: { ...defaultToolParams('length'), radius: 30, rate, falloff: 'constant' as const, shrink }, symmetry: false });

  it('grows by the asked amount, past the length the hair grew to, each strand along its tip', () => {
    const g = straightGroom([[0, 0, 60], [5, 0, 60]], { perWisp: 4 });
    const offsets = g.model.strands.offsets().slice();
    run(g, grow(0.5), at([0, -10, 60], 8));
    for (let i = 0; i < g.model.strands.strandCount; i++) expect(Math.abs(strandLength(g, i) - 24) / 4).toBeLessThan(0.01);
    expect(firstDifference(offsets, g.model.strands.offsets())).toBe(-1);
    // Straight hair grows straight on, down.
    expect(keyNode(g, 0, 20)[1]).toBeCloseTo(-24, 4);
    expect(keyNode(g, 0, 20)[0]).toBeCloseTo(0, 4);
    for (const d of keySegments(g, 0)) expect(d).toBeCloseTo(1.2, 5);
    expectStrandSegmentsKept(g);
  });

  it('only within the reach, with the falloff', () => {
    const g = straightGroom([[0, 0, 60], [5, 0, 60], [20, 0, 60]]);
    run(g, { tool: 'length', params: { ...defaultToolParams('length'), radius: 8, rate: 1 }, symmetry: false }, at([0, -10, 60], 2));
    // Its nearest node is at the centre, or near it once the hair has grown.
    expect(strandLength(g, 0)).toBeGreaterThan(21.95);
    expect(strandLength(g, 0)).toBeLessThan(22 + 1e-4);
    expect(strandLength(g, 1)).toBeGreaterThan(20.1);
    expect(strandLength(g, 1)).toBeLessThan(21.9);
    expect(strandLength(g, 2)).toBeCloseTo(20, 4);
  });

  for (const shrink of ['trim', 'scale'] as const) {
    it(`shrinks (${shrink}) without removing a node, cut strands too`, () => {
      const g = straightGroom([[0, 0, 60], [5, 0, 60]], { perWisp: 4 });
      // Cut the second wisp at 13.5 cm, within a segment.
      run(g, { tool: 'scissors', params: { radius: 6, blade: 'plane' }, symmetry: false }, [{ position: [5, -13.5, 60], direction: [0, 1, 0] }]);
      const offsets = g.model.strands.offsets().slice();
      const lengths = Array.from({ length: 8 }, (_, i) => strandLength(g, i));
      expect(lengths[4]).toBeCloseTo(13.5, 4);
      const bent = shrink === 'scale' ? keyNode(g, 0, 20) : null;
      run(g, grow(-0.5, shrink), at([0, -10, 60], 8));
      expect(firstDifference(offsets, g.model.strands.offsets())).toBe(-1);
      for (let i = 0; i < 8; i++) expect(strandLength(g, i)).toBeCloseTo(lengths[i] * 16 / 20, 3);
      expect(g.model.cut[4]).toBeCloseTo(13.5, 4);
      expectStrandSegmentsKept(g);
      if (bent) expect(keyNode(g, 0, 20)[1]).toBeCloseTo(bent[1] * 0.8, 4);
    });
  }

  it('shrinking by trim keeps the shape along the path; scaling keeps it smaller', () => {
    const curl = (shrink: 'trim' | 'scale') => {
      const g = straightGroom([[0, 0, 60]]);
      run(g, { tool: 'curler', params: { ...defaultToolParams('curler'), radius: 3 }, symmetry: false }, [{ position: [0, -6, 60], direction: [1, 0, 0] }]);
      const before = g.model.keys.positions().slice();
      run(g, grow(-1, shrink), at([0, -6, 60], 5));
      return { before, after: g.model.keys.positions() };
    };
    const trim = curl('trim');
    // Node 6 was on the straight part, before the curl: trimmed, node 3 lies on the old path between nodes 2 and 3.
    expect(trim.after[3 * 3 + 1]).toBeLessThan(trim.before[2 * 3 + 1]);
    expect(trim.after[3 * 3 + 1]).toBeGreaterThan(trim.before[3 * 3 + 1]);
    const scaled = curl('scale');
    for (let j = 1; j <= 20; j++) {
      for (let c = 0; c < 3; c++) expect(scaled.after[j * 3 + c] - scaled.before[c]).toBeCloseTo((scaled.before[j * 3 + c] - scaled.before[c]) * 0.75, 3);
    }
  });
});

describe('puff', () => {
  it('raises the hair near the roots off the scalp', () => {
    const g = headGroom({ density: 10, wispSize: 8 });
    const m = g.model, kp = m.keys.positions(), ko = m.keys.offsets(), n = m.growth.normals;
    const rootAngle = () => {
      let sum = 0, count = 0;
      for (let w = 0; w + 1 < ko.length; w++) {
        const o = ko[w] * 3, r = m.pore[m.wispOffsets[w]] * 3;
        if (kp[o + 1] < 9) continue;
        const d = [kp[o + 3] - kp[o], kp[o + 4] - kp[o + 1], kp[o + 5] - kp[o + 2]], l = Math.hypot(...d);
        sum += Math.asin((d[0] * n[r] + d[1] * n[r + 1] + d[2] * n[r + 2]) / l); count++;
      }
      expect(count).toBeGreaterThan(5);
      return sum / count;
    };
    const before = rootAngle();
    run(g, { tool: 'puff', params: { ...defaultToolParams('puff'), radius: 8, strength: 0.5 }, symmetry: false }, at([0, 13, 0], 5));
    const after = rootAngle();
    expect(after).toBeGreaterThan(before + 0.1);
    expectStrandSegmentsKept(g);
  });
});

describe('smooth', () => {
  it('lowers the curvature of a noisy key hair, keeping its lengths', () => {
    const g = straightGroom([[0, 0, 60]], { perWisp: 3 });
    run(g, { tool: 'fluff', params: { ...defaultToolParams('fluff'), radius: 30, min: 0.3, max: 0.6, seed: 3 }, symmetry: false }, at([0, -10, 60], 1));
    const noisy = turning(g, 0);
    expect(noisy).toBeGreaterThan(1);
    run(g, { tool: 'smooth', params: { ...defaultToolParams('smooth'), radius: 30 }, symmetry: false }, at([0, -10, 60], 4));
    expect(turning(g, 0)).toBeLessThan(noisy * 0.5);
    for (const d of keySegments(g, 0)) expect(d).toBeCloseTo(1, 5);
    expectStrandSegmentsKept(g);
  });
});

describe('clump', () => {
  it('draws the strands of each wisp toward its key hair (mode key)', () => {
    const g = straightGroom([[0, 0, 60], [5, 0, 60]], { perWisp: 5 });
    const keys = g.model.keys.positions().slice();
    const before = [spread(g, 0), spread(g, 1)];
    run(g, { tool: 'clump', params: { ...defaultToolParams('clump'), radius: 30, strength: 0.3 }, symmetry: false }, at([2, -10, 60], 2));
    for (const w of [0, 1]) expect(spread(g, w)).toBeLessThan(before[w] * 0.9);
    expect(firstDifference(keys, g.model.keys.positions())).toBe(-1);
    expectStrandSegmentsKept(g);
    // Loosening spreads them again.
    run(g, { tool: 'clump', params: { ...defaultToolParams('clump'), radius: 30, strength: -1 }, symmetry: false }, at([2, -10, 60], 1));
    for (const w of [0, 1]) expect(spread(g, w)).toBeGreaterThan(before[w]);
  });

  it('pulls the key hairs toward the brush axis (mode centre)', () => {
    const g = straightGroom([[-2, 0, 60], [2, 0, 60]]);
    run(g, { tool: 'clump', params: { ...defaultToolParams('clump'), radius: 6, mode: 'centre' }, symmetry: false }, at([0, -14, 60], 3, [0, 0, 1]));
    expect(keyNode(g, 0, 14)[0]).toBeGreaterThan(-1.9);
    expect(keyNode(g, 1, 14)[0]).toBeLessThan(1.9);
    expect(keyNode(g, 0, 14)[0]).toBeCloseTo(-keyNode(g, 1, 14)[0], 5);
    for (const d of keySegments(g, 0)) expect(d).toBeCloseTo(1, 5);
  });
});

const BRUSH_OPS: StrokeOperation[] = [
  { tool: 'grab', params: { ...defaultToolParams('grab'), radius: 4 }, path: line([6, -8, -9], [9, -12, -11], 4), symmetry: true },
  { tool: 'length', params: { ...defaultToolParams('length'), radius: 5, rate: 1 }, path: line([-8, -6, -8], [-8, -10, -8], 3), symmetry: false },
  { tool: 'length', params: { ...defaultToolParams('length'), radius: 5, rate: -1, shrink: 'scale' }, path: line([0, -14, -14], [4, -14, -14], 3), symmetry: true },
  { tool: 'puff', params: { ...defaultToolParams('puff'), radius: 5 }, path: line([0, 13, 0], [0, 12, -4], 3), symmetry: false },
  { tool: 'smooth', params: { ...defaultToolParams('smooth'), radius: 5 }, path: line([9, -4, 0], [9, -10, 0], 3, [1, 0, 0]), symmetry: true },
  { tool: 'clump', params: { ...defaultToolParams('clump'), radius: 6, strength: 0.5 }, path: line([-9, -6, 2], [-9, -10, 2], 2, [1, 0, 0]), symmetry: false },
  { tool: 'clump', params: { ...defaultToolParams('clump'), radius: 5, mode: 'centre' }, path: line([0, -10, -12], [0, -14, -12], 2), symmetry: true },
];

describe('undo, redo and replay', () => {
  const params = resolveParams({ density: 12, wispSize: 8, length: 24, segments: 24, collisionResolution: RESOLUTION, settleSteps: 0 });
  const grow = (history = {}) => StyleSession.grow(mannequinPrepared(), params, headReference(mannequinPrepared().head), history);

  it.each([['copies of strands', {}], ['regrowth alone', { strandBudget: 0 }]])('undoes and redoes every brush bit for bit (%s)', (_, history) => {
    const s = grow(history);
    const states = [snapshot(s.groom)];
    for (const op of BRUSH_OPS) {
      s.apply(op);
      const state = snapshot(s.groom);
      // Every brush changed something.
      expect(['strands', 'keys', 'lengthScale', 'clump'].some((k) => firstDifference(state[k as 'keys'], states.at(-1)![k as 'keys']) >= 0)).toBe(true);
      states.push(state);
    }
    for (let k = BRUSH_OPS.length - 1; k >= 0; k--) { expect(s.undo()).toBe(true); expectSameHair(snapshot(s.groom), states[k]); }
    for (let k = 1; k <= BRUSH_OPS.length; k++) { expect(s.redo()).toBe(true); expectSameHair(snapshot(s.groom), states[k]); }
  });

  it('replays its document, with a live stroke, to the same strands bit for bit', () => {
    const s = grow();
    for (const op of BRUSH_OPS) s.apply(op);
    const live = s.beginStroke({ tool: 'grab', params: { ...defaultToolParams('grab'), radius: 3 }, symmetry: true });
    for (const smp of line([-6, -10, -9], [-8, -14, -6], 5, [0, 0, 3])) live.add(smp);
    live.end();
    const text = writeStyleDocument(s.document());
    const again = StyleSession.replay(mannequinPrepared(), parseStyleDocument(text, 'brushes.coif.json'));
    expectSameHair(snapshot(again.groom), snapshot(s.groom));
    expect(again.operations.map((o) => o.tool)).toEqual([...BRUSH_OPS.map((o) => o.tool), 'grab']);
  });
});

describe('selection and locks', () => {
  it('no brush changes locked or unselected wisps', () => {
    const g = headGroom({ density: 10, wispSize: 8 });
    applyOperation(g, { tool: 'lock', selection: { regions: ['crown'] }, locked: true, symmetry: false });
    const m = g.model, ko = m.keys.offsets(), so = m.strands.offsets();
    const keep = (w: number) => g.locked[w] === 1 || !['top left', 'crown'].includes(REGION_NAMES[m.region[m.wispOffsets[w]]]);
    const before = snapshot(g);
    for (const op of BRUSH_OPS) {
      const everywhere = { ...op, params: { ...op.params, radius: 40, falloff: 'constant' }, selection: { regions: ['top left', 'crown'] }, symmetry: false } as Operation;
      applyOperation(g, everywhere);
    }
    let kept = 0, changed = 0;
    for (let w = 0; w + 1 < ko.length; w++) {
      const k = [ko[w] * 3, ko[w + 1] * 3], s = [so[m.wispOffsets[w]] * 3, so[m.wispOffsets[w + 1]] * 3];
      const same = firstDifference(before.keys.subarray(k[0], k[1]), m.keys.positions().subarray(k[0], k[1])) < 0
        && firstDifference(before.strands.subarray(s[0], s[1]), m.strands.positions().subarray(s[0], s[1])) < 0
        && before.lengthScale[w] === m.lengthScale[w] && before.clump[w] === m.clump[w];
      if (keep(w)) { expect(same).toBe(true); kept++; } else if (!same) changed++;
    }
    expect(kept).toBeGreaterThan(20);
    expect(changed).toBeGreaterThan(5);
  });
});
