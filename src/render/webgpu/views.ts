/**
 * The camera and the lights' views as WebGPU clip-space matrices (depth 0..1),
 * with the scale that turns a width in cm into pixels: a strand `w` cm wide at
 * clip-space w = `c.w` covers `w * pixelsPerCm / c.w` pixels (c.w = 1 for the
 * lights' orthographic views).
 */
import { OrthographicCamera, PerspectiveCamera, Vector3, WebGPUCoordinateSystem, type Camera } from 'three';
import { frameLight } from '../render-look.ts';
import type { RenderSettings } from '../render-settings.ts';

export interface View {
  /** World (head frame, cm) to clip space, column-major. */
  viewProj: Float32Array;
  /** Pixels per cm at clip w = 1 (see above). */
  pixelsPerCm: number;
  /** Eye position, head frame cm (the camera's; a light's is far along its direction). */
  eye: [number, number, number];
  /** Ortho views: their depth range in cm (depth 0..1 maps onto it). */
  depthRangeCm: number;
}

function matrixOf(camera: Camera): Float32Array {
  camera.updateMatrixWorld();
  return new Float32Array(camera.projectionMatrix.clone().multiply(camera.matrixWorldInverse).elements);
}

/** The render camera for an image of `width` x `height` pixels (times the filter). */
export function cameraView(s: RenderSettings, width: number, height: number): View {
  const camera = new PerspectiveCamera(s.camera.fov, width / height, 1, 2000);
  camera.coordinateSystem = WebGPUCoordinateSystem;
  camera.position.set(...s.camera.position);
  if (s.camera.up) camera.up.set(...s.camera.up);
  camera.lookAt(new Vector3(...s.camera.target));
  camera.updateProjectionMatrix();
  const pixelsPerCm = height / (2 * Math.tan((s.camera.fov * Math.PI) / 360));
  return { viewProj: matrixOf(camera), pixelsPerCm, eye: [...s.camera.position], depthRangeCm: 1999 };
}

/**
 * A directional light's view of `bounds` ([cx, cy, cz, r], cm) on a map of
 * `size` texels, framed as the WebGL engine's light maps are (`frameLight`).
 */
export function lightView(direction: readonly number[], bounds: readonly number[], size: number): View {
  const c = new OrthographicCamera();
  c.coordinateSystem = WebGPUCoordinateSystem;
  frameLight(c, new Vector3(direction[0], direction[1], direction[2]), new Vector3(bounds[0], bounds[1], bounds[2]), bounds[3]);
  c.updateProjectionMatrix();
  return { viewProj: matrixOf(c), pixelsPerCm: size / (2 * c.right), eye: [c.position.x, c.position.y, c.position.z], depthRangeCm: c.far - c.near };
}
