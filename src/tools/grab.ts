/**
 * Grab (Blender's Snake Hook): the wisps within the reach at the stroke's first
 * sample are held for the whole stroke, each by the falloff at its key node
 * nearest the pointer then; every step moves their key nodes by the pointer's
 * motion, times that grip and a weight rising from 0 at the root to 1 at the
 * tip, and follow-the-leader keeps the lengths. The tips follow the drag.
 */
import type { KeyField } from './key-field.ts';
import type { StrokeStep } from './stroke-context.ts';
import type { ToolParams } from './tool-params.ts';
import { wispWeight } from './wisp-reach.ts';

/** The grab's field for this step; at the first sample it takes hold of the wisps (s.grip) and moves nothing. */
export function grabField(s: StrokeStep, params: ToolParams<'grab'>): KeyField | null {
  if (!s.previous) {
    for (const w of s.wisps) s.grip[w] = params.strength * wispWeight(s.groom, w, s.sample.position, params.radius, params.falloff);
    return null;
  }
  const [ax, ay, az] = s.previous.position, [bx, by, bz] = s.sample.position;
  const mx = bx - ax, my = by - ay, mz = bz - az;
  if (mx === 0 && my === 0 && mz === 0) return null;
  const ko = s.groom.model.keys.offsets(), grip = s.grip;
  return (_x, _y, _z, w, j, out) => {
    const g = grip[w];
    if (g === 0) return false;
    const f = g * j / (ko[w + 1] - ko[w] - 1);
    out[0] = f * mx; out[1] = f * my; out[2] = f * mz;
    return true;
  };
}
