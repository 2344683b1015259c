/**
 * Strands are derived data: each is regrown from its wisp's key hair (followKey,
 * with the wisp's clump), pulled to its own segment length (follow-the-leader,
 * with collision; scaled by the wisp's lengthScale), and cut to the length the
 * scissors left it. A tool changes key hairs and cut lengths
 * only, then regrows the strands of the wisps it touched; undo restores key hairs
 * and cut lengths and regrows the same way, so the strands come back bit for bit.
 */
import type { HairModel } from './hair-model.ts';
import type { ClumpParams } from './wisp.ts';
import { clumpFactors, firstNodeFollowing, wispClump } from './wisp.ts';
import { settleNode, settleOutside } from './follow-the-leader.ts';
import type { ContourBuffers } from './contour-buffers.ts';
import { pushOutOfCell, SKIN_MARGIN } from './contour-buffers.ts';
import { shareableFloat32 } from './strands.ts';

export interface RegrowthParams extends ClumpParams {
  /** Key hair length, cm (the uncut length of the longest strands). */
  length: number;
  segments: number;
}

/** Points of a strand of `length` cm in `segments` equal segments with only `kept` cm left. */
export function keptPointCount(length: number, kept: number, segments: number): number {
  if (kept >= length) return segments + 1;
  const segment = length / segments;
  const full = Math.min(Math.floor(kept / segment), segments - 1);
  return kept - full * segment > segment * 1e-6 ? full + 2 : full + 1;
}

/**
 * Builds the strand layout that the cut lengths call for, after the cut lengths
 * of `candidates` changed. Strands whose point count is unchanged keep their
 * points; the others are returned to be regrown. Points move within the array
 * that holds them while it is large enough, so cutting and undoing cuts cost no new array.
 */
export function relayoutStrands(model: HairModel, segments: number, candidates: readonly number[]): Uint32Array {
  const old = model.strands, oldOff = old.offsets(), oldPts = old.positions();
  const n = old.strandCount;
  const counts = new Map<number, number>();
  let shrinkOnly = true, growOnly = true;
  for (const i of candidates) {
    const count = keptPointCount(model.length[i], model.cut[i], segments);
    if (count === oldOff[i + 1] - oldOff[i]) continue;
    counts.set(i, count);
    if (count > oldOff[i + 1] - oldOff[i]) shrinkOnly = false; else growOnly = false;
  }
  if (counts.size === 0) return new Uint32Array(0);
  const changed = Uint32Array.from(counts.keys()).sort();
  const off = new Uint32Array(n + 1);
  for (let i = 0; i < n; i++) off[i + 1] = off[i] + (counts.get(i) ?? oldOff[i + 1] - oldOff[i]);
  const total = off[n] * 3;
  // Cuts leave the array at its first size, so undoing them can move points back up in place.
  const backing = new Float32Array(oldPts.buffer, oldPts.byteOffset, (oldPts.buffer.byteLength - oldPts.byteOffset) / 4);
  const pts = shrinkOnly || growOnly && backing.length >= total ? backing : shareableFloat32(total);
  const runs: [number, number][] = [];
  let run = 0;
  for (const i of [...changed, n]) { if (i > run) runs.push([run, i]); run = i + 1; }
  if (pts !== backing) {
    for (const [a, b] of runs) pts.set(oldPts.subarray(oldOff[a] * 3, oldOff[b] * 3), off[a] * 3);
  } else if (shrinkOnly) {
    // Runs move down, in order: none is overwritten before it has moved.
    for (const [a, b] of runs) pts.copyWithin(off[a] * 3, oldOff[a] * 3, oldOff[b] * 3);
  } else {
    // Runs move up, last first.
    for (let k = runs.length - 1; k >= 0; k--) pts.copyWithin(off[runs[k][0]] * 3, oldOff[runs[k][0]] * 3, oldOff[runs[k][1]] * 3);
  }
  model.strands.replace(pts.length === total ? pts : pts.subarray(0, total), off);
  return changed;
}

/** What regrowth reads and writes of a model. */
export type RegrowthModel = Pick<HairModel, 'keys' | 'strands' | 'length' | 'cut' | 'pore' | 'wispOffsets' | 'lengthScale' | 'clump'> & { growth: Pick<HairModel['growth'], 'positions'> };

/** Regrows the wisps as regrowWisps does, elsewhere (over threads: core/regrowth-pool.ts); false where it cannot, and nothing changed. */
export type WispRegrower = (model: RegrowthModel, wisps: ArrayLike<number>, params: RegrowthParams, buffers: ContourBuffers, grown?: Float32Array) => boolean;
let regrower: WispRegrower | null = null;

/** Every regrowWisps goes to `r` first (null: all on this thread). */
export function setWispRegrower(r: WispRegrower | null): void { regrower = r; }

/**
 * Regrows every strand of the given wisps from its key hair; the layout must
 * match the cut lengths. With `grown` (the key hairs as they were when the
 * strands were last regrown), only what follows the first changed key node is
 * recomputed: earlier strand nodes would come out the same, bit for bit, since
 * each node depends only on the nodes before it. `grown` is then brought up to
 * date. A wisp whose `grown` root is NaN is regrown whole. Wisps (each listed
 * once) are independent of each other, so the installed WispRegrower may share
 * them out over threads.
 */
export function regrowWisps(model: RegrowthModel, wisps: ArrayLike<number>, params: RegrowthParams, buffers: ContourBuffers, grown?: Float32Array): void {
  if (!regrower || !regrower(model, wisps, params, buffers, grown)) regrowWispsHere(model, wisps, params, buffers, grown);
}

/** regrowWisps on this thread. */
export function regrowWispsHere(model: RegrowthModel, wisps: ArrayLike<number>, params: RegrowthParams, buffers: ContourBuffers, grown?: Float32Array): void {
  const nodes = params.segments + 1;
  const kp = model.keys.positions(), ko = model.keys.offsets();
  const gp = model.growth.positions;
  const sp = model.strands.positionsForWrite(), so = model.strands.offsets();
  const { length, cut, pore, wispOffsets } = model;
  for (let k = 0; k < wisps.length; k++) {
    const w = wisps[k];
    const c = pore[wispOffsets[w]] * 3;
    let changed = 0;
    if (grown) {
      const a = ko[w] * 3, n = nodes * 3;
      while (changed < n && grown[a + changed] === kp[a + changed]) changed++;
      changed = Math.floor(changed / 3);
      if (changed === nodes) continue;
      grown.set(kp.subarray(a, a + n), a);
    }
    const sized = model.lengthScale[w], size = wispOffsets[w + 1] - wispOffsets[w];
    if (plan.from.length < size) plan = newPlan(size);
    const { first, from: fromOf, end, scale: scaleOf, offset, segment: segmentOf, tip } = plan;
    let m = 0;
    for (let i = wispOffsets[w]; i < wispOffsets[w + 1]; i++) {
      const r = pore[i] * 3, scale = length[i] / params.length;
      const isCut = cut[i] < length[i];
      // The layout and where the cut falls come from the lengths as grown; the length brush scales the segments.
      const grownSegment = length[i] / params.segments;
      const full = isCut ? Math.min(Math.floor(cut[i] / grownSegment), params.segments - 1) : params.segments;
      // Nodes before `from` stay; the tip of a cut strand comes from nodes full and full + 1.
      const from = changed > 0 ? firstNodeFollowing(changed, nodes, scale) : 0;
      if (from > full + (isCut ? 1 : 0)) continue;
      // A cut strand is regrown in place up to its last point (node full + 1 goes where its tip will be): later nodes would be cut off.
      const hasTip = isCut && so[i + 1] - so[i] === full + 2;
      first[m] = so[i]; fromOf[m] = from; end[m] = hasTip ? full + 2 : full + 1;
      scaleOf[m] = scale; segmentOf[m] = grownSegment * sized;
      offset[m * 3] = gp[r] - gp[c]; offset[m * 3 + 1] = gp[r + 1] - gp[c + 1]; offset[m * 3 + 2] = gp[r + 2] - gp[c + 2];
      tip[m] = hasTip ? (cut[i] - full * grownSegment) / grownSegment : NaN;
      m++;
    }
    regrowPlanned(sp, m, kp, ko[w], nodes, wispClump(params, model.clump[w]), buffers);
  }
}

/** The strands of the wisp being regrown: where each starts in the strands, its nodes [from, end), its root offset, scale, segment and cut tip. */
interface Plan { first: Int32Array; from: Int32Array; end: Int32Array; scale: Float64Array; offset: Float64Array; segment: Float64Array; tip: Float64Array }
const newPlan = (n: number): Plan => ({
  first: new Int32Array(n), from: new Int32Array(n), end: new Int32Array(n),
  scale: new Float64Array(n), offset: new Float64Array(n * 3), segment: new Float64Array(n), tip: new Float64Array(n),
});
let plan = newPlan(64);

/**
 * followKey then followTheLeader (with collision) on each of the `count`
 * strands of `plan`, in one pass over each strand's nodes, writing the same
 * bits as those two would (a test holds it to that), then the cut tips.
 * (Node by node across the strands was slower: it touches more of the contour buffers at once.)
 */
function regrowPlanned(
  sp: Float32Array, count: number, key: Float32Array, keyFirst: number, nodes: number, clump: ClumpParams, buffers: ContourBuffers,
): void {
  const { first, from: fromOf, end, scale: scaleOf, offset, segment: segmentOf, tip } = plan;
  const factors = clumpFactors(nodes, clump), last = nodes - 1, lastSpan = Math.max(last - 1, 0);
  // pushOut's first test (the node's cell is occupied), hoisted: most nodes are far from the body and stop there.
  const occupied = buffers.occupied, inv = buffers.inverseCell;
  const mx = buffers.min[0], my = buffers.min[1], mz = buffers.min[2];
  const nx = buffers.dims[0], ny = buffers.dims[1], nz = buffers.dims[2];
  for (let s = 0; s < count; s++) {
    // The strand's constants in registers: stores to the strands might otherwise make them be read again.
    const scale = scaleOf[s], segment = segmentOf[s], base = first[s];
    const ox = offset[s * 3], oy = offset[s * 3 + 1], oz = offset[s * 3 + 2];
    for (let j = fromOf[s], e = end[s]; j < e; j++) {
      const c = factors[j];
      // followKey's node j.
      const f = j * scale;
      const i0 = Math.min(Math.floor(f), lastSpan);
      const a = f - i0;
      const k0 = (keyFirst + i0) * 3, k1 = (keyFirst + Math.min(i0 + 1, last)) * 3;
      const index = base + j, o = index * 3;
      let x = Math.fround(key[k0] + (key[k1] - key[k0]) * a + ox * c);
      let y = Math.fround(key[k0 + 1] + (key[k1 + 1] - key[k0 + 1]) * a + oy * c);
      let z = Math.fround(key[k0 + 2] + (key[k1 + 2] - key[k0 + 2]) * a + oz * c);
      if (j === 0) { sp[o] = x; sp[o + 1] = y; sp[o + 2] = z; continue; }
      // followTheLeader's node j: onto the sphere about its parent, then out of the body.
      const px = sp[o - 3], py = sp[o - 2], pz = sp[o - 1];
      const ex = x - px, ey = y - py, ez = z - pz;
      const len = Math.sqrt(ex * ex + ey * ey + ez * ez);
      if (len > 1e-9) {
        const t = segment / len;
        x = Math.fround(px + ex * t); y = Math.fround(py + ey * t); z = Math.fround(pz + ez * t);
        sp[o] = x; sp[o + 1] = y; sp[o + 2] = z;
      } else {
        sp[o] = x; sp[o + 1] = y; sp[o + 2] = z;
        settleAt(sp, index, j, segment, null);
        x = sp[o]; y = sp[o + 1]; z = sp[o + 2];
      }
      const ix = ((x - mx) * inv + 0.5) | 0, iy = ((y - my) * inv + 0.5) | 0, iz = ((z - mz) * inv + 0.5) | 0;
      if (ix >= 0 && iy >= 0 && iz >= 0 && ix < nx && iy < ny && iz < nz) {
        const bit = ix + nx * (iy + ny * iz);
        if ((occupied[bit >>> 5] & (1 << (bit & 31))) !== 0 && pushOutOfCell(buffers, sp, index, SKIN_MARGIN, ix, iy, iz)) {
          settleAt(sp, index, j, segment, buffers);
        }
      }
    }
  }
  // Cut: the full segments, then a last node exactly at the kept length.
  for (let s = 0; s < count; s++) {
    const t = tip[s];
    if (t !== t) continue;
    const e = (first[s] + end[s] - 1) * 3, a = e - 3;
    sp[e] = sp[a] + (sp[e] - sp[a]) * t;
    sp[e + 1] = sp[a + 1] + (sp[e + 1] - sp[a + 1]) * t;
    sp[e + 2] = sp[a + 2] + (sp[e + 2] - sp[a + 2]) * t;
  }
}

/**
 * followTheLeader's settling of node j (point `index`), out of the body in `buffers`
 * (null: onto its sphere only), with its fallback direction: the parent segment, or down at the root.
 */
function settleAt(p: Float32Array, index: number, j: number, segment: number, buffers: ContourBuffers | null): void {
  const o = index * 3, root = j <= 1;
  const fx = root ? 0 : p[o - 3] - p[o - 6], fy = root ? -1 : p[o - 2] - p[o - 5], fz = root ? 0 : p[o - 1] - p[o - 4];
  if (buffers) settleOutside(p, index, segment, buffers, fx, fy, fz);
  else settleNode(p, index, segment, undefined, fx, fy, fz);
}
