/**
 * The look, camera and lights given on the command line, shared by `coif render`
 * and `coif export --scene`: colours as #rrggbb display colours, points in
 * head-frame cm, each bad value refused naming its option.
 */
import { FINAL, LIGHT_PRESETS, RenderSettingsError, resolveRenderSettings, rgbFromHex, type RenderLight, type RenderSettings, type Rgb } from '../render/render-settings.ts';
import type { HairLook } from '../core/hair-look.ts';
import type { Vec3 } from '../core/vec3.ts';
import { UsageError } from './usage-error.ts';

/** The fibre's physical look (Blender's Principled Hair BSDF), option by option: the settings field each sets. */
const FIBRE_OPTIONS = {
  melanin: 'melanin', 'tip-melanin': 'tipMelanin', redness: 'redness', roughness: 'roughness', 'radial-roughness': 'radialRoughness',
  'cuticle-tilt': 'cuticleTilt', ior: 'ior', 'melanin-variation': 'melaninVariation', 'roughness-variation': 'roughnessVariation',
} as const satisfies Record<string, keyof HairLook | 'tipMelanin'>;

/** The parseArgs options these are read from. */
export const LOOK_OPTIONS = {
  lights: { type: 'string' }, 'hair-color': { type: 'string' }, 'tip-color': { type: 'string' }, specular: { type: 'string' }, background: { type: 'string' },
  camera: { type: 'string' }, target: { type: 'string' }, fov: { type: 'string' },
  ...Object.fromEntries(Object.keys(FIBRE_OPTIONS).map((k) => [k, { type: 'string' }])) as Record<keyof typeof FIBRE_OPTIONS, { type: 'string' }>,
} as const;

/** The usage lines of the fibre's options. */
export const FIBRE_USAGE = `  --melanin M       the hair's melanin at the root, 0 (white) to 1 (black), instead of a colour; --tip-melanin M at the tip
  --redness R       pheomelanin's share of it, 0..1 (default 1); --melanin-variation V per strand, 0..1 (default 0.1)
  --roughness B     longitudinal roughness, 0..1 (default 0.3); --radial-roughness B (default 0.3); --roughness-variation V (default 0.1)
  --cuticle-tilt D  tilt of the cuticle scales, degrees (default 2); --ior N the fibre's index of refraction (default 1.55)`;

export function colour(v: string | undefined, name: string): Rgb | undefined {
  if (v === undefined) return undefined;
  const c = rgbFromHex(v);
  if (!c) throw new UsageError(`--${name} must be a colour written #rrggbb (got "${v}")`);
  return c;
}

export function point(v: string | undefined, name: string): Vec3 | undefined {
  if (v === undefined) return undefined;
  const n = v.split(',').map(Number);
  if (n.length !== 3 || !n.every(Number.isFinite)) throw new UsageError(`--${name} must be three numbers X,Y,Z in cm (got "${v}")`);
  return n as Vec3;
}

/** The lights of preset `name` (--lights), or undefined where none is given. */
export function lightPreset(name: string | undefined): RenderLight[] | undefined {
  if (name === undefined) return undefined;
  if (!(name in LIGHT_PRESETS)) throw new UsageError(`--lights must be one of ${Object.keys(LIGHT_PRESETS).join(', ')} (got "${name}")`);
  return LIGHT_PRESETS[name];
}

/** The colours and camera given on the command line, as render settings. */
export function lookSettings(values: Record<string, string | boolean | undefined>): Partial<RenderSettings> {
  const str = (k: string) => values[k] as string | undefined;
  const out: Partial<RenderSettings> = {};
  const set = <K extends keyof RenderSettings>(k: K, v: RenderSettings[K] | undefined) => { if (v !== undefined) out[k] = v; };
  set('hairBase', colour(str('hair-color'), 'hair-color'));
  set('hairTip', colour(str('tip-color'), 'tip-color') ?? out.hairBase);
  set('specular', colour(str('specular'), 'specular'));
  // The background is given to the renderer as a display colour, not as light.
  set('background', colour(str('background'), 'background')?.map((v) => v ** (1 / 2.2)) as Rgb | undefined);
  const position = point(str('camera'), 'camera'), target = point(str('target'), 'target');
  const fov = str('fov') === undefined ? undefined : Number(str('fov'));
  if (fov !== undefined && !(fov >= 1 && fov <= 170)) throw new UsageError(`--fov must be a number of degrees between 1 and 170 (got "${str('fov')}")`);
  if (position || target || fov !== undefined) out.camera = { ...FINAL.camera, ...(position ? { position } : {}), ...(target ? { target } : {}), ...(fov !== undefined ? { fov } : {}) };
  for (const [option, field] of Object.entries(FIBRE_OPTIONS)) {
    const v = str(option);
    if (v === undefined) continue;
    if (v.trim() === '' || !Number.isFinite(Number(v))) throw new UsageError(`--${option} must be a number (got "${v}")`);
    set(field, Number(v));
  }
  // The ranges are the settings' own: a value out of them is refused here, naming its option.
  try {
    resolveRenderSettings(out);
  } catch (e) {
    const option = e instanceof RenderSettingsError && Object.entries(FIBRE_OPTIONS).find(([, field]) => field === e.field)?.[0];
    if (option) throw new UsageError(`--${option} ${e.message.slice(e.field.length + 2)}`);
    throw e;
  }
  return out;
}
