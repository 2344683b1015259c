/**
 * The groom's colour as pigment: melanin and redness (Blender's Principled
 * Hair "Melanin" and "Melanin Redness": the share of the melanin that is
 * pheomelanin) at the root and at the tip, blended along each strand; each
 * strand's melanin varied by a seeded factor; and colour painted on the scalp
 * in dabs, which colour the strands rooted under them. The style document
 * holds the description (`colour`); this computes each strand's pigment and
 * each point's linear RGB from it, the same bits for the same description and
 * strands. Dabs are kept as places on the scalp (head frame, cm), not as
 * strand indices, so a paint survives the hair regrowing.
 *
 * The per-strand factor is the renderers' (strandVaried with the strand's
 * index), salted by the seed: with seed 0, a strand's melanin is the one the
 * physically based renderer draws strand i with at the same variation.
 */
import { colorFromAbsorption, EUMELANIN_ABSORPTION, melaninQuantity, PHEOMELANIN_ABSORPTION, chiangColourFactor } from './melanin.ts';
import { deriveSeed } from './random.ts';
import { strandVaried } from './strand-variation.ts';
import type { Vec3 } from './vec3.ts';

/** A dab of the colour brush: strands rooted within `radius` cm of `centre` take its pigment, by `strength` (0..1) and a smooth falloff. */
export interface ColourDab {
  centre: Vec3;
  radius: number;
  melanin: number;
  redness: number;
  strength: number;
}

export interface HairColour {
  /** Melanin at the root, 0 (white) .. 1 (black). */
  melanin: number;
  /** Pheomelanin's share of it, 0 (ash brown/black) .. 1 (red). */
  redness: number;
  /** At the tip (absent: the root's); the strand blends from root to tip. */
  tipMelanin?: number;
  tipRedness?: number;
  /** Each strand's melanin is scaled by a factor in 1 ± this (0..1), Blender's "Random Color". */
  variation: number;
  /** The variation's pattern (a u32). */
  seed: number;
  /** Dabs in the order painted; a later dab paints over an earlier one. */
  paint?: ColourDab[];
}

/** Medium brown, near the viewer's own root colour, with the renderers' default variation. */
export const DEFAULT_HAIR_COLOUR: Readonly<HairColour> = { melanin: 0.5, redness: 0.3, variation: 0.1, seed: 0 };

/** Blender's default Radial Roughness, at which colours are taken (Chiang's colour of a mass of fibres depends on it). */
export const COLOUR_RADIAL_ROUGHNESS = 0.3;

/** Each strand's pigment, root and tip: melanin and redness, 0..1. */
export interface StrandPigments {
  melanin: Float32Array;
  redness: Float32Array;
  tipMelanin: Float32Array;
  tipRedness: Float32Array;
}

/** Numbers per strand of packPigments: root melanin, root redness, tip melanin, tip redness. */
export const PIGMENT_STRIDE = 4;

/** Each strand's pigment as its four numbers together (PIGMENT_STRIDE a strand), as the renderers take it per strand. */
export function packPigments(p: StrandPigments): Float32Array {
  const n = p.melanin.length, out = new Float32Array(n * PIGMENT_STRIDE);
  for (let s = 0; s < n; s++) out.set([p.melanin[s], p.redness[s], p.tipMelanin[s], p.tipRedness[s]], s * PIGMENT_STRIDE);
  return out;
}

/** Throws unless `p` is the pigment of `strands` strands, each number 0..1 (pigments a renderer is given). */
export function checkStrandPigments(p: StrandPigments, strands: number): void {
  for (const key of ['melanin', 'redness', 'tipMelanin', 'tipRedness'] as const) {
    const a = p[key] as Float32Array | undefined;
    if (!(a instanceof Float32Array) || a.length !== strands) throw new Error(`strand pigments: ${key} has ${a instanceof Float32Array ? a.length : 'no'} values for ${strands} strands`);
    for (let s = 0; s < strands; s++) if (!(a[s] >= 0 && a[s] <= 1)) throw new Error(`strand pigments: ${key} of strand ${s} is ${a[s]}, not 0..1`);
  }
}

/** The linear RGB a mass of fibres of melanin `melanin` and redness `redness` shows (Chiang 2016 eq. 9 on Cycles' absorption). */
export function melaninColour(melanin: number, redness: number, radialRoughness = COLOUR_RADIAL_ROUGHNESS): Vec3 {
  const q = melaninQuantity(melanin);
  return colorFromAbsorption([0, 1, 2].map((k) => q * ((1 - redness) * EUMELANIN_ABSORPTION[k] + redness * PHEOMELANIN_ABSORPTION[k])) as Vec3, radialRoughness);
}

/** The pigment of `n` strands, rooted at the first point of each (offsets into xyz `points`), as painted: before the variation. */
export function paintedPigments(colour: HairColour, points: Float32Array, offsets: Uint32Array): StrandPigments {
  const n = offsets.length - 1;
  const out: StrandPigments = {
    melanin: new Float32Array(n).fill(colour.melanin), redness: new Float32Array(n).fill(colour.redness),
    tipMelanin: new Float32Array(n).fill(colour.tipMelanin ?? colour.melanin), tipRedness: new Float32Array(n).fill(colour.tipRedness ?? colour.redness),
  };
  for (const dab of colour.paint ?? []) paintDab(out, points, offsets, dab);
  return out;
}

/**
 * Paints one dab over `pigments` in place (what paintedPigments does for each): a
 * dab is added without going through the others again. Returns the strands it changed.
 */
export function paintDab(pigments: StrandPigments, points: Float32Array, offsets: Uint32Array, dab: ColourDab): number[] {
  const [cx, cy, cz] = dab.centre, r2 = dab.radius * dab.radius, changed: number[] = [];
  for (let s = 0; s + 1 < offsets.length; s++) {
    if (offsets[s + 1] === offsets[s]) continue;
    const i = offsets[s] * 3, dx = points[i] - cx, dy = points[i + 1] - cy, dz = points[i + 2] - cz;
    const d2 = dx * dx + dy * dy + dz * dz;
    if (d2 >= r2) continue;
    // Smooth to the rim, full at the centre: (1 - (d/r)^2)^2.
    const f = 1 - d2 / r2, w = dab.strength * f * f;
    pigments.melanin[s] += (dab.melanin - pigments.melanin[s]) * w;
    pigments.redness[s] += (dab.redness - pigments.redness[s]) * w;
    pigments.tipMelanin[s] += (dab.melanin - pigments.tipMelanin[s]) * w;
    pigments.tipRedness[s] += (dab.redness - pigments.tipRedness[s]) * w;
    changed.push(s);
  }
  return changed;
}

/** The colour seed as strandVaried's salt: 0 stays 0 (the renderers' own pattern). */
const saltOf = (seed: number) => (seed === 0 ? 0 : deriveSeed(seed, 0x636f6c));

/** `pigments` with each strand's melanin, root and tip, scaled by its own factor (a copy). */
export function variedPigments(pigments: StrandPigments, variation: number, seed: number): StrandPigments {
  const out: StrandPigments = { melanin: pigments.melanin.slice(), redness: pigments.redness.slice(), tipMelanin: pigments.tipMelanin.slice(), tipRedness: pigments.tipRedness.slice() };
  if (variation === 0) return out;
  const salt = saltOf(seed);
  for (let s = 0; s < out.melanin.length; s++) {
    out.melanin[s] = strandVaried(out.melanin[s], variation, s, 'melanin', salt);
    out.tipMelanin[s] = strandVaried(out.tipMelanin[s], variation, s, 'melanin', salt);
  }
  return out;
}

/** Each strand's pigment, painted and varied. */
export function strandPigments(colour: HairColour, points: Float32Array, offsets: Uint32Array): StrandPigments {
  return variedPigments(paintedPigments(colour, points, offsets), colour.variation, colour.seed);
}

/**
 * Each point's linear RGB (three numbers a point): the strand's melanin and
 * redness blended from root (its first point) to tip (its last) by the
 * point's index, then taken to a colour as melaninColour does.
 */
export function pointColours(pigments: StrandPigments, offsets: Uint32Array, radialRoughness = COLOUR_RADIAL_ROUGHNESS): Float32Array {
  const out = new Float32Array(offsets[offsets.length - 1] * 3);
  for (let s = 0; s + 1 < offsets.length; s++) strandPointColours(pigments, offsets, s, out, radialRoughness);
  return out;
}

/** pointColours for strand `s` alone, written into `out` (three numbers a point of all the strands). */
export function strandPointColours(pigments: StrandPigments, offsets: Uint32Array, s: number, out: Float32Array, radialRoughness = COLOUR_RADIAL_ROUGHNESS): void {
  const f = chiangColourFactor(radialRoughness);
  const [e0, e1, e2] = EUMELANIN_ABSORPTION, [p0, p1, p2] = PHEOMELANIN_ABSORPTION;
  const first = offsets[s], n = offsets[s + 1] - first;
  const m0 = pigments.melanin[s], dm = pigments.tipMelanin[s] - m0, r0 = pigments.redness[s], dr = pigments.tipRedness[s] - r0;
  // A strand of one pigment root to tip (no gradient) is one colour: taken once.
  const points = dm === 0 && dr === 0 ? Math.min(n, 1) : n;
  for (let k = 0; k < points; k++) {
    const t = n > 1 ? k / (n - 1) : 0, q = melaninQuantity(m0 + dm * t), r = r0 + dr * t, at = (first + k) * 3;
    out[at] = Math.exp(-Math.sqrt(q * ((1 - r) * e0 + r * p0)) * f);
    out[at + 1] = Math.exp(-Math.sqrt(q * ((1 - r) * e1 + r * p1)) * f);
    out[at + 2] = Math.exp(-Math.sqrt(q * ((1 - r) * e2 + r * p2)) * f);
  }
  for (let k = points; k < n; k++) out.copyWithin((first + k) * 3, first * 3, first * 3 + 3);
}

/** Each point's linear RGB of `colour` on these strands. */
export function strandColours(colour: HairColour, points: Float32Array, offsets: Uint32Array): Float32Array {
  return pointColours(strandPigments(colour, points, offsets), offsets);
}
