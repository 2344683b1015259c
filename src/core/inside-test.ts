/**
 * An exact point-in-mesh test by ray parity, on a BVH (three-mesh-bvh): a point
 * is inside when a ray from it crosses the surface an odd number of times. Three
 * rays vote, so a ray grazing an edge or leaving through an open bust bottom
 * cannot decide alone. Used to check collision, never inside it.
 *
 * Counting many points first sorts them through a voxel grid: a voxel that no
 * triangle's bounds touch is wholly inside or wholly outside, so one ray from
 * its centre decides all its points exactly; only points in voxels near the
 * surface cast their own rays. The centres are classified a column at a time,
 * by one upward ray per column counting the crossings above each centre.
 */
import { BufferAttribute, BufferGeometry, DoubleSide, Ray, Vector3 } from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import type { HeadMesh } from './head-mesh.ts';
import { meshBounds } from './head-mesh.ts';

/** Upward-leaning directions, away from the usual open cut at the bottom of a bust. */
const DIRECTIONS = [new Vector3(0.03, 1, 0.02), new Vector3(0.7, 0.7, 0.1), new Vector3(-0.3, 0.6, -0.74)].map((v) => v.normalize());

const OUTSIDE = 1, INSIDE = 2, NEAR = 3;

export class InsideTest {
  private readonly bvh: MeshBVH;
  private readonly bounds: number[];
  private readonly ray = new Ray();

  constructor(head: HeadMesh) {
    const g = new BufferGeometry();
    g.setAttribute('position', new BufferAttribute(head.positions, 3));
    g.setIndex(new BufferAttribute(head.indices.slice(), 1));
    this.bvh = new MeshBVH(g);
    this.bounds = meshBounds(head.positions);
  }

  isInside(x: number, y: number, z: number): boolean {
    const b = this.bounds;
    if (x < b[0] || y < b[1] || z < b[2] || x > b[3] || y > b[4] || z > b[5]) return false;
    let votes = 0;
    for (let k = 0; k < DIRECTIONS.length; k++) {
      this.ray.origin.set(x, y, z);
      this.ray.direction.copy(DIRECTIONS[k]);
      if (this.bvh.raycast(this.ray, DoubleSide).length % 2 === 1) votes++;
      // Two rays that agree are a majority: the third cannot change the answer.
      if (k === 1 && votes !== 1) break;
    }
    return votes >= 2;
  }

  /** Number of points (xyz triples) inside the mesh; with strand `offsets`, each strand's first point (its root, on the skin) is skipped. */
  countInside(points: Float32Array, offsets?: Uint32Array): number {
    const grid = this.voxels();
    const { cell, nx, ny, nz } = grid;
    const b = this.bounds;
    let n = 0, strand = 0;
    for (let i = 0; i < points.length / 3; i++) {
      if (offsets && i === offsets[strand]) { strand++; continue; }
      const x = points[i * 3], y = points[i * 3 + 1], z = points[i * 3 + 2];
      const ix = Math.floor((x - b[0]) / cell), iy = Math.floor((y - b[1]) / cell), iz = Math.floor((z - b[2]) / cell);
      if (ix < 0 || iy < 0 || iz < 0 || ix >= nx || iy >= ny || iz >= nz) continue;
      const state = grid.state[ix + nx * (iy + ny * iz)];
      if (state === NEAR ? this.isInside(x, y, z) : state === INSIDE) n++;
    }
    return n;
  }

  private grid?: { cell: number; nx: number; ny: number; nz: number; state: Uint8Array };

  private voxels(): { cell: number; nx: number; ny: number; nz: number; state: Uint8Array } {
    if (this.grid) return this.grid;
    const b = this.bounds;
    const cell = Math.max(b[3] - b[0], b[4] - b[1], b[5] - b[2]) / 160;
    const nx = Math.ceil((b[3] - b[0]) / cell) + 1, ny = Math.ceil((b[4] - b[1]) / cell) + 1, nz = Math.ceil((b[5] - b[2]) / cell) + 1;
    const state = new Uint8Array(nx * ny * nz);
    const geometry = this.bvh.geometry;
    const pos = geometry.attributes.position.array, idx = geometry.index!.array;
    // Voxels touched by a triangle's bounds are near the surface; the surface crosses no other voxel.
    for (let t = 0; t < idx.length; t += 3) {
      let x0 = Infinity, y0 = Infinity, z0 = Infinity, x1 = -Infinity, y1 = -Infinity, z1 = -Infinity;
      for (let k = 0; k < 3; k++) {
        const v = idx[t + k] * 3;
        x0 = Math.min(x0, pos[v]); x1 = Math.max(x1, pos[v]);
        y0 = Math.min(y0, pos[v + 1]); y1 = Math.max(y1, pos[v + 1]);
        z0 = Math.min(z0, pos[v + 2]); z1 = Math.max(z1, pos[v + 2]);
      }
      const i0 = Math.floor((x0 - b[0]) / cell), i1 = Math.min(nx - 1, Math.floor((x1 - b[0]) / cell));
      const j0 = Math.floor((y0 - b[1]) / cell), j1 = Math.min(ny - 1, Math.floor((y1 - b[1]) / cell));
      const k0 = Math.floor((z0 - b[2]) / cell), k1 = Math.min(nz - 1, Math.floor((z1 - b[2]) / cell));
      for (let k = k0; k <= k1; k++) for (let j = j0; j <= j1; j++) for (let i = i0; i <= i1; i++) state[i + nx * (j + ny * k)] = NEAR;
    }
    // Every other voxel takes the exact answer at its centre: the parity of the crossings above it.
    for (let k = 0; k < nz; k++) for (let i = 0; i < nx; i++) {
      this.ray.origin.set(b[0] + (i + 0.5) * cell, b[1] - cell, b[2] + (k + 0.5) * cell);
      this.ray.direction.set(0, 1, 0);
      const ys = this.bvh.raycast(this.ray, DoubleSide).map((h) => h.point.y);
      for (let j = 0; j < ny; j++) {
        const v = i + nx * (j + ny * k);
        if (state[v] === NEAR) continue;
        const yc = b[1] + (j + 0.5) * cell;
        let above = 0;
        for (const y of ys) if (y > yc) above++;
        state[v] = above % 2 === 1 ? INSIDE : OUTSIDE;
      }
    }
    this.grid = { cell, nx, ny, nz, state };
    return this.grid;
  }
}
