/**
 * Clump (Blender's Pinch), two ways:
 *  - 'key': draws the strands of each wisp within the reach toward its key hair.
 *    Strands follow their key hair at their root's offset, shrunk along the hair
 *    by the clump degree (core/wisp.ts); the brush changes the wisp's own clump
 *    (HairModel.clump) by `strength` times the falloff at its key node nearest
 *    the brush, a step, so the degree moves toward 1 (tips on the key hair), or
 *    toward -1 below 0. The key hairs stay where they are.
 *  - 'centre': moves the key nodes within the reach toward the brush's axis (the
 *    line through the sample along its direction), `strength` times the falloff
 *    of the way; follow-the-leader keeps the lengths.
 */
import type { KeyField } from './key-field.ts';
import { falloffWeight } from './falloff.ts';
import type { Groom } from './groom.ts';
import { setClump } from './groom.ts';
import type { StrokeStep, WispAmount } from './stroke-context.ts';
import type { ToolParams } from './tool-params.ts';
import { wispWeight } from './wisp-reach.ts';

/** The change of wisp w's clump this step ('key' mode). */
export function clumpAmount(s: StrokeStep, params: ToolParams<'clump'>): WispAmount {
  return (w) => params.strength * wispWeight(s.groom, w, s.sample.position, params.radius, params.falloff);
}

/** Changes the clump of each of `wisps` by amount(w), within -1..1; returns how many changed. */
export function applyClump(groom: Groom, wisps: ArrayLike<number>, amount: WispAmount): number {
  const clump = groom.model.clump;
  let changed = 0;
  for (let k = 0; k < wisps.length; k++) {
    const w = wisps[k], d = amount(w);
    if (d === 0) continue;
    const c = Math.min(1, Math.max(-1, clump[w] + d));
    if (c === clump[w]) continue;
    setClump(groom, w, c);
    changed++;
  }
  return changed;
}

/** The pull toward the brush's axis ('centre' mode). */
export function clumpCentreField(s: StrokeStep, params: ToolParams<'clump'>): KeyField {
  const [px, py, pz] = s.sample.position, [ax, ay, az] = s.sample.direction;
  const r = params.radius, r2 = r * r;
  return (x, y, z, _w, _j, out) => {
    const rx = x - px, ry = y - py, rz = z - pz;
    const d2 = rx * rx + ry * ry + rz * rz;
    if (d2 >= r2) return false;
    const f = params.strength * falloffWeight(params.falloff, Math.sqrt(d2) / r);
    if (f === 0) return false;
    // Toward the nearest point of the axis.
    const h = rx * ax + ry * ay + rz * az;
    out[0] = f * (h * ax - rx); out[1] = f * (h * ay - ry); out[2] = f * (h * az - rz);
    return true;
  };
}
