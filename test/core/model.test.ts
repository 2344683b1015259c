import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { createMannequin } from '../../src/core/mannequin.ts';
import { measureLandmarks } from '../../src/core/head-frame.ts';
import { hairAreaCm2, REGION_COUNT } from '../../src/core/hair-area.ts';
import { growHair, prepareHead, type HairModel, type PreparedHead } from '../../src/core/hair-model.ts';
import { DEFAULT_PARAMS, type ModelParams } from '../../src/core/params.ts';
import { InsideTest } from '../../src/core/inside-test.ts';
import type { HeadMesh } from '../../src/core/head-mesh.ts';
import { parseHeadFile } from '../../src/io/head-file.ts';
import { hasShared, LEE_PERRY_SMITH } from '../shared-assets.ts';

const mannequin = createMannequin();
const params: ModelParams = { ...DEFAULT_PARAMS, density: 40 };

/** Pores lie on their triangle: distance to the triangle's plane and inside its edges. */
function onTriangle(head: HeadMesh, t: number, x: number, y: number, z: number): boolean {
  const p = head.positions, i = head.indices;
  const a = i[t * 3] * 3, b = i[t * 3 + 1] * 3, c = i[t * 3 + 2] * 3;
  const ab = [p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]];
  const ac = [p[c] - p[a], p[c + 1] - p[a + 1], p[c + 2] - p[a + 2]];
  const ap = [x - p[a], y - p[a + 1], z - p[a + 2]];
  const n = [ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2], ab[0] * ac[1] - ab[1] * ac[0]];
  const nn = Math.hypot(n[0], n[1], n[2]);
  const dist = Math.abs(ap[0] * n[0] + ap[1] * n[1] + ap[2] * n[2]) / nn;
  const dot = (u: number[], v: number[]) => u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  const d00 = dot(ab, ab), d01 = dot(ab, ac), d11 = dot(ac, ac), d20 = dot(ap, ab), d21 = dot(ap, ac);
  const den = d00 * d11 - d01 * d01;
  const v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
  const eps = 1e-3;
  return dist < 1e-4 && v > -eps && w > -eps && v + w < 1 + eps;
}

/** Non-root nodes inside the mesh by the exact test (roots lie on the skin itself). */
function nodesInside(head: HeadMesh, points: Float32Array, offsets: Uint32Array): { inside: number; total: number } {
  const test = new InsideTest(head);
  let inside = 0, total = 0;
  for (let s = 0; s + 1 < offsets.length; s++) {
    for (let i = offsets[s] + 1; i < offsets[s + 1]; i++) {
      total++;
      if (test.isInside(points[i * 3], points[i * 3 + 1], points[i * 3 + 2])) inside++;
    }
  }
  return { inside, total };
}

describe('modeling stage on the mannequin', () => {
  let prepared: PreparedHead;
  let model: HairModel;
  beforeAll(() => {
    prepared = prepareHead(mannequin, 256);
    model = growHair(prepared, params).model;
  });

  it('has a hair area in ten regions on top of the head, not the face', () => {
    const { hairArea } = prepared;
    const seen = new Set(hairArea.regions);
    expect(seen.size).toBe(REGION_COUNT);
    const area = hairAreaCm2(mannequin, hairArea);
    expect(area).toBeGreaterThan(350);
    expect(area).toBeLessThan(900);
    const p = mannequin.positions, idx = mannequin.indices;
    for (const t of hairArea.triangles) {
      const a = idx[t * 3] * 3;
      // Nothing on the face (forehead below the hair line, eyes, nose) or on the neck.
      if (p[a + 2] > 5 && Math.abs(p[a]) < 5) expect(p[a + 1]).toBeGreaterThan(6);
      expect(p[a + 1]).toBeGreaterThan(-7);
    }
  });

  it('grows pores within 5% of density × area, each on a hair triangle', () => {
    const area = hairAreaCm2(mannequin, prepared.hairArea);
    const g = model.growth;
    expect(Math.abs(g.poreCount - params.density * area) / (params.density * area)).toBeLessThan(0.05);
    const hairTris = new Set(prepared.hairArea.triangles);
    for (let i = 0; i < g.poreCount; i++) {
      expect(hairTris.has(g.triangle[i])).toBe(true);
      expect(onTriangle(mannequin, g.triangle[i], g.positions[i * 3], g.positions[i * 3 + 1], g.positions[i * 3 + 2])).toBe(true);
    }
  });

  it('spreads pores as blue noise: no two closer than the minimum distance', () => {
    const g = model.growth;
    const minDist = Math.sqrt(0.4 * g.area / g.poreCount);
    // Nearest neighbour of a sample of pores, by brute force.
    for (let i = 0; i < g.poreCount; i += 97) {
      let best = Infinity;
      for (let j = 0; j < g.poreCount; j++) {
        if (j === i) continue;
        best = Math.min(best, Math.hypot(g.positions[i * 3] - g.positions[j * 3], g.positions[i * 3 + 1] - g.positions[j * 3 + 1], g.positions[i * 3 + 2] - g.positions[j * 3 + 2]));
      }
      expect(best).toBeGreaterThanOrEqual(minDist * 0.999);
    }
  });

  it('puts every strand in exactly one wisp of neighbouring pores, the key hair at its centre', () => {
    const { wispOffsets, wisp } = model;
    const n = model.strands.strandCount;
    const count = new Uint32Array(n);
    for (let w = 0; w + 1 < wispOffsets.length; w++) {
      for (let i = wispOffsets[w]; i < wispOffsets[w + 1]; i++) { count[i]++; expect(wisp[i]).toBe(w); }
    }
    expect(count.every((c) => c === 1)).toBe(true);
    const wisps = wispOffsets.length - 1;
    expect(model.keys.strandCount).toBe(wisps);
    expect(n / wisps).toBeGreaterThan(params.wispSize * 0.9);
    expect(n / wisps).toBeLessThan(params.wispSize * 1.1);
    // Wisps are compact: each pore is within a few wisp radii of its key root.
    const g = model.growth;
    const wispRadius = Math.sqrt(g.area / wisps / Math.PI);
    const kp = model.keys.positions(), ko = model.keys.offsets();
    for (let i = 0; i < n; i += 7) {
      const k = ko[wisp[i]] * 3;
      expect(Math.hypot(g.positions[i * 3] - kp[k], g.positions[i * 3 + 1] - kp[k + 1], g.positions[i * 3 + 2] - kp[k + 2])).toBeLessThan(3 * wispRadius);
    }
  });

  it('grows tangent to the scalp', () => {
    const g = model.growth;
    for (let i = 0; i < g.poreCount; i++) {
      const d = g.directions.subarray(i * 3, i * 3 + 3), nrm = g.normals.subarray(i * 3, i * 3 + 3);
      expect(Math.abs(d[0] * nrm[0] + d[1] * nrm[1] + d[2] * nrm[2])).toBeLessThan(1e-5);
      expect(Math.hypot(d[0], d[1], d[2])).toBeCloseTo(1, 5);
    }
  });

  it('leaves fewer than 0.1% of nodes inside the mesh (exact ray-parity test)', () => {
    const { inside, total } = nodesInside(mannequin, model.strands.positions(), model.strands.offsets());
    expect(total).toBeGreaterThan(100_000);
    expect(inside / total).toBeLessThan(0.001);
  });

  it('collision does real work: without it many nodes would be inside', () => {
    const loose = { ...prepared, buffers: { ...prepared.buffers, up: new Float32Array(prepared.buffers.up.length).fill(-Infinity) } };
    const { model } = growHair(loose, params);
    const { inside, total } = nodesInside(mannequin, model.strands.positions(), model.strands.offsets());
    expect(inside / total).toBeGreaterThan(0.01);
  });

  it('keeps key hair segment lengths exact', () => {
    const p = model.keys.positions(), d = params.length / params.segments, n = params.segments + 1;
    for (let s = 0; s < model.keys.strandCount; s++) {
      for (let i = s * n + 1; i < (s + 1) * n; i++) {
        const len = Math.hypot(p[i * 3] - p[i * 3 - 3], p[i * 3 + 1] - p[i * 3 - 2], p[i * 3 + 2] - p[i * 3 - 1]);
        expect(Math.abs(len - d) / d).toBeLessThan(1e-5);
      }
    }
  });

  it('hangs hair down: tips are lower than roots on average', () => {
    const p = model.strands.positions(), o = model.strands.offsets();
    let drop = 0;
    for (let s = 0; s < model.strands.strandCount; s++) drop += p[o[s] * 3 + 1] - p[(o[s + 1] - 1) * 3 + 1];
    expect(drop / model.strands.strandCount).toBeGreaterThan(8);
  });

  it('is deterministic: same seed, same hair bit for bit; another seed, other hair', () => {
    const a = model.strands.positions();
    const b = growHair(prepareHead(createMannequin(), 256), params).model.strands.positions();
    expect(Buffer.from(a.buffer).equals(Buffer.from(b.buffer))).toBe(true);
    const c = growHair(prepared, { ...params, seed: 2 }).model.strands.positions();
    expect(Buffer.from(a.buffer).equals(Buffer.from(c.buffer))).toBe(false);
  });
});

describe.skipIf(!hasShared)('modeling stage on the lee-perry-smith head', () => {
  let head: HeadMesh;
  beforeAll(async () => {
    head = await parseHeadFile('LeePerrySmith.glb', readFileSync(LEE_PERRY_SMITH), measureLandmarks(mannequin.positions));
  });

  it('is normalised to the head frame at real size', () => {
    const l = measureLandmarks(head.positions);
    const ref = measureLandmarks(mannequin.positions);
    expect(l.top).toBeCloseTo(ref.top, 3);
    expect(l.scaleLength).toBeCloseTo(ref.scaleLength, 1);
    let maxZ = -Infinity, noseY = 0;
    for (let i = 0; i < head.positions.length; i += 3) if (head.positions[i + 2] > maxZ) { maxZ = head.positions[i + 2]; noseY = head.positions[i + 1]; }
    // The nose points +Z, at a human distance in front of the ears, between the chin and the top.
    expect(maxZ).toBeGreaterThan(8);
    expect(maxZ).toBeLessThan(16);
    expect(noseY).toBeLessThan(ref.top - 8);
    expect(noseY).toBeGreaterThan(ref.top - 22);
  });

  it('detects a plausible scalp and grows hair with fewer than 0.1% of nodes inside', () => {
    const prepared = prepareHead(head, 256);
    const area = hairAreaCm2(head, prepared.hairArea);
    expect(area).toBeGreaterThan(300);
    expect(area).toBeLessThan(1000);
    expect(new Set(prepared.hairArea.regions).size).toBe(REGION_COUNT);
    const { model } = growHair(prepared, params);
    const { inside, total } = nodesInside(head, model.strands.positions(), model.strands.offsets());
    expect(total).toBeGreaterThan(100_000);
    expect(inside / total).toBeLessThan(0.001);
  });
});
