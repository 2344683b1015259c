/**
 * The paper's pseudo force field (§4): a tool gives each key-hair node an
 * influence vector, added to its position; then, root to tip, every node is
 * pulled back to its segment length from its parent (follow-the-leader) and out
 * of the body (contour buffers). Nodes before the first one the field reaches
 * stay bit for bit as they were.
 */
import { followTheLeader } from '../core/follow-the-leader.ts';
import { keySegment } from '../core/hair-model.ts';
import type { Groom } from './groom.ts';
import { touchWisp } from './groom.ts';

/**
 * Writes the displacement (head frame, cm) of a node at (x, y, z) into out and
 * returns true, or returns false where the field is zero (outside the reach).
 * w is the wisp, j the node (0 = root).
 */
export type KeyField = (x: number, y: number, z: number, w: number, j: number, out: Float64Array) => boolean;

const v = new Float64Array(3);

/** Applies `field` to the key hairs of `wisps`; returns how many key hairs moved. */
export function applyKeyField(groom: Groom, wisps: ArrayLike<number>, field: KeyField): number {
  const keys = groom.model.keys, ko = keys.offsets();
  const kp = keys.positionsForWrite();
  const buffers = groom.prepared.buffers;
  let moved = 0;
  for (let k = 0; k < wisps.length; k++) {
    const w = wisps[k];
    const first = ko[w], count = ko[w + 1] - first;
    let from = 0;
    for (let j = 1; j < count; j++) {
      const o = (first + j) * 3;
      if (!field(kp[o], kp[o + 1], kp[o + 2], w, j, v)) continue;
      if (from === 0) { touchWisp(groom, w); from = j; }
      kp[o] += v[0]; kp[o + 1] += v[1]; kp[o + 2] += v[2];
    }
    if (from === 0) continue;
    followTheLeader(keys.positionsForWrite(), first, count, keySegment(groom.model, w, groom.params.length, groom.params.segments), buffers, from);
    moved++;
  }
  return moved;
}
