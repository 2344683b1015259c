/**
 * Strands are derived data: each is regrown from its wisp's key hair (followKey),
 * pulled to its own segment length (follow-the-leader, with collision), and cut
 * to the length the scissors left it. A tool changes key hairs and cut lengths
 * only, then regrows the strands of the wisps it touched; undo restores key hairs
 * and cut lengths and regrows the same way, so the strands come back bit for bit.
 */
import type { HairModel } from './hair-model.ts';
import type { ClumpParams } from './wisp.ts';
import { followKey } from './wisp.ts';
import { followTheLeader } from './follow-the-leader.ts';
import type { ContourBuffers } from './contour-buffers.ts';
import { pushOut, SKIN_MARGIN } from './contour-buffers.ts';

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
 * Builds the strand layout that the cut lengths call for. Strands whose point
 * count is unchanged keep their points; the others are returned to be regrown.
 */
export function relayoutStrands(model: HairModel, segments: number): Uint32Array {
  const old = model.strands, oldOff = old.offsets(), oldPts = old.positions();
  const n = old.strandCount;
  const off = new Uint32Array(n + 1);
  const changed: number[] = [];
  for (let i = 0; i < n; i++) {
    const count = keptPointCount(model.length[i], model.cut[i], segments);
    off[i + 1] = off[i] + count;
    if (count !== oldOff[i + 1] - oldOff[i]) changed.push(i);
  }
  if (changed.length === 0) return new Uint32Array(0);
  const pts = new Float32Array(off[n] * 3);
  // Copy runs of unchanged strands in one call each.
  let run = 0;
  for (const i of [...changed, n]) {
    if (i > run) pts.set(oldPts.subarray(oldOff[run] * 3, oldOff[i] * 3), off[run] * 3);
    run = i + 1;
  }
  model.strands.replace(pts, off);
  return Uint32Array.from(changed);
}

let scratch = new Float32Array(0);

/** Regrows every strand of the given wisps from its key hair; the layout must match the cut lengths. */
export function regrowWisps(model: HairModel, wisps: ArrayLike<number>, params: RegrowthParams, buffers: ContourBuffers): void {
  const nodes = params.segments + 1;
  if (scratch.length < nodes * 3) scratch = new Float32Array(nodes * 3);
  const tmp = scratch;
  const collide = (out: Float32Array, i: number) => pushOut(buffers, out, i, SKIN_MARGIN);
  const kp = model.keys.positions(), ko = model.keys.offsets();
  const gp = model.growth.positions;
  const sp = model.strands.positionsForWrite(), so = model.strands.offsets();
  const { length, cut, pore, wispOffsets } = model;
  for (let k = 0; k < wisps.length; k++) {
    const w = wisps[k];
    const c = pore[wispOffsets[w]] * 3;
    for (let i = wispOffsets[w]; i < wispOffsets[w + 1]; i++) {
      const r = pore[i] * 3;
      followKey(tmp, 0, kp, ko[w], nodes, gp[r] - gp[c], gp[r + 1] - gp[c + 1], gp[r + 2] - gp[c + 2], length[i] / params.length, params);
      const segment = length[i] / params.segments;
      followTheLeader(tmp, 0, nodes, segment, collide);
      const count = so[i + 1] - so[i], o = so[i] * 3;
      if (!(cut[i] < length[i])) { sp.set(tmp.subarray(0, nodes * 3), o); continue; }
      // Cut: the full segments, then a last node exactly at the kept length.
      const full = Math.min(Math.floor(cut[i] / segment), params.segments - 1);
      sp.set(tmp.subarray(0, (full + 1) * 3), o);
      if (count === full + 2) {
        const t = (cut[i] - full * segment) / segment, a = full * 3, e = o + (full + 1) * 3;
        sp[e] = tmp[a] + (tmp[a + 3] - tmp[a]) * t;
        sp[e + 1] = tmp[a + 1] + (tmp[a + 4] - tmp[a + 1]) * t;
        sp[e + 2] = tmp[a + 2] + (tmp[a + 5] - tmp[a + 2]) * t;
      }
    }
  }
}
