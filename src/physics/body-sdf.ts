/**
 * The body as a signed distance field on a grid, built once per head: negative
 * inside, positive outside, cm. Distances are exact (three-mesh-bvh's closest
 * distance to the nearest triangle) in a band around the skin and clamped to ±BAND beyond it; the sign of
 * every cell comes from the parity of one upward ray per grid column, which is
 * exact for the open cut at the bottom of a bust. The simulation collides hair
 * against it; the contour buffers stay the check after each step.
 */
import { BufferAttribute, BufferGeometry, DoubleSide, Ray, Vector3 } from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import type { HeadMesh } from '../core/head-mesh.ts';
import { meshBounds } from '../core/head-mesh.ts';

/** Grid cell, cm: fine enough for the ears and the nose, cheap to build. */
const CELL = 0.5;
/** Distances beyond this are clamped, cm: deeper points have no gradient and leave by the contour buffers. */
export const BAND = 1;

export interface BodySdf {
  cell: number;
  inverseCell: number;
  /** Position of the centre of cell (0, 0, 0), and the cell counts. */
  min: [number, number, number];
  nx: number;
  ny: number;
  nz: number;
  /** Signed distance at cell centres: ix + nx (iy + ny iz). */
  distance: Float32Array;
  /** The field's steepest slope, per cm: a point at distance d from where the field is D is at least D - slope d. */
  slope: number;
}

const built = new WeakMap<HeadMesh, BodySdf>();

/** The head's field, built on first use and kept with the head. */
export function bodySdf(head: HeadMesh): BodySdf {
  let sdf = built.get(head);
  if (!sdf) { sdf = buildBodySdf(head); built.set(head, sdf); }
  return sdf;
}

export function buildBodySdf(head: HeadMesh, cell = CELL): BodySdf {
  const b = meshBounds(head.positions);
  const pad = BAND + cell;
  const min: [number, number, number] = [b[0] - pad, b[1] - pad, b[2] - pad];
  const nx = Math.ceil((b[3] - b[0] + 2 * pad) / cell) + 1;
  const ny = Math.ceil((b[4] - b[1] + 2 * pad) / cell) + 1;
  const nz = Math.ceil((b[5] - b[2] + 2 * pad) / cell) + 1;
  const distance = new Float32Array(nx * ny * nz).fill(BAND);
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(head.positions, 3));
  g.setIndex(new BufferAttribute(head.indices.slice(), 1));
  const bvh = new MeshBVH(g);

  // Every cell within BAND of a triangle's bounds takes its distance to the triangle; the least wins.
  const pos = head.positions, idx = head.indices, reach = Math.ceil(BAND / cell);
  for (let t = 0; t < idx.length; t += 3) {
    const a = idx[t] * 3, b1 = idx[t + 1] * 3, c1 = idx[t + 2] * 3;
    const x0 = Math.min(pos[a], pos[b1], pos[c1]), x1 = Math.max(pos[a], pos[b1], pos[c1]);
    const y0 = Math.min(pos[a + 1], pos[b1 + 1], pos[c1 + 1]), y1 = Math.max(pos[a + 1], pos[b1 + 1], pos[c1 + 1]);
    const z0 = Math.min(pos[a + 2], pos[b1 + 2], pos[c1 + 2]), z1 = Math.max(pos[a + 2], pos[b1 + 2], pos[c1 + 2]);
    const i0 = Math.max(0, Math.floor((x0 - min[0]) / cell) - reach + 1), i1 = Math.min(nx - 1, Math.ceil((x1 - min[0]) / cell) + reach - 1);
    const j0 = Math.max(0, Math.floor((y0 - min[1]) / cell) - reach + 1), j1 = Math.min(ny - 1, Math.ceil((y1 - min[1]) / cell) + reach - 1);
    const k0 = Math.max(0, Math.floor((z0 - min[2]) / cell) - reach + 1), k1 = Math.min(nz - 1, Math.ceil((z1 - min[2]) / cell) + reach - 1);
    // A cell whose distance the triangle's bounding sphere cannot beat (by a little, for rounding) is left
    // alone: most are, once their neighbours' triangles are in.
    const sx = (x0 + x1) / 2, sy = (y0 + y1) / 2, sz = (z0 + z1) / 2, r = Math.hypot(x1 - sx, y1 - sy, z1 - sz) + 1e-4;
    for (let k = k0; k <= k1; k++) for (let j = j0; j <= j1; j++) for (let i = i0; i <= i1; i++) {
      const cc = i + nx * (j + ny * k), px = min[0] + i * cell, py = min[1] + j * cell, pz = min[2] + k * cell;
      const beat = r + distance[cc], ex = px - sx, ey = py - sy, ez = pz - sz;
      if (ex * ex + ey * ey + ez * ez >= beat * beat) continue;
      const d = pointTriangleDistance(px, py, pz, pos, a, b1, c1);
      if (d < distance[cc]) distance[cc] = d;
    }
  }

  // Sign: a cell centre is inside when an odd number of crossings lie above it in its column.
  const ray = new Ray(new Vector3(), new Vector3(0, 1, 0));
  for (let k = 0; k < nz; k++) for (let i = 0; i < nx; i++) {
    ray.origin.set(min[0] + i * cell, min[1] - cell, min[2] + k * cell);
    const ys = bvh.raycast(ray, DoubleSide).map((h) => h.point.y).sort((a, c) => a - c);
    let above = ys.length, next = 0;
    for (let j = 0; j < ny; j++) {
      const y = min[1] + j * cell;
      while (next < ys.length && ys[next] <= y) { next++; above--; }
      if (above % 2 === 1) distance[i + nx * (j + ny * k)] *= -1;
    }
  }
  // Trilinear, the field's slope along an axis is at most the largest step between neighbours along it.
  let step = 0;
  for (let k = 0; k < nz; k++) for (let j = 0; j < ny; j++) for (let i = 0; i < nx; i++) {
    const c = i + nx * (j + ny * k), v = distance[c];
    if (i + 1 < nx) step = Math.max(step, Math.abs(distance[c + 1] - v));
    if (j + 1 < ny) step = Math.max(step, Math.abs(distance[c + nx] - v));
    if (k + 1 < nz) step = Math.max(step, Math.abs(distance[c + nx * ny] - v));
  }
  return { cell, inverseCell: 1 / cell, min, nx, ny, nz, distance, slope: Math.sqrt(3) * step / cell };
}

/**
 * Trilinear distance at (x, y, z) and its gradient (not normalised) in out[0..2];
 * BAND outside the grid, with a zero gradient.
 */
export function sampleSdf(sdf: BodySdf, x: number, y: number, z: number, out: Float64Array): number {
  const fx = (x - sdf.min[0]) * sdf.inverseCell, fy = (y - sdf.min[1]) * sdf.inverseCell, fz = (z - sdf.min[2]) * sdf.inverseCell;
  const { nx, ny, nz } = sdf;
  if (!(fx >= 0 && fy >= 0 && fz >= 0 && fx < nx - 1 && fy < ny - 1 && fz < nz - 1)) { out[0] = out[1] = out[2] = 0; return BAND; }
  const i = fx | 0, j = fy | 0, k = fz | 0;
  const tx = fx - i, ty = fy - j, tz = fz - k;
  const d = sdf.distance, c = i + nx * (j + ny * k), sy = nx, sz = nx * ny;
  const d000 = d[c], d100 = d[c + 1], d010 = d[c + sy], d110 = d[c + sy + 1];
  const d001 = d[c + sz], d101 = d[c + sz + 1], d011 = d[c + sz + sy], d111 = d[c + sz + sy + 1];
  const x00 = d000 + (d100 - d000) * tx, x10 = d010 + (d110 - d010) * tx;
  const x01 = d001 + (d101 - d001) * tx, x11 = d011 + (d111 - d011) * tx;
  const y0 = x00 + (x10 - x00) * ty, y1 = x01 + (x11 - x01) * ty;
  const gx0 = (d100 - d000) + (d110 - d010 - d100 + d000) * ty, gx1 = (d101 - d001) + (d111 - d011 - d101 + d001) * ty;
  out[0] = gx0 + (gx1 - gx0) * tz;
  out[1] = (x10 - x00) + ((x11 - x01) - (x10 - x00)) * tz;
  out[2] = y1 - y0;
  return y0 + (y1 - y0) * tz;
}

/** Distance from (px, py, pz) to the triangle of vertices a, b, c (offsets into `pos`): Ericson's closest point by Voronoi regions. */
function pointTriangleDistance(px: number, py: number, pz: number, pos: Float32Array, a: number, b: number, c: number): number {
  const ax = pos[a], ay = pos[a + 1], az = pos[a + 2];
  const abx = pos[b] - ax, aby = pos[b + 1] - ay, abz = pos[b + 2] - az;
  const acx = pos[c] - ax, acy = pos[c + 1] - ay, acz = pos[c + 2] - az;
  const apx = px - ax, apy = py - ay, apz = pz - az;
  const d1 = abx * apx + aby * apy + abz * apz, d2 = acx * apx + acy * apy + acz * apz;
  let qx: number, qy: number, qz: number;
  if (d1 <= 0 && d2 <= 0) { qx = ax; qy = ay; qz = az; } else {
    const bpx = px - pos[b], bpy = py - pos[b + 1], bpz = pz - pos[b + 2];
    const d3 = abx * bpx + aby * bpy + abz * bpz, d4 = acx * bpx + acy * bpy + acz * bpz;
    const cpx = px - pos[c], cpy = py - pos[c + 1], cpz = pz - pos[c + 2];
    const d5 = abx * cpx + aby * cpy + abz * cpz, d6 = acx * cpx + acy * cpy + acz * cpz;
    const vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
    if (d3 >= 0 && d4 <= d3) { qx = pos[b]; qy = pos[b + 1]; qz = pos[b + 2]; }
    else if (d6 >= 0 && d5 <= d6) { qx = pos[c]; qy = pos[c + 1]; qz = pos[c + 2]; }
    else if (vc <= 0 && d1 >= 0 && d3 <= 0) { const v = d1 / (d1 - d3); qx = ax + abx * v; qy = ay + aby * v; qz = az + abz * v; }
    else if (vb <= 0 && d2 >= 0 && d6 <= 0) { const w = d2 / (d2 - d6); qx = ax + acx * w; qy = ay + acy * w; qz = az + acz * w; }
    else if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
      const w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
      qx = pos[b] + (pos[c] - pos[b]) * w; qy = pos[b + 1] + (pos[c + 1] - pos[b + 1]) * w; qz = pos[b + 2] + (pos[c + 2] - pos[b + 2]) * w;
    } else {
      const den = 1 / (va + vb + vc), v = vb * den, w = vc * den;
      qx = ax + abx * v + acx * w; qy = ay + aby * v + acy * w; qz = az + abz * v + acz * w;
    }
  }
  const dx = px - qx, dy = py - qy, dz = pz - qz;
  return Math.sqrt(dx * dx + dy * dy + dz * dz);
}
