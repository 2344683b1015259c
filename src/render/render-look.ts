/**
 * What the two render engines (WebGL2 `hair-renderer.ts`, WebGPU `webgpu/`)
 * share so that they draw the same picture: the practice head's matte look,
 * the ambient share, the shadow lookups' bias, the display curve's inverse and
 * how a light's orthographic view frames the scene.
 */
import type { OrthographicCamera, Vector3 } from 'three';

/** The practice head's albedo, linear RGB. */
export const HEAD_ALBEDO: readonly [number, number, number] = [0.62, 0.5, 0.42];
/** The share of a surface's colour lit from all around (head and hair). */
export const AMBIENT = 0.12;
/** Depth bias of shadow lookups, in light-map depth units. */
export const SURFACE_BIAS = 0.004;

/**
 * The inverse of the engines' display curve (`pow(1 - exp(-1.3 c), 1 / 2.2)`)
 * for one channel: the linear light that shows as display colour `c` (0..1).
 */
export function undisplay(c: number): number {
  return -Math.log(1 - Math.min(0.999, c) ** 2.2) / 1.3;
}

/**
 * Aims the orthographic `camera` of a directional light (`direction` toward
 * the light, any length) so that it frames the sphere at `center`, `radius`
 * cm, with 5% to spare; returns the camera. Matrices are the caller's to update.
 */
export function frameLight(camera: OrthographicCamera, direction: Vector3, center: Vector3, radius: number): OrthographicCamera {
  const r = radius * 1.05;
  const d = direction.clone().normalize();
  camera.left = -r; camera.right = r; camera.top = r; camera.bottom = -r; camera.near = 0.5; camera.far = 2 * r + 1;
  camera.position.copy(center).addScaledVector(d, r + 0.5);
  camera.up.set(Math.abs(d.y) > 0.99 ? 1 : 0, Math.abs(d.y) > 0.99 ? 0 : 1, 0);
  camera.lookAt(center);
  return camera;
}
