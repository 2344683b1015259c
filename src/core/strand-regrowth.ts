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
import { firstNodeFollowing, followKey, wispClump } from './wisp.ts';
import { followTheLeader } from './follow-the-leader.ts';
import type { ContourBuffers } from './contour-buffers.ts';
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

let scratch = new Float32Array(0);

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
  if (scratch.length < nodes * 3) scratch = new Float32Array(nodes * 3);
  const tmp = scratch;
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
    const clump = wispClump(params, model.clump[w]), sized = model.lengthScale[w];
    for (let i = wispOffsets[w]; i < wispOffsets[w + 1]; i++) {
      const r = pore[i] * 3, scale = length[i] / params.length, o = so[i] * 3;
      const isCut = cut[i] < length[i];
      // The layout and where the cut falls come from the lengths as grown; the length brush scales the segments.
      const grownSegment = length[i] / params.segments, segment = grownSegment * sized;
      const full = isCut ? Math.min(Math.floor(cut[i] / grownSegment), params.segments - 1) : params.segments;
      // Nodes before `from` stay; the tip of a cut strand comes from nodes full and full + 1.
      const from = changed > 0 ? firstNodeFollowing(changed, nodes, scale) : 0;
      if (from > full + (isCut ? 1 : 0)) continue;
      const ox = gp[r] - gp[c], oy = gp[r + 1] - gp[c + 1], oz = gp[r + 2] - gp[c + 2];
      if (!isCut) {
        // Whole strands are regrown where they lie.
        followKey(sp, so[i], kp, ko[w], nodes, ox, oy, oz, scale, clump, from);
        followTheLeader(sp, so[i], nodes, segment, buffers, Math.max(1, from));
        continue;
      }
      if (from > 0) tmp.set(sp.subarray(o, o + from * 3));
      followKey(tmp, 0, kp, ko[w], nodes, ox, oy, oz, scale, clump, from);
      followTheLeader(tmp, 0, nodes, segment, buffers, Math.max(1, from));
      // Cut: the full segments, then a last node exactly at the kept length.
      sp.set(tmp.subarray(from * 3, (full + 1) * 3), o + from * 3);
      if (so[i + 1] - so[i] === full + 2) {
        const t = (cut[i] - full * grownSegment) / grownSegment, a = full * 3, e = o + (full + 1) * 3;
        sp[e] = tmp[a] + (tmp[a + 3] - tmp[a]) * t;
        sp[e + 1] = tmp[a + 1] + (tmp[a + 4] - tmp[a + 1]) * t;
        sp[e + 2] = tmp[a + 2] + (tmp[a + 5] - tmp[a + 2]) * t;
      }
    }
  }
}
