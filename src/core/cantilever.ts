/**
 * Anjyo's cantilever beam (Anjyo, Usami, Kurihara 1992; REFERENCE.md): a strand
 * of k equal segments, clamped at the pore, bent under its own weight. The
 * moment at a node grows with the square of the hanging length beyond it, so
 * bending is strongest near the root; each segment is turned toward gravity
 * and renormalised, which keeps every segment length exact.
 */
import { length3 } from './vec3.ts';
import { settleNode, type NodeConstraint } from './follow-the-leader.ts';

export interface BeamParams {
  /** Strand length, cm. */
  length: number;
  /** Number of equal segments (nodes = segments + 1). */
  segments: number;
  /** Bending stiffness EI per unit weight, cm³·m/s² (larger: straighter). */
  stiffness: number;
  /** Gravity, m/s², acting along -Y. */
  gravity: number;
}

const DOWN = [0, -1, 0] as const;

/** Largest turn of one segment, radians: the model is a small-deflection one. */
const MAX_TURN = 0.6;

/**
 * Writes the segments + 1 nodes of one strand into `out` starting at point
 * `first`: root (rx, ry, rz), unit growth direction (dx, dy, dz), head frame cm.
 * `down`: the unit direction the load pulls in (gravity's, -Y, unless a comb
 * holds the hair another way).
 */
export function bendCantilever(
  out: Float32Array, first: number,
  rx: number, ry: number, rz: number, dx: number, dy: number, dz: number,
  params: BeamParams, constraint?: NodeConstraint, down: readonly [number, number, number] = DOWN,
): Float32Array {
  const k = params.segments;
  const d = params.length / k;
  // Turn per unit deflection: M_i = g L_i^2 / 2 and y_i = (M_i / EI) d^2 / 2 (REFERENCE.md), L_i the hanging length.
  const bend = params.gravity / (2 * params.stiffness) * d * d / 2;
  let tx = dx, ty = dy, tz = dz;
  let px = rx, py = ry, pz = rz;
  let o = first * 3;
  out[o] = px; out[o + 1] = py; out[o + 2] = pz;
  for (let i = 1; i <= k; i++) {
    const hang = (k - i + 1) * d;
    const y = bend * hang * hang;
    // The load without its component along the segment: n |g_perp|, so a
    // segment already hanging straight along it is no longer bent (no overshoot).
    const along = down[0] * tx + down[1] * ty + down[2] * tz;
    let nx = down[0] - along * tx, ny = down[1] - along * ty, nz = down[2] - along * tz;
    let ex = tx * d + y * nx, ey = ty * d + y * ny, ez = tz * d + y * nz;
    // Clamp the turn of this segment to MAX_TURN.
    const perp = y * length3(nx, ny, nz);
    if (perp > d * Math.tan(MAX_TURN)) {
      const s = d * Math.tan(MAX_TURN) / perp;
      nx *= y * s; ny *= y * s; nz *= y * s;
      ex = tx * d + nx; ey = ty * d + ny; ez = tz * d + nz;
    }
    const inv = 1 / length3(ex, ey, ez);
    tx = ex * inv; ty = ey * inv; tz = ez * inv;
    o += 3;
    out[o] = px + d * tx; out[o + 1] = py + d * ty; out[o + 2] = pz + d * tz;
    // Collision moves the node; it is pulled back to distance d from its parent,
    // which keeps the segment length exact and carries the new direction on.
    if (constraint) {
      settleNode(out, first + i, d, constraint, tx, ty, tz);
      ex = out[o] - px; ey = out[o + 1] - py; ez = out[o + 2] - pz;
      tx = ex / d; ty = ey / d; tz = ez / d;
    }
    px = out[o]; py = out[o + 1]; pz = out[o + 2];
  }
  return out;
}
