/**
 * One sample of a tool's path: where the tool is and which way it points, in the
 * head frame (cm; the direction is a unit vector). A stroke is a list of them.
 * Per tool the direction means: comb, fluffing: unused (the motion gives the
 * direction); scissors: the blade (sweep) or the cutting plane's normal (plane);
 * curler: the side the hair wraps toward; dryer: the nozzle; circular brush: the barrel axis;
 * grab, length, puff, smooth: unused; clump: the brush's axis (mode centre).
 */
import type { Vec3 } from '../core/vec3.ts';

export interface ToolSample {
  position: Vec3;
  direction: Vec3;
}

/** Mirror image across the head's mid plane x = 0. */
export function mirrorSample(s: ToolSample): ToolSample {
  return { position: [-s.position[0], s.position[1], s.position[2]], direction: [-s.direction[0], s.direction[1], s.direction[2]] };
}

/**
 * The sample with a unit direction. One already unit length (within 1e-9) is
 * returned as it is, so a sample read back from a document is bit for bit the one written.
 */
export function normalizeSample(s: ToolSample): ToolSample {
  const [x, y, z] = s.direction;
  const len = Math.hypot(x, y, z);
  if (!(len > 0)) throw new Error('tool direction must not be zero');
  if (Math.abs(len - 1) <= 1e-9) return s;
  return { position: s.position, direction: [x / len, y / len, z / len] };
}
