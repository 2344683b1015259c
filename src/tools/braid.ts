/**
 * Braiding (the paper §4.1.7): three selections become three clusters A, B, C;
 * each cluster's key hair is its central wisp. B's key hair, as it hangs, is the
 * braid's axis. From `start` (cm along B from its root) for `length` cm, each
 * cluster key hair winds about the axis as a figure eight, a sin(t + phase) across
 * (dir0, horizontal) and b sin(2 (t + phase)) in depth (dir2) with a = 2b and
 * phases 0 (B), -120 and +120 degrees (A and C by the side they come from), so the
 * outer bundles cross over the middle one in turn. Before the start A and C are
 * pulled over to B; after the braid the bundles gather in a tie of `tie` cm and
 * the rest hangs free along the axis. The other wisps of a cluster follow its key
 * hair, clumped to a bundle of radius (1 - tightness) a. Hair is laid along these
 * paths with its own segment lengths, then pushed out of the body.
 */
import type { Cluster } from '../core/cluster.ts';
import { centralWisp } from '../core/cluster.ts';
import { FramedPolyline } from '../core/framed-polyline.ts';
import { walkCurve } from '../core/walk-curve.ts';
import { followTheLeader } from '../core/follow-the-leader.ts';
import { keySegment } from '../core/hair-model.ts';
import type { Groom } from './groom.ts';
import { setClusters, touchWisp } from './groom.ts';
import type { SelectionSpec } from './selection.ts';
import { selectedWisps, SelectionError } from './selection.ts';
import type { ToolParams } from './tool-params.ts';

const smoothstep = (t: number) => (t <= 0 ? 0 : t >= 1 ? 1 : t * t * (3 - 2 * t));

/**
 * Braids the three clusters; returns the clusters made (A, B, C). Handedness -1
 * makes the mirror image (across x = 0) of the braid the same selections mirrored would give.
 */
export function braid(groom: Groom, specs: readonly SelectionSpec[], params: ToolParams<'braid'>, handedness: 1 | -1 = 1): Cluster[] {
  const model = groom.model, keys = model.keys, ko = keys.offsets();
  const owner = new Int8Array(model.wispOffsets.length - 1).fill(-1);
  const members: number[][] = [[], [], []];
  specs.forEach((spec, k) => {
    for (const w of selectedWisps(groom, spec)) if (owner[w] < 0) { owner[w] = k; members[k].push(w); }
  });
  members.forEach((m, k) => { if (m.length === 0) throw new SelectionError(`braid cluster ${'ABC'[k]} selects no unlocked hair`); });
  const clusters: Cluster[] = members.map((m) => { const wisps = Uint32Array.from(m); return { wisps, keyWisp: centralWisp(keys, wisps) }; });

  const kp = keys.positions();
  const count = ko[1] - ko[0];
  // dir0 points to the head's left (+x), or its mirror image; then dir2 = T x dir0 flips, and depth is negated to match.
  const pathOf = (w: number) => new FramedPolyline(kp, ko[w], count, [handedness, 0, 0]);
  const axis = pathOf(clusters[1].keyWisp);
  const leads = clusters.map((c) => pathOf(c.keyWisp));
  const { width: a, start, length, tie } = params;
  const b = a / 2, omega = 2 * Math.PI / params.period;

  // A and C take the phase that starts them on the side they come from.
  const p0 = new Float64Array(3), e1 = new Float64Array(3), e2 = new Float64Array(3);
  axis.at(start, p0, e1, e2);
  const side = (c: Cluster) => {
    let s = 0;
    for (const w of c.wisps) { const o = ko[w] * 3; s += (kp[o] - p0[0]) * e1[0] + (kp[o + 1] - p0[1]) * e1[1] + (kp[o + 2] - p0[2]) * e1[2]; }
    return s / c.wisps.length;
  };
  const third = 2 * Math.PI / 3;
  const aLeft = side(clusters[0]) <= side(clusters[2]);
  const phases = [aLeft ? -third : third, 0, aLeft ? third : -third];

  const p = new Float64Array(3), q = new Float64Array(3), f1 = new Float64Array(3), f2 = new Float64Array(3);
  /** The path of cluster k's key hair at axis arc length u, into out. */
  const leadPath = (k: number, u: number, out: Float64Array) => {
    axis.at(u, p, e1, e2);
    const phase = phases[k];
    const t = omega * Math.max(0, Math.min(u, start + length) - start);
    const gather = u <= start + length ? 1 : tie > 0 ? Math.max(0, 1 - (u - start - length) / tie) : 0;
    const x = a * Math.sin(t + phase) * gather, z = handedness * b * Math.sin(2 * (t + phase)) * gather;
    for (let i = 0; i < 3; i++) out[i] = p[i] + x * e1[i] + z * e2[i];
    if (u < start) {
      // Pulled over from its own path to the braid's entry.
      leads[k].at(u, q, f1, f2);
      const beta = smoothstep(u / start);
      for (let i = 0; i < 3; i++) out[i] = q[i] + (out[i] - q[i]) * beta;
    }
  };

  const buffers = groom.prepared.buffers;
  const bundle = (1 - params.tightness) * a;
  clusters.forEach((c, k) => {
    const lo = ko[c.keyWisp] * 3;
    let spread = 0;
    for (const w of c.wisps) spread = Math.max(spread, Math.hypot(kp[ko[w] * 3] - kp[lo], kp[ko[w] * 3 + 1] - kp[lo + 1], kp[ko[w] * 3 + 2] - kp[lo + 2]));
    const clumped = spread > bundle ? bundle / spread : 1;
    // Members keep their root offset from the lead, shrunk to the bundle's size by the start.
    const order = [c.keyWisp, ...[...c.wisps].filter((w) => w !== c.keyWisp)];
    for (const w of order) {
      const o = ko[w] * 3;
      const ox = kp[o] - kp[lo], oy = kp[o + 1] - kp[lo + 1], oz = kp[o + 2] - kp[lo + 2];
      const curve = (u: number, out: Float64Array) => {
        leadPath(k, u, out);
        const g = 1 + (clumped - 1) * (start > 0 ? smoothstep(u / start) : 1);
        out[0] += ox * g; out[1] += oy * g; out[2] += oz * g;
      };
      touchWisp(groom, w);
      const out = keys.positionsForWrite(), segment = keySegment(model, w, groom.params.length, groom.params.segments);
      // Steps short against the segment and the braid's period, so the walk never skips a turn.
      walkCurve(out, ko[w], count, segment, curve, Math.min(segment / 8, params.period / 32));
      followTheLeader(out, ko[w], count, segment, buffers);
    }
  });
  setClusters(groom, [...model.clusters, ...clusters]);
  return clusters;
}
