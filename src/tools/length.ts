/**
 * Grow / shrink (Blender's Grow/Shrink): each wisp within the reach changes its
 * length by `rate` cm a step times the falloff at its key node nearest the
 * brush. No node comes or goes, and nothing is cut: the wisp's length scale
 * (HairModel.lengthScale) changes, so its strands and their cuts change in
 * proportion, and its key hair is laid out anew with the new segment length.
 * Growing continues the hair straight along its tip's direction; shrinking
 * either trims it along its own path or scales its whole shape toward the root.
 * The scissors stay the tool for an exact cut.
 */
import { followTheLeader } from '../core/follow-the-leader.ts';
import { keySegment } from '../core/hair-model.ts';
import { PARAM_RANGES } from '../core/params.ts';
import { walkPolyline } from '../core/walk-curve.ts';
import type { Groom } from './groom.ts';
import { setLengthScale, touchWisp } from './groom.ts';
import type { StrokeStep, WispAmount } from './stroke-context.ts';
import type { ToolParams } from './tool-params.ts';
import { wispWeight } from './wisp-reach.ts';

/** Centimetres wisp w grows this step (below 0: shrinks). */
export function lengthAmount(s: StrokeStep, params: ToolParams<'length'>): WispAmount {
  return (w) => params.rate * wispWeight(s.groom, w, s.sample.position, params.radius, params.falloff);
}

/** Changes the length of each of `wisps` by amount(w) cm, its key hair within the model's limits; returns how many changed. */
export function applyLength(groom: Groom, wisps: ArrayLike<number>, amount: WispAmount, shrink: ToolParams<'length'>['shrink']): number {
  const { model, params } = groom;
  const keys = model.keys, ko = keys.offsets();
  const { min, max } = PARAM_RANGES.length;
  let changed = 0;
  for (let k = 0; k < wisps.length; k++) {
    const w = wisps[k], d = amount(w);
    if (d === 0) continue;
    const before = params.length * model.lengthScale[w];
    const after = Math.min(max, Math.max(min, before + d));
    if (after === before) continue;
    touchWisp(groom, w);
    setLengthScale(groom, w, after / params.length);
    const first = ko[w], count = ko[w + 1] - first, segment = keySegment(model, w, params.length, params.segments);
    const kp = keys.positionsForWrite();
    if (after < before && shrink === 'scale') {
      const f = after / before, o = first * 3;
      for (let j = o + 3; j < (first + count) * 3; j += 3) {
        for (let c = 0; c < 3; c++) kp[j + c] = kp[o + c] + (kp[j + c] - kp[o + c]) * f;
      }
    } else {
      // The hair's path as it was, continued straight past the tip.
      const path = Float64Array.from(kp.subarray(first * 3, (first + count) * 3));
      walkPolyline(kp, first, count, segment, path, count);
    }
    followTheLeader(kp, first, count, segment, groom.prepared.buffers);
    changed++;
  }
  return changed;
}
