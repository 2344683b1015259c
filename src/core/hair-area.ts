/**
 * The hair area (the paper §3.1): the scalp triangles that grow hair, each in one
 * of ten regions. It is plain data (triangle indices and region ids) so the UI can
 * edit it; `detectHairArea` proposes one for any head in the head frame.
 */
import type { HeadMesh } from './head-mesh.ts';
import { length3 } from './vec3.ts';

export const REGION_NAMES = [
  'fringe left', 'fringe right', 'top left', 'top right', 'crown',
  'side left', 'side right', 'back left', 'back right', 'nape',
] as const;
export const REGION_COUNT = REGION_NAMES.length;

export interface HairArea {
  /** Indices of hair triangles in the head mesh, ascending. */
  triangles: Uint32Array;
  /** Region id (index into REGION_NAMES) per entry of `triangles`. */
  regions: Uint8Array;
}

/** Centre of the cranium in the head frame, cm: the pole of the region layout. */
export const CRANIUM_CENTRE: readonly [number, number, number] = [0, 3, -0.5];

/**
 * Height (y, cm) of the hair line at azimuth phi (radians, 0 = front, +pi/2 = the
 * head's left, +X): high at the forehead, dipping at the temples, just above the
 * ears, then down to the nape. Sampled at these azimuths and interpolated.
 */
const HAIRLINE: readonly [number, number][] = [
  [0, 7.2], [0.45, 6.6], [0.8, 4.6], [1.15, 3.9], [1.45, 4.2], [1.85, 4.2], [2.2, 0.5], [2.6, -3.6], [Math.PI, -5.2],
];

export function hairlineHeight(phi: number): number {
  const a = Math.abs(phi);
  for (let i = 1; i < HAIRLINE.length; i++) {
    if (a <= HAIRLINE[i][0]) {
      const [a0, y0] = HAIRLINE[i - 1], [a1, y1] = HAIRLINE[i];
      const t = (a - a0) / (a1 - a0);
      // Smoothstep between samples keeps the line free of kinks.
      return y0 + (y1 - y0) * t * t * (3 - 2 * t);
    }
  }
  return HAIRLINE[HAIRLINE.length - 1][1];
}

/** Region of a scalp point in the head frame (cm). */
export function regionOf(x: number, y: number, z: number): number {
  const dx = x - CRANIUM_CENTRE[0], dy = y - CRANIUM_CENTRE[1], dz = z - CRANIUM_CENTRE[2];
  const phi = Math.atan2(dx, dz);
  const elevation = Math.atan2(dy, Math.sqrt(dx * dx + dz * dz));
  const a = Math.abs(phi);
  const left = dx >= 0 ? 0 : 1;
  const deg = Math.PI / 180;
  if (a < 40 * deg && elevation < 62 * deg) return 0 + left;
  // The crown lies behind and below the top; the top cap itself is split left and right.
  if (elevation >= 66 * deg) return 2 + left;
  if (a > 135 * deg && elevation >= 25 * deg) return 4;
  if (elevation >= 55 * deg) return 2 + left;
  if (a < 105 * deg) return 5 + left;
  if (elevation < 0) return 9;
  return 7 + left;
}

/**
 * Proposes the hair area of a head in the head frame: triangles above the hair
 * line that face outward from the cranium (up, sideways or back), so the face,
 * ears and neck stay bare.
 */
export function detectHairArea(head: HeadMesh): HairArea {
  const p = head.positions, idx = head.indices;
  const tris: number[] = [];
  const regions: number[] = [];
  for (let t = 0; t < idx.length / 3; t++) {
    const a = idx[t * 3] * 3, b = idx[t * 3 + 1] * 3, c = idx[t * 3 + 2] * 3;
    const x = (p[a] + p[b] + p[c]) / 3, y = (p[a + 1] + p[b + 1] + p[c + 1]) / 3, z = (p[a + 2] + p[b + 2] + p[c + 2]) / 3;
    const dx = x - CRANIUM_CENTRE[0], dy = y - CRANIUM_CENTRE[1], dz = z - CRANIUM_CENTRE[2];
    if (y < hairlineHeight(Math.atan2(dx, dz))) continue;
    // Face normal against the direction from the cranium centre: skin folds and ear backs face away.
    const ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
    const vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const nl = length3(nx, ny, nz), dl = length3(dx, dy, dz);
    if (nl === 0 || (nx * dx + ny * dy + nz * dz) / (nl * dl) < 0.35) continue;
    tris.push(t);
    regions.push(regionOf(x, y, z));
  }
  return { triangles: Uint32Array.from(tris), regions: Uint8Array.from(regions) };
}

/** Surface area of each hair triangle (cm²). */
export function hairTriangleAreas(head: HeadMesh, area: HairArea): Float64Array {
  const p = head.positions, idx = head.indices;
  const out = new Float64Array(area.triangles.length);
  for (let i = 0; i < area.triangles.length; i++) {
    const t = area.triangles[i] * 3;
    const a = idx[t] * 3, b = idx[t + 1] * 3, c = idx[t + 2] * 3;
    const ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
    const vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
    out[i] = 0.5 * length3(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx);
  }
  return out;
}

/** Total hair area, cm². */
export function hairAreaCm2(head: HeadMesh, area: HairArea): number {
  let total = 0;
  for (const a of hairTriangleAreas(head, area)) total += a;
  return total;
}

/** Checks that an area refers to real triangles of `head` with valid regions; throws naming the field. */
export function validateHairArea(head: HeadMesh, area: HairArea): void {
  const n = head.indices.length / 3;
  if (area.triangles.length !== area.regions.length) throw new Error(`hair area: ${area.triangles.length} triangles but ${area.regions.length} regions`);
  if (area.triangles.length === 0) throw new Error('hair area: no triangles');
  for (let i = 0; i < area.triangles.length; i++) {
    if (area.triangles[i] >= n) throw new Error(`hair area: triangle ${area.triangles[i]} does not exist (the head has ${n})`);
    if (area.regions[i] >= REGION_COUNT) throw new Error(`hair area: region ${area.regions[i]} is not one of the ${REGION_COUNT}`);
  }
}
