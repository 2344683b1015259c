/**
 * What a render looks like and how it is made: image size and supersampling
 * filter, hair colour and Goldman's reflect/transmit (the WebGL engine), the
 * fibre's melanin, roughness, cuticle tilt and IOR (the physically based
 * shading of hair-bsdf.ts), up to four lights, the camera; presets for the
 * viewport (fluid) and for final images. Every value from outside goes
 * through `resolveRenderSettings`, which names a bad field.
 *
 * Colour or melanin: with `melanin` the hair is that melanin (Blender's
 * Principled Hair "Melanin" and "Melanin Redness"); without it, `hairBase` and
 * `hairTip` are the colours of the hair at the root and tip, converted to
 * absorption by Chiang's inversion. The presets give no melanin, and a request
 * that gives a colour but no melanin is a colour even over a base with melanin,
 * so old requests (hairBase / hairTip / specular) look as they asked. `specular`
 * tints the physical highlight by its ratio to PHYSICAL_SPECULAR.
 */
import type { Vec3 } from '../core/vec3.ts';
import type { HairLook } from '../core/hair-look.ts';

export type Rgb = [number, number, number];

export interface RenderLight {
  /** Direction toward the light, head frame (need not be unit). */
  direction: Vec3;
  color: Rgb;
  intensity: number;
  /** Casts shadows (a shadow map and a density map for it). */
  shadows: boolean;
}

/** With the fibre's look (core/hair-look.ts), which the USD scene writes as primvars too. */
export interface RenderSettings extends HairLook {
  width: number;
  height: number;
  /** Supersampling: the hair is drawn at filter x the output size, then averaged down. */
  filter: 1 | 2 | 4;
  hairBase: Rgb;
  hairTip: Rgb;
  specular: Rgb;
  /** Kajiya-Kay's highlight exponent (the WebGL engine; the physical shading has `roughness`). */
  shininess: number;
  /** Goldman's directional attenuation: light reflected from the front, transmitted from behind. */
  reflect: number;
  transmit: number;
  /** Opacity of one strand crossing a density-map texel, and the map's size. */
  strandOpacity: number;
  shadowSize: number;
  /** Strand width at the tip as a share of the root (hair thins toward the tip). */
  tipWidth: number;
  /**
   * Strand width at the root in output pixels, the same whatever the filter: a
   * strand covers this share of the pixels it crosses (lines are one pixel wide
   * at filter x the size, so beyond 1 / filter a strand is as wide as a line can be).
   */
  strandWidth: number;
  /** Points per segment when strands are drawn as Cardinal splines (1: straight segments). */
  subdivisions: number;
  /** Share of the strands drawn, (0, 1]: the viewport draws fewer while the view moves. */
  detail: number;
  shadows: boolean;
  lights: RenderLight[];
  background: Rgb;
  /** `up`: the image's up, default +y (a head turned on the rotor leaves the world's up elsewhere in the head frame). */
  camera: { position: Vec3; target: Vec3; fov: number; up?: Vec3 };
}

export const LIGHT_PRESETS: Record<string, RenderLight[]> = {
  /** Key from the upper left front, fill from the right, rim from behind. */
  studio: [
    { direction: [-0.5, 0.8, 0.6], color: [1, 0.97, 0.92], intensity: 1.1, shadows: true },
    { direction: [0.9, 0.1, 0.4], color: [0.8, 0.85, 1], intensity: 0.3, shadows: false },
    { direction: [0.2, 0.5, -1], color: [1, 0.9, 0.8], intensity: 0.9, shadows: true },
  ],
  /** One light behind the head, facing the camera: the halo. */
  backlit: [
    { direction: [0, 0.25, -1], color: [1, 0.95, 0.85], intensity: 1.8, shadows: true },
    { direction: [0, 0.3, 1], color: [0.7, 0.75, 0.85], intensity: 0.2, shadows: false },
  ],
  /** One light from the front left. */
  key: [{ direction: [-0.5, 0.8, 0.6], color: [1, 1, 1], intensity: 1.3, shadows: true }],
};

/** The `specular` that means the physical highlight: others tint it by their ratio to this, channel by channel. */
export const PHYSICAL_SPECULAR: Rgb = [0.35, 0.32, 0.3];

const BASE: Omit<RenderSettings, 'width' | 'height' | 'filter' | 'subdivisions' | 'shadowSize' | 'detail' | 'strandWidth'> = {
  hairBase: [0.045, 0.024, 0.012], hairTip: [0.1, 0.06, 0.032], specular: PHYSICAL_SPECULAR, shininess: 60,
  // Blender's Principled Hair defaults for the fibre, with a little variation between strands (Blender's is none).
  redness: 1, roughness: 0.3, radialRoughness: 0.3, cuticleTilt: 2, ior: 1.55, melaninVariation: 0.1, roughnessVariation: 0.1,
  reflect: 1, transmit: 0.8, strandOpacity: 0.25, tipWidth: 0.35, shadows: true,
  lights: LIGHT_PRESETS.studio, background: [0.16, 0.17, 0.2],
  camera: { position: [42, 4, 78], target: [0, -3, 0], fov: 35 },
};

/** The viewport: no supersampling, straight segments, a quarter of the strands (a pixel wide each), small maps. */
export const INTERACTIVE: RenderSettings = { ...BASE, width: 1280, height: 720, filter: 1, subdivisions: 1, shadowSize: 512, detail: 0.25, strandWidth: 1 };
/** Final images: 4x4 supersampling, spline strands, every strand (a quarter pixel wide), large maps. */
export const FINAL: RenderSettings = { ...BASE, width: 512, height: 512, filter: 4, subdivisions: 2, shadowSize: 1024, detail: 1, strandWidth: 0.25 };

/**
 * Colours are linear light here; people pick display (sRGB) colours, written
 * #rrggbb. These convert with the display's gamma of 2.2.
 */
export function rgbFromHex(hex: string): Rgb | null {
  const m = /^#?([0-9a-f]{6})$/i.exec(hex.trim());
  if (!m) return null;
  const n = parseInt(m[1], 16);
  return [(n >> 16) & 255, (n >> 8) & 255, n & 255].map((v) => (v / 255) ** 2.2) as Rgb;
}

export function hexFromRgb(c: Rgb): string {
  return '#' + c.map((v) => Math.round(Math.min(1, Math.max(0, v)) ** (1 / 2.2) * 255).toString(16).padStart(2, '0')).join('');
}

export class RenderSettingsError extends Error {
  constructor(readonly field: string, reason: string) {
    super(`${field}: ${reason}`);
    this.name = 'RenderSettingsError';
  }
}

const num = (v: unknown, field: string, min: number, max: number, integer = false): number => {
  if (typeof v !== 'number' || !Number.isFinite(v) || v < min || v > max || (integer && !Number.isInteger(v))) {
    throw new RenderSettingsError(field, `must be ${integer ? 'an integer' : 'a number'} between ${min} and ${max} (got ${JSON.stringify(v)})`);
  }
  return v;
};
const triple = (v: unknown, field: string, min: number, max: number): [number, number, number] => {
  if (!Array.isArray(v) || v.length !== 3) throw new RenderSettingsError(field, `must be a list of 3 numbers (got ${JSON.stringify(v)})`);
  return [num(v[0], `${field}[0]`, min, max), num(v[1], `${field}[1]`, min, max), num(v[2], `${field}[2]`, min, max)];
};

/** Merges `input` over `base` and checks every field; throws RenderSettingsError naming the first bad one. */
export function resolveRenderSettings(input: Partial<RenderSettings>, base: RenderSettings = FINAL): RenderSettings {
  const s = { ...base, ...input, camera: { ...base.camera, ...input.camera } };
  // A colour asked for without melanin is the hair's colour, whatever melanin the base has.
  if (input.melanin === undefined && (input.hairBase !== undefined || input.hairTip !== undefined)) {
    delete s.melanin;
    delete s.tipMelanin;
  }
  num(s.width, 'width', 1, 8192, true);
  num(s.height, 'height', 1, 8192, true);
  if (![1, 2, 4].includes(s.filter)) throw new RenderSettingsError('filter', `must be 1, 2 or 4 (got ${JSON.stringify(s.filter)})`);
  if (s.width * s.filter > 16384 || s.height * s.filter > 16384) throw new RenderSettingsError('filter', `size × filter must stay within 16384 pixels a side (got ${s.width * s.filter} × ${s.height * s.filter})`);
  for (const k of ['hairBase', 'hairTip', 'specular', 'background'] as const) triple(s[k], k, 0, 1);
  num(s.shininess, 'shininess', 1, 1000);
  if (s.melanin !== undefined) num(s.melanin, 'melanin', 0, 1);
  if (s.tipMelanin !== undefined) {
    if (s.melanin === undefined) throw new RenderSettingsError('tipMelanin', 'needs melanin (the root\'s) beside it');
    num(s.tipMelanin, 'tipMelanin', 0, 1);
  }
  num(s.redness, 'redness', 0, 1);
  num(s.roughness, 'roughness', 0, 1);
  num(s.radialRoughness, 'radialRoughness', 0, 1);
  num(s.cuticleTilt, 'cuticleTilt', -20, 20);
  num(s.ior, 'ior', 1.01, 3);
  num(s.melaninVariation, 'melaninVariation', 0, 1);
  num(s.roughnessVariation, 'roughnessVariation', 0, 1);
  num(s.reflect, 'reflect', 0, 1);
  num(s.transmit, 'transmit', 0, 1);
  num(s.strandOpacity, 'strandOpacity', 0, 1);
  num(s.shadowSize, 'shadowSize', 64, 8192, true);
  num(s.tipWidth, 'tipWidth', 0.05, 1);
  num(s.strandWidth, 'strandWidth', 0.01, 1);
  num(s.subdivisions, 'subdivisions', 1, 8, true);
  num(s.detail, 'detail', 0.01, 1);
  if (!Array.isArray(s.lights) || s.lights.length < 1 || s.lights.length > 4) throw new RenderSettingsError('lights', `must hold 1 to 4 lights (got ${Array.isArray(s.lights) ? s.lights.length : JSON.stringify(s.lights)})`);
  s.lights.forEach((l, i) => {
    const d = triple(l.direction, `lights[${i}].direction`, -1e6, 1e6);
    if (!(Math.hypot(...d) > 0)) throw new RenderSettingsError(`lights[${i}].direction`, 'must not be zero');
    triple(l.color, `lights[${i}].color`, 0, 1);
    num(l.intensity, `lights[${i}].intensity`, 0, 100);
  });
  triple(s.camera.position, 'camera.position', -1e4, 1e4);
  triple(s.camera.target, 'camera.target', -1e4, 1e4);
  num(s.camera.fov, 'camera.fov', 1, 170);
  if (s.camera.up !== undefined) {
    const up = triple(s.camera.up, 'camera.up', -1e4, 1e4);
    if (!(Math.hypot(...up) > 0)) throw new RenderSettingsError('camera.up', 'must not be zero');
  }
  return s;
}
