/**
 * Follow-the-leader length constraint (as in Blender's curves sculpt brushes):
 * each node is pulled to its rest distance from its parent, root first, so a
 * tool may move nodes freely and the strand keeps every segment length. Points
 * are flat xyz arrays in the head frame, cm.
 */
import { length3 } from './vec3.ts';
import type { ContourBuffers } from './contour-buffers.ts';
import { pushOut, pushOutOfCell, SKIN_MARGIN } from './contour-buffers.ts';

/** May move node `index` of `out` (collision) and says whether it did. */
export type NodeConstraint = (out: Float32Array, index: number) => boolean;

/**
 * Moves node `index` onto the sphere of radius `segment` around node `index - 1`,
 * toward where it is now, then lets `constraint` push it (collision) and pulls it
 * back to the sphere, a few rounds, so the segment length stays exact.
 * (fx, fy, fz): direction used when the node sits on its parent.
 */
export function settleNode(
  out: Float32Array, index: number, segment: number, constraint: NodeConstraint | undefined,
  fx: number, fy: number, fz: number,
): void {
  const o = index * 3, q = o - 3;
  const px = out[q], py = out[q + 1], pz = out[q + 2];
  project(out, o, px, py, pz, segment, fx, fy, fz);
  for (let round = 0; constraint && round < 8 && constraint(out, index); round++) {
    project(out, o, px, py, pz, segment, fx, fy, fz);
  }
}

/** settleNode with collisionWith(buffers) as the constraint, pushOut called directly (nodes that hit the body are many near the scalp). */
export function settleOutside(
  out: Float32Array, index: number, segment: number, buffers: ContourBuffers, fx: number, fy: number, fz: number,
): void {
  const o = index * 3, q = o - 3;
  const px = out[q], py = out[q + 1], pz = out[q + 2];
  project(out, o, px, py, pz, segment, fx, fy, fz);
  for (let round = 0; round < 8 && pushOut(buffers, out, index, SKIN_MARGIN); round++) project(out, o, px, py, pz, segment, fx, fy, fz);
}

function project(out: Float32Array, o: number, px: number, py: number, pz: number, segment: number, fx: number, fy: number, fz: number): void {
  let ex = out[o] - px, ey = out[o + 1] - py, ez = out[o + 2] - pz;
  let len = length3(ex, ey, ez);
  if (len < 1e-9) { ex = fx; ey = fy; ez = fz; len = length3(ex, ey, ez) || 1; }
  const s = segment / len;
  out[o] = px + ex * s; out[o + 1] = py + ey * s; out[o + 2] = pz + ez * s;
}

/** Pushes a node out of the body held by `buffers`, to SKIN_MARGIN beyond the skin. */
export function collisionWith(buffers: ContourBuffers): NodeConstraint {
  let c = constraints.get(buffers);
  if (!c) { c = (out, i) => pushOut(buffers, out, i, SKIN_MARGIN); constraints.set(buffers, c); }
  return c;
}
const constraints = new WeakMap<ContourBuffers, NodeConstraint>();

/**
 * Restores the segment lengths of the `count` nodes at point `first`, all equal
 * to `segment` cm, from node `from` (>= 1) to the tip, keeping nodes out of the
 * body in `buffers` (if given); the nodes before `from` stay as they are.
 */
export function followTheLeader(
  out: Float32Array, first: number, count: number, segment: number, buffers?: ContourBuffers, from = 1,
): Float32Array {
  const start = Math.max(1, from);
  let o = (first + start - 1) * 3;
  let px = out[o], py = out[o + 1], pz = out[o + 2];
  // Direction of the parent segment, used when a node sits on its parent (hangs down at the root).
  let fx = 0, fy = -1, fz = 0;
  if (start > 1) { fx = px - out[o - 3]; fy = py - out[o - 2]; fz = pz - out[o - 1]; }
  // pushOut's first test (the node's cell is occupied), hoisted: most nodes are far from the body and stop there.
  const occupied = buffers ? buffers.occupied : EMPTY, inv = buffers ? buffers.inverseCell : 0;
  const mx = buffers ? buffers.min[0] : 0, my = buffers ? buffers.min[1] : 0, mz = buffers ? buffers.min[2] : 0;
  const nx = buffers ? buffers.dims[0] : 0, ny = buffers ? buffers.dims[1] : 0, nz = buffers ? buffers.dims[2] : 0;
  for (let j = start; j < count; j++) {
    o += 3;
    const ex = out[o] - px, ey = out[o + 1] - py, ez = out[o + 2] - pz;
    const len = Math.sqrt(ex * ex + ey * ey + ez * ez);
    let x: number, y: number, z: number;
    if (len > 1e-9) {
      const s = segment / len;
      x = Math.fround(px + ex * s); y = Math.fround(py + ey * s); z = Math.fround(pz + ez * s);
      out[o] = x; out[o + 1] = y; out[o + 2] = z;
    } else {
      settleNode(out, first + j, segment, undefined, fx, fy, fz);
      x = out[o]; y = out[o + 1]; z = out[o + 2];
    }
    const ix = ((x - mx) * inv + 0.5) | 0, iy = ((y - my) * inv + 0.5) | 0, iz = ((z - mz) * inv + 0.5) | 0;
    if (ix >= 0 && iy >= 0 && iz >= 0 && ix < nx && iy < ny && iz < nz) {
      const bit = ix + nx * (iy + ny * iz);
      if ((occupied[bit >>> 5] & (1 << (bit & 31))) !== 0 && pushOutOfCell(buffers!, out, first + j, SKIN_MARGIN, ix, iy, iz)) {
        settleOutside(out, first + j, segment, buffers!, fx, fy, fz);
        x = out[o]; y = out[o + 1]; z = out[o + 2];
      }
    }
    fx = x - px; fy = y - py; fz = z - pz;
    px = x; py = y; pz = z;
  }
  return out;
}
const EMPTY = new Uint32Array(0);
