/**
 * Seeded pseudo-random numbers (mulberry32). Every random choice in Coif
 * comes from one of these so that the same inputs give the same hair, bit for bit.
 */
export type Random = () => number;

/** A generator of uniform numbers in [0, 1) from a 32-bit seed. */
export function createRandom(seed: number): Random {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Derives an independent stream for a named stage, so adding draws to one stage never shifts another. */
export function deriveSeed(seed: number, stage: number): number {
  let h = Math.imul((seed >>> 0) ^ 0x9e3779b9, 0x85ebca6b) ^ Math.imul(stage + 1, 0xc2b2ae35);
  h ^= h >>> 16;
  h = Math.imul(h, 0x7feb352d);
  h ^= h >>> 15;
  return h >>> 0;
}

/**
 * A uniform number in [0, 1) from a seed and three integers, without a stream:
 * the same arguments always give the same number, whatever else is drawn.
 */
export function hashUniform(seed: number, a: number, b: number, c: number): number {
  let h = deriveSeed(seed, a);
  h = Math.imul(h ^ (b >>> 0), 0x85ebca6b) ^ Math.imul((c >>> 0) + 0x632be5ab, 0xc2b2ae35);
  h ^= h >>> 13;
  h = Math.imul(h, 0x27d4eb2f);
  h ^= h >>> 16;
  return (h >>> 0) / 4294967296;
}
