/**
 * Each strand's own share of the hair's melanin and roughness variation
 * (Blender's Random Color and Random Roughness), seeded by the strand's index
 * in the groom. The renderer's strandMaterial (src/render/hair-bsdf-material.ts,
 * whose WGSL twin computes the same) and the USD scene's look
 * (src/io/strand-look.ts) both take it, so an exported strand carries the
 * melanin and roughness it is drawn with.
 */

/** Which of a strand's two variations: its melanin, or both its roughnesses (one factor, as Cycles'). */
export type StrandVaried = 'melanin' | 'roughness';

const bits = new DataView(new ArrayBuffer(4));

/** PCG hash (Jarzynski and Olano 2020), in 32-bit unsigned arithmetic as WGSL's u32. */
function pcgHash(v: number): number {
  const state = (Math.imul(v, 747796405) + 2891336453) >>> 0;
  const word = Math.imul(((state >>> ((state >>> 28) + 4)) ^ state) >>> 0, 277803737) >>> 0;
  return ((word >>> 22) ^ word) >>> 0;
}

/**
 * `value` (0..1) as strand `seed` has it: value × (1 + (2r − 1) × variation),
 * clamped to [0, 1], where r in [0, 1) is the strand's own for `what`. The seed's
 * float32 bits are hashed (the GPU takes it as an f32), once for the melanin and
 * again for the roughness; any index below 2^24 is exact as a float32. `salt`
 * (a u32, xored into those bits) gives another pattern: the groom's colour seed
 * (src/core/hair-colour.ts); the renderers' is 0.
 */
export function strandVaried(value: number, variation: number, seed: number, what: StrandVaried, salt = 0): number {
  bits.setFloat32(0, seed, true);
  const h1 = pcgHash((bits.getUint32(0, true) ^ salt) >>> 0);
  const h = what === 'melanin' ? h1 : pcgHash(h1);
  const r = (h >>> 8) / 16777216;
  return Math.min(1, Math.max(0, value * (1 + 2 * (r - 0.5) * variation)));
}
