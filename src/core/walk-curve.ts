/**
 * Lays a strand along a curve with its own segment lengths: node 0 on the curve
 * at u = 0, and each next node the first point further along the curve at exactly
 * `segment` cm (straight-line) from the node before. Nodes lie on the curve and
 * lengths are exact, which is what a curler or a braid needs: the hair is wound,
 * not stretched. Head frame, cm.
 */

/** Writes the point of the curve at parameter u >= 0 into out[0..2]. */
export type Curve = (u: number, out: Float64Array) => void;

const here = new Float64Array(3);

/**
 * Writes `count` nodes at point `first` of `out`. `du` is a parameter step short
 * enough that the curve never turns back within it (a fraction of the segment).
 */
export function walkCurve(out: Float32Array, first: number, count: number, segment: number, curve: Curve, du: number): Float32Array {
  curve(0, here);
  let o = first * 3;
  out[o] = here[0]; out[o + 1] = here[1]; out[o + 2] = here[2];
  let u = 0;
  for (let j = 1; j < count; j++) {
    const px = out[o], py = out[o + 1], pz = out[o + 2];
    // March until the curve leaves the sphere around the parent, then bisect the step.
    let lo = u, hi = u + du;
    for (let guard = 0; distance(curve, hi, px, py, pz) < segment; guard++) {
      if (guard > 1e5) throw new Error('walkCurve: the curve does not leave the sphere around a node');
      lo = hi; hi += du;
    }
    for (let k = 0; k < 40; k++) {
      const mid = (lo + hi) / 2;
      if (distance(curve, mid, px, py, pz) < segment) lo = mid; else hi = mid;
    }
    curve(hi, here);
    // Put the node exactly at the segment length along its direction from the parent.
    const ex = here[0] - px, ey = here[1] - py, ez = here[2] - pz;
    const s = segment / Math.hypot(ex, ey, ez);
    o += 3;
    out[o] = px + ex * s; out[o + 1] = py + ey * s; out[o + 2] = pz + ez * s;
    u = hi;
  }
  return out;
}

function distance(curve: Curve, u: number, px: number, py: number, pz: number): number {
  curve(u, here);
  return Math.hypot(here[0] - px, here[1] - py, here[2] - pz);
}

/**
 * walkCurve along a polyline (`n` points of `pts`, continued straight past its
 * end), solved exactly: each node is where the polyline first leaves the sphere
 * of radius `segment` about the node before, found segment by segment as the
 * larger root of a quadratic, in time linear in the nodes and points.
 */
export function walkPolyline(out: Float32Array, first: number, count: number, segment: number, pts: Float64Array, n: number): Float32Array {
  // Past the end: on along the last segment that has a length (down for a single point).
  let rx = 0, ry = -1, rz = 0;
  for (let k = n - 2; k >= 0; k--) {
    const ex = pts[k * 3 + 3] - pts[k * 3], ey = pts[k * 3 + 4] - pts[k * 3 + 1], ez = pts[k * 3 + 5] - pts[k * 3 + 2];
    const l = Math.sqrt(ex * ex + ey * ey + ez * ez);
    if (l > 0) { rx = ex / l; ry = ey / l; rz = ez / l; break; }
  }
  let o = first * 3;
  let px = pts[0], py = pts[1], pz = pts[2];
  out[o] = px; out[o + 1] = py; out[o + 2] = pz;
  // The walk is at parameter t of segment i (from point i to i + 1; i = n - 1: the ray on from the last point).
  let i = 0, t = 0;
  for (let j = 1; j < count; j++) {
    for (;;) {
      const a = i * 3, ray = i >= n - 1;
      const ax = pts[a], ay = pts[a + 1], az = pts[a + 2];
      const dx = ray ? rx : pts[a + 3] - ax, dy = ray ? ry : pts[a + 4] - ay, dz = ray ? rz : pts[a + 5] - az;
      const dd = dx * dx + dy * dy + dz * dz;
      if (dd > 0) {
        // |A + t D - P| = segment; the walk starts inside the sphere, so it leaves at the larger root.
        const fx = ax - px, fy = ay - py, fz = az - pz;
        const b = fx * dx + fy * dy + fz * dz, c = fx * fx + fy * fy + fz * fz - segment * segment;
        const exit = (-b + Math.sqrt(Math.max(0, b * b - dd * c))) / dd;
        if (exit >= t && (ray || exit <= 1)) {
          t = exit;
          px = ax + dx * t; py = ay + dy * t; pz = az + dz * t;
          break;
        }
      }
      i++; t = 0;
    }
    o += 3;
    out[o] = px; out[o + 1] = py; out[o + 2] = pz;
  }
  return out;
}
