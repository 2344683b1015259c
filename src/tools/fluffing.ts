/**
 * Fluffing (the paper §4.1.6): seeded noise vectors that undo a too-neat look.
 * Every key-hair node within the reach gets a vector of uniformly random direction
 * and a magnitude uniformly in [min, max] (times the falloff, which is constant by
 * default so the bounds hold exactly). The noise depends on the seed, the step,
 * the wisp's root position and the node, so it is the same on replay and does
 * not depend on which other hair is selected.
 */
import { hashUniform } from '../core/random.ts';
import type { KeyField } from './key-field.ts';
import { falloffWeight } from './falloff.ts';
import type { StrokeStep } from './stroke-context.ts';
import type { ToolParams } from './tool-params.ts';

/** A noise vector with |v| in [min, max] written into out, from four integers. */
export function noiseVector(seed: number, step: number, anchor: number, node: number, min: number, max: number, out: Float64Array): Float64Array {
  const u = hashUniform(seed, step, anchor, node * 3), v = hashUniform(seed, step, anchor, node * 3 + 1), m = hashUniform(seed, step, anchor, node * 3 + 2);
  const z = 2 * u - 1, phi = 2 * Math.PI * v, s = Math.sqrt(1 - z * z);
  const mag = min + (max - min) * m;
  out[0] = mag * s * Math.cos(phi); out[1] = mag * s * Math.sin(phi); out[2] = mag * z;
  return out;
}

/** An integer naming a wisp by its root position (0.1 mm grid), not by its index. */
function rootAnchor(x: number, y: number, z: number): number {
  return Math.imul(Math.round(x * 100) | 0, 73856093) ^ Math.imul(Math.round(y * 100) | 0, 19349663) ^ Math.imul(Math.round(z * 100) | 0, 83492791);
}

export function fluffField(s: StrokeStep, params: ToolParams<'fluff'>): KeyField {
  const [px, py, pz] = s.sample.position;
  const r = params.radius, r2 = r * r;
  const lo = Math.min(params.min, params.max), hi = Math.max(params.min, params.max);
  const kp = s.groom.model.keys.positions(), ko = s.groom.model.keys.offsets();
  return (x, y, z, w, j, out) => {
    const d2 = (x - px) ** 2 + (y - py) ** 2 + (z - pz) ** 2;
    if (d2 >= r2) return false;
    const f = falloffWeight(params.falloff, Math.sqrt(d2) / r);
    if (f === 0) return false;
    const o = ko[w] * 3;
    noiseVector(params.seed, s.step, rootAnchor(kp[o], kp[o + 1], kp[o + 2]), j, lo, hi, out);
    out[0] *= f; out[1] *= f; out[2] *= f;
    return true;
  };
}
