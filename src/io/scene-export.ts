/**
 * A render's whole scene for other renderers (`coif export --scene`): the
 * groom, the head, the camera, the lights and the hair's look, taken from the
 * head frame to the export frame and written as one USD stage (usd-scene.ts).
 */
import type { HairModel } from '../core/hair-model.ts';
import type { HeadMesh } from '../core/head-mesh.ts';
import type { Vec3 } from '../core/vec3.ts';
import { exportGuides, exportHead, exportStrands, METERS_PER_UNIT, toFrame, type ExportFrame } from './strand-export.ts';
import type { StrandData } from './strand-data.ts';
import { hairLook, strandLook, type HairLook } from './strand-look.ts';
import { writeUsdScene } from './usd-scene.ts';

/** What the scene takes of render settings (src/render/render-settings.ts): colours linear RGB, the camera and lights in the head frame (cm). */
export interface SceneSettings extends Partial<Record<keyof HairLook, unknown>> {
  width: number;
  height: number;
  hairBase: Vec3;
  hairTip: Vec3;
  lights: { direction: Vec3; color: Vec3; intensity: number; shadows: boolean }[];
  camera: { position: Vec3; target: Vec3; fov: number; up?: Vec3 };
}

export interface SceneExportOptions extends ExportFrame {
  /** The strands, the guides (one key hair per wisp, purpose "guide"), or both. */
  curves: 'strands' | 'guides' | 'all';
}

/** The near and far planes of the renderer's camera, cm. */
const CLIP_CM: [number, number] = [1, 2000];

/** Per point, the colour from the root's to the tip's along each strand, as the renderer blends them. */
function rootToTip(d: StrandData, base: Vec3, tip: Vec3): Float32Array {
  const out = new Float32Array(d.points.length);
  for (let s = 0; s + 1 < d.offsets.length; s++) {
    const first = d.offsets[s], n = d.offsets[s + 1] - first;
    for (let k = 0; k < n; k++) {
      const t = n > 1 ? k / (n - 1) : 0;
      for (let c = 0; c < 3; c++) out[(first + k) * 3 + c] = base[c] + (tip[c] - base[c]) * t;
    }
  }
  return out;
}

/** `v` (a point or a direction, head-frame cm) in `frame`. */
const inFrame = (v: Vec3, frame: ExportFrame): Vec3 => Array.from(toFrame(Float32Array.from(v), frame)) as Vec3;

/** The USD stage of the scene `settings` render, for `model` on `head`. */
export function exportScene(model: HairModel, head: HeadMesh, settings: SceneSettings, o: SceneExportOptions): Uint8Array {
  const frame: ExportFrame = { units: o.units, up: o.up };
  const curves: { name: string; data: StrandData; guide: boolean }[] = [];
  if (o.curves !== 'guides') curves.push({ name: 'Strands', data: exportStrands(model, frame), guide: false });
  if (o.curves !== 'strands') curves.push({ name: 'Guides', data: exportGuides(model, frame), guide: true });
  for (const c of curves) c.data.colors = rootToTip(c.data, settings.hairBase, settings.hairTip);
  const look = hairLook(settings);
  const cm = 0.01 / METERS_PER_UNIT[o.units], cam = settings.camera;
  return writeUsdScene({
    curves, looks: curves.map((c) => strandLook(look, c.data.offsets.length - 1)),
    head: exportHead(head, frame),
    camera: {
      position: inFrame(cam.position, frame), target: inFrame(cam.target, frame), up: inFrame(cam.up ?? [0, 1, 0], frame),
      fov: cam.fov, aspect: settings.width / settings.height, clip: [CLIP_CM[0] * cm, CLIP_CM[1] * cm],
    },
    lights: settings.lights.map((l) => ({ ...l, direction: inFrame(l.direction, frame) })),
    resolution: [settings.width, settings.height],
  }, { metersPerUnit: METERS_PER_UNIT[o.units], upAxis: o.up === 'z' ? 'Z' : 'Y' });
}
