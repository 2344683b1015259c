/**
 * The paper's body contour buffers (§3.4): the outermost depth of the body seen
 * from five directions, Up (+Y), Left (-X), Right (+X), Front (+Z) and Back (-Z),
 * built once from the head mesh. A point lies inside the body only if it is
 * inside all five depth bounds; it is moved out along the axis where it is
 * nearest to leaving. The five bounds together contain the body (a depth hull),
 * so a point the buffers call outside is outside the mesh, up to one cell.
 */
import type { HeadMesh } from './head-mesh.ts';
import { meshBounds } from './head-mesh.ts';

/** Distance kept between hair and skin, cm. */
export const SKIN_MARGIN = 0.05;

export interface ContourBuffers {
  /** Cell size, cm, and its inverse. */
  cell: number;
  inverseCell: number;
  /** Grid origin (cell centre 0) and cell counts along x, y, z. */
  min: [number, number, number];
  dims: [number, number, number];
  /** Max y over (x, z): index ix + iz * nx. */
  up: Float32Array;
  /** Min x over (y, z) (seen from -X): index iy + iz * ny. */
  left: Float32Array;
  /** Max x over (y, z). */
  right: Float32Array;
  /** Max z over (x, y): index ix + iy * nx. */
  front: Float32Array;
  /** Min z over (x, y). */
  back: Float32Array;
  /**
   * One bit per cell (ix + nx (iy + ny iz)): set where some point of the cell may be
   * inside all five bounds. Most hair nodes are far from the body, and this lets
   * them leave after one lookup.
   */
  occupied: Uint32Array;
}

/** Builds the buffers with `resolution` cells along the body's longest side. */
export function buildContourBuffers(head: HeadMesh, resolution = 256): ContourBuffers {
  const b = meshBounds(head.positions);
  const extent = Math.max(b[3] - b[0], b[4] - b[1], b[5] - b[2]);
  const cell = extent / resolution;
  const min: [number, number, number] = [b[0] - 2 * cell, b[1] - 2 * cell, b[2] - 2 * cell];
  const dims: [number, number, number] = [0, 1, 2].map((k) => Math.ceil((b[k + 3] - b[k]) / cell) + 5) as [number, number, number];
  const [nx, ny, nz] = dims;
  const buffers: ContourBuffers = {
    cell, inverseCell: 1 / cell, min, dims,
    up: new Float32Array(nx * nz).fill(-Infinity),
    left: new Float32Array(ny * nz).fill(Infinity),
    right: new Float32Array(ny * nz).fill(-Infinity),
    front: new Float32Array(nx * ny).fill(-Infinity),
    back: new Float32Array(nx * ny).fill(Infinity),
    occupied: new Uint32Array(Math.ceil(nx * ny * nz / 32)),
  };
  // Each buffer is a z-buffer of the mesh along one axis: (u, v) are the plane axes, w the depth axis.
  rasterize(head, buffers, 0, 2, 1, buffers.up, null);
  rasterize(head, buffers, 1, 2, 0, buffers.right, buffers.left);
  rasterize(head, buffers, 0, 1, 2, buffers.front, buffers.back);
  // Widen each bound by one cell so that lookups between cell centres stay conservative.
  dilate(buffers.up, nx, nz, 1);
  dilate(buffers.right, ny, nz, 1);
  dilate(buffers.left, ny, nz, -1);
  dilate(buffers.front, nx, ny, 1);
  dilate(buffers.back, nx, ny, -1);
  markOccupied(buffers);
  return buffers;
}

/** Sets the bit of every cell that any of its points could be inside (the cell's whole extent is tested). */
function markOccupied(buf: ContourBuffers): void {
  const { cell, min, dims, occupied } = buf;
  const [nx, ny, nz] = dims;
  const h = cell / 2;
  for (let iz = 0; iz < nz; iz++) {
    const z = min[2] + iz * cell;
    for (let iy = 0; iy < ny; iy++) {
      const y = min[1] + iy * cell;
      const kyz = iy + iz * ny;
      const right = buf.right[kyz], left = buf.left[kyz];
      if (!(right > left)) continue;
      for (let ix = 0; ix < nx; ix++) {
        const x = min[0] + ix * cell;
        if (!(y - h < buf.up[ix + iz * nx] && x - h < right && x + h > left)) continue;
        const kxy = ix + iy * nx;
        if (!(z - h < buf.front[kxy] && z + h > buf.back[kxy])) continue;
        const bit = ix + nx * (iy + ny * iz);
        occupied[bit >>> 5] |= 1 << (bit & 31);
      }
    }
  }
}

function rasterize(head: HeadMesh, buf: ContourBuffers, u: number, v: number, w: number, maxOut: Float32Array, minOut: Float32Array | null): void {
  const p = head.positions, idx = head.indices;
  const { cell, min, dims } = buf;
  const nu = dims[u], nv = dims[v];
  const inv = 1 / cell;
  for (let t = 0; t < idx.length; t += 3) {
    const a = idx[t] * 3, bb = idx[t + 1] * 3, c = idx[t + 2] * 3;
    // Triangle in grid units of the (u, v) plane.
    const au = (p[a + u] - min[u]) * inv, av = (p[a + v] - min[v]) * inv, aw = p[a + w];
    const bu = (p[bb + u] - min[u]) * inv, bv = (p[bb + v] - min[v]) * inv, bw = p[bb + w];
    const cu = (p[c + u] - min[u]) * inv, cv = (p[c + v] - min[v]) * inv, cw = p[c + w];
    // Vertices always count, so slivers thinner than a cell are not lost.
    splat(maxOut, minOut, nu, au, av, aw);
    splat(maxOut, minOut, nu, bu, bv, bw);
    splat(maxOut, minOut, nu, cu, cv, cw);
    const det = (bu - au) * (cv - av) - (cu - au) * (bv - av);
    if (Math.abs(det) < 1e-12) continue;
    const u0 = Math.max(0, Math.ceil(Math.min(au, bu, cu))), u1 = Math.min(nu - 1, Math.floor(Math.max(au, bu, cu)));
    const v0 = Math.max(0, Math.ceil(Math.min(av, bv, cv))), v1 = Math.min(nv - 1, Math.floor(Math.max(av, bv, cv)));
    const invDet = 1 / det;
    for (let iv = v0; iv <= v1; iv++) {
      for (let iu = u0; iu <= u1; iu++) {
        const l1 = ((iu - au) * (cv - av) - (cu - au) * (iv - av)) * invDet;
        const l2 = ((bu - au) * (iv - av) - (iu - au) * (bv - av)) * invDet;
        const l0 = 1 - l1 - l2;
        if (l0 < -1e-9 || l1 < -1e-9 || l2 < -1e-9) continue;
        const depth = l0 * aw + l1 * bw + l2 * cw;
        const k = iu + iv * nu;
        if (depth > maxOut[k]) maxOut[k] = depth;
        if (minOut && depth < minOut[k]) minOut[k] = depth;
      }
    }
  }
}

function splat(maxOut: Float32Array, minOut: Float32Array | null, nu: number, gu: number, gv: number, depth: number): void {
  const k = Math.round(gu) + Math.round(gv) * nu;
  if (depth > maxOut[k]) maxOut[k] = depth;
  if (minOut && depth < minOut[k]) minOut[k] = depth;
}

/** 3x3 max (sign 1) or min (sign -1) filter; empty cells stay empty unless a neighbour has body. */
function dilate(buf: Float32Array, nu: number, nv: number, sign: 1 | -1): void {
  const src = buf.slice();
  for (let iv = 0; iv < nv; iv++) {
    for (let iu = 0; iu < nu; iu++) {
      let best = src[iu + iv * nu] * sign;
      for (let dv = -1; dv <= 1; dv++) {
        const jv = iv + dv;
        if (jv < 0 || jv >= nv) continue;
        for (let du = -1; du <= 1; du++) {
          const ju = iu + du;
          if (ju < 0 || ju >= nu) continue;
          const x = src[ju + jv * nu] * sign;
          if (x > best) best = x;
        }
      }
      buf[iu + iv * nu] = best * sign;
    }
  }
}

/**
 * Moves every point of `points` in [first, last) that lies inside the body out
 * along its outward vector, to `margin` cm beyond the surface. Returns how many moved.
 */
export function resolveCollisions(buf: ContourBuffers, points: Float32Array, first = 0, last = points.length / 3, margin = 0.05): number {
  let moved = 0;
  for (let i = first; i < last; i++) if (pushOut(buf, points, i, margin)) moved++;
  return moved;
}

/** Pushes point i of `points` out of the body; true when it was inside. */
export function pushOut(buf: ContourBuffers, points: Float32Array, i: number, margin: number): boolean {
  const inv = buf.inverseCell, min = buf.min, dims = buf.dims;
  const nx = dims[0], ny = dims[1], nz = dims[2];
  const x = points[i * 3], y = points[i * 3 + 1], z = points[i * 3 + 2];
  // Nearest cell; truncation maps points just below the grid to its empty border cells, which is the same answer.
  const ix = ((x - min[0]) * inv + 0.5) | 0, iy = ((y - min[1]) * inv + 0.5) | 0, iz = ((z - min[2]) * inv + 0.5) | 0;
  if (!(ix >= 0 && iy >= 0 && iz >= 0 && ix < nx && iy < ny && iz < nz)) return false;
  const bit = ix + nx * (iy + ny * iz);
  if ((buf.occupied[bit >>> 5] & (1 << (bit & 31))) === 0) return false;
  return pushOutOfCell(buf, points, i, margin, ix, iy, iz);
}

/**
 * pushOut past its first test, for loops that make that test themselves (with
 * the buffers' fields at hand): point i lies nearest cell (ix, iy, iz), which is occupied.
 */
export function pushOutOfCell(buf: ContourBuffers, points: Float32Array, i: number, margin: number, ix: number, iy: number, iz: number): boolean {
  const nx = buf.dims[0], ny = buf.dims[1];
  const x = points[i * 3], y = points[i * 3 + 1], z = points[i * 3 + 2];
  const up = buf.up[ix + iz * nx];
  const pu = up - y;
  if (!(pu > 0)) return false;
  const kyz = iy + iz * ny, kxy = ix + iy * nx;
  const pr = buf.right[kyz] - x, pl = x - buf.left[kyz];
  if (!(pr > 0 && pl > 0)) return false;
  const pf = buf.front[kxy] - z, pb = z - buf.back[kxy];
  if (!(pf > 0 && pb > 0)) return false;
  // Inside all five: leave through the nearest bound.
  let best = pu, axis = 1, dir = 1;
  if (pr < best) { best = pr; axis = 0; dir = 1; }
  if (pl < best) { best = pl; axis = 0; dir = -1; }
  if (pf < best) { best = pf; axis = 2; dir = 1; }
  if (pb < best) { best = pb; axis = 2; dir = -1; }
  points[i * 3 + axis] += dir * (best + margin);
  return true;
}

/** True when the point (x, y, z) lies inside the body according to the buffers. */
export function isInside(buf: ContourBuffers, x: number, y: number, z: number): boolean {
  scratch[0] = x; scratch[1] = y; scratch[2] = z;
  return pushOut(buf, scratch, 0, 0);
}
const scratch = new Float32Array(3);
