/**
 * Puff: lifts the hair near its roots off the scalp, for volume (Blender's
 * Puff). Every key node of a wisp within the reach (weighed by the falloff at
 * its node nearest the pointer) moves toward where it would be if the hair rose
 * straight along the scalp's normal at its root, by `strength` times that weight
 * times (1 - t)², t its share of the way from root to tip: the root's end turns
 * most. Follow-the-leader then keeps the lengths.
 */
import { keySegment } from '../core/hair-model.ts';
import type { KeyField } from './key-field.ts';
import type { StrokeStep } from './stroke-context.ts';
import type { ToolParams } from './tool-params.ts';
import { wispWeight } from './wisp-reach.ts';

export function puffField(s: StrokeStep, params: ToolParams<'puff'>): KeyField {
  const { groom } = s;
  const model = groom.model, kp = model.keys.positions(), ko = model.keys.offsets(), normals = model.growth.normals;
  // Per wisp, found at the field's first call for it (its node 1, before any node moves): its weight, root and normal.
  let held = -1, weight = 0, segment = 0, rx = 0, ry = 0, rz = 0, nx = 0, ny = 0, nz = 0;
  return (x, y, z, w, j, out) => {
    if (held !== w) {
      held = w;
      weight = params.strength * wispWeight(groom, w, s.sample.position, params.radius, params.falloff);
      const o = ko[w] * 3, n = model.pore[model.wispOffsets[w]] * 3;
      rx = kp[o]; ry = kp[o + 1]; rz = kp[o + 2];
      nx = normals[n]; ny = normals[n + 1]; nz = normals[n + 2];
      segment = keySegment(model, w, groom.params.length, groom.params.segments);
    }
    if (weight === 0 || (nx === 0 && ny === 0 && nz === 0)) return false;
    const t = j / (ko[w + 1] - ko[w] - 1), f = weight * (1 - t) * (1 - t);
    if (f === 0) return false;
    const h = j * segment;
    out[0] = f * (rx + nx * h - x); out[1] = f * (ry + ny * h - y); out[2] = f * (rz + nz * h - z);
    return true;
  };
}
