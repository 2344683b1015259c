/**
 * The hair dryer (the paper §4.1.4, Eq. 2): wind from the nozzle along its
 * direction, pushing each key-hair node away from the nozzle with magnitude
 * kappa / d², d the distance to the nozzle (at least 1 cm, the nozzle's size),
 * inside a cone of half-angle `cone` and up to `radius`; the falloff runs from the
 * cone's axis to its edge.
 */
import type { KeyField } from './key-field.ts';
import { falloffWeight, type Falloff } from './falloff.ts';
import type { StrokeStep } from './stroke-context.ts';
import type { ToolParams } from './tool-params.ts';
import type { ToolSample } from './tool-sample.ts';

const NOZZLE = 1;

/** The wind at (x, y, z) written into out; false outside the cone. */
export function dryerField(sample: ToolSample, kappa: number, reach: number, coneDeg: number, falloff: Falloff, x: number, y: number, z: number, out: Float64Array): boolean {
  const [px, py, pz] = sample.position, [dx, dy, dz] = sample.direction;
  return wind(px, py, pz, dx, dy, dz, kappa, reach, coneDeg, falloff, x, y, z, out);
}

/** dryerField with the nozzle (p) and its direction (d) as numbers: a step evaluates it at every key node. */
function wind(
  px: number, py: number, pz: number, dx: number, dy: number, dz: number,
  kappa: number, reach: number, coneDeg: number, falloff: Falloff, x: number, y: number, z: number, out: Float64Array,
): boolean {
  const rx = x - px, ry = y - py, rz = z - pz;
  const d = Math.sqrt(rx * rx + ry * ry + rz * rz);
  if (d === 0 || d > reach) return false;
  const cos = (rx * dx + ry * dy + rz * dz) / d;
  const angle = Math.acos(Math.min(1, cos));
  const cone = coneDeg * Math.PI / 180;
  if (angle >= cone) return false;
  const f = kappa * falloffWeight(falloff, angle / cone) / Math.max(d, NOZZLE) ** 2;
  if (f === 0) return false;
  out[0] = f * rx / d; out[1] = f * ry / d; out[2] = f * rz / d;
  return true;
}

export function dryerStepField(s: StrokeStep, params: ToolParams<'dryer'>): KeyField {
  const [px, py, pz] = s.sample.position, [dx, dy, dz] = s.sample.direction;
  const { strength, radius, cone, falloff } = params;
  return (x, y, z, _w, _j, out) => wind(px, py, pz, dx, dy, dz, strength, radius, cone, falloff, x, y, z, out);
}
