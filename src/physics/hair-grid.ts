/**
 * Hair–hair interaction through a grid (Petrovic, Henne, Anderson 2005;
 * McAdams et al. 2009): the key hairs' nodes splat their hair (strand length)
 * and momentum into cells, trilinearly. Where the hair is denser than loose
 * hair packs, nodes are pushed down the density gradient (volume); every node's
 * velocity is drawn toward the grid's (friction and damping between hairs).
 * Coordinates are head frame cm, so the grid moves with the head.
 */

/** Cell size, cm: about the spacing of neighbouring key hairs. */
const CELL = 1;
const INVERSE_CELL = 1 / CELL;

export class HairGrid {
  readonly nx: number;
  readonly ny: number;
  readonly nz: number;
  private readonly min: [number, number, number];
  /** Per cell: hair (strand-cm) and momentum (x, y, z), interleaved. */
  private readonly cells: Float32Array;

  /** A grid over the box (x0, y0, z0)-(x1, y1, z1), cm. */
  constructor(box: readonly number[]) {
    this.min = [box[0] - CELL, box[1] - CELL, box[2] - CELL];
    this.nx = Math.ceil((box[3] - box[0]) / CELL) + 3;
    this.ny = Math.ceil((box[4] - box[1]) / CELL) + 3;
    this.nz = Math.ceil((box[5] - box[2]) / CELL) + 3;
    this.cells = new Float32Array(this.nx * this.ny * this.nz * 4);
  }

  clear(): void {
    this.cells.fill(0);
  }

  /** Adds `hair` strand-cm at (x, y, z) moving by (vx, vy, vz) cm a step. */
  splat(x: number, y: number, z: number, hair: number, vx: number, vy: number, vz: number): void {
    const fx = (x - this.min[0]) * INVERSE_CELL, fy = (y - this.min[1]) * INVERSE_CELL, fz = (z - this.min[2]) * INVERSE_CELL;
    if (!(fx >= 0 && fy >= 0 && fz >= 0 && fx < this.nx - 1 && fy < this.ny - 1 && fz < this.nz - 1)) return;
    const i = fx | 0, j = fy | 0, k = fz | 0;
    const tx = fx - i, ty = fy - j, tz = fz - k, ux = 1 - tx, uy = 1 - ty, uz = 1 - tz;
    const m = this.cells, sy = this.nx * 4, sz = this.nx * this.ny * 4, a = (i + this.nx * (j + this.ny * k)) * 4;
    const w0 = hair * uy * uz, w1 = hair * ty * uz, w2 = hair * uy * tz, w3 = hair * ty * tz;
    add(m, a, w0 * ux, vx, vy, vz); add(m, a + 4, w0 * tx, vx, vy, vz);
    add(m, a + sy, w1 * ux, vx, vy, vz); add(m, a + sy + 4, w1 * tx, vx, vy, vz);
    add(m, a + sz, w2 * ux, vx, vy, vz); add(m, a + sz + 4, w2 * tx, vx, vy, vz);
    add(m, a + sz + sy, w3 * ux, vx, vy, vz); add(m, a + sz + sy + 4, w3 * tx, vx, vy, vz);
  }

  /**
   * Samples at (x, y, z): returns the density (strand-cm / cm³), writes its
   * gradient (per cm) into out[0..2] and the mean velocity into out[3..5].
   */
  sample(x: number, y: number, z: number, out: Float64Array): number {
    const fx = (x - this.min[0]) * INVERSE_CELL, fy = (y - this.min[1]) * INVERSE_CELL, fz = (z - this.min[2]) * INVERSE_CELL;
    if (!(fx >= 0 && fy >= 0 && fz >= 0 && fx < this.nx - 1 && fy < this.ny - 1 && fz < this.nz - 1)) { out.fill(0, 0, 6); return 0; }
    const i = fx | 0, j = fy | 0, k = fz | 0;
    const tx = fx - i, ty = fy - j, tz = fz - k, ux = 1 - tx, uy = 1 - ty, uz = 1 - tz;
    const m = this.cells, sy = this.nx * 4, sz = this.nx * this.ny * 4, a = (i + this.nx * (j + this.ny * k)) * 4;
    const d000 = m[a], d100 = m[a + 4], d010 = m[a + sy], d110 = m[a + sy + 4];
    const d001 = m[a + sz], d101 = m[a + sz + 4], d011 = m[a + sz + sy], d111 = m[a + sz + sy + 4];
    const w000 = ux * uy * uz, w100 = tx * uy * uz, w010 = ux * ty * uz, w110 = tx * ty * uz;
    const w001 = ux * uy * tz, w101 = tx * uy * tz, w011 = ux * ty * tz, w111 = tx * ty * tz;
    const rho = d000 * w000 + d100 * w100 + d010 * w010 + d110 * w110 + d001 * w001 + d101 * w101 + d011 * w011 + d111 * w111;
    const perVolume = 1 / (CELL * CELL * CELL), perCm = perVolume / CELL;
    out[0] = ((d100 - d000) * uy * uz + (d110 - d010) * ty * uz + (d101 - d001) * uy * tz + (d111 - d011) * ty * tz) * perCm;
    out[1] = ((d010 - d000) * ux * uz + (d110 - d100) * tx * uz + (d011 - d001) * ux * tz + (d111 - d101) * tx * tz) * perCm;
    out[2] = ((d001 - d000) * ux * uy + (d101 - d100) * tx * uy + (d011 - d010) * ux * ty + (d111 - d110) * tx * ty) * perCm;
    if (rho > 0) {
      for (let k = 1; k < 4; k++) {
        out[2 + k] = (m[a + k] * w000 + m[a + 4 + k] * w100 + m[a + sy + k] * w010 + m[a + sy + 4 + k] * w110
          + m[a + sz + k] * w001 + m[a + sz + 4 + k] * w101 + m[a + sz + sy + k] * w011 + m[a + sz + sy + 4 + k] * w111) / rho;
      }
    } else {
      out[3] = out[4] = out[5] = 0;
    }
    return rho * perVolume;
  }
}

function add(m: Float32Array, a: number, w: number, vx: number, vy: number, vz: number): void {
  m[a] += w; m[a + 1] += w * vx; m[a + 2] += w * vy; m[a + 3] += w * vz;
}
