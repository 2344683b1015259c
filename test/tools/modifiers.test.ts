import { describe, expect, it } from 'vitest';
import { evaluateModifiers, modifiedModel } from '../../src/tools/modifier-stack.ts';
import { MODIFIER_KINDS, newModifier, type Modifier, type ModifierKind } from '../../src/tools/modifiers/modifier-params.ts';
import type { Groom } from '../../src/tools/groom.ts';
import { headGroom, straightGroom } from './fixtures.ts';
import { isInside } from '../../src/core/contour-buffers.ts';

const X = 40;
/** A grid of n x n roots, far from the head. */
const grid = (n: number, step = 0.7): [number, number, number][] =>
  Array.from({ length: n * n }, (_, k) => [X + (k % n) * step, 0, Math.floor(k / n) * step]);

const shown = (g: Groom, list: Modifier[]) => modifiedModel(g, list).strands.positions();
const mod = <K extends ModifierKind>(kind: K, params: Partial<Extract<Modifier, { kind: K }>['params']> = {}, rest: Partial<Modifier> = {}): Modifier =>
  ({ ...newModifier(kind), ...rest, params: { ...newModifier(kind).params, ...params } }) as Modifier;

/** Per strand, the nodes' distance from where they were. */
function moved(g: Groom, out: Float32Array, i: number): number[] {
  const p = g.model.strands.positions(), o = g.model.strands.offsets();
  const d: number[] = [];
  for (let j = o[i]; j < o[i + 1]; j++) d.push(Math.hypot(out[j * 3] - p[j * 3], out[j * 3 + 1] - p[j * 3 + 1], out[j * 3 + 2] - p[j * 3 + 2]));
  return d;
}

/** Mean |second difference| of the nodes of strand i over the node range [a, b). */
function bending(pts: Float32Array, g: Groom, i: number, a: number, b: number): number {
  const o = g.model.strands.offsets()[i];
  let sum = 0;
  for (let j = o + Math.max(1, a); j < o + b && j + 1 < g.model.strands.offsets()[i + 1]; j++) {
    sum += Math.hypot(pts[j * 3 + 3] - 2 * pts[j * 3] + pts[j * 3 - 3], pts[j * 3 + 4] - 2 * pts[j * 3 + 1] + pts[j * 3 - 2], pts[j * 3 + 5] - 2 * pts[j * 3 + 2] + pts[j * 3 - 1]);
  }
  return sum / (b - a);
}

/** The largest relative change of any segment's length. */
function segmentChange(g: Groom, out: Float32Array): number {
  const p = g.model.strands.positions(), o = g.model.strands.offsets();
  let worst = 0;
  for (let i = 0; i < g.model.strands.strandCount; i++) {
    for (let j = o[i] + 1; j < o[i + 1]; j++) {
      const a = Math.hypot(p[j * 3] - p[j * 3 - 3], p[j * 3 + 1] - p[j * 3 - 2], p[j * 3 + 2] - p[j * 3 - 1]);
      const b = Math.hypot(out[j * 3] - out[j * 3 - 3], out[j * 3 + 1] - out[j * 3 - 2], out[j * 3 + 2] - out[j * 3 - 1]);
      worst = Math.max(worst, Math.abs(b - a) / a);
    }
  }
  return worst;
}

describe('modifiers', () => {
  const g = straightGroom(grid(8), { length: 20, segments: 40, perWisp: 3 });
  const strands = g.model.strands.strandCount, nodes = 41;

  it.each(MODIFIER_KINDS)('%s: roots stay, segment lengths are kept to 1e-5, the tools\' result is untouched', (kind) => {
    const before = g.model.strands.positions().slice();
    const list = [mod(kind, kind === 'flyaways' ? { fraction: 1 } : {})];
    const out = shown(g, list);
    expect(g.model.strands.positions()).toEqual(before);
    let changed = 0;
    for (let i = 0; i < strands; i++) {
      const d = moved(g, out, i);
      expect(d[0]).toBe(0);
      if (Math.max(...d) > 1e-3) changed++;
    }
    // Clump variation leaves a wisp's key strand on its key hair, where it already is.
    expect(changed).toBeGreaterThanOrEqual(kind === 'clump' ? strands * 0.6 : strands);
    expect(segmentChange(g, out)).toBeLessThan(1e-5);
  });

  it('frizz: a node-to-node jitter that grows toward the tips, none before its start', () => {
    const out = shown(g, [mod('frizz', { amount: 0.2, start: 0.3 })]);
    let root = 0, tip = 0;
    for (let i = 0; i < strands; i++) {
      // The hair hung all but straight before.
      expect(bending(g.model.strands.positions(), g, i, 1, nodes - 1)).toBeLessThan(1e-3);
      expect(Math.max(...moved(g, out, i).slice(0, 12))).toBe(0);
      root += bending(out, g, i, 13, 22);
      tip += bending(out, g, i, 31, 40);
    }
    expect(tip / strands).toBeGreaterThan(0.08);
    expect(tip).toBeGreaterThan(2 * root);
  });

  it('noise: smooth along the strand, where frizz is not', () => {
    const roughness = (list: Modifier[]) => {
      const out = shown(g, list), p = g.model.strands.positions();
      const d = out.map((v, k) => v - p[k]);
      let second = 0, size = 0;
      for (let i = 0; i < strands; i++) { second += bending(d, g, i, 25, 40); size += moved(g, out, i).slice(25, 40).reduce((a, b) => a + b, 0) / 15; }
      return second / size;
    };
    const smooth = roughness([mod('noise', { amount: 1, scale: 6 })]), rough = roughness([mod('frizz', { amount: 1 })]);
    expect(smooth).toBeLessThan(0.15);
    expect(rough).toBeGreaterThan(3 * smooth);
  });

  it('curl variation: a helix of its own radius per strand, the same radius for all without variation', () => {
    /** Per strand, the mean distance of the tip third from the strand's straight line. */
    const radii = (list: Modifier[]) => {
      const out = shown(g, list), o = g.model.strands.offsets(), p = g.model.strands.positions();
      return Array.from({ length: strands }, (_, i) => {
        let s = 0;
        for (let j = o[i] + 28; j < o[i + 1]; j++) s += Math.hypot(out[j * 3] - p[o[i] * 3], out[j * 3 + 2] - p[o[i] * 3 + 2]);
        return s / 13;
      });
    };
    const spread = (r: number[]) => { const m = r.reduce((a, b) => a + b) / r.length; return Math.sqrt(r.reduce((a, b) => a + (b - m) ** 2, 0) / r.length) / m; };
    const even = radii([mod('curl', { radius: 0.8, radiusVariation: 0, periodVariation: 0 })]);
    const varied = radii([mod('curl', { radius: 0.8, radiusVariation: 0.6, periodVariation: 0.3 })]);
    expect(even.reduce((a, b) => a + b) / strands).toBeGreaterThan(0.25);
    expect(spread(even)).toBeLessThan(0.05);
    expect(spread(varied)).toBeGreaterThan(0.15);
  });

  it('clump variation: tighter draws the tips onto the key hair, looser pushes them out', () => {
    const tipGap = (pts: Float32Array) => {
      const o = g.model.strands.offsets(), ko = g.model.keys.offsets(), kp = g.model.keys.positions();
      let s = 0, n = 0;
      for (let i = 0; i < strands; i++) {
        if (i % 3 === 0) continue;
        const t = (o[i + 1] - 1) * 3, k = (ko[g.model.wisp[i] + 1] - 1) * 3;
        s += Math.hypot(pts[t] - kp[k], pts[t + 1] - kp[k + 1], pts[t + 2] - kp[k + 2]); n++;
      }
      return s / n;
    };
    const base = tipGap(g.model.strands.positions());
    expect(base).toBeGreaterThan(0.05);
    expect(tipGap(shown(g, [mod('clump', { bias: 1, amount: 0, start: 0 })]))).toBeLessThan(0.05 * base);
    expect(tipGap(shown(g, [mod('clump', { bias: -1, amount: 0, start: 0 })]))).toBeGreaterThan(1.8 * base);
  });

  it('flyaways: about the asked share of strands stray, their tip part only, away from the head', () => {
    const many = straightGroom(grid(40, 0.3), { length: 10, segments: 10 });
    const n = many.model.strands.strandCount;
    const out = shown(many, [mod('flyaways', { fraction: 0.2, length: 0.4, lift: 3 })]);
    let stray = 0;
    for (let i = 0; i < n; i++) {
      const d = moved(many, out, i);
      if (d[10] > 0.5) {
        stray++;
        // The first 60% of the strand stays in the groom.
        expect(Math.max(...d.slice(0, 7))).toBe(0);
      }
    }
    expect(stray / n).toBeGreaterThan(0.17);
    expect(stray / n).toBeLessThan(0.23);
  });

  it('is seeded: the same seed gives the same strands bit for bit, another seed others', () => {
    const list = [mod('frizz'), mod('noise'), mod('curl'), mod('clump'), mod('flyaways', { fraction: 0.3 })];
    const a = shown(g, list), b = shown(g, structuredClone(list));
    expect(b).toEqual(a);
    const c = shown(g, list.map((m) => ({ ...m, seed: 7 })));
    // Past 30% of the length every modifier has faded in: hardly a coordinate agrees there.
    let same = 0, all = 0;
    for (let i = 0; i < strands; i++) {
      for (let k = (i * nodes + 13) * 3; k < (i + 1) * nodes * 3; k++) { all++; if (a[k] === c[k]) same++; }
    }
    expect(same / all).toBeLessThan(0.01);
  });

  it('follows the strand\'s root, not its index: hair elsewhere changing leaves a strand as it was', () => {
    const roots = grid(5);
    const all = straightGroom(roots), fewer = straightGroom(roots.slice(3));
    const list = [mod('frizz'), mod('noise'), mod('curl'), mod('flyaways', { fraction: 0.5 })];
    const a = shown(all, list), b = shown(fewer, list);
    const per = 21 * 3;
    expect(b).toEqual(a.subarray(3 * per));
  });

  it('changes only the hair in its scope, and is off when disabled', () => {
    const base = g.model.strands.positions();
    const scope = { spheres: [{ centre: [X, 0, 0] as [number, number, number], radius: 1 }] };
    const out = shown(g, [mod('noise', {}, { scope })]);
    const kp = g.model.keys.positions(), ko = g.model.keys.offsets(), o = g.model.strands.offsets();
    let inside = 0;
    for (let i = 0; i < strands; i++) {
      const w = g.model.wisp[i], k = ko[w] * 3;
      const within = Math.hypot(kp[k] - X, kp[k + 1], kp[k + 2]) <= 1;
      const same = out.subarray(o[i] * 3, o[i + 1] * 3).every((v, j) => v === base[o[i] * 3 + j]);
      expect(same).toBe(!within);
      if (within) inside++;
    }
    expect(inside).toBeGreaterThan(0);
    expect(shown(g, [mod('noise', {}, { scope: { regions: ['crown'] } })])).toEqual(base);
    expect(shown(g, [mod('noise', {}, { enabled: false })])).toBe(base);
    // A scope naming a set that is gone holds no hair.
    expect(shown(g, [mod('noise', {}, { scope: { set: 'gone' } })])).toEqual(base);
  });

  it('evaluates runs of strands alone exactly as the whole hair', () => {
    const list = [mod('curl'), mod('clump'), mod('frizz')];
    const whole = shown(g, list);
    const part = new Float32Array(whole.length);
    const runs = Uint32Array.of(4, 10, 100, 30);
    evaluateModifiers(g, list, part, runs);
    const o = g.model.strands.offsets();
    for (let r = 0; r < runs.length; r += 2) {
      const a = o[runs[r]] * 3, b = o[runs[r] + runs[r + 1]] * 3;
      expect(part.subarray(a, b)).toEqual(whole.subarray(a, b));
    }
    expect(part.subarray(0, o[4] * 3).every((v) => v === 0)).toBe(true);
  });

  it('keeps hair on the head out of it, as the tools do', () => {
    const h = headGroom({ density: 8, wispSize: 8, segments: 20 });
    const inside = (pts: Float32Array) => { let n = 0; for (let k = 0; k < pts.length; k += 3) if (isInside(h.prepared.buffers, pts[k], pts[k + 1], pts[k + 2])) n++; return n; };
    const base = inside(h.model.strands.positions());
    const out = shown(h, [mod('noise', { amount: 4, scale: 4, start: 0 }), mod('curl', { radius: 2, start: 0 }), mod('frizz', { amount: 1, start: 0 })]);
    expect(inside(out)).toBeLessThanOrEqual(base);
    expect(segmentChange(h, out)).toBeLessThan(1e-5);
  });
});
