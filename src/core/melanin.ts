/**
 * Hair pigment as absorption (Chiang et al. 2016, with the constants of
 * Blender Cycles' Principled Hair BSDF): Blender's perceptual "Melanin" and
 * "Melanin Redness" as eumelanin and pheomelanin concentrations, their
 * absorption, and the colour a mass of fibres of an absorption shows (and
 * back). The renderers (src/render/hair-bsdf-material.ts) shade with these;
 * the groom's colour (hair-colour.ts) turns its melanin into RGB with them.
 *
 * Absorption `sigma_a` is per unit fibre radius (the path through a fibre
 * through its axis is 2), as in pbrt-v3 and Cycles. Colours are linear RGB.
 */
import type { Vec3 } from './vec3.ts';

/** Cycles' absorption of eumelanin and pheomelanin per unit concentration (bsdf_principled_hair_sigma_from_concentration). */
export const EUMELANIN_ABSORPTION: Vec3 = [0.506, 0.841, 1.653];
export const PHEOMELANIN_ABSORPTION: Vec3 = [0.343, 0.733, 1.924];

/** sigma_a of eumelanin and pheomelanin concentrations (Cycles' units, 0..infinity), per unit fibre radius. */
export function absorptionFromMelanin(eumelanin: number, pheomelanin: number): Vec3 {
  return [0, 1, 2].map((k) => eumelanin * EUMELANIN_ABSORPTION[k] + pheomelanin * PHEOMELANIN_ABSORPTION[k]) as Vec3;
}

/** Blender's "Melanin" (0..1, perceptually even) as a melanin quantity 0..9.2, which "Melanin Redness" splits into eu- and pheomelanin. */
export function melaninQuantity(melanin: number): number {
  return -Math.log(Math.max(1 - melanin, 1e-4));
}

/** The eumelanin and pheomelanin concentrations of Blender's Melanin and Melanin Redness (0..1 each). */
export function melaninConcentrations(melanin: number, redness: number): { eumelanin: number; pheomelanin: number } {
  const q = melaninQuantity(melanin);
  return { eumelanin: q * (1 - redness), pheomelanin: q * redness };
}

/** Chiang 2016 eq. 9: how the radial roughness b sets the colour of a mass of fibres of a given absorption. */
export function chiangColourFactor(radialRoughness: number): number {
  const b = radialRoughness;
  return 5.969 + b * (-0.215 + b * (2.532 + b * (-10.73 + b * (5.574 + b * 0.245))));
}

/** sigma_a that makes a mass of fibres look `rgb` (linear, 0..1; Chiang's inversion, as Cycles' "Direct Coloring"). */
export function absorptionFromColor(rgb: Vec3, radialRoughness: number): Vec3 {
  const f = chiangColourFactor(radialRoughness);
  return rgb.map((c) => (Math.log(Math.min(1, Math.max(c, 1e-4))) / f) ** 2) as Vec3;
}

/** The colour of a mass of fibres of absorption `sigma` (the inverse of absorptionFromColor). */
export function colorFromAbsorption(sigma: Vec3, radialRoughness: number): Vec3 {
  const f = chiangColourFactor(radialRoughness);
  return sigma.map((s) => Math.exp(-Math.sqrt(s) * f)) as Vec3;
}
