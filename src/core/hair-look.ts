/**
 * The fibre's look as physically based renderers take it (Chiang 2016;
 * Blender's Principled Hair BSDF, Chiang model): what the render settings and
 * the USD scene's primvars share.
 */
export interface HairLook {
  /** Eumelanin at the root, 0..1 as Blender's "Melanin"; absent: the hair is `hairBase` to `hairTip`. */
  melanin?: number;
  /** Melanin at the tip (needs `melanin`; absent: the same as the root). */
  tipMelanin?: number;
  /** Share of the melanin that is pheomelanin, 0..1 (Blender's "Melanin Redness"). */
  redness: number;
  /** Longitudinal roughness of the fibre, 0..1 (Blender's "Roughness"). */
  roughness: number;
  /** Azimuthal roughness, 0..1 (Blender's "Radial Roughness"). */
  radialRoughness: number;
  /** Tilt of the cuticle scales, degrees (Blender's "Offset"): moves the highlight toward the root. */
  cuticleTilt: number;
  /** Index of refraction of the fibre. */
  ior: number;
  /** Per-strand randomness of melanin and of roughness, 0..1 (Blender's "Random Color" and "Random Roughness"). */
  melaninVariation: number;
  roughnessVariation: number;
}
