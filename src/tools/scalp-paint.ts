/**
 * Editing the hair area with a brush (the paper §3.1, done by hand): triangles
 * whose centre lies within the brush are painted into the hair area (with a
 * region), out of it, or given another region. The area is kept as one entry per
 * head triangle (-1: bare skin) while it is edited.
 */
import type { HeadMesh } from '../core/head-mesh.ts';
import type { HairArea } from '../core/hair-area.ts';
import { regionOf } from '../core/hair-area.ts';
import type { Vec3 } from '../core/vec3.ts';
import type { Groom } from './groom.ts';
import { selectionMask, type SelectionSpec } from './selection.ts';

/**
 * Per head triangle, 1 where hair grows that a dab must not take away: locked
 * hair, and with a selection, the hair outside it.
 */
export function heldTriangles(groom: Groom, triangles: number, selection?: SelectionSpec): Uint8Array {
  const held = new Uint8Array(triangles), model = groom.model;
  const selected = selection ? selectionMask(groom, selection) : null;
  for (let w = 0; w < groom.locked.length; w++) {
    if (!groom.locked[w] && (!selected || selected[w])) continue;
    for (let i = model.wispOffsets[w]; i < model.wispOffsets[w + 1]; i++) held[model.growth.triangle[model.pore[i]]] = 1;
  }
  return held;
}

/** Per head triangle: its region, or -1 where no hair grows. */
export function regionPerTriangle(head: HeadMesh, area: HairArea): Int8Array {
  const out = new Int8Array(head.indices.length / 3).fill(-1);
  area.triangles.forEach((t, i) => { out[t] = area.regions[i]; });
  return out;
}

export function hairAreaOf(perTriangle: Int8Array): HairArea {
  const triangles: number[] = [], regions: number[] = [];
  perTriangle.forEach((r, t) => { if (r >= 0) { triangles.push(t); regions.push(r); } });
  return { triangles: Uint32Array.from(triangles), regions: Uint8Array.from(regions) };
}

/**
 * Paints the triangles whose centre lies within `radius` of `centre`:
 * 'add' grows hair there, 'remove' leaves the skin bare, 'region' moves hair triangles
 * already there into another region. The region is `region`, or without one the
 * region the head's layout gives each triangle (regionOf).
 * Triangles `keep` marks (1 per head triangle) stay as they are.
 * Returns how many triangles changed.
 */
export function paintScalp(head: HeadMesh, perTriangle: Int8Array, mode: 'add' | 'remove' | 'region', centre: Vec3, radius: number, region?: number, keep?: Uint8Array): number {
  const p = head.positions, idx = head.indices, r2 = radius * radius;
  let changed = 0;
  for (let t = 0; t < perTriangle.length; t++) {
    const a = idx[t * 3] * 3, b = idx[t * 3 + 1] * 3, c = idx[t * 3 + 2] * 3;
    const x = (p[a] + p[b] + p[c]) / 3, y = (p[a + 1] + p[b + 1] + p[c + 1]) / 3, z = (p[a + 2] + p[b + 2] + p[c + 2]) / 3;
    if ((x - centre[0]) ** 2 + (y - centre[1]) ** 2 + (z - centre[2]) ** 2 > r2 || keep?.[t]) continue;
    const before = perTriangle[t];
    if (mode === 'remove') perTriangle[t] = -1;
    else if (mode === 'add') perTriangle[t] = before >= 0 ? before : region ?? regionOf(x, y, z);
    else if (before >= 0) perTriangle[t] = region ?? regionOf(x, y, z);
    if (perTriangle[t] !== before) changed++;
  }
  return changed;
}
