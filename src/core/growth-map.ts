/**
 * The growth map (the paper §3.1): pores on the hair area from two parameters,
 * pore density (pores per cm²) and wisp size (strands per wisp). Pores are spread
 * as blue noise (dart throwing with a minimum distance), grouped into wisps of
 * neighbouring pores around blue-noise centres, and the centre pore of each
 * wisp grows its key hair. Pores come out sorted by wisp, centre first.
 */
import type { HeadMesh } from './head-mesh.ts';
import type { HairArea } from './hair-area.ts';
import { hairTriangleAreas } from './hair-area.ts';
import type { GrowthDirections } from './growth-direction.ts';
import { growthDirection } from './growth-direction.ts';
import { createRandom, deriveSeed, type Random } from './random.ts';
import { SpatialHash } from './spatial-hash.ts';
import { length3 } from './vec3.ts';
import { partingCode } from './parting.ts';

export interface GrowthMap {
  /** Hair area, cm². */
  area: number;
  poreCount: number;
  /** Pore positions on the scalp, head frame cm. */
  positions: Float32Array;
  /** Unit scalp normals at the pores. */
  normals: Float32Array;
  /** Unit growth directions, tangent to the scalp. */
  directions: Float32Array;
  /** Mesh triangle of each pore. */
  triangle: Uint32Array;
  /** Region of each pore. */
  region: Uint8Array;
  /** Wisp of each pore. */
  wisp: Uint32Array;
  /** Pores of wisp w: wispOffsets[w] .. wispOffsets[w + 1] - 1; the first is its centre. */
  wispOffsets: Uint32Array;
}

/** Minimum pore distance as a share of the mean spacing: well below jamming, so darts land quickly. */
const SPACING = Math.sqrt(0.4);
/** Darts thrown per pore wanted before the rest is filled without the distance test. */
const MAX_TRIES = 30;

export function buildGrowthMap(
  head: HeadMesh, hairArea: HairArea, directions: GrowthDirections,
  density: number, wispSize: number, seed: number, faceClear = 0,
): GrowthMap {
  const areas = hairTriangleAreas(head, hairArea);
  const cdf = new Float64Array(areas.length);
  let total = 0;
  for (let i = 0; i < areas.length; i++) { total += areas[i]; cdf[i] = total; }
  const n = Math.max(1, Math.round(density * total));
  const random = createRandom(deriveSeed(seed, 1));

  // 1. Pores: dart throwing, stopped at exactly n.
  const hash = new SpatialHash(SPACING * Math.sqrt(total / n), n);
  const triOf = new Uint32Array(n);
  const bary = new Float32Array(n * 2);
  const idx = head.indices, p = head.positions;
  let tries = 0;
  while (hash.count < n) {
    const forced = tries++ > MAX_TRIES * n;
    const k = pickTriangle(cdf, random() * total);
    // Uniform point on a triangle: barycentric (1 - u - v, u, v) with u = √r1 (1 - r2), v = √r1 r2.
    const r1 = Math.sqrt(random()), r2 = random();
    const u = r1 * (1 - r2), v = r1 * r2;
    const t = hairArea.triangles[k] * 3;
    const a = idx[t] * 3, b = idx[t + 1] * 3, c = idx[t + 2] * 3;
    const l0 = 1 - u - v;
    const x = l0 * p[a] + u * p[b] + v * p[c];
    const y = l0 * p[a + 1] + u * p[b + 1] + v * p[c + 1];
    const z = l0 * p[a + 2] + u * p[b + 2] + v * p[c + 2];
    if (!forced && hash.anyWithinCell(x, y, z)) continue;
    const i = hash.insert(x, y, z);
    triOf[i] = k; bary[i * 2] = u; bary[i * 2 + 1] = v;
  }

  // Unit normals at the pores (in dart order).
  const nrm = head.normals;
  const normals = new Float64Array(n * 3);
  for (let i = 0; i < n; i++) {
    const t = hairArea.triangles[triOf[i]] * 3;
    const a = idx[t] * 3, b = idx[t + 1] * 3, c = idx[t + 2] * 3;
    const u = bary[i * 2], v = bary[i * 2 + 1], l0 = 1 - u - v;
    const nx = l0 * nrm[a] + u * nrm[b] + v * nrm[c];
    const ny = l0 * nrm[a + 1] + u * nrm[b + 1] + v * nrm[c + 1];
    const nz = l0 * nrm[a + 2] + u * nrm[b + 2] + v * nrm[c + 2];
    const nl = length3(nx, ny, nz) || 1;
    normals[i * 3] = nx / nl; normals[i * 3 + 1] = ny / nl; normals[i * 3 + 2] = nz / nl;
  }

  // 2. Wisps: blue-noise centres among the pores, every pore joins its nearest centre
  // (on its own side of every drawn part).
  const wispCount = Math.max(1, Math.min(n, Math.round(n / wispSize)));
  const centres = chooseCentres(hash.points, n, wispCount, total, random);
  const centreHash = new SpatialHash(SPACING * Math.sqrt(total / wispCount), wispCount);
  for (let w = 0; w < wispCount; w++) {
    const c = centres[w] * 3;
    centreHash.insert(hash.points[c], hash.points[c + 1], hash.points[c + 2]);
  }
  const wispOfPore = new Uint32Array(n);
  const isCentre = new Uint8Array(n);
  for (let w = 0; w < wispCount; w++) { wispOfPore[centres[w]] = w; isCentre[centres[w]] = 1; }
  const code = sideCodes(directions, hash.points, normals, n);
  const sameSide = code && ((i: number) => (w: number) => code[centres[w]] === code[i]);
  for (let i = 0; i < n; i++) {
    if (isCentre[i]) continue;
    const x = hash.points[i * 3], y = hash.points[i * 3 + 1], z = hash.points[i * 3 + 2];
    const w = sameSide ? centreHash.nearest(x, y, z, sameSide(i)) : -1;
    wispOfPore[i] = w >= 0 ? w : centreHash.nearest(x, y, z);
  }

  // 3. Sort pores by wisp, centre first (counting sort; stable, so the order stays seeded).
  const wispOffsets = new Uint32Array(wispCount + 1);
  for (let i = 0; i < n; i++) wispOffsets[wispOfPore[i] + 1]++;
  for (let w = 0; w < wispCount; w++) wispOffsets[w + 1] += wispOffsets[w];
  const fill = wispOffsets.slice(0, wispCount);
  const order = new Uint32Array(n);
  for (let w = 0; w < wispCount; w++) order[fill[w]++] = centres[w];
  for (let i = 0; i < n; i++) if (!isCentre[i]) order[fill[wispOfPore[i]]++] = i;

  const map: GrowthMap = {
    area: total, poreCount: n,
    positions: new Float32Array(n * 3), normals: new Float32Array(n * 3), directions: new Float32Array(n * 3),
    triangle: new Uint32Array(n), region: new Uint8Array(n), wisp: new Uint32Array(n), wispOffsets,
  };
  for (let j = 0; j < n; j++) {
    const i = order[j];
    const k = triOf[i];
    map.positions.set(hash.points.subarray(i * 3, i * 3 + 3), j * 3);
    const nx = normals[i * 3], ny = normals[i * 3 + 1], nz = normals[i * 3 + 2];
    map.normals.set(normals.subarray(i * 3, i * 3 + 3), j * 3);
    map.triangle[j] = hairArea.triangles[k];
    map.region[j] = hairArea.regions[k];
    map.wisp[j] = wispOfPore[i];
    growthDirection(map.directions, j * 3, directions, hairArea.regions[k],
      hash.points[i * 3], hash.points[i * 3 + 1], hash.points[i * 3 + 2], nx, ny, nz, faceClear);
  }
  return map;
}

/** Per pore, which side of every drawn part it lies on (see partingCode); null without parts. */
function sideCodes(directions: GrowthDirections, points: Float32Array, normals: Float64Array, n: number): Float64Array | null {
  const parts = directions.parts;
  if (!parts || parts.length === 0) return null;
  const code = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const o = i * 3;
    code[i] = partingCode(parts, points[o], points[o + 1], points[o + 2], normals[o], normals[o + 1], normals[o + 2]);
  }
  return code;
}

function pickTriangle(cdf: Float64Array, x: number): number {
  let lo = 0, hi = cdf.length - 1;
  while (lo < hi) {
    const mid = (lo + hi) >>> 1;
    if (cdf[mid] < x) lo = mid + 1; else hi = mid;
  }
  return lo;
}

/** `count` pore indices spread as blue noise: darts over a shuffled pore order, then the rest in that order. */
function chooseCentres(points: Float32Array, n: number, count: number, area: number, random: Random): Uint32Array {
  const perm = new Uint32Array(n);
  for (let i = 0; i < n; i++) perm[i] = i;
  for (let i = n - 1; i > 0; i--) {
    const j = Math.floor(random() * (i + 1));
    const t = perm[i]; perm[i] = perm[j]; perm[j] = t;
  }
  const centres = new Uint32Array(count);
  const taken = new Uint8Array(n);
  const hash = new SpatialHash(SPACING * Math.sqrt(area / count), count);
  let m = 0;
  for (let j = 0; j < n && m < count; j++) {
    const i = perm[j];
    const x = points[i * 3], y = points[i * 3 + 1], z = points[i * 3 + 2];
    if (hash.anyWithinCell(x, y, z)) continue;
    hash.insert(x, y, z);
    centres[m++] = i; taken[i] = 1;
  }
  for (let j = 0; j < n && m < count; j++) if (!taken[perm[j]]) { centres[m++] = perm[j]; taken[perm[j]] = 1; }
  return centres;
}
