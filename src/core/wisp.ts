/**
 * The wisp model (Watanabe and Suenaga; the paper §3.3): strands follow their
 * wisp's key hair, offset by their root's distance from the key root, and clump
 * toward it beyond a point.
 *   clump-degree d in [-1, 1]: the share of the root offset removed at the tip
 *     (1: tips on the key hair, 0: parallel to it, -1: twice as far out).
 *   clump-rate r in [0, 1]: where clumping starts, as a fraction of the length.
 */

export interface ClumpParams {
  clumpDegree: number;
  clumpRate: number;
}

/** Factor of the root offset kept at arc-length fraction s in [0, 1]. */
export function clumpFactor(s: number, degree: number, rate: number): number {
  if (s <= rate || rate >= 1) return 1;
  return 1 - degree * ((s - rate) / (1 - rate));
}

/**
 * The clump of a wisp the clump brush changed by `tighten` in [-1, 1]: the
 * degree moved that share of the way toward 1 (or, below 0, toward -1).
 * Untouched wisps get `clump` itself, so grown hair comes out as it did.
 */
export function wispClump(clump: ClumpParams, tighten: number): ClumpParams {
  if (tighten === 0) return clump;
  const d = clump.clumpDegree;
  return { clumpDegree: d + tighten * (tighten > 0 ? 1 - d : 1 + d), clumpRate: clump.clumpRate };
}

/**
 * Writes `count` nodes of a strand into `out` at point `first`, following the
 * key polyline of `count` nodes at point `keyFirst` of `key`. (ox, oy, oz) is the
 * strand root minus the key root, cm. `lengthScale` in (0, 1] shortens the strand
 * by sampling the key's first part (uneven tips). `out` and `key` may be the same
 * array when the ranges do not overlap. Nodes before `from` are left as they are.
 */
export function followKey(
  out: Float32Array, first: number, key: Float32Array, keyFirst: number, count: number,
  ox: number, oy: number, oz: number, lengthScale: number, clump: ClumpParams, from = 0,
): Float32Array {
  const last = count - 1;
  const factors = clumpFactors(count, clump);
  for (let j = from; j < count; j++) {
    const f = j * lengthScale;
    const i0 = Math.min(Math.floor(f), Math.max(last - 1, 0));
    const a = f - i0;
    const k0 = (keyFirst + i0) * 3, k1 = (keyFirst + Math.min(i0 + 1, last)) * 3;
    const c = factors[j];
    const o = (first + j) * 3;
    out[o] = key[k0] + (key[k1] - key[k0]) * a + ox * c;
    out[o + 1] = key[k0 + 1] + (key[k1 + 1] - key[k0 + 1]) * a + oy * c;
    out[o + 2] = key[k0 + 2] + (key[k1 + 2] - key[k0 + 2]) * a + oz * c;
  }
  return out;
}

/** clumpFactor at each of `count` nodes, kept for the last parameters asked (they rarely change). */
let factorCache = { count: -1, degree: NaN, rate: NaN, factors: new Float64Array(0) };
export function clumpFactors(count: number, clump: ClumpParams): Float64Array {
  const c = factorCache;
  if (c.count === count && c.degree === clump.clumpDegree && c.rate === clump.clumpRate) return c.factors;
  const factors = new Float64Array(count), last = count - 1;
  for (let j = 0; j < count; j++) factors[j] = clumpFactor(last > 0 ? j / last : 0, clump.clumpDegree, clump.clumpRate);
  factorCache = { count, degree: clump.clumpDegree, rate: clump.clumpRate, factors };
  return factors;
}

/**
 * The first node of a strand that followKey places from key node `keyNode` or
 * later: nodes before it depend only on earlier key nodes.
 */
export function firstNodeFollowing(keyNode: number, count: number, lengthScale: number): number {
  const last = count - 1;
  for (let j = 0; j < count; j++) {
    if (Math.min(Math.floor(j * lengthScale), Math.max(last - 1, 0)) + 1 >= keyNode) return j;
  }
  return count;
}
