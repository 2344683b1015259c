/**
 * The circular brush (the paper §4.1.5, Eq. 3): a vortex around the brush's
 * barrel axis. In cylindrical coordinates about the axis, V_theta = kappa / r and
 * V_r = V_z = 0: each key-hair node within the reach (a cylinder of radius and
 * half-length `radius`) turns about the axis; r is at least the barrel radius
 * `core`. The sense of rotation is right-handed about the direction, reversed in
 * the mirror image.
 */
import type { KeyField } from './key-field.ts';
import { falloffWeight, type Falloff } from './falloff.ts';
import type { StrokeStep } from './stroke-context.ts';
import type { ToolParams } from './tool-params.ts';
import type { ToolSample } from './tool-sample.ts';

/** The vortex at (x, y, z) written into out; false outside the reach. */
export function vortexField(sample: ToolSample, kappa: number, reach: number, core: number, falloff: Falloff, handedness: number, x: number, y: number, z: number, out: Float64Array): boolean {
  const [px, py, pz] = sample.position, [ax, ay, az] = sample.direction;
  const rx = x - px, ry = y - py, rz = z - pz;
  const h = rx * ax + ry * ay + rz * az;
  if (Math.abs(h) > reach) return false;
  const qx = rx - h * ax, qy = ry - h * ay, qz = rz - h * az;
  const r = Math.sqrt(qx * qx + qy * qy + qz * qz);
  if (r === 0 || r > reach) return false;
  const f = handedness * kappa * falloffWeight(falloff, r / reach) / Math.max(r, core);
  if (f === 0) return false;
  // Tangent: axis x radial unit vector.
  out[0] = f * (ay * qz - az * qy) / r;
  out[1] = f * (az * qx - ax * qz) / r;
  out[2] = f * (ax * qy - ay * qx) / r;
  return true;
}

export function circularBrushField(s: StrokeStep, params: ToolParams<'brush'>): KeyField {
  return (x, y, z, _w, _j, out) => vortexField(s.sample, params.strength, params.radius, params.core, params.falloff, s.handedness, x, y, z, out);
}
