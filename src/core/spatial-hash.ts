/**
 * A hashed uniform grid over points in 3D, for "any point within r?" and
 * "nearest point" queries with cell size r. Flat arrays: bucket heads and a
 * next-index chain per point.
 */
export class SpatialHash {
  private readonly head: Int32Array;
  private readonly next: Int32Array;
  private readonly mask: number;
  private readonly inv: number;
  readonly points: Float32Array;
  count = 0;

  constructor(readonly cell: number, capacity: number) {
    let size = 1024;
    while (size < capacity * 2) size *= 2;
    this.head = new Int32Array(size).fill(-1);
    this.mask = size - 1;
    this.next = new Int32Array(capacity);
    this.points = new Float32Array(capacity * 3);
    this.inv = 1 / cell;
  }

  private bucket(ix: number, iy: number, iz: number): number {
    return (Math.imul(ix, 73856093) ^ Math.imul(iy, 19349663) ^ Math.imul(iz, 83492791)) & this.mask;
  }

  /** Adds a point; returns its index in insertion order. */
  insert(x: number, y: number, z: number): number {
    const i = this.count++;
    this.points[i * 3] = x; this.points[i * 3 + 1] = y; this.points[i * 3 + 2] = z;
    const b = this.bucket(Math.floor(x * this.inv), Math.floor(y * this.inv), Math.floor(z * this.inv));
    this.next[i] = this.head[b];
    this.head[b] = i;
    return i;
  }

  /** True when some stored point lies closer than the cell size to (x, y, z). */
  anyWithinCell(x: number, y: number, z: number): boolean {
    const r2 = this.cell * this.cell;
    const ix = Math.floor(x * this.inv), iy = Math.floor(y * this.inv), iz = Math.floor(z * this.inv);
    const p = this.points;
    for (let dz = -1; dz <= 1; dz++) for (let dy = -1; dy <= 1; dy++) for (let dx = -1; dx <= 1; dx++) {
      for (let j = this.head[this.bucket(ix + dx, iy + dy, iz + dz)]; j >= 0; j = this.next[j]) {
        const ex = p[j * 3] - x, ey = p[j * 3 + 1] - y, ez = p[j * 3 + 2] - z;
        if (ex * ex + ey * ey + ez * ez < r2) return true;
      }
    }
    return false;
  }

  /** Index of the nearest stored point (of those `accept` takes, given one), searching outward ring by ring; -1 when none. */
  nearest(x: number, y: number, z: number, accept?: (j: number) => boolean): number {
    if (this.count === 0) return -1;
    const ix = Math.floor(x * this.inv), iy = Math.floor(y * this.inv), iz = Math.floor(z * this.inv);
    const p = this.points;
    let best = -1, bestD = Infinity;
    for (let ring = 1; ring <= 4; ring++) {
      for (let dz = -ring; dz <= ring; dz++) for (let dy = -ring; dy <= ring; dy++) for (let dx = -ring; dx <= ring; dx++) {
        // Only the shell of this ring: the inside was searched already.
        if (ring > 1 && Math.max(Math.abs(dx), Math.abs(dy), Math.abs(dz)) < ring) continue;
        for (let j = this.head[this.bucket(ix + dx, iy + dy, iz + dz)]; j >= 0; j = this.next[j]) {
          const ex = p[j * 3] - x, ey = p[j * 3 + 1] - y, ez = p[j * 3 + 2] - z;
          const d = ex * ex + ey * ey + ez * ez;
          if ((d < bestD || (d === bestD && j < best)) && (!accept || accept(j))) { bestD = d; best = j; }
        }
      }
      // Anything found within `ring` cells is nearer than all points beyond it.
      if (best >= 0 && Math.sqrt(bestD) <= ring * this.cell) return best;
    }
    for (let j = 0; j < this.count; j++) {
      const ex = p[j * 3] - x, ey = p[j * 3 + 1] - y, ez = p[j * 3 + 2] - z;
      const d = ex * ex + ey * ey + ez * ez;
      if (d < bestD && (!accept || accept(j))) { bestD = d; best = j; }
    }
    return best;
  }
}
