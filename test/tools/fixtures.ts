/**
 * Hair to test tools on. `straightGroom`: wisps of straight strands hanging
 * from given roots, far enough from the mannequin that no collision interferes,
 * so geometry can be checked exactly. `headGroom`: real hair grown on the mannequin.
 */
import { createMannequin } from '../../src/core/mannequin.ts';
import { growHair, prepareHead, type HairModel, type PreparedHead } from '../../src/core/hair-model.ts';
import { DEFAULT_PARAMS, resolveParams, type ModelParams } from '../../src/core/params.ts';
import { Strands } from '../../src/core/strands.ts';
import { regrowWisps } from '../../src/core/strand-regrowth.ts';
import { createGroom, type Groom } from '../../src/tools/groom.ts';
import type { GrowthMap } from '../../src/core/growth-map.ts';

export const RESOLUTION = 128;
let prepared: PreparedHead | undefined;
export function mannequinPrepared(): PreparedHead {
  prepared ??= prepareHead(createMannequin(), RESOLUTION);
  return prepared;
}

/**
 * One wisp per root (x, y, z), each of `perWisp` strands whose roots sit on a
 * small ring (radius 0.2 cm in the xz plane) about it, all hanging straight down.
 */
export function straightGroom(roots: [number, number, number][], opts: { length?: number; segments?: number; perWisp?: number } = {}): Groom {
  const params: ModelParams = { ...DEFAULT_PARAMS, length: opts.length ?? 20, segments: opts.segments ?? 20, lengthVariation: 0, collisionResolution: RESOLUTION };
  const perWisp = opts.perWisp ?? 1, nodes = params.segments + 1, d = params.length / params.segments;
  const wisps = roots.length, n = wisps * perWisp;
  const pos = new Float32Array(n * 3);
  roots.forEach(([x, y, z], w) => {
    for (let k = 0; k < perWisp; k++) {
      const a = 2 * Math.PI * k / Math.max(1, perWisp - 1), r = k === 0 ? 0 : 0.2;
      pos.set([x + r * Math.cos(a), y, z + r * Math.sin(a)], (w * perWisp + k) * 3);
    }
  });
  const wispOffsets = Uint32Array.from({ length: wisps + 1 }, (_, w) => w * perWisp);
  const wisp = Uint32Array.from({ length: n }, (_, i) => Math.floor(i / perWisp));
  const growth: GrowthMap = {
    area: 1, poreCount: n, positions: pos, normals: new Float32Array(n * 3), directions: new Float32Array(n * 3),
    triangle: new Uint32Array(n), region: new Uint8Array(n), wisp, wispOffsets,
  };
  const keys = Strands.uniform(wisps, nodes);
  const kp = keys.positionsForWrite();
  roots.forEach(([x, y, z], w) => { for (let j = 0; j < nodes; j++) kp.set([x, y - j * d, z], (w * nodes + j) * 3); });
  const length = new Float32Array(n).fill(params.length);
  const model: HairModel = {
    strands: Strands.uniform(n, nodes), keys, growth, length, cut: length.slice(), clusters: [],
    pore: Uint32Array.from({ length: n }, (_, i) => i), wisp, region: growth.region, wispOffsets,
    lengthScale: new Float64Array(wisps).fill(1), clump: new Float64Array(wisps),
  };
  regrowWisps(model, Uint32Array.from({ length: wisps }, (_, w) => w), params, mannequinPrepared().buffers);
  return createGroom(mannequinPrepared(), params, model);
}

/** Hair grown on the mannequin (about 12,000 strands by default). */
export function headGroom(overrides: Partial<ModelParams> = {}): Groom {
  const params = resolveParams({ density: 25, wispSize: 16, length: 30, segments: 30, collisionResolution: RESOLUTION, ...overrides });
  return createGroom(mannequinPrepared(), params, growHair(mannequinPrepared(), params).model);
}

/** A copy of what a groom's strands and key hairs are now. */
export function snapshot(g: Groom) {
  return {
    strands: g.model.strands.positions().slice(), offsets: g.model.strands.offsets().slice(),
    keys: g.model.keys.positions().slice(), cut: g.model.cut.slice(), locked: g.locked.slice(),
    lengthScale: g.model.lengthScale.slice(), clump: g.model.clump.slice(),
  };
}

/** Index of the first element where two arrays differ, or -1 (bit for bit). */
export function firstDifference(a: ArrayLike<number>, b: ArrayLike<number>): number {
  if (a.length !== b.length) return Math.min(a.length, b.length);
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return i;
  return -1;
}

export function expectSameHair(a: ReturnType<typeof snapshot>, b: ReturnType<typeof snapshot>): void {
  for (const k of ['strands', 'offsets', 'keys', 'cut', 'locked', 'lengthScale', 'clump'] as const) {
    const at = firstDifference(a[k], b[k]);
    if (at >= 0) throw new Error(`${k} differ at ${at}: ${a[k][at]} vs ${b[k][at]}`);
  }
}

/** Segment lengths of the key hair of wisp w. */
export function keySegments(g: Groom, w: number): number[] {
  const p = g.model.keys.positions(), o = g.model.keys.offsets();
  const out: number[] = [];
  for (let j = o[w] + 1; j < o[w + 1]; j++) out.push(Math.hypot(p[j * 3] - p[j * 3 - 3], p[j * 3 + 1] - p[j * 3 - 2], p[j * 3 + 2] - p[j * 3 - 1]));
  return out;
}

export function keyNode(g: Groom, w: number, j: number): [number, number, number] {
  const p = g.model.keys.positions(), o = (g.model.keys.offsets()[w] + j) * 3;
  return [p[o], p[o + 1], p[o + 2]];
}
