/**
 * The comb (the paper §4.1.2, Eq. 1): a constant influence vector along the
 * stroke, alpha times the comb's motion, given to every key-hair node within the
 * reach of the comb's path over this step (a capsule), scaled by the falloff.
 * Applied root to tip with follow-the-leader, so repeated strokes lay the hair
 * along the stroke.
 */
import type { KeyField } from './key-field.ts';
import { falloffWeight } from './falloff.ts';
import type { StrokeStep } from './stroke-context.ts';
import type { ToolParams } from './tool-params.ts';

/** The comb's field for this step; null when the comb has not moved. */
export function combField(s: StrokeStep, params: ToolParams<'comb'>): KeyField | null {
  if (!s.previous) return null;
  const [ax, ay, az] = s.previous.position, [bx, by, bz] = s.sample.position;
  const mx = bx - ax, my = by - ay, mz = bz - az;
  const mm = mx * mx + my * my + mz * mz;
  if (mm === 0) return null;
  const r = params.radius, r2 = r * r, alpha = params.strength, falloff = params.falloff;
  return (x, y, z, _w, _j, out) => {
    // Distance to the step's segment.
    const t = Math.min(1, Math.max(0, ((x - ax) * mx + (y - ay) * my + (z - az) * mz) / mm));
    const dx = x - ax - t * mx, dy = y - ay - t * my, dz = z - az - t * mz;
    const d2 = dx * dx + dy * dy + dz * dz;
    if (d2 >= r2) return false;
    const f = alpha * falloffWeight(falloff, Math.sqrt(d2) / r);
    if (f === 0) return false;
    out[0] = f * mx; out[1] = f * my; out[2] = f * mz;
    return true;
  };
}
