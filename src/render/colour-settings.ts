/**
 * The groom's colour (src/core/hair-colour.ts) as render settings: the
 * physically based shading takes its melanin at root and tip, the redness and
 * the variation (it varies each strand as the groom's colour does with seed 0);
 * the WebGL engine and other RGB-only consumers take `hairBase` and `hairTip`,
 * the colours of that melanin. The shading has one redness: the root's.
 * Paint, the tip's redness and the colour's seed are per strand, which these
 * uniform settings do not carry: where the style's colour applies
 * (styleColourOver), the renderers are given each strand's pigment with the
 * hair (hair-colour.ts's strandPigments) and draw it over these.
 */
import { melaninColour, type HairColour } from '../core/hair-colour.ts';
import type { RenderSettings } from './render-settings.ts';

export type ColourSettings = Pick<RenderSettings, 'melanin' | 'tipMelanin' | 'redness' | 'melaninVariation' | 'hairBase' | 'hairTip'>;

export function colourRenderSettings(c: HairColour): ColourSettings {
  const tipMelanin = c.tipMelanin ?? c.melanin;
  return {
    melanin: c.melanin, tipMelanin, redness: c.redness, melaninVariation: c.variation,
    hairBase: melaninColour(c.melanin, c.redness), hairTip: melaninColour(tipMelanin, c.tipRedness ?? c.redness),
  };
}

/** Render settings that say what colour the hair is: given any of them, a request's colour is its own. */
const COLOUR_FIELDS = ['hairBase', 'hairTip', 'melanin', 'tipMelanin', 'redness', 'melaninVariation'] as const;

/** The style's colour, where `settings` (a request's) give no colour of their own: the hair is drawn in it, strand by strand. */
export function styleColourOver(settings: Partial<RenderSettings>, colour: HairColour | undefined): HairColour | undefined {
  return colour && !COLOUR_FIELDS.some((k) => settings[k] !== undefined) ? colour : undefined;
}

/** `settings` (a request's) over the style's colour, where they give no colour of their own. */
export function withStyleColour(settings: Partial<RenderSettings>, colour: HairColour | undefined): Partial<RenderSettings> {
  const c = styleColourOver(settings, colour);
  return c ? { ...colourRenderSettings(c), ...settings } : settings;
}
