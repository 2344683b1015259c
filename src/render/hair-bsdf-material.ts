/**
 * What a hair fibre is made of, for the physically based shading in
 * hair-bsdf.ts: absorption from melanin or from a colour (src/core/melanin.ts,
 * re-exported here), the uniform
 * `HairShading` that a renderer uploads (its WGSL struct, its byte layout and
 * `packHairShading`), and `strandMaterial`, which gives each strand its own
 * seeded melanin and roughness and mixes the colour from root to tip. The
 * structs and strandMaterial have WGSL twins in `HAIR_MATERIAL_WGSL` with the
 * same numbers, so Node tests check the maths the GPU runs; the absorption
 * functions run on the CPU, once per settings.
 *
 * Absorption `sigma_a` is per unit fibre radius (the path through a fibre
 * through its axis is 2), as in pbrt-v3 and Cycles.
 */
import { strandVaried } from '../core/strand-variation.ts';
import { absorptionFromColor, EUMELANIN_ABSORPTION, melaninQuantity, PHEOMELANIN_ABSORPTION } from '../core/melanin.ts';
import type { Rgb, RenderSettings } from './render-settings.ts';
import { PHYSICAL_SPECULAR } from './render-settings.ts';

export * from '../core/melanin.ts';

/** A strand's optical parameters, as `hairShade` takes them. */
export interface HairMaterial {
  /** sigma_a per unit fibre radius, linear RGB. */
  absorption: Rgb;
  /** Longitudinal roughness, 0..1 (Blender's "Roughness"). */
  roughness: number;
  /** Azimuthal roughness, 0..1 (Blender's "Radial Roughness"). */
  radialRoughness: number;
  /** Tilt of the cuticle scales, radians (Blender's "Offset", 2 degrees by default). */
  cuticleTilt: number;
  /** Index of refraction of the fibre (1.55 for keratin). */
  ior: number;
  /** Tint of the R lobe (the white highlight): 1, 1, 1 is the physical one; it carries the old `specular` setting. */
  specularTint: Rgb;
}

/**
 * The uniform a renderer uploads once per frame. Melanin mixes from root to
 * tip and varies per strand as Blender's "Melanin" and "Random Color" do:
 * the absorption of a strand at `along` is `pigment * q`, with
 * `q = -ln(max(1 - m, 1e-4))` and m the strand's melanin there.
 */
export interface HairShading {
  /** Absorption per unit of melanin quantity q at the root (sigma_a = q * pigment). */
  rootPigment: Rgb;
  /** Melanin at the root, 0..1 (Blender's perceptual "Melanin"). */
  rootMelanin: number;
  tipPigment: Rgb;
  tipMelanin: number;
  specularTint: Rgb;
  roughness: number;
  radialRoughness: number;
  /** Radians. */
  cuticleTilt: number;
  ior: number;
  /** Blender's "Random Color": each strand's melanin is scaled by a factor in 1 +- this. */
  melaninVariation: number;
  /** Blender's "Random Roughness": both roughnesses of a strand are scaled by a factor in 1 +- this. */
  roughnessVariation: number;
}

const LUMINANCE: Rgb = [0.2126, 0.7152, 0.0722];
const dot3 = (a: Rgb, b: Rgb) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/**
 * A colour as melanin and pigment: its absorption is taken as that of the
 * eumelanin quantity with the same luminance-weighted absorption, so the
 * per-strand melanin variation acts on a colour as it would on that melanin.
 */
function pigmentOfColour(rgb: Rgb, radialRoughness: number): { pigment: Rgb; melanin: number } {
  const sigma = absorptionFromColor(rgb, radialRoughness);
  const q = dot3(sigma, LUMINANCE) / dot3(EUMELANIN_ABSORPTION, LUMINANCE);
  return q > 0 ? { pigment: sigma.map((s) => s / q) as Rgb, melanin: 1 - Math.exp(-q) } : { pigment: [0, 0, 0], melanin: 0 };
}

function pigmentOfMelanin(redness: number): Rgb {
  return [0, 1, 2].map((k) => (1 - redness) * EUMELANIN_ABSORPTION[k] + redness * PHEOMELANIN_ABSORPTION[k]) as Rgb;
}

/**
 * The shading uniform of resolved render settings. With `melanin`, the hair
 * is that melanin and redness (and `tipMelanin` at the tip); without it, the
 * old colours `hairBase` and `hairTip` are converted by Chiang's inversion at
 * the settings' radial roughness. `specular` tints the R lobe relative to
 * PHYSICAL_SPECULAR (the default), channel by channel.
 */
export function hairShadingFromSettings(s: RenderSettings): HairShading {
  const root = s.melanin !== undefined ? { pigment: pigmentOfMelanin(s.redness), melanin: s.melanin } : pigmentOfColour(s.hairBase, s.radialRoughness);
  const tip = s.melanin !== undefined ? { pigment: root.pigment, melanin: s.tipMelanin ?? s.melanin } : pigmentOfColour(s.hairTip, s.radialRoughness);
  return {
    rootPigment: root.pigment, rootMelanin: root.melanin, tipPigment: tip.pigment, tipMelanin: tip.melanin,
    specularTint: s.specular.map((c, k) => c / PHYSICAL_SPECULAR[k]) as Rgb,
    roughness: s.roughness, radialRoughness: s.radialRoughness, cuticleTilt: (s.cuticleTilt * Math.PI) / 180, ior: s.ior,
    melaninVariation: s.melaninVariation, roughnessVariation: s.roughnessVariation,
  };
}

/**
 * Byte offsets of HairShading's fields in the uniform buffer, by WGSL's
 * rules: a vec3f is aligned to 16 bytes and takes 12, so each vec3f is
 * followed by an f32 in its last 4 bytes; the struct's size rounds up to 16.
 */
export const HAIR_SHADING_LAYOUT: Readonly<Record<keyof HairShading, number>> = {
  rootPigment: 0, rootMelanin: 12, tipPigment: 16, tipMelanin: 28, specularTint: 32, roughness: 44,
  radialRoughness: 48, cuticleTilt: 52, ior: 56, melaninVariation: 60, roughnessVariation: 64,
};
export const HAIR_SHADING_BYTES = 80;

/** HairShading as the bytes of its WGSL uniform struct (HAIR_SHADING_BYTES long; the padding is zero). */
export function packHairShading(u: HairShading): Float32Array<ArrayBuffer> {
  const out = new Float32Array(HAIR_SHADING_BYTES / 4);
  for (const key of Object.keys(HAIR_SHADING_LAYOUT) as (keyof HairShading)[]) {
    const v = u[key];
    out.set(typeof v === 'number' ? [v] : v, HAIR_SHADING_LAYOUT[key] / 4);
  }
  return out;
}

const clamp = (x: number, lo: number, hi: number) => Math.min(hi, Math.max(lo, x));
const mix = (a: number, b: number, t: number) => a + (b - a) * t;

/**
 * The material of one strand at `along` (0 root .. 1 tip). `seed` is the
 * strand's index in the whole groom, as `coif export --scene` numbers its
 * curves, never in the share of strands a level of detail draws: its variation
 * (src/core/strand-variation.ts) is then the exported strand's, and the WGSL
 * twin hashes the same f32 bits.
 */
export function strandMaterial(u: HairShading, seed: number, along: number): HairMaterial {
  const a = clamp(along, 0, 1);
  const m = strandVaried(mix(u.rootMelanin, u.tipMelanin, a), u.melaninVariation, seed, 'melanin');
  const q = melaninQuantity(m);
  return {
    absorption: [0, 1, 2].map((k) => mix(u.rootPigment[k], u.tipPigment[k], a) * q) as Rgb,
    roughness: strandVaried(u.roughness, u.roughnessVariation, seed, 'roughness'),
    radialRoughness: strandVaried(u.radialRoughness, u.roughnessVariation, seed, 'roughness'),
    cuticleTilt: u.cuticleTilt, ior: u.ior, specularTint: [...u.specularTint],
  };
}

/**
 * strandMaterial for a strand of its own pigment: `pigment` is its root
 * melanin, root redness, tip melanin and tip redness (hair-colour.ts's
 * packPigments), already painted and varied, so its melanin is not varied
 * again; its roughness is, by `seed`, and the rest is `u`'s.
 */
export function strandPigmentMaterial(u: HairShading, seed: number, along: number, pigment: ArrayLike<number>): HairMaterial {
  return strandMaterial({
    ...u, rootMelanin: pigment[0], rootPigment: pigmentOfMelanin(pigment[1]), tipMelanin: pigment[2], tipPigment: pigmentOfMelanin(pigment[3]), melaninVariation: 0,
  }, seed, along);
}

/** The WGSL twin of this file: the structs, the hash, strandMaterial and strandPigmentMaterial. */
export const HAIR_MATERIAL_WGSL = /* wgsl */ `
// Fields as HairMaterial in hair-bsdf-material.ts: absorption sigma_a per unit
// fibre radius; roughness and radialRoughness 0..1; cuticleTilt in radians;
// ior; specularTint the R lobe's tint (1 = physical).
struct HairMaterial {
  absorption: vec3f,
  roughness: f32,
  radialRoughness: f32,
  cuticleTilt: f32,
  ior: f32,
  specularTint: vec3f,
}

// The uniform: packHairShading writes it (HAIR_SHADING_LAYOUT gives the offsets).
struct HairShading {
  rootPigment: vec3f,
  rootMelanin: f32,
  tipPigment: vec3f,
  tipMelanin: f32,
  specularTint: vec3f,
  roughness: f32,
  radialRoughness: f32,
  cuticleTilt: f32,
  ior: f32,
  melaninVariation: f32,
  roughnessVariation: f32,
}

// hairHash and the variation below are pcgHash and strandVaried of src/core/strand-variation.ts.
fn hairHash(v: u32) -> u32 {
  let state = v * 747796405u + 2891336453u;
  let word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

fn strandMaterial(u: HairShading, seed: f32, along: f32) -> HairMaterial {
  let h1 = hairHash(bitcast<u32>(seed));
  let h2 = hairHash(h1);
  let r1 = f32(h1 >> 8u) / 16777216.0;
  let r2 = f32(h2 >> 8u) / 16777216.0;
  let a = clamp(along, 0.0, 1.0);
  let m = clamp(mix(u.rootMelanin, u.tipMelanin, a) * (1.0 + 2.0 * (r1 - 0.5) * u.melaninVariation), 0.0, 1.0);
  let q = -log(max(1.0 - m, 1e-4));
  let rough = 1.0 + 2.0 * (r2 - 0.5) * u.roughnessVariation;
  return HairMaterial(
    mix(u.rootPigment, u.tipPigment, a) * q,
    clamp(u.roughness * rough, 0.0, 1.0),
    clamp(u.radialRoughness * rough, 0.0, 1.0),
    u.cuticleTilt,
    u.ior,
    u.specularTint,
  );
}

const HAIR_EUMELANIN = vec3f(${EUMELANIN_ABSORPTION.join(', ')});
const HAIR_PHEOMELANIN = vec3f(${PHEOMELANIN_ABSORPTION.join(', ')});

fn strandPigmentMaterial(u: HairShading, seed: f32, along: f32, pigment: vec4f) -> HairMaterial {
  var v = u;
  v.rootMelanin = pigment.x;
  v.rootPigment = mix(HAIR_EUMELANIN, HAIR_PHEOMELANIN, pigment.y);
  v.tipMelanin = pigment.z;
  v.tipPigment = mix(HAIR_EUMELANIN, HAIR_PHEOMELANIN, pigment.w);
  v.melaninVariation = 0.0;
  return strandMaterial(v, seed, along);
}
`;
