/**
 * The uniforms every shading pass reads (the head and the hair): the camera
 * and up to four lights with their deep opacity maps (the hair's material is
 * hair-bsdf.ts's HairShading, a uniform of its own). One WGSL
 * struct and the function that packs it, side by side so that they agree.
 */
import type { RenderSettings } from '../render-settings.ts';
import type { View } from './views.ts';

export const MAX_LIGHTS = 4;

export const SCENE_WGSL = /* wgsl */ `
struct Light {
  dir: vec4f,       // xyz toward the light (unit), w: its map's layer, or -1 without shadows
  color: vec4f,     // rgb times intensity
  viewProj: mat4x4f,
  layers: vec4f,    // the deep opacity map's layer ends behind the first hair, in the map's depth units
}
struct Scene {
  viewProj: mat4x4f,
  camPos: vec4f,
  samples: vec4u,   // sample width, sample height, filter, light count
  mapInfo: vec4u,   // x: light map size
  lights: array<Light, ${MAX_LIGHTS}>,
}
`;

const FLOATS = 16 + 4 * 3 + MAX_LIGHTS * 28;
export const SCENE_BYTES = FLOATS * 4;

export interface SceneLight { settings: RenderSettings['lights'][number]; map: number; view: View | null; layers: [number, number, number] }

/** Packs the Scene struct, `camera` at sample resolution. */
export function packScene(s: RenderSettings, camera: View, lights: SceneLight[]): ArrayBuffer {
  const buffer = new ArrayBuffer(SCENE_BYTES);
  const f = new Float32Array(buffer), u = new Uint32Array(buffer);
  f.set(camera.viewProj, 0);
  f.set(camera.eye, 16);
  u.set([s.width * s.filter, s.height * s.filter, s.filter, lights.length], 20);
  u.set([s.shadowSize, 0, 0, 0], 24);
  lights.forEach((l, i) => {
    const o = 28 + i * 28;
    const d = l.settings.direction, n = Math.hypot(...d);
    f.set([d[0] / n, d[1] / n, d[2] / n, l.map], o);
    f.set([...l.settings.color.map((c) => c * l.settings.intensity), 0], o + 4);
    if (l.view) f.set(l.view.viewProj, o + 8);
    f.set([...l.layers, 0], o + 24);
  });
  return buffer;
}
