/**
 * What lies under the pointer: the head (its mesh, by a BVH raycast in the
 * world) or a key hair (a node near the view ray, in the head frame), nearest
 * first. Hidden hair (another region isolated) and hair not shown are not hit.
 */
import { type Matrix4, type Mesh, type PerspectiveCamera, Raycaster, Vector2, type Vector3 } from 'three';
import type { Pick as ViewPick } from '../../input/mouse-tool.ts';
import type { HairDrawables } from './hair-drawables.ts';

/** How close to the view ray a key-hair node must pass to be picked, cm. */
const PICK_WIDTH = 0.8;

const caster = new Raycaster();
const ndc = new Vector2();

export interface PickScene {
  camera: PerspectiveCamera;
  head: Mesh | null;
  /** The key hairs to hit, or null where the hair is not shown (or `headOnly`). */
  hair: HairDrawables | null;
  worldToHead: Matrix4;
  /** The depth along the ray (world units) of a pick that hits nothing. */
  fallbackDepth: number;
}

/** The pick under a point of the canvas in normalized device coordinates (x right, y up, -1..1); the point and ray in the head frame. */
export function pickAt(x: number, y: number, scene: PickScene): ViewPick {
  caster.setFromCamera(ndc.set(x, y), scene.camera);
  let best = Infinity;
  let on: ViewPick['on'] = 'air';
  let face: number | undefined;
  if (scene.head) {
    // In the world (the raycast places the head by its matrix); the turn keeps distances.
    const hit = caster.intersectObject(scene.head, false)[0];
    if (hit) { best = hit.distance; on = 'head'; face = hit.faceIndex ?? undefined; }
  }
  const { origin, direction } = caster.ray.applyMatrix4(scene.worldToHead);
  if (scene.hair) {
    const t = nearestKeyHair(origin, direction, best, scene.hair);
    if (t < best) { best = t; on = 'hair'; }
  }
  const depth = on === 'air' ? scene.fallbackDepth : best;
  direction.normalize();
  return { point: origin.clone().addScaledVector(direction, depth), ray: direction.clone(), on, ...(on === 'head' ? { face } : {}) };
}

/**
 * The distance along the ray (in units of `direction`'s length) to the nearest
 * node of a shown key hair within PICK_WIDTH of it, if nearer than `before`; else Infinity.
 */
export function nearestKeyHair(origin: Vector3, direction: Vector3, before: number, hair: PickHair): number {
  const { keyPoints: kp, keyOffsets: ko, hiddenWisps } = hair, w2 = PICK_WIDTH * PICK_WIDTH;
  let best = before, hit = false;
  for (let w = 0; w + 1 < ko.length; w++) {
    if (hiddenWisps[w]) continue;
    for (let i = ko[w] * 3; i < ko[w + 1] * 3; i += 3) {
      const dx = kp[i] - origin.x, dy = kp[i + 1] - origin.y, dz = kp[i + 2] - origin.z;
      const t = dx * direction.x + dy * direction.y + dz * direction.z;
      if (t <= 0 || t >= best) continue;
      if (dx * dx + dy * dy + dz * dz - t * t <= w2) { best = t; hit = true; }
    }
  }
  return hit ? best : Infinity;
}

/** The key hairs, one per wisp (see HairDrawables), and which wisps are hidden. */
export type PickHair = Pick<HairDrawables, 'keyPoints' | 'keyOffsets' | 'hiddenWisps'>;
