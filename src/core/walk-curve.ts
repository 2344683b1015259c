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
