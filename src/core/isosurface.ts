/**
 * Isosurface extraction: the zero level of a signed distance function
 * (negative inside) sampled on a regular or rectilinear grid, as a closed,
 * welded triangle mesh.
 *
 * The method is marching cubes without its 256-case table. Each cube face
 * gets contour segments from its four corner signs alone; an ambiguous face
 * (inside corners on one diagonal) is resolved by the bilinear saddle test,
 * which reads only that face's values, so the two cubes sharing a face always
 * draw the same segments. The segments of one cube chain into closed loops and
 * each loop is triangulated inside the cube. Because vertices live on grid
 * edges and are shared by every cube around that edge, and no triangle edge is
 * used by two cubes except a face segment (used once from each side, in
 * opposite directions), the result is watertight, 2-manifold and consistently
 * wound, whatever the function.
 */

/** A scalar field of space; the surface is its zero level, negative inside. */
export type ScalarField = (x: number, y: number, z: number) => number;

/** [minX, minY, minZ, maxX, maxY, maxZ], in the field's units. */
export type Bounds = readonly [number, number, number, number, number, number];

/** A rectilinear grid: the node coordinates along each axis, strictly increasing, field units. */
export interface GridAxes {
  xs: Float64Array;
  ys: Float64Array;
  zs: Float64Array;
}

export interface IsosurfaceOptions {
  /**
   * If set, the field promises never to overstate the distance to its surface by more than this
   * factor: |field(p)| <= lipschitz * distance(p, surface), as any lipschitz-Lipschitz field does.
   * Regions provably far from the surface are then not sampled point by point, which is most
   * of the grid. Unset, every grid point is sampled.
   */
  lipschitz?: number;
}

export interface IsosurfaceMesh {
  /** xyz per vertex, in the field's units. */
  positions: Float32Array;
  /** Three vertex indices per triangle, counter-clockwise seen from outside (where the field is positive). */
  indices: Uint32Array;
}

// Cube corner c is at offset (c & 1, c >> 1 & 1, c >> 2 & 1) cells.
// The six faces, each as its four corners counter-clockwise seen from outside the cube,
// ordered -x, +x, -y, +y, -z, +z.
const FACE_CORNERS = [
  [0, 4, 6, 2], [1, 3, 7, 5],
  [0, 1, 5, 4], [2, 6, 7, 3],
  [0, 2, 3, 1], [4, 5, 7, 6],
];

// Cube edge e = axis * 4 + n joins lower corner EDGE_CORNER[e] to EDGE_CORNER[e] + (1 << axis).
const EDGE_CORNER = new Uint8Array(12);
// Bit f is set when edge e lies on face f: two edges on a common face may be joined by a face
// segment of the neighbouring cube, so a loop may not use them as an inner diagonal.
const EDGE_FACES = new Uint8Array(12);
// Edge joining two corners, indexed corner * 8 + corner.
const EDGE_BETWEEN = new Int8Array(64).fill(-1);
// For each face, the edge from each corner to the next one (counter-clockwise).
const FACE_EDGES: number[][] = [];

{
  for (let axis = 0; axis < 3; axis++) {
    let n = 0;
    for (let c = 0; c < 8; c++) {
      if (c & (1 << axis)) continue;
      const e = axis * 4 + n++;
      const d = c | (1 << axis);
      EDGE_CORNER[e] = c;
      EDGE_BETWEEN[c * 8 + d] = e;
      EDGE_BETWEEN[d * 8 + c] = e;
      for (let other = 0; other < 3; other++) {
        if (other !== axis) EDGE_FACES[e] |= 1 << (other * 2 + ((c >> other) & 1));
      }
    }
  }
  for (const fc of FACE_CORNERS) {
    FACE_EDGES.push(fc.map((c, q) => EDGE_BETWEEN[c * 8 + fc[(q + 1) % 4]]));
  }
}

/**
 * Triangulates the zero level of `field` over `bounds`, sampled every `cellSize` (same units).
 * Vertices are welded: one per crossed grid edge, plus one per loop that no fan can split.
 * Throws when the surface reaches the bounds, since it could not be closed there.
 */
export function extractIsosurface(field: ScalarField, bounds: Bounds, cellSize: number, options: IsosurfaceOptions = {}): IsosurfaceMesh {
  if (!(cellSize > 0)) throw new Error(`cellSize must be positive, got ${cellSize}`);
  const axis = (lo: number, hi: number) => {
    const nodes = new Float64Array(Math.ceil((hi - lo) / cellSize) + 1);
    for (let i = 0; i < nodes.length; i++) nodes[i] = lo + i * cellSize;
    return nodes;
  };
  return extractIsosurfaceOnGrid(field, { xs: axis(bounds[0], bounds[3]), ys: axis(bounds[1], bounds[4]), zs: axis(bounds[2], bounds[5]) }, options);
}

/** As `extractIsosurface`, on a rectilinear grid (finer where its axes' nodes are denser). */
export function extractIsosurfaceOnGrid(field: ScalarField, axes: GridAxes, options: IsosurfaceOptions = {}): IsosurfaceMesh {
  const { xs, ys, zs } = axes;
  const nx = xs.length, ny = ys.length, nz = zs.length;
  for (const nodes of [xs, ys, zs]) {
    if (nodes.length < 2) throw new Error('each grid axis needs at least two nodes');
    for (let i = 1; i < nodes.length; i++) if (!(nodes[i] > nodes[i - 1])) throw new Error('grid axes must increase strictly');
  }
  const sx = 1, sy = nx, sz = nx * ny, count = nx * ny * nz;
  const values = sampleGrid(field, axes, options.lipschitz);

  const positions = new GrowableFloats(Math.max(1024, (count / 8) | 0));
  const indices = new GrowableInts(Math.max(1024, (count / 4) | 0));

  // One vertex per grid edge whose ends differ in sign, at the linear zero crossing, made when
  // the first cube around the edge needs it; edgeVertex[axis * count + p] is the vertex on the
  // edge leaving point p along axis.
  const edgeVertex = new Int32Array(3 * count).fill(-1);
  const vertexOnEdge = (i: number, j: number, k: number, axis: number): number => {
    const p = i * sx + j * sy + k * sz, g = axis * count + p;
    if (edgeVertex[g] >= 0) return edgeVertex[g];
    const a = values[p], b = values[p + (axis === 0 ? sx : axis === 1 ? sy : sz)];
    if ((a < 0) === (b < 0)) throw new Error('internal: contour segment on an uncrossed edge');
    // Never exactly at a node, so that no two vertices coincide (and mid-edge if the values are infinite).
    const r = a / (a - b), t = Number.isNaN(r) ? 0.5 : Math.min(0.999, Math.max(0.001, r));
    const v = positions.length / 3;
    positions.push(
      axis === 0 ? xs[i] + t * (xs[i + 1] - xs[i]) : xs[i],
      axis === 1 ? ys[j] + t * (ys[j + 1] - ys[j]) : ys[j],
      axis === 2 ? zs[k] + t * (zs[k + 1] - zs[k]) : zs[k],
    );
    edgeVertex[g] = v;
    return v;
  };

  const cornerOffset = new Int32Array(8);
  for (let c = 0; c < 8; c++) cornerOffset[c] = (c & 1) * sx + ((c >> 1) & 1) * sy + ((c >> 2) & 1) * sz;

  // Per-cube scratch, reused: corner values, the outgoing segment of each edge, a loop.
  const corner = new Float64Array(8);
  const next = new Int8Array(12);
  const loop = new Int32Array(12);
  const loopEdge = new Int8Array(12);

  for (let k = 0; k < nz - 1; k++) {
    for (let j = 0; j < ny - 1; j++) {
      for (let i = 0; i < nx - 1; i++) {
        const base = i * sx + j * sy + k * sz;
        let inside = 0;
        for (let c = 0; c < 8; c++) {
          corner[c] = values[base + cornerOffset[c]];
          if (corner[c] < 0) inside |= 1 << c;
        }
        if (inside === 0 || inside === 255) continue;

        // Face segments, each from the edge where a counter-clockwise walk leaves the inside
        // to the edge where it re-enters, so the inside lies to the segment's left.
        next.fill(-1);
        for (let f = 0; f < 6; f++) {
          const fc = FACE_CORNERS[f], fe = FACE_EDGES[f];
          let start = -1, end = -1, ambiguous = false;
          for (let q = 0; q < 4; q++) {
            const inA = (inside >> fc[q]) & 1, inB = (inside >> fc[(q + 1) & 3]) & 1;
            if (inA && !inB) {
              if (start < 0) start = q;
              else ambiguous = true;
            } else if (!inA && inB) end = q;
          }
          if (start < 0) continue;
          if (!ambiguous) {
            next[fe[start]] = fe[end];
            continue;
          }
          // Ambiguous face: fc[start] and fc[start + 2] inside, the other two outside. By the
          // bilinear interpolant the insides join across the face when their product beats the
          // outsides' product; joined, each segment cuts off the outside corner after its start,
          // else it cuts off its own inside corner.
          const a = start, b = (start + 2) & 3;
          const joined = corner[fc[a]] * corner[fc[b]] > corner[fc[(a + 1) & 3]] * corner[fc[(b + 1) & 3]];
          next[fe[a]] = fe[joined ? (a + 1) & 3 : (a + 3) & 3];
          next[fe[b]] = fe[joined ? (b + 1) & 3 : (b + 3) & 3];
        }

        // Chain segments into loops and triangulate each.
        for (let e0 = 0; e0 < 12; e0++) {
          if (next[e0] < 0) continue;
          let n = 0;
          for (let e = e0; next[e] >= 0;) {
            const after = next[e];
            next[e] = -1;
            loopEdge[n] = e;
            const c = EDGE_CORNER[e];
            loop[n++] = vertexOnEdge(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1), e >> 2);
            e = after;
          }
          emitLoop(n, Math.min(xs[i + 1] - xs[i], ys[j + 1] - ys[j], zs[k + 1] - zs[k]));
        }
      }
    }
  }

  // A loop runs clockwise seen from outside, so triangles are emitted in reverse loop order.
  // `cell` is the cube's shortest side, the scale for the centroid's correction.
  function emitLoop(n: number, cell: number): void {
    if (n === 3) {
      indices.push(loop[0], loop[2], loop[1]);
      return;
    }
    // A fan from one loop vertex, if its diagonals are safe: their ends must share no cube face
    // (see EDGE_FACES). Of the safe fans, the one with the shortest diagonals folds least.
    let best = -1, bestLength = Infinity;
    for (let s = 0; s < n; s++) {
      let length = 0;
      for (let m = 2; m < n - 1 && length < Infinity; m++) {
        const o = (s + m) % n;
        length = (EDGE_FACES[loopEdge[s]] & EDGE_FACES[loopEdge[o]]) === 0 ? length + positions.dist2(loop[s], loop[o]) : Infinity;
      }
      if (length < bestLength) { best = s; bestLength = length; }
    }
    if (best >= 0) {
      for (let m = 1; m < n - 1; m++) indices.push(loop[best], loop[(best + m + 1) % n], loop[(best + m) % n]);
      return;
    }
    // No safe fan: a fan around a new vertex, its centroid pulled onto the surface.
    let cx = 0, cy = 0, cz = 0;
    for (let m = 0; m < n; m++) {
      cx += positions.data[loop[m] * 3]; cy += positions.data[loop[m] * 3 + 1]; cz += positions.data[loop[m] * 3 + 2];
    }
    cx /= n; cy /= n; cz /= n;
    // One Newton step along the central-difference gradient, limited to a fraction of a cell.
    const h = cell * 0.25, f = field(cx, cy, cz);
    const gx = (field(cx + h, cy, cz) - field(cx - h, cy, cz)) / (2 * h);
    const gy = (field(cx, cy + h, cz) - field(cx, cy - h, cz)) / (2 * h);
    const gz = (field(cx, cy, cz + h) - field(cx, cy, cz - h)) / (2 * h);
    const g2 = gx * gx + gy * gy + gz * gz;
    if (g2 > 1e-12) {
      const step = Math.max(-0.3 * cell, Math.min(0.3 * cell, f / Math.sqrt(g2))) / Math.sqrt(g2);
      cx -= gx * step; cy -= gy * step; cz -= gz * step;
    }
    const c = positions.length / 3;
    positions.push(cx, cy, cz);
    for (let m = 0; m < n; m++) indices.push(c, loop[(m + 1) % n], loop[m]);
  }

  return { positions: positions.toArray(), indices: indices.toArray() };
}

/**
 * The field at every grid point, index i + nx * (j + ny * k). With a distance bound, the grid
 * is split recursively into blocks; a block whose centre value proves that no surface lies
 * within its points or one cell beyond them gets that value everywhere, unsampled. Only the
 * sign of such a value is ever read, since every edge, face and cube touching the block then
 * has a single sign.
 */
function sampleGrid(field: ScalarField, axes: GridAxes, lipschitz: number | undefined): Float32Array {
  const { xs, ys, zs } = axes;
  const nx = xs.length, ny = ys.length, nz = zs.length;
  const values = new Float32Array(nx * ny * nz).fill(NaN);
  if (lipschitz !== undefined && !(lipschitz > 0)) throw new Error(`lipschitz must be positive, got ${lipschitz}`);

  const sample = (i: number, j: number, k: number) => {
    const p = i + nx * (j + ny * k);
    if (!Number.isNaN(values[p])) return;
    const v = field(xs[i], ys[j], zs[k]);
    if (Number.isNaN(v)) throw new Error(`field is NaN at grid point ${i},${j},${k}`);
    if (v < 0 && (i === 0 || j === 0 || k === 0 || i === nx - 1 || j === ny - 1 || k === nz - 1)) {
      throw new Error(`surface reaches the bounds at grid point ${i},${j},${k}; enlarge them`);
    }
    values[p] = v;
  };

  // Points i0..i1 × j0..j1 × k0..k1, inclusive.
  const fill = (i0: number, i1: number, j0: number, j1: number, k0: number, k1: number) => {
    if (lipschitz !== undefined && (i1 - i0) + (j1 - j0) + (k1 - k0) > 3) {
      const cx = (xs[i0] + xs[i1]) / 2, cy = (ys[j0] + ys[j1]) / 2, cz = (zs[k0] + zs[k1]) / 2;
      // Farthest reach: the block grown by one cell on every side, centre to corner.
      const rx = Math.max(cx - xs[Math.max(0, i0 - 1)], xs[Math.min(nx - 1, i1 + 1)] - cx);
      const ry = Math.max(cy - ys[Math.max(0, j0 - 1)], ys[Math.min(ny - 1, j1 + 1)] - cy);
      const rz = Math.max(cz - zs[Math.max(0, k0 - 1)], zs[Math.min(nz - 1, k1 + 1)] - cz);
      const v = field(cx, cy, cz);
      if (Math.abs(v) > lipschitz * Math.sqrt(rx * rx + ry * ry + rz * rz)) {
        const onBounds = v < 0 && (i0 === 0 || j0 === 0 || k0 === 0 || i1 === nx - 1 || j1 === ny - 1 || k1 === nz - 1);
        if (onBounds) throw new Error('surface reaches the bounds; enlarge them');
        for (let k = k0; k <= k1; k++) {
          for (let j = j0; j <= j1; j++) {
            for (let i = i0, p = i0 + nx * (j + ny * k); i <= i1; i++, p++) if (Number.isNaN(values[p])) values[p] = v;
          }
        }
        return;
      }
      // Halve the longest index range.
      if (i1 - i0 >= j1 - j0 && i1 - i0 >= k1 - k0) {
        const m = (i0 + i1) >> 1;
        fill(i0, m, j0, j1, k0, k1); fill(m, i1, j0, j1, k0, k1);
      } else if (j1 - j0 >= k1 - k0) {
        const m = (j0 + j1) >> 1;
        fill(i0, i1, j0, m, k0, k1); fill(i0, i1, m, j1, k0, k1);
      } else {
        const m = (k0 + k1) >> 1;
        fill(i0, i1, j0, j1, k0, m); fill(i0, i1, j0, j1, m, k1);
      }
      return;
    }
    for (let k = k0; k <= k1; k++) for (let j = j0; j <= j1; j++) for (let i = i0; i <= i1; i++) sample(i, j, k);
  };
  fill(0, nx - 1, 0, ny - 1, 0, nz - 1);
  return values;
}

/** Append-only Float32Array with amortised doubling, so the extractor allocates no per-vertex objects. */
class GrowableFloats {
  data: Float32Array;
  length = 0;
  constructor(capacity: number) { this.data = new Float32Array(capacity); }
  push(a: number, b: number, c: number): void {
    if (this.length + 3 > this.data.length) {
      const grown = new Float32Array(this.data.length * 2);
      grown.set(this.data);
      this.data = grown;
    }
    this.data[this.length++] = a; this.data[this.length++] = b; this.data[this.length++] = c;
  }
  /** Squared distance between points u and v. */
  dist2(u: number, v: number): number {
    const d = this.data;
    const x = d[u * 3] - d[v * 3], y = d[u * 3 + 1] - d[v * 3 + 1], z = d[u * 3 + 2] - d[v * 3 + 2];
    return x * x + y * y + z * z;
  }
  toArray(): Float32Array { return this.data.slice(0, this.length); }
}

class GrowableInts {
  data: Uint32Array;
  length = 0;
  constructor(capacity: number) { this.data = new Uint32Array(capacity); }
  push(a: number, b: number, c: number): void {
    if (this.length + 3 > this.data.length) {
      const grown = new Uint32Array(this.data.length * 2);
      grown.set(this.data);
      this.data = grown;
    }
    this.data[this.length++] = a; this.data[this.length++] = b; this.data[this.length++] = c;
  }
  toArray(): Uint32Array { return this.data.slice(0, this.length); }
}
