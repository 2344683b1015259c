import { describe, expect, it } from 'vitest';
import { StyleSession } from '../../src/style/style-session.ts';
import { headReference, writeStyleDocument } from '../../src/style/style-document.ts';
import { parseStyleDocument } from '../../src/style/read-style.ts';
import type { Operation } from '../../src/style/operation.ts';
import { defaultToolParams } from '../../src/tools/tool-params.ts';
import { resolveParams } from '../../src/core/params.ts';
import type { Vec3 } from '../../src/core/vec3.ts';
import { regrowWisps } from '../../src/core/strand-regrowth.ts';
import { expectSameHair, firstDifference, mannequinPrepared, RESOLUTION, snapshot } from '../tools/fixtures.ts';

const params = resolveParams({ density: 25, wispSize: 16, length: 32, segments: 32, collisionResolution: RESOLUTION });
const grow = (p = params, history = {}) => StyleSession.grow(mannequinPrepared(), p, headReference(mannequinPrepared().head), history);
const line = (from: Vec3, to: Vec3, n: number, direction: Vec3 = [0, 0, 1]) =>
  Array.from({ length: n + 1 }, (_, k) => ({ position: from.map((v, i) => v + (to[i] - v) * k / n) as Vec3, direction }));

/** A groom that uses every tool, a lock and a saved set. */
const OPS: Operation[] = [
  { tool: 'set', name: 'left fringe', selection: { regions: ['fringe left'] } },
  { tool: 'comb', params: defaultToolParams('comb'), path: line([5, 12, 4], [8, -2, -4], 10), symmetry: true },
  { tool: 'lock', selection: { regions: ['nape'] }, locked: true, symmetry: false },
  { tool: 'scissors', params: { radius: 16, blade: 'sweep' }, path: line([0, -14, -16], [0, -14, 16], 4, [1, 0, 0]), symmetry: false },
  { tool: 'curler', params: defaultToolParams('curler'), path: [{ position: [10, -6, -2], direction: [1, 0, 0] }], symmetry: true },
  { tool: 'dryer', params: defaultToolParams('dryer'), path: [{ position: [0, 6, 22], direction: [0, -0.2, -1] }], symmetry: false },
  { tool: 'brush', params: defaultToolParams('brush'), path: line([-9, -4, 0], [-9, -8, 0], 3, [0, 1, 0]), symmetry: true },
  { tool: 'fluff', params: defaultToolParams('fluff'), path: [{ position: [0, 8, -6], direction: [0, 1, 0] }], selection: { set: 'left fringe', invert: true }, symmetry: false },
  { tool: 'lock', selection: { regions: ['nape'] }, locked: false, symmetry: false },
  { tool: 'braid', params: { ...defaultToolParams('braid'), length: 8 }, clusters: [{ regions: ['back left'] }, { regions: ['nape'] }, { regions: ['back right'] }], symmetry: false },
];

describe('style session', () => {
  it.each([['copies of strands', {}], ['regrowth alone', { strandBudget: 0 }]])('undoes every operation back to exactly the earlier state, and redoes them exactly (%s)', (_, history) => {
    const s = grow(params, history);
    const states = [snapshot(s.groom)];
    for (const op of OPS) { s.apply(op); states.push(snapshot(s.groom)); }
    expect(s.history.undoCount).toBe(OPS.length);
    for (let k = OPS.length - 1; k >= 0; k--) {
      expect(s.undo()).toBe(true);
      expectSameHair(snapshot(s.groom), states[k]);
      expect(s.operations).toHaveLength(k);
    }
    expect(s.undo()).toBe(false);
    for (let k = 1; k <= OPS.length; k++) { expect(s.redo()).toBe(true); expectSameHair(snapshot(s.groom), states[k]); }
    expect(s.redo()).toBe(false);
    // Strands regrown step by step, from the first changed node on, are what a whole regrowth gives.
    const strands = s.model.strands.positions().slice();
    regrowWisps(s.model, Uint32Array.from({ length: s.model.keys.strandCount }, (_, w) => w), s.params, s.prepared.buffers);
    expect(firstDifference(strands, s.model.strands.positions())).toBe(-1);
    // A new operation after an undo drops the redo stack.
    s.undo();
    s.apply(OPS[1]);
    expect(s.history.redoCount).toBe(0);
  });

  it('replays its document to the live result, bit for bit, through JSON', () => {
    const s = grow();
    for (const op of OPS) s.apply(op);
    // A live stroke too, with directions that are not unit length.
    const live = s.beginStroke({ tool: 'comb', params: { ...defaultToolParams('comb'), radius: 4 }, symmetry: true });
    for (const smp of line([3, 10, -9], [5, -10, -11], 12, [0, 0, 3])) live.add(smp);
    live.end();
    const text = writeStyleDocument(s.document());
    const replayed = StyleSession.replay(mannequinPrepared(), parseStyleDocument(text, 'groom.coif.json'));
    expectSameHair(snapshot(replayed.groom), snapshot(s.groom));
    expect(writeStyleDocument(replayed.document())).toBe(text);
    expect(replayed.model.clusters).toHaveLength(3);
  });

  it('records its own copies of operations, checked as a document would be', () => {
    const s = grow();
    const params = { ...defaultToolParams('comb'), radius: 3 };
    const stroke = s.beginStroke({ tool: 'comb', params, symmetry: false });
    for (const smp of line([4, 8, -8], [6, 0, -10], 6)) stroke.add(smp);
    stroke.end();
    const op = { tool: 'fluff' as const, params: defaultToolParams('fluff'), path: [{ position: [0, 8, -6] as Vec3, direction: [0, 1, 0] as Vec3 }], symmetry: false };
    s.apply(op);
    // Changing what was passed in, or what document() gave, changes nothing recorded.
    params.radius = 9;
    op.path[0].position[1] = -20;
    s.document().operations.length = 0;
    const replayed = StyleSession.replay(mannequinPrepared(), s.document());
    expectSameHair(snapshot(replayed.groom), snapshot(s.groom));
    // What a document could not hold is refused before anything is applied.
    const before = snapshot(s.groom);
    expect(() => s.apply({ ...op, params: { ...op.params, radius: 150 } })).toThrow(/^operation\.params\.radius: must be between 0\.1 and 100 \(got 150\)$/);
    expect(() => s.beginStroke({ tool: 'comb', params: { ...defaultToolParams('comb'), strength: 2 }, symmetry: false })).toThrow(/operation\.params\.strength/);
    const live = s.beginStroke({ tool: 'comb', params: defaultToolParams('comb'), symmetry: false });
    expect(() => live.add({ position: [NaN, 0, 0], direction: [0, 0, 1] })).toThrow(/^sample\[0\]: must be a number \(got NaN\)$/);
    live.cancel();
    expectSameHair(snapshot(s.groom), before);
    expect(s.operations).toHaveLength(2);
  });

  it('keeps 200 steps of history, each undone exactly', () => {
    const s = grow(params, { limit: 200 });
    const first = snapshot(s.groom);
    for (let k = 0; k < 205; k++) {
      s.apply({ tool: 'fluff', params: { ...defaultToolParams('fluff'), radius: 1.5, seed: k }, path: [{ position: [Math.sin(k) * 8, 8 + Math.cos(k) * 3, -5], direction: [0, 1, 0] }], symmetry: false });
    }
    const after5 = (() => { const t = grow(); for (let k = 0; k < 5; k++) t.apply(s.operations[k]); return snapshot(t.groom); })();
    let undone = 0;
    while (s.undo()) undone++;
    expect(undone).toBe(200);
    expectSameHair(snapshot(s.groom), after5);
    expect(s.operations).toHaveLength(5);
    expect(first.keys).not.toEqual(after5.keys);
  });

  it('rolls back an operation that fails, and a cancelled stroke', () => {
    const s = grow();
    s.apply(OPS[1]);
    const before = snapshot(s.groom);
    expect(() => s.apply({ tool: 'braid', params: defaultToolParams('braid'), clusters: [{ regions: ['back left'] }, { set: 'missing' }, { regions: ['back right'] }], symmetry: false })).toThrow(/no selection set named "missing"/);
    // This one fails after the first two clusters are found: nothing is left half-braided.
    expect(() => s.apply({ tool: 'braid', params: defaultToolParams('braid'), clusters: [{ regions: ['back left'] }, { regions: ['nape'] }, { regions: ['back left'] }], symmetry: false })).toThrow(/cluster C selects no unlocked hair/);
    expectSameHair(snapshot(s.groom), before);
    expect(s.operations).toHaveLength(1);
    const stroke = s.beginStroke({ tool: 'scissors', params: { radius: 20, blade: 'plane' }, symmetry: false });
    stroke.add({ position: [0, -5, 0], direction: [0, 1, 0] });
    expect(s.model.cut.some((c, i) => c < s.model.length[i])).toBe(true);
    expect(() => s.undo()).toThrow(/stroke is in progress/);
    stroke.cancel();
    expectSameHair(snapshot(s.groom), before);
    expect(s.history.undoCount).toBe(1);
  });

  it('keeps the groom when density and wisp size change: the cut length stays where it was', () => {
    // The paper's hair, not draped: its side hair stands out where the curler below winds it.
    const s = grow({ ...params, settleSteps: 0 });
    s.apply({ tool: 'scissors', params: { radius: 30, blade: 'plane' }, path: [{ position: [0, -9, 0], direction: [0, 1, 0] }], symmetry: false });
    s.apply({ tool: 'curler', params: { ...defaultToolParams('curler'), radius: 3 }, path: [{ position: [10, -4, -1], direction: [1, 0, 0] }], symmetry: false });
    const denser = s.withParams({ ...s.params, density: 50, wispSize: 24 });
    expect(denser.model.strands.strandCount).toBeGreaterThan(1.8 * s.model.strands.strandCount);
    for (const session of [s, denser]) {
      const p = session.model.strands.positions(), off = session.model.strands.offsets();
      let lowest = Infinity, cut = 0;
      for (let i = 0; i < session.model.strands.strandCount; i++) {
        for (let j = off[i]; j < off[i + 1]; j++) lowest = Math.min(lowest, p[j * 3 + 1]);
        if (session.model.cut[i] < session.model.length[i]) cut++;
      }
      // Hair that reached below the blade ends on it, at either density.
      expect(lowest).toBeGreaterThan(-9 - 1e-3);
      expect(cut / session.model.strands.strandCount).toBeGreaterThan(0.3);
    }
    // And the curl is there: key hairs near the curler wind about 1 cm circles in both.
    const curled = (session: StyleSession) => {
      const kp = session.model.keys.positions(), ko = session.model.keys.offsets();
      let n = 0;
      for (let w = 0; w + 1 < ko.length; w++) {
        const a = ko[w] * 3, b = (ko[w + 1] - 1) * 3;
        const chord = Math.hypot(kp[b] - kp[a], kp[b + 1] - kp[a + 1], kp[b + 2] - kp[a + 2]);
        if (chord < 0.7 * params.length && kp[a] > 5) n++;
      }
      return n;
    };
    expect(curled(s)).toBeGreaterThan(3);
    expect(curled(denser)).toBeGreaterThan(curled(s));
    // And a braid hangs where it did: its three bundles' key hairs pass close to where they were.
    const braided = grow();
    braided.apply({ tool: 'braid', params: { ...defaultToolParams('braid'), length: 10 }, clusters: [{ regions: ['back left'] }, { regions: ['nape'] }, { regions: ['back right'] }], symmetry: false });
    const braidedDenser = braided.withParams({ ...params, density: 50, wispSize: 24 });
    expect(braidedDenser.model.clusters).toHaveLength(3);
    const leadAt = (session: StyleSession, k: number, j: number) => {
      const o = (session.model.keys.offsets()[session.model.clusters[k].keyWisp] + j) * 3, p = session.model.keys.positions();
      return [p[o], p[o + 1], p[o + 2]];
    };
    // In both, the three bundles are gathered into one braid (A and C hang apart unbraided).
    for (const session of [braided, braidedDenser]) {
      const [a, c] = [leadAt(session, 0, 20), leadAt(session, 2, 20)];
      expect(Math.hypot(a[0] - c[0], a[1] - c[1], a[2] - c[2])).toBeLessThan(2 * defaultToolParams('braid').width + 0.5);
    }
    const unbraided = grow();
    const leadOf = (k: number) => { const w = braided.model.clusters[k].keyWisp, o = (unbraided.model.keys.offsets()[w] + 20) * 3, p = unbraided.model.keys.positions(); return [p[o], p[o + 1], p[o + 2]]; };
    expect(Math.hypot(...leadOf(0).map((v, i) => v - leadOf(2)[i]))).toBeGreaterThan(2 * defaultToolParams('braid').width + 0.5);
    for (let k = 0; k < 3; k++) {
      for (const j of [16, 20, 24]) {
        const a = leadAt(braided, k, j), b = leadAt(braidedDenser, k, j);
        expect(Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2])).toBeLessThan(1.5);
      }
    }
  });
});
