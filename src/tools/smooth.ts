/**
 * Smooth: relaxes kinks and noise along the hair (Laplacian smoothing). Each
 * key node within the reach moves `strength` times the falloff of the way toward
 * the mean of its two neighbours, as they were before the step; root and tip
 * stay, and follow-the-leader then gives the segments back their lengths.
 */
import type { KeyField } from './key-field.ts';
import { falloffWeight } from './falloff.ts';
import type { StrokeStep } from './stroke-context.ts';
import type { ToolParams } from './tool-params.ts';

export function smoothField(s: StrokeStep, params: ToolParams<'smooth'>): KeyField {
  const [px, py, pz] = s.sample.position;
  const r = params.radius, r2 = r * r;
  const keys = s.groom.model.keys, ko = keys.offsets();
  // The wisp's nodes as the step found them, copied at the field's first call for the wisp (its node 1), before any moves.
  let held = -1, before = new Float64Array(0);
  return (x, y, z, w, j, out) => {
    const count = ko[w + 1] - ko[w];
    if (held !== w) {
      held = w;
      if (before.length < count * 3) before = new Float64Array(count * 3);
      before.set(keys.positions().subarray(ko[w] * 3, ko[w + 1] * 3));
    }
    if (j >= count - 1) return false;
    const d2 = (x - px) ** 2 + (y - py) ** 2 + (z - pz) ** 2;
    if (d2 >= r2) return false;
    const f = params.strength * falloffWeight(params.falloff, Math.sqrt(d2) / r);
    if (f === 0) return false;
    const a = (j - 1) * 3, b = (j + 1) * 3;
    out[0] = f * ((before[a] + before[b]) / 2 - x);
    out[1] = f * ((before[a + 1] + before[b + 1]) / 2 - y);
    out[2] = f * ((before[a + 2] + before[b + 2]) / 2 - z);
    return true;
  };
}
