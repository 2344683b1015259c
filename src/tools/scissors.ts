/**
 * Scissors (the paper §4.1.1): every drawn strand of the selected wisps is cut
 * where it first crosses the blade, counting from its root; the nodes beyond go
 * and a new node is put exactly at the crossing. The blade is either the surface
 * the blade segment (the sample's position ± radius along its direction) sweeps
 * between two samples, or, with blade 'plane', a disc of that radius about the
 * sample with the direction as its normal. Key hairs stay whole: they are the
 * guides that cut strands keep following when the hair is combed afterwards.
 */
import type { StrokeStep } from './stroke-context.ts';
import type { ToolParams } from './tool-params.ts';
import { setCut } from './groom.ts';

/** Shortest length a cut leaves, cm: a blade on the scalp does not shave. */
export const MIN_KEPT = 0.1;

/** Triangles of the blade for this step, 9 numbers each; empty when the step cuts nothing. */
export function bladeTriangles(s: StrokeStep, params: ToolParams<'scissors'>): Float64Array {
  const r = params.radius;
  const end = (x: readonly number[], d: readonly number[], sign: number) => [x[0] + sign * r * d[0], x[1] + sign * r * d[1], x[2] + sign * r * d[2]];
  if (params.blade === 'plane') {
    // The disc as a fan of 32 triangles.
    const [cx, cy, cz] = s.sample.position, [nx, ny, nz] = s.sample.direction;
    const ax = Math.abs(nx) < 0.9 ? [1, 0, 0] : [0, 1, 0];
    let ux = ny * ax[2] - nz * ax[1], uy = nz * ax[0] - nx * ax[2], uz = nx * ax[1] - ny * ax[0];
    const ul = Math.hypot(ux, uy, uz); ux /= ul; uy /= ul; uz /= ul;
    const vx = ny * uz - nz * uy, vy = nz * ux - nx * uz, vz = nx * uy - ny * ux;
    const n = 32, out = new Float64Array(n * 9);
    // The fan's rim lies outside the circle so the whole disc cuts.
    const rr = r / Math.cos(Math.PI / n);
    for (let k = 0; k < n; k++) {
      const a0 = 2 * Math.PI * k / n, a1 = 2 * Math.PI * (k + 1) / n;
      out.set([cx, cy, cz,
        cx + rr * (Math.cos(a0) * ux + Math.sin(a0) * vx), cy + rr * (Math.cos(a0) * uy + Math.sin(a0) * vy), cz + rr * (Math.cos(a0) * uz + Math.sin(a0) * vz),
        cx + rr * (Math.cos(a1) * ux + Math.sin(a1) * vx), cy + rr * (Math.cos(a1) * uy + Math.sin(a1) * vy), cz + rr * (Math.cos(a1) * uz + Math.sin(a1) * vz)], k * 9);
    }
    return out;
  }
  if (!s.previous) return new Float64Array(0);
  const p = s.previous, q = s.sample;
  const a0 = end(p.position, p.direction, -1), b0 = end(p.position, p.direction, 1);
  const a1 = end(q.position, q.direction, -1), b1 = end(q.position, q.direction, 1);
  return Float64Array.from([...a0, ...b0, ...b1, ...a0, ...b1, ...a1]);
}

/** Parameter t in [0, 1] where segment p + t (q - p) meets triangle k of `tris`, or -1 (Möller–Trumbore). */
function segmentHit(tris: Float64Array, k: number, px: number, py: number, pz: number, qx: number, qy: number, qz: number): number {
  const o = k * 9;
  const e1x = tris[o + 3] - tris[o], e1y = tris[o + 4] - tris[o + 1], e1z = tris[o + 5] - tris[o + 2];
  const e2x = tris[o + 6] - tris[o], e2y = tris[o + 7] - tris[o + 1], e2z = tris[o + 8] - tris[o + 2];
  const dx = qx - px, dy = qy - py, dz = qz - pz;
  const hx = dy * e2z - dz * e2y, hy = dz * e2x - dx * e2z, hz = dx * e2y - dy * e2x;
  const det = e1x * hx + e1y * hy + e1z * hz;
  if (Math.abs(det) < 1e-12) return -1;
  const inv = 1 / det;
  const sx = px - tris[o], sy = py - tris[o + 1], sz = pz - tris[o + 2];
  const u = (sx * hx + sy * hy + sz * hz) * inv;
  if (u < 0 || u > 1) return -1;
  const cx = sy * e1z - sz * e1y, cy = sz * e1x - sx * e1z, cz = sx * e1y - sy * e1x;
  const v = (dx * cx + dy * cy + dz * cz) * inv;
  if (v < 0 || u + v > 1) return -1;
  const t = (e2x * cx + e2y * cy + e2z * cz) * inv;
  return t >= 0 && t <= 1 ? t : -1;
}

/** Cuts the strands of the step's wisps at the blade; returns how many strands got shorter. */
export function scissorsStep(s: StrokeStep, params: ToolParams<'scissors'>): number {
  const tris = bladeTriangles(s, params);
  const nt = tris.length / 9;
  if (nt === 0) return 0;
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let k = 0; k < tris.length; k++) { lo[k % 3] = Math.min(lo[k % 3], tris[k]); hi[k % 3] = Math.max(hi[k % 3], tris[k]); }
  const { model, params: mp } = s.groom;
  const kp = model.keys.positions(), ko = model.keys.offsets();
  const sp = model.strands.positions(), so = model.strands.offsets();
  // Cut lengths are kept as a share of the wisp's lengthScale (see HairModel).
  const segmentOf = (i: number) => (model.length[i] / mp.segments) * model.lengthScale[model.wisp[i]];
  let cut = 0;
  for (const w of s.wisps) {
    // Strands stay near their key hair: skip wisps none of whose key segments, widened, meets the blade's box.
    const m = 2 * s.groom.wispRadius[w] + 1;
    let near = false;
    for (let j = ko[w]; j + 1 < ko[w + 1] && !near; j++) {
      near = true;
      for (let c = 0; c < 3 && near; c++) {
        const a = kp[j * 3 + c], b = kp[j * 3 + 3 + c];
        near = Math.max(a, b) > lo[c] - m && Math.min(a, b) < hi[c] + m;
      }
    }
    if (!near) continue;
    for (let i = model.wispOffsets[w]; i < model.wispOffsets[w + 1]; i++) {
      const segment = segmentOf(i);
      for (let j = so[i]; j + 1 < so[i + 1]; j++) {
        const px = sp[j * 3], py = sp[j * 3 + 1], pz = sp[j * 3 + 2], qx = sp[j * 3 + 3], qy = sp[j * 3 + 4], qz = sp[j * 3 + 5];
        if (Math.max(px, qx) < lo[0] || Math.min(px, qx) > hi[0] || Math.max(py, qy) < lo[1] || Math.min(py, qy) > hi[1] || Math.max(pz, qz) < lo[2] || Math.min(pz, qz) > hi[2]) continue;
        let t = 2;
        for (let k = 0; k < nt; k++) { const h = segmentHit(tris, k, px, py, pz, qx, qy, qz); if (h >= 0 && h < t) t = h; }
        if (t > 1) continue;
        const kept = Math.max(MIN_KEPT, (j - so[i]) * segment + t * Math.hypot(qx - px, qy - py, qz - pz));
        const sized = model.lengthScale[w];
        if (kept < model.cut[i] * sized) { setCut(s.groom, i, Math.fround(kept / sized)); cut++; }
        break;
      }
    }
  }
  return cut;
}
