/** Checks of triangle meshes shared by the mesh tests. */
import { expect } from 'vitest';

/** Directed edge a→b as one number (vertex counts stay far below 2^26). */
const edgeKey = (a: number, b: number) => a * 67108864 + b;

/** Each directed edge of the mesh with the number of triangles using it in that direction. */
function directedEdges(indices: Uint32Array): Map<number, number> {
  const edges = new Map<number, number>();
  for (let t = 0; t < indices.length; t += 3) {
    for (let e = 0; e < 3; e++) {
      const key = edgeKey(indices[t + e], indices[t + ((e + 1) % 3)]);
      edges.set(key, (edges.get(key) ?? 0) + 1);
    }
  }
  return edges;
}

/** Closed 2-manifold with consistent winding: every edge used once each way. */
export function expectClosedAndConsistent(indices: Uint32Array): void {
  const edges = directedEdges(indices);
  let bad = 0;
  for (const [key, n] of edges) {
    const a = Math.floor(key / 67108864), b = key % 67108864;
    if (n !== 1 || edges.get(edgeKey(b, a)) !== 1) bad++;
  }
  expect(bad).toBe(0);
}

/** Volume enclosed, positive for outward (counter-clockwise from outside) winding. */
export function signedVolume(positions: Float32Array, indices: Uint32Array): number {
  let v = 0;
  for (let t = 0; t < indices.length; t += 3) {
    const a = indices[t] * 3, b = indices[t + 1] * 3, c = indices[t + 2] * 3;
    v += positions[a] * (positions[b + 1] * positions[c + 2] - positions[b + 2] * positions[c + 1])
      - positions[a + 1] * (positions[b] * positions[c + 2] - positions[b + 2] * positions[c])
      + positions[a + 2] * (positions[b] * positions[c + 1] - positions[b + 1] * positions[c]);
  }
  return v / 6;
}
