import { describe, it, expect } from 'vitest';
import { createMannequin } from '../../src/core/mannequin.ts';
import { meshBounds, triangleCount, vertexCount, type HeadMesh } from '../../src/core/head-mesh.ts';
import { expectClosedAndConsistent, signedVolume } from './mesh-checks.ts';

// One bust for the whole file: generation is the expensive part.
const head = createMannequin();
const P = head.positions, I = head.indices;

/** Largest and smallest x of the vertices inside a y-z window. */
function xExtent(mesh: HeadMesh, y0: number, y1: number, z0: number, z1: number): [number, number] {
  let min = Infinity, max = -Infinity;
  const p = mesh.positions;
  for (let i = 0; i < p.length; i += 3) {
    if (p[i + 1] < y0 || p[i + 1] > y1 || p[i + 2] < z0 || p[i + 2] > z1) continue;
    min = Math.min(min, p[i]);
    max = Math.max(max, p[i]);
  }
  return [min, max];
}

/** Index of the vertex with the largest coordinate `axis`. */
function extremeVertex(axis: number): number {
  let best = 0;
  for (let v = 1; v < P.length / 3; v++) if (P[v * 3 + axis] > P[best * 3 + axis]) best = v;
  return best;
}

describe('createMannequin', () => {
  it('is a named, indexed mesh of 10,000 to 40,000 triangles', () => {
    expect(head.name).toBe('mannequin');
    expect(triangleCount(head)).toBeGreaterThanOrEqual(10_000);
    expect(triangleCount(head)).toBeLessThanOrEqual(40_000);
    expect(head.normals.length).toBe(P.length);
    let maxIndex = 0;
    for (const i of I) maxIndex = Math.max(maxIndex, i);
    expect(maxIndex).toBe(vertexCount(head) - 1);
  });

  it('is watertight with consistent winding: every edge has two triangles, one each way', () => {
    expectClosedAndConsistent(I);
  });

  it('winds outward: positive enclosed volume of a plausible bust', () => {
    const volume = signedVolume(P, I);
    expect(volume).toBeGreaterThan(0);
    // A head is about 4 litres; with neck and upper torso the bust is a small multiple of that.
    expect(volume).toBeGreaterThan(8_000);
    expect(volume).toBeLessThan(25_000);
  });

  it('has unit normals pointing out of the surface', () => {
    let misaligned = 0;
    for (let v = 0; v < P.length; v += 3) {
      expect(Math.hypot(head.normals[v], head.normals[v + 1], head.normals[v + 2])).toBeCloseTo(1, 5);
    }
    for (let t = 0; t < I.length; t += 3) {
      const a = I[t] * 3, b = I[t + 1] * 3, c = I[t + 2] * 3;
      const ux = P[b] - P[a], uy = P[b + 1] - P[a + 1], uz = P[b + 2] - P[a + 2];
      const vx = P[c] - P[a], vy = P[c + 1] - P[a + 1], vz = P[c + 2] - P[a + 2];
      const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
      for (const v of [a, b, c]) {
        if (head.normals[v] * nx + head.normals[v + 1] * ny + head.normals[v + 2] * nz <= 0) misaligned++;
      }
    }
    expect(misaligned / I.length).toBeLessThan(0.005);
  });

  it('fills the head frame: top 13, bottom cut -34, back -10, nose 12, shoulders ±20 (cm)', () => {
    const [minX, minY, minZ, maxX, maxY, maxZ] = meshBounds(P);
    expect(Math.abs(maxY - 13)).toBeLessThan(1);
    expect(Math.abs(minY + 34)).toBeLessThan(1);
    expect(Math.abs(minZ + 10)).toBeLessThan(1);
    expect(Math.abs(maxZ - 12)).toBeLessThan(1);
    expect(Math.abs(maxX - 20)).toBeLessThan(1);
    expect(Math.abs(minX + 20)).toBeLessThan(1);
    // The widest point is the shoulder, at about y = -24.
    expect(Math.abs(P[extremeVertex(0) * 3 + 1] + 24)).toBeLessThan(1.5);
  });

  it('is mirror-symmetric about x = 0, with the top of the head on the midline', () => {
    const [minX, , , maxX] = meshBounds(P);
    expect(minX).toBeCloseTo(-maxX, 4);
    const top = extremeVertex(1);
    expect(Math.abs(P[top * 3])).toBeLessThan(0.5);
  });

  it('has a face: the nose is foremost, below the top of the head and above the chin', () => {
    const nose = extremeVertex(2);
    const noseY = P[nose * 3 + 1];
    expect(Math.abs(P[nose * 3])).toBeLessThan(0.5);
    // The chin: the lowest point of the head's front, above the neck.
    let chinY = Infinity;
    for (let v = 0; v < P.length; v += 3) {
      if (Math.abs(P[v]) < 1 && P[v + 2] > 5 && P[v + 1] > -15) chinY = Math.min(chinY, P[v + 1]);
    }
    expect(Math.abs(chinY + 10.5)).toBeLessThan(1);
    expect(noseY).toBeGreaterThan(chinY + 5);
    expect(noseY).toBeLessThan(P[extremeVertex(1) * 3 + 1] - 10);
    // Forehead about 9.5 cm in front of the ear canals.
    const [, , , , , foreheadZ] = meshBounds(slab(P, 5, 7));
    expect(Math.abs(foreheadZ - 9.5)).toBeLessThan(1);
  });

  it('has ears standing out beside the ear canals, wider than the cranium above them', () => {
    const [earMin, earMax] = xExtent(head, -1, 1, -1.5, 1.5);
    expect(earMax).toBeGreaterThan(8.5);
    expect(earMin).toBeLessThan(-8.5);
    // Protruding to about 9.3 at most.
    const [, , , maxEarX] = meshBounds(slab(P, -3, 3.5));
    expect(Math.abs(maxEarX - 9.3)).toBeLessThan(1);
    const [craniumMin, craniumMax] = xExtent(head, 7.5, 8.5, -20, 20);
    expect(craniumMax).toBeLessThan(earMax);
    expect(craniumMin).toBeGreaterThan(earMin);
    // The cranium's breadth, above the ears.
    const [, , , breadth] = meshBounds(slab(P, 4, 6));
    expect(Math.abs(breadth - 7.7)).toBeLessThan(0.5);
  });

  it('has a neck of about 5.5 cm radius, a little behind the ear canals', () => {
    const [, , neckMinZ, neckMaxX, , neckMaxZ] = meshBounds(slab(P, -12.5, -11.5));
    expect(Math.abs(neckMaxX - 5.5)).toBeLessThan(1);
    expect((neckMinZ + neckMaxZ) / 2).toBeLessThan(0);
    expect(neckMaxZ - neckMinZ).toBeGreaterThan(9);
    expect(neckMaxZ - neckMinZ).toBeLessThan(13);
  });

  it('is deterministic, and a coarser cell gives fewer triangles that still close', () => {
    const again = createMannequin();
    expect(again.positions).toEqual(head.positions);
    expect(again.indices).toEqual(head.indices);
    const coarse = createMannequin({ cellSize: 0.8 });
    expect(triangleCount(coarse)).toBeLessThan(triangleCount(head) / 2);
    expectClosedAndConsistent(coarse.indices);
    expect(() => createMannequin({ cellSize: 0 })).toThrow();
  });
});

// The extractor's own contract, exercised on a sphere whose answer is known.
/** The vertices with y in y0..y1, as positions (for meshBounds). */
function slab(positions: Float32Array, y0: number, y1: number): Float32Array {
  const out: number[] = [];
  for (let v = 0; v < positions.length; v += 3) {
    if (positions[v + 1] >= y0 && positions[v + 1] <= y1) out.push(positions[v], positions[v + 1], positions[v + 2]);
  }
  return new Float32Array(out);
}
