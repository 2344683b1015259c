/**
 * Parting lines drawn on the scalp: polylines (head frame, cm) that hair flows
 * away from. Each pore within a part's reach, beside the line (not beyond its
 * ends), lies on one of its two sides; wisps never mix sides, so no strand is
 * drawn across the line by its key hair.
 */
import type { Vec3 } from './vec3.ts';

export interface Parting {
  /** The line on the scalp, at least two points, head frame cm. */
  points: Vec3[];
  /** How far from the line hair turns away from it, cm. */
  reach: number;
}

/** Limits a document's parts are checked against. */
export const MAX_PARTS = 16;
export const MAX_PART_POINTS = 512;
export const PART_REACH = { min: 0.5, max: 20 } as const;

/**
 * The point of `part` nearest (px, py, pz): out[0..2] the point, out[3..5] the
 * unit tangent there, out[6] the distance, out[7] 1 when the point lies beside
 * the line (its foot is not past either end), else 0.
 */
export function nearestOnParting(part: Parting, px: number, py: number, pz: number, out: Float64Array): Float64Array {
  const pts = part.points, last = pts.length - 2;
  let best = Infinity;
  for (let k = 0; k <= last; k++) {
    const [ax, ay, az] = pts[k], [bx, by, bz] = pts[k + 1];
    const ex = bx - ax, ey = by - ay, ez = bz - az;
    const ee = ex * ex + ey * ey + ez * ez;
    if (ee === 0) continue;
    const raw = ((px - ax) * ex + (py - ay) * ey + (pz - az) * ez) / ee;
    const t = Math.min(1, Math.max(0, raw));
    const cx = ax + t * ex, cy = ay + t * ey, cz = az + t * ez;
    const d2 = (px - cx) ** 2 + (py - cy) ** 2 + (pz - cz) ** 2;
    if (d2 >= best) continue;
    best = d2;
    const el = Math.sqrt(ee);
    out[0] = cx; out[1] = cy; out[2] = cz;
    out[3] = ex / el; out[4] = ey / el; out[5] = ez / el;
    out[7] = (k === 0 && raw < 0) || (k === last && raw > 1) ? 0 : 1;
  }
  out[6] = best === Infinity ? Infinity : Math.sqrt(best);
  if (best === Infinity) out[7] = 0;
  return out;
}

const near = new Float64Array(8);

/**
 * The side of `part` a scalp point (p, unit normal n) lies on: 1 or 2, or 0
 * where the part does not split hair (beyond its reach or its ends). With
 * `away`, the unit direction from the line toward the point, in the scalp's
 * tangent plane, goes into away[0..2], the part's pull (1 at the line,
 * fading to 0 at its reach) into away[3] and the line's unit tangent into away[4..6].
 */
export function partingSide(part: Parting, px: number, py: number, pz: number, nx: number, ny: number, nz: number, away?: Float64Array): number {
  nearestOnParting(part, px, py, pz, near);
  const d = near[6];
  if (away) away[3] = 0;
  if (!(d < part.reach) || near[7] === 0) return 0;
  // The side normal: tangent x scalp normal, in the tangent plane across the line.
  const sx = near[4] * nz - near[5] * ny, sy = near[5] * nx - near[3] * nz, sz = near[3] * ny - near[4] * nx;
  const rx = px - near[0], ry = py - near[1], rz = pz - near[2];
  const side = rx * sx + ry * sy + rz * sz >= 0 ? 1 : 2;
  if (away) {
    const sl = Math.sqrt(sx * sx + sy * sy + sz * sz) || 1, sign = side === 1 ? 1 : -1;
    away[0] = sign * sx / sl; away[1] = sign * sy / sl; away[2] = sign * sz / sl;
    // Full pull over the first half of the reach, then a smooth fade.
    const t = Math.max(0, 2 * d / part.reach - 1);
    away[3] = 1 - t * t * (3 - 2 * t);
    away[4] = near[3]; away[5] = near[4]; away[6] = near[5];
  }
  return side;
}

/** One number for a point's sides of every part (0 where none splits it): pores of one wisp share it. */
export function partingCode(parts: readonly Parting[], px: number, py: number, pz: number, nx: number, ny: number, nz: number): number {
  let code = 0;
  for (let k = parts.length - 1; k >= 0; k--) code = code * 3 + partingSide(parts[k], px, py, pz, nx, ny, nz);
  return code;
}

/** Throws, naming the field, when a list of parts is malformed. */
export function validateParts(parts: unknown): void {
  if (!Array.isArray(parts) || parts.length > MAX_PARTS) throw new Error(`growth directions: parts must be a list of at most ${MAX_PARTS}`);
  parts.forEach((p: Parting, i) => {
    if (!Array.isArray(p?.points) || p.points.length < 2 || p.points.length > MAX_PART_POINTS) throw new Error(`growth directions: parts[${i}].points must hold 2 to ${MAX_PART_POINTS} points`);
    p.points.forEach((q, j) => {
      if (!Array.isArray(q) || q.length !== 3 || !q.every((x) => Number.isFinite(x))) throw new Error(`growth directions: parts[${i}].points[${j}] must be three finite numbers`);
    });
    if (!(p.reach >= PART_REACH.min && p.reach <= PART_REACH.max)) throw new Error(`growth directions: parts[${i}].reach must be between ${PART_REACH.min} and ${PART_REACH.max} cm`);
  });
}
