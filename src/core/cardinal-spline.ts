/**
 * Cardinal splines (the paper §3, REFERENCE "Splines"): a curve through every
 * control point, used to draw strands smoothly. Tension c in [0, 1]; c = 0 is Catmull-Rom.
 */

/**
 * Point at t in [0, 1] on the span p1..p2 with neighbours p0 and p3 (xyz triples
 * read from `src` at the given point indices), written into `out` at `outIndex`.
 */
export function cardinalPoint(
  out: Float32Array, outIndex: number, src: Float32Array,
  i0: number, i1: number, i2: number, i3: number, t: number, tension: number,
): Float32Array {
  const s = (1 - tension) / 2;
  const t2 = t * t, t3 = t2 * t;
  // Basis weights: [t^3 t^2 t 1] M with M from REFERENCE.md.
  const w0 = -s * t3 + 2 * s * t2 - s * t;
  const w1 = (2 - s) * t3 + (s - 3) * t2 + 1;
  const w2 = (s - 2) * t3 + (3 - 2 * s) * t2 + s * t;
  const w3 = s * t3 - s * t2;
  const a = i0 * 3, b = i1 * 3, c = i2 * 3, d = i3 * 3;
  for (let k = 0; k < 3; k++) {
    out[outIndex * 3 + k] = w0 * src[a + k] + w1 * src[b + k] + w2 * src[c + k] + w3 * src[d + k];
  }
  return out;
}

/** Points of a strand of `n` control points once resampled with `subdivisions` points a segment. */
function subdividedLength(n: number, subdivisions: number): number {
  return n < 2 ? n : (n - 1) * subdivisions + 1;
}

/**
 * Resamples polylines (points + strand offsets) into smooth curves with
 * `subdivisions` points per original segment; the ends are clamped by
 * repeating the end points, so every original point is kept exactly.
 */
export function subdivideCardinal(
  points: Float32Array, offsets: Uint32Array, subdivisions: number, tension = 0,
): { points: Float32Array; offsets: Uint32Array } {
  const strandCount = offsets.length - 1;
  const outOffsets = new Uint32Array(strandCount + 1);
  for (let s = 0; s < strandCount; s++) outOffsets[s + 1] = outOffsets[s] + subdividedLength(offsets[s + 1] - offsets[s], subdivisions);
  const out = new Float32Array(outOffsets[strandCount] * 3);
  subdivideStrands(out, 0, points, offsets, 0, strandCount, subdivisions, tension);
  return { points: out, offsets: outOffsets };
}

/**
 * Strands s0 .. s1 - 1 resampled as subdivideCardinal does, written into `out`
 * from point `at` on (one after another); returns the point after the last one
 * written. A changed strand is resampled again in place, without the others.
 */
export function subdivideStrands(
  out: Float32Array, at: number, points: Float32Array, offsets: Uint32Array, s0: number, s1: number, subdivisions: number, tension = 0,
): number {
  let o = at;
  for (let s = s0; s < s1; s++) {
    const first = offsets[s], last = offsets[s + 1] - 1;
    if (last - first < 1) {
      if (last === first) out.set(points.subarray(first * 3, first * 3 + 3), o++ * 3);
      continue;
    }
    for (let i = first; i < last; i++) {
      const i0 = i > first ? i - 1 : first, i3 = i + 2 <= last ? i + 2 : last;
      for (let k = 0; k < subdivisions; k++) cardinalPoint(out, o++, points, i0, i, i + 1, i3, k / subdivisions, tension);
    }
    out.set(points.subarray(last * 3, last * 3 + 3), o++ * 3);
  }
  return o;
}
