/**
 * The hair's look as physically based renderers take it (Chiang 2016;
 * Blender's Principled Hair BSDF, Chiang model): melanin, redness, roughness,
 * radial roughness, cuticle tilt and IOR, each strand's own where they vary,
 * and the melanin at the tip where it differs from the root's.
 * Settings without these fields take Blender's defaults (Blender 5.0's node),
 * except melanin: without it the hair is its colour (the renderer then takes
 * the absorption from the colour, as Blender's Direct Coloring does).
 */
import { strandVaried, type StrandVaried } from '../core/strand-variation.ts';
import type { HairLook } from '../core/hair-look.ts';

export type { HairLook };

export const HAIR_LOOK_DEFAULTS: Readonly<Required<Omit<HairLook, 'tipMelanin'>>> = {
  melanin: 0.8, redness: 1, roughness: 0.3, radialRoughness: 0.3, cuticleTilt: 2, ior: 1.55, melaninVariation: 0, roughnessVariation: 0,
};

/** The look fields of `settings` (render settings, which may not have them yet), the defaults for those it lacks. */
export function hairLook(settings: Partial<Record<keyof HairLook, unknown>>): HairLook {
  const out: HairLook = { ...HAIR_LOOK_DEFAULTS, melanin: undefined };
  for (const k of Object.keys(HAIR_LOOK_DEFAULTS) as (keyof typeof HAIR_LOOK_DEFAULTS)[]) {
    const v = settings[k];
    if (typeof v === 'number') out[k] = v;
  }
  if (typeof settings.tipMelanin === 'number' && out.melanin !== undefined) out.tipMelanin = settings.tipMelanin;
  return out;
}

/** A value for every strand (an array) or one for all (a number). */
export type PerStrand = number | Float32Array;

export interface StrandLook { melanin?: PerStrand; tipMelanin?: PerStrand; redness: number; roughness: PerStrand; radialRoughness: PerStrand; cuticleTilt: number; ior: number }

/**
 * The look of `count` strands: where a variation is set, each strand's melanin (or
 * both roughnesses) varied as the renderer's strandMaterial varies it for that
 * strand, its seed the strand's index (strandVaried), so curve i carries what the
 * engine draws strand i with.
 */
export function strandLook(look: HairLook, count: number): StrandLook {
  const varied = (value: number, variation: number, what: StrandVaried): PerStrand => {
    if (variation === 0) return value;
    const out = new Float32Array(count);
    for (let s = 0; s < count; s++) out[s] = strandVaried(value, variation, s, what);
    return out;
  };
  return {
    melanin: look.melanin === undefined ? undefined : varied(look.melanin, look.melaninVariation, 'melanin'), redness: look.redness,
    // The renderer varies the melanin all along a strand by one factor, so its tip by the root's.
    ...(look.melanin === undefined || look.tipMelanin === undefined ? {} : { tipMelanin: varied(look.tipMelanin, look.melaninVariation, 'melanin') }),
    roughness: varied(look.roughness, look.roughnessVariation, 'roughness'), radialRoughness: varied(look.radialRoughness, look.roughnessVariation, 'roughness'),
    cuticleTilt: look.cuticleTilt, ior: look.ior,
  };
}
