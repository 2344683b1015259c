/**
 * A polyline by arc length with a frame (e1, e2) that turns as little as possible
 * along it (projected from node to node), continued straight past its end. e1
 * starts as `toward` made perpendicular to the polyline; e2 = tangent x e1.
 * Used to wind hair about a path (curls, braids). Head frame, cm.
 */
export class FramedPolyline {
  private readonly pts: Float64Array;
  private readonly e1: Float64Array;
  private readonly e2: Float64Array;
  private readonly arc: Float64Array;
  private readonly n: number;
  /** The segment the last lookup found. */
  private last = 0;

  constructor(src: Float32Array, first: number, count: number, toward: readonly number[]) {
    const n = this.n = count;
    this.pts = Float64Array.from(src.subarray(first * 3, (first + count) * 3));
    this.arc = new Float64Array(n);
    this.e1 = new Float64Array(n * 3);
    this.e2 = new Float64Array(n * 3);
    const p = this.pts;
    for (let i = 1; i < n; i++) this.arc[i] = this.arc[i - 1] + Math.hypot(p[i * 3] - p[i * 3 - 3], p[i * 3 + 1] - p[i * 3 - 2], p[i * 3 + 2] - p[i * 3 - 1]);
    let ux = toward[0], uy = toward[1], uz = toward[2];
    for (let i = 0; i < n; i++) {
      // Vertex tangent: the mean of the neighbouring segments.
      const a = Math.max(0, i - 1), b = Math.min(n - 1, i + 1);
      let tx = p[b * 3] - p[a * 3], ty = p[b * 3 + 1] - p[a * 3 + 1], tz = p[b * 3 + 2] - p[a * 3 + 2];
      const tl = Math.hypot(tx, ty, tz) || 1;
      tx /= tl; ty /= tl; tz /= tl;
      let d = ux * tx + uy * ty + uz * tz;
      let x = ux - d * tx, y = uy - d * ty, z = uz - d * tz;
      if (Math.hypot(x, y, z) < 1e-6) {
        // The direction lies along the hair: any perpendicular will do.
        [ux, uy, uz] = Math.abs(tx) < 0.9 ? [1, 0, 0] : [0, 1, 0];
        d = ux * tx + uy * ty + uz * tz;
        x = ux - d * tx; y = uy - d * ty; z = uz - d * tz;
      }
      const l = Math.hypot(x, y, z);
      x /= l; y /= l; z /= l;
      this.e1.set([x, y, z], i * 3);
      this.e2.set([ty * z - tz * y, tz * x - tx * z, tx * y - ty * x], i * 3);
      ux = x; uy = y; uz = z;
    }
  }

  /** Point, e1 and e2 at arc length u (beyond the end: straight on). */
  at(u: number, p: Float64Array, e1: Float64Array, e2: Float64Array): void {
    const n = this.n, arc = this.arc;
    if (n < 2) { for (let k = 0; k < 3; k++) { p[k] = this.pts[k]; e1[k] = this.e1[k]; e2[k] = this.e2[k]; } return; }
    // The segment holding u: the first i with arc[i + 1] >= u (or the last), searched from the one found last,
    // as callers walk along the curve.
    let i = Math.min(this.last, n - 2);
    while (i > 0 && arc[i] >= u) i--;
    while (i < n - 2 && arc[i + 1] < u) i++;
    this.last = i;
    const len = arc[i + 1] - arc[i] || 1;
    const t = (u - arc[i]) / len;
    const tc = Math.min(1, t);
    for (let k = 0; k < 3; k++) {
      p[k] = this.pts[i * 3 + k] + (this.pts[i * 3 + 3 + k] - this.pts[i * 3 + k]) * t;
      e1[k] = this.e1[i * 3 + k] + (this.e1[i * 3 + 3 + k] - this.e1[i * 3 + k]) * tc;
      e2[k] = this.e2[i * 3 + k] + (this.e2[i * 3 + 3 + k] - this.e2[i * 3 + k]) * tc;
    }
    // Blended frames are shorter than unit where the path turns: a curl keeps its radius.
    const l1 = Math.hypot(e1[0], e1[1], e1[2]) || 1, l2 = Math.hypot(e2[0], e2[1], e2[2]) || 1;
    for (let k = 0; k < 3; k++) { e1[k] /= l1; e2[k] /= l2; }
  }
}
