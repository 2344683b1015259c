/**
 * A head (bust) as one indexed triangle mesh in the head frame:
 * centimetres, Y up, facing +Z, origin midway between the ear canals.
 */
export interface HeadMesh {
  /** Display name (file name for loaded heads). */
  name: string;
  /** xyz per vertex, cm. */
  positions: Float32Array;
  /** Unit xyz per vertex. */
  normals: Float32Array;
  /** Three vertex indices per triangle, counter-clockwise seen from outside. */
  indices: Uint32Array;
}

export function vertexCount(head: HeadMesh): number {
  return head.positions.length / 3;
}

export function triangleCount(head: HeadMesh): number {
  return head.indices.length / 3;
}

/** Area-weighted smooth vertex normals, written into `out` (length 3 × vertices). */
export function computeVertexNormals(positions: Float32Array, indices: Uint32Array, out = new Float32Array(positions.length)): Float32Array {
  out.fill(0);
  for (let t = 0; t < indices.length; t += 3) {
    const a = indices[t] * 3, b = indices[t + 1] * 3, c = indices[t + 2] * 3;
    const ux = positions[b] - positions[a], uy = positions[b + 1] - positions[a + 1], uz = positions[b + 2] - positions[a + 2];
    const vx = positions[c] - positions[a], vy = positions[c + 1] - positions[a + 1], vz = positions[c + 2] - positions[a + 2];
    // The cross product's length is twice the area, so summing it weights by area.
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    out[a] += nx; out[a + 1] += ny; out[a + 2] += nz;
    out[b] += nx; out[b + 1] += ny; out[b + 2] += nz;
    out[c] += nx; out[c + 1] += ny; out[c + 2] += nz;
  }
  for (let v = 0; v < out.length; v += 3) {
    const len = Math.hypot(out[v], out[v + 1], out[v + 2]) || 1;
    out[v] /= len; out[v + 1] /= len; out[v + 2] /= len;
  }
  return out;
}

/** Axis-aligned bounds of the vertices: [minX, minY, minZ, maxX, maxY, maxZ]. */
export function meshBounds(positions: Float32Array): [number, number, number, number, number, number] {
  const b: [number, number, number, number, number, number] = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      const v = positions[i + k];
      if (v < b[k]) b[k] = v;
      if (v > b[k + 3]) b[k + 3] = v;
    }
  }
  return b;
}
