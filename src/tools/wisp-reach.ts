/** How strongly a brush reaches a wisp: by the key node nearest its centre. */
import type { Vec3 } from '../core/vec3.ts';
import type { Groom } from './groom.ts';
import { falloffWeight, type Falloff } from './falloff.ts';

/** The falloff at the node of wisp w's key hair nearest `centre`, 0 where none is within `radius`. */
export function wispWeight(groom: Groom, w: number, centre: Vec3, radius: number, falloff: Falloff): number {
  const kp = groom.model.keys.positions(), ko = groom.model.keys.offsets();
  const [px, py, pz] = centre;
  let best = radius * radius;
  for (let j = ko[w] * 3; j < ko[w + 1] * 3; j += 3) best = Math.min(best, (kp[j] - px) ** 2 + (kp[j + 1] - py) ** 2 + (kp[j + 2] - pz) ** 2);
  return falloffWeight(falloff, Math.sqrt(best) / radius);
}
