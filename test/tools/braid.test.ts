import { beforeAll, describe, expect, it } from 'vitest';
import { braid } from '../../src/tools/braid.ts';
import { finishStep, type Groom } from '../../src/tools/groom.ts';
import { defaultToolParams } from '../../src/tools/tool-params.ts';
import { FramedPolyline } from '../../src/core/framed-polyline.ts';
import { centralWisp, type Cluster } from '../../src/core/cluster.ts';
import { selectedWisps } from '../../src/tools/selection.ts';
import { headGroom, keySegments, snapshot, straightGroom } from './fixtures.ts';

const params = { ...defaultToolParams('braid'), start: 8, length: 14, width: 1.5, period: 7, tie: 1 };

/** Lateral (e1) and depth (e2) offsets of a polyline from the axis, as functions of the axis arc length. */
function profile(axis: FramedPolyline, pts: Float32Array, first: number, count: number, uMax: number) {
  const p = new Float64Array(3), e1 = new Float64Array(3), e2 = new Float64Array(3);
  const grid: { u: number; p: number[] }[] = [];
  for (let u = 0; u <= uMax; u += 0.05) { axis.at(u, p, e1, e2); grid.push({ u, p: [...p] }); }
  const out: { u: number; x: number; z: number }[] = [];
  for (let j = 0; j < count; j++) {
    const o = (first + j) * 3, q = [pts[o], pts[o + 1], pts[o + 2]];
    let best = grid[0], bd = Infinity;
    for (const g of grid) { const d = (g.p[0] - q[0]) ** 2 + (g.p[1] - q[1]) ** 2 + (g.p[2] - q[2]) ** 2; if (d < bd) { bd = d; best = g; } }
    axis.at(best.u, p, e1, e2);
    const r = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
    out.push({ u: best.u, x: r[0] * e1[0] + r[1] * e1[1] + r[2] * e1[2], z: r[0] * e2[0] + r[1] * e2[1] + r[2] * e2[2] });
  }
  return (u: number) => {
    let k = 0;
    while (k < out.length - 2 && out[k + 1].u < u) k++;
    const a = out[k], b = out[k + 1], t = b.u > a.u ? (u - a.u) / (b.u - a.u) : 0;
    return { x: a.x + (b.x - a.x) * t, z: a.z + (b.z - a.z) * t };
  };
}

describe('braiding', () => {
  let g: Groom, before: ReturnType<typeof snapshot>, clusters: Cluster[], axis: FramedPolyline;
  beforeAll(() => {
    g = headGroom({ length: 45, segments: 90 });
    before = snapshot(g);
    const specs = [{ regions: ['back left' as const] }, { regions: ['nape' as const] }, { regions: ['back right' as const] }];
    // B's key hair (the nape's central wisp) as it hangs before braiding is the axis.
    const mid = centralWisp(g.model.keys, selectedWisps(g, specs[1]));
    axis = new FramedPolyline(before.keys, g.model.keys.offsets()[mid], 91, [1, 0, 0]);
    clusters = braid(g, specs, params);
    finishStep(g);
  });

  it('makes three clusters led by their central wisps, and records them', () => {
    expect(clusters.map((c) => c.wisps.includes(c.keyWisp))).toEqual([true, true, true]);
    expect(g.model.clusters).toHaveLength(3);
    const owner = new Map<number, number>();
    clusters.forEach((c, k) => c.wisps.forEach((w) => { expect(owner.has(w)).toBe(false); owner.set(w, k); }));
  });

  it('crosses the outer bundles over the middle one alternately from each side, one above the other', () => {
    const kp = g.model.keys.positions(), ko = g.model.keys.offsets();
    const leads = clusters.map((c) => profile(axis, kp, ko[c.keyWisp], 91, 50));
    const events: { u: number; side: number; gap: number; pair: string }[] = [];
    const pairs = [[0, 1], [1, 2], [0, 2]];
    let last = pairs.map(([i, j]) => Math.sign(leads[i](params.start + 0.3).x - leads[j](params.start + 0.3).x));
    for (let u = params.start + 0.3; u < params.start + params.length - 0.3; u += 0.02) {
      const now = pairs.map(([i, j]) => Math.sign(leads[i](u).x - leads[j](u).x));
      pairs.forEach(([i, j], k) => {
        if (now[k] !== last[k] && now[k] !== 0) {
          const a = leads[i](u), b = leads[j](u);
          events.push({ u, side: Math.sign(a.x + b.x), gap: Math.abs(a.z - b.z), pair: `${i}${j}` });
        }
      });
      last = now;
    }
    // 14 cm of braid at 6 crossings per 7 cm period.
    expect(events.length).toBeGreaterThanOrEqual(9);
    for (let k = 1; k < events.length; k++) expect(events[k].side).toBe(-events[k - 1].side);
    // Crossing bundles pass one over the other (a = 2b: depths ±0.87 b at a crossing).
    for (const e of events) expect(e.gap).toBeGreaterThan(0.5 * params.width / 2);
    // Every pair crosses, and always the same one on top (A over B, B over C, C over A).
    expect(new Set(events.map((e) => e.pair)).size).toBe(3);
  });

  it('keeps each cluster a separate bundle and gathers them in the tie', () => {
    const kp = g.model.keys.positions(), ko = g.model.keys.offsets();
    const sp = g.model.strands.positions(), so = g.model.strands.offsets();
    const leadPts = clusters.map((c) => Array.from({ length: 91 }, (_, j) => [kp[(ko[c.keyWisp] + j) * 3], kp[(ko[c.keyWisp] + j) * 3 + 1], kp[(ko[c.keyWisp] + j) * 3 + 2]]));
    const distTo = (pts: number[][], x: number, y: number, z: number) => Math.min(...pts.map((q) => (q[0] - x) ** 2 + (q[1] - y) ** 2 + (q[2] - z) ** 2));
    let own = 0, total = 0;
    clusters.forEach((c, k) => {
      for (let m = 0; m < c.wisps.length; m += 3) {
        const w = c.wisps[m];
        for (let i = g.model.wispOffsets[w]; i < g.model.wispOffsets[w + 1]; i += 4) {
          // Nodes well inside the braid: between 16 and 26 cm of hair from the root.
          for (let j = so[i] + 32; j < Math.min(so[i + 1], so[i] + 52); j += 3) {
            const d = [0, 1, 2].map((l) => distTo(leadPts[l], sp[j * 3], sp[j * 3 + 1], sp[j * 3 + 2]));
            total++;
            if (d[k] < Math.min(...d.filter((_, l) => l !== k))) own++;
          }
        }
      }
    });
    expect(total).toBeGreaterThan(200);
    expect(own / total).toBeGreaterThan(0.9);
    const leads = clusters.map((c) => profile(axis, kp, ko[c.keyWisp], 91, 50));
    const after = params.start + params.length + params.tie + 0.5;
    for (const l of leads) { const { x, z } = l(after); expect(Math.hypot(x, z)).toBeLessThan(0.2); }
  });

  it('keeps roots, segment lengths and strand lengths', () => {
    const ko = g.model.keys.offsets(), kp = g.model.keys.positions();
    for (const c of clusters) {
      for (const w of c.wisps) {
        for (let k = 0; k < 3; k++) expect(kp[ko[w] * 3 + k]).toBe(before.keys[ko[w] * 3 + k]);
        for (const s of keySegments(g, w)) expect(Math.abs(s - 0.5)).toBeLessThan(1e-4);
      }
    }
    let off = 0;
    for (let i = 0; i < g.model.strands.strandCount; i += 5) if (Math.abs(g.model.strands.strandLength(i) - g.model.length[i]) > 1e-3 * g.model.length[i]) off++;
    expect(off).toBe(0);
  });
});

describe('symmetric braids', () => {
  it('the mirrored braid is the mirror image of the braid', () => {
    // Two mirrored rows of three wisps in front of the head, each row braided: A, B, C at +x, their mirrors at -x.
    const roots: [number, number, number][] = [];
    for (const x of [3, 4, 5]) roots.push([x, 0, 60], [-x, 0, 60]);
    const g = straightGroom(roots, { length: 40, segments: 80 });
    const sphere = (x: number) => ({ spheres: [{ centre: [x, 0, 60] as [number, number, number], radius: 0.2 }] });
    const params = { ...defaultToolParams('braid'), start: 4, length: 20, width: 0.6, period: 4 };
    braid(g, [sphere(3), sphere(4), sphere(5)], params, 1);
    braid(g, [sphere(-3), sphere(-4), sphere(-5)], params, -1);
    const p = g.model.keys.positions(), ko = g.model.keys.offsets();
    let worst = 0;
    for (let w = 0; w < 6; w += 2) {
      for (let j = 0; j < 81; j++) {
        const a = (ko[w] + j) * 3, b = (ko[w + 1] + j) * 3;
        worst = Math.max(worst, Math.abs(p[a] + p[b]), Math.abs(p[a + 1] - p[b + 1]), Math.abs(p[a + 2] - p[b + 2]));
      }
    }
    expect(worst).toBeLessThan(1e-4);
    // And it is braided: the lead of A left its straight path.
    expect(Math.abs(p[(ko[0] + 40) * 3 + 2] - 60)).toBeGreaterThan(0.05);
  });
});
