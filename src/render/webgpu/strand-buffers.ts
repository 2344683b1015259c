/**
 * The hair as the WebGPU engine draws it: every `stride`-th strand (level of
 * detail), resampled as Cardinal splines, packed into flat buffers:
 * `points` xyz (cm, head frame) and `along` (0 at the root, 1 at the tip) per
 * point, and the strand each point belongs to (a segment joins point i and
 * i + 1 where both are of one strand).
 */
import { subdivideStrands } from '../../core/cardinal-spline.ts';

export interface PackedStrands {
  /** x, y, z, along per point. */
  points: Float32Array;
  /** The index (in the source) of each point's strand. */
  strandOf: Uint32Array;
  /** The first point of each packed strand, and the point count last. */
  firsts: Uint32Array;
  pointCount: number;
  strandCount: number;
}

export function packStrands(points: Float32Array, offsets: Uint32Array, subdivisions: number, stride: number): PackedStrands {
  const sourceStrands = offsets.length - 1;
  let total = 0, strands = 0;
  for (let s = 0; s < sourceStrands; s += stride) {
    const n = offsets[s + 1] - offsets[s];
    total += n < 2 ? n : (n - 1) * subdivisions + 1;
    strands++;
  }
  const xyz = new Float32Array(total * 3);
  const strandOf = new Uint32Array(total);
  const firsts = new Uint32Array(strands + 1);
  let at = 0, k = 0;
  for (let s = 0; s < sourceStrands; s += stride) {
    const next = subdivideStrands(xyz, at, points, offsets, s, s + 1, subdivisions);
    strandOf.fill(s, at, next);
    firsts[k++] = at;
    at = next;
  }
  firsts[k] = total;
  const packed = new Float32Array(total * 4);
  for (let i = 0; i < total;) {
    let j = i;
    while (j + 1 < total && strandOf[j + 1] === strandOf[i]) j++;
    for (let k = i; k <= j; k++) {
      packed.set(xyz.subarray(k * 3, k * 3 + 3), k * 4);
      packed[k * 4 + 3] = j > i ? (k - i) / (j - i) : 0;
    }
    i = j + 1;
  }
  return { points: packed, strandOf, firsts, pointCount: total, strandCount: strands };
}

/**
 * The shading's pigment per source strand (vec4f each, packPigments' four
 * numbers): `packed` itself, or, for hair of the settings' one colour, a single
 * entry whose negative melanin says so.
 */
export function strandPigmentsBuffer(packed: Float32Array | null): Float32Array {
  return packed ?? Float32Array.of(-1, 0, 0, 0);
}

/** The sphere around the bounding box of point sets (xyz every `stride` floats), cm: [cx, cy, cz, r]; r = 30 around the origin when empty. */
export function boundingSphere(sets: { data: Float32Array; stride: number }[]): [number, number, number, number] {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (const { data, stride } of sets) {
    for (let i = 0; i + 2 < data.length; i += stride) {
      for (let k = 0; k < 3; k++) { const v = data[i + k]; if (v < lo[k]) lo[k] = v; if (v > hi[k]) hi[k] = v; }
    }
  }
  if (!(lo[0] <= hi[0])) return [0, 0, 0, 30];
  const c = [0, 1, 2].map((k) => (lo[k] + hi[k]) / 2);
  return [c[0], c[1], c[2], Math.hypot(hi[0] - c[0], hi[1] - c[1], hi[2] - c[2])];
}

/** Bits of a `colorSources` entry that hold the share of the way to the next control point, in 256ths. */
export const COLOR_SOURCE_SHIFT = 8;

/**
 * Where each point of `packStrands(points, offsets, subdivisions, stride)`
 * takes its colour from: the control points (`packStrands(points, offsets, 1,
 * stride)`) are shaded and the subdivided points between them interpolate
 * their colours, as the paper does (colours at segment end points). An entry
 * is control index << COLOR_SOURCE_SHIFT | 256ths of the way to the next one.
 */
export function colorSources(offsets: Uint32Array, subdivisions: number, stride: number): Uint32Array {
  let total = 0, controls = 0;
  for (let s = 0; s + 1 < offsets.length; s += stride) {
    const n = offsets[s + 1] - offsets[s];
    total += n < 2 ? n : (n - 1) * subdivisions + 1;
    controls += n;
  }
  if (controls >= 2 ** (32 - COLOR_SOURCE_SHIFT)) throw new Error(`the hair has ${controls} points to shade, more than the WebGPU engine indexes (${2 ** (32 - COLOR_SOURCE_SHIFT)})`);
  const out = new Uint32Array(total);
  let at = 0, control = 0;
  for (let s = 0; s + 1 < offsets.length; s += stride) {
    const n = offsets[s + 1] - offsets[s];
    for (let j = 0; j + 1 < n; j++) {
      for (let k = 0; k < subdivisions; k++) out[at++] = ((control + j) << COLOR_SOURCE_SHIFT | Math.round((256 * k) / subdivisions)) >>> 0;
    }
    if (n > 0) out[at++] = ((control + n - 1) << COLOR_SOURCE_SHIFT) >>> 0;
    control += n;
  }
  return out;
}
