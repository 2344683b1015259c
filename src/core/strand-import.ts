/**
 * Strands from another tool as an editable model: their roots attached to the
 * nearest points of the current head's hair area, grouped into wisps of
 * nearby roots, each wisp's longest strand its key hair (resampled to the
 * model's segments), so that every tool, which moves key hairs, works on
 * them, and the strands follow as grown ones do.
 *
 * The strands come in the head frame (cm). A key hair spans the model's
 * length (the longest strand); one shorter than that carries on straight past
 * its tip, where no strand of its wisp reaches. Clumping is off: the strands
 * keep the offsets from their key that their roots give them.
 */
import { BufferAttribute, BufferGeometry, Vector3 } from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import type { HairModel, PreparedHead } from './hair-model.ts';
import type { GrowthMap } from './growth-map.ts';
import { hairAreaCm2 } from './hair-area.ts';
import type { ModelParams } from './params.ts';
import { resolveParams } from './params.ts';
import { regrowWisps } from './strand-regrowth.ts';
import { Strands } from './strands.ts';

/** Imported strands in the head frame, cm. */
export interface ImportedStrands {
  points: Float32Array;
  offsets: Uint32Array;
}

/** The parameters an imported groom is modelled with: its own length, enough segments for its detail, no clumping. */
export function importParams(strands: ImportedStrands, params: ModelParams, prepared: PreparedHead): ModelParams {
  const o = strands.offsets;
  let longest = 0, most = 2;
  for (let s = 0; s + 1 < o.length; s++) { longest = Math.max(longest, arcLength(strands.points, o[s], o[s + 1])); most = Math.max(most, o[s + 1] - o[s]); }
  const area = hairAreaCm2(prepared.head, prepared.hairArea);
  return resolveParams({
    length: Math.min(200, Math.max(0.5, longest)), segments: Math.min(64, Math.max(params.segments, most - 1)), clumpDegree: 0,
    density: Math.min(1000, Math.max(1, (o.length - 1) / area)), lengthVariation: 0,
    // Imported hair is someone's groom as it was made: it is not draped.
    settleSteps: 0,
  }, params);
}

/** The model of `strands` on `prepared`'s hair area, with `params` from importParams (the wisp size is the user's). */
export function importedModel(prepared: PreparedHead, strands: ImportedStrands, params: ModelParams): HairModel {
  const src = strands.points, so = strands.offsets;
  const kept: number[] = [];
  for (let s = 0; s + 1 < so.length; s++) if (so[s + 1] - so[s] >= 2 && arcLength(src, so[s], so[s + 1]) > 1e-4) kept.push(s);
  if (!kept.length) throw new Error('none of the imported strands is longer than 1 µm');
  const n = kept.length;

  // 1. Roots on the scalp: the nearest point of the hair area.
  const scalp = scalpSurface(prepared);
  const root = new Float32Array(n * 3), normal = new Float32Array(n * 3), dir = new Float32Array(n * 3);
  const triangle = new Uint32Array(n), region = new Uint8Array(n);
  const p = new Vector3(), hit = { point: new Vector3(), distance: 0, faceIndex: 0 };
  kept.forEach((s, i) => {
    const a = so[s] * 3;
    p.set(src[a], src[a + 1], src[a + 2]);
    scalp.bvh.closestPointToPoint(p, hit);
    root.set([hit.point.x, hit.point.y, hit.point.z], i * 3);
    const t = scalp.triangles[hit.faceIndex];
    triangle[i] = t;
    region[i] = scalp.regions[hit.faceIndex];
    const nrm = scalp.normal(hit.faceIndex);
    normal.set(nrm, i * 3);
    // The growth direction: the strand's first segment, in the scalp's tangent plane.
    const d = new Vector3(src[a + 3] - src[a], src[a + 4] - src[a + 1], src[a + 5] - src[a + 2]);
    const nv = new Vector3(...nrm);
    d.addScaledVector(nv, -d.dot(nv));
    if (d.lengthSq() < 1e-12) d.set(0, -1, 0).addScaledVector(nv, nv.y);
    dir.set(d.normalize().toArray(), i * 3);
  });

  // 2. Wisps: runs of wispSize strands along a Morton order of the roots (nearby roots, one wisp), the longest first.
  const order = mortonOrder(root, n);
  const wispSize = Math.max(1, params.wispSize);
  const wispCount = Math.ceil(n / wispSize);
  const byWisp: number[] = [];
  const wispOffsets = new Uint32Array(wispCount + 1);
  const lengthOf = (i: number) => arcLength(src, so[kept[i]], so[kept[i] + 1]);
  for (let w = 0; w < wispCount; w++) {
    const members = order.slice(w * wispSize, (w + 1) * wispSize).sort((x, y) => lengthOf(y) - lengthOf(x) || x - y);
    byWisp.push(...members);
    wispOffsets[w + 1] = byWisp.length;
  }

  // 3. The growth map the model keeps: one pore per strand, in wisp order.
  const growth: GrowthMap = {
    area: hairAreaCm2(prepared.head, prepared.hairArea), poreCount: n,
    positions: new Float32Array(n * 3), normals: new Float32Array(n * 3), directions: new Float32Array(n * 3),
    triangle: new Uint32Array(n), region: new Uint8Array(n), wisp: new Uint32Array(n), wispOffsets,
  };
  const length = new Float32Array(n);
  byWisp.forEach((i, k) => {
    growth.positions.set(root.subarray(i * 3, i * 3 + 3), k * 3);
    growth.normals.set(normal.subarray(i * 3, i * 3 + 3), k * 3);
    growth.directions.set(dir.subarray(i * 3, i * 3 + 3), k * 3);
    growth.triangle[k] = triangle[i];
    growth.region[k] = region[i];
    length[k] = Math.min(params.length, lengthOf(i));
  });
  for (let w = 0; w < wispCount; w++) for (let k = wispOffsets[w]; k < wispOffsets[w + 1]; k++) growth.wisp[k] = w;

  // 4. Key hairs: each wisp's longest strand, moved onto its root, resampled to the model's segments over the model's length.
  const nodes = params.segments + 1;
  const keys = Strands.uniform(wispCount, nodes);
  const kp = keys.positionsForWrite();
  for (let w = 0; w < wispCount; w++) {
    const i = byWisp[wispOffsets[w]], s = kept[i], a = so[s] * 3;
    resample(src, so[s], so[s + 1], params.length, nodes, kp, w * nodes,
      root[i * 3] - src[a], root[i * 3 + 1] - src[a + 1], root[i * 3 + 2] - src[a + 2]);
  }
  const pore = new Uint32Array(n);
  for (let k = 0; k < n; k++) pore[k] = k;
  const model: HairModel = {
    strands: Strands.uniform(n, nodes), keys, growth, length, cut: length.slice(), clusters: [], pore,
    wisp: growth.wisp, region: growth.region, wispOffsets,
    lengthScale: new Float64Array(wispCount).fill(1), clump: new Float64Array(wispCount),
  };
  regrowWisps(model, Uint32Array.from({ length: wispCount }, (_, w) => w), params, prepared.buffers);
  return model;
}

function arcLength(p: Float32Array, from: number, to: number): number {
  let len = 0;
  for (let k = from + 1; k < to; k++) len += Math.hypot(p[k * 3] - p[k * 3 - 3], p[k * 3 + 1] - p[k * 3 - 2], p[k * 3 + 2] - p[k * 3 - 1]);
  return len;
}

/**
 * `nodes` points `length / (nodes - 1)` apart along the polyline of points
 * from..to-1, moved by (dx, dy, dz); past its tip it goes on straight, along
 * its last segment that has a length (a repeated tip point has none).
 */
function resample(p: Float32Array, from: number, to: number, length: number, nodes: number, out: Float32Array, first: number, dx: number, dy: number, dz: number): void {
  const n = to - from;
  const seg = (i: number) => Math.hypot(p[i * 3 + 3] - p[i * 3], p[i * 3 + 4] - p[i * 3 + 1], p[i * 3 + 5] - p[i * 3 + 2]);
  const along = new Float64Array(n);
  for (let i = 1; i < n; i++) along[i] = along[i - 1] + seg(from + i - 1);
  const total = along[n - 1];
  let e = to - 2;
  while (e > from && seg(e) < 1e-9) e--;
  const el = seg(e) || 1, tip = (to - 1) * 3;
  const step = length / (nodes - 1);
  let k = 0;
  for (let j = 0; j < nodes; j++) {
    const want = j * step, o = (first + j) * 3;
    if (want >= total) {
      const past = want - total;
      out[o] = p[tip] + ((p[e * 3 + 3] - p[e * 3]) / el) * past + dx;
      out[o + 1] = p[tip + 1] + ((p[e * 3 + 4] - p[e * 3 + 1]) / el) * past + dy;
      out[o + 2] = p[tip + 2] + ((p[e * 3 + 5] - p[e * 3 + 2]) / el) * past + dz;
      continue;
    }
    // The segment holding `want`: along[k] <= want < along[k + 1], so it has a length.
    while (along[k + 1] <= want) k++;
    const t = (want - along[k]) / (along[k + 1] - along[k]), a = (from + k) * 3;
    out[o] = p[a] + (p[a + 3] - p[a]) * t + dx;
    out[o + 1] = p[a + 1] + (p[a + 4] - p[a + 1]) * t + dy;
    out[o + 2] = p[a + 2] + (p[a + 5] - p[a + 2]) * t + dz;
  }
}

/** The hair area's triangles as a BVH, with their head triangle, region and normal. */
function scalpSurface(prepared: PreparedHead) {
  const { head, hairArea } = prepared;
  const idx = new Uint32Array(hairArea.triangles.length * 3);
  hairArea.triangles.forEach((t, i) => idx.set(head.indices.subarray(t * 3, t * 3 + 3), i * 3));
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(head.positions, 3));
  g.setIndex(new BufferAttribute(idx, 1));
  const bvh = new MeshBVH(g, { indirect: true });
  const p = head.positions;
  return {
    bvh, triangles: hairArea.triangles, regions: hairArea.regions,
    normal(face: number): [number, number, number] {
      const a = idx[face * 3] * 3, b = idx[face * 3 + 1] * 3, c = idx[face * 3 + 2] * 3;
      const n = new Vector3(p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]).cross(new Vector3(p[c] - p[a], p[c + 1] - p[a + 1], p[c + 2] - p[a + 2])).normalize();
      return [n.x, n.y, n.z];
    },
  };
}

/** Indices 0..n-1 in Morton (Z-curve) order of their points: neighbours on the curve lie close on the scalp. */
function mortonOrder(p: Float32Array, n: number): number[] {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < n * 3; i++) { lo[i % 3] = Math.min(lo[i % 3], p[i]); hi[i % 3] = Math.max(hi[i % 3], p[i]); }
  const span = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) || 1;
  // Ten bits an axis, interleaved: 30 bits, exact in a double.
  const codes = Array.from({ length: n }, (_, i) => {
    const q = [0, 1, 2].map((k) => Math.min(1023, Math.floor(((p[i * 3 + k] - lo[k]) / span) * 1023)));
    let c = 0;
    for (let b = 9; b >= 0; b--) for (const v of q) c = c * 2 + ((v >> b) & 1);
    return c;
  });
  return Array.from({ length: n }, (_, i) => i).sort((a, b) => codes[a] - codes[b] || a - b);
}
