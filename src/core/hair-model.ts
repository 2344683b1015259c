/**
 * The modeling stage of the paper (§3) end to end: growth map, key hairs bent as
 * cantilever beams with collision, strands following their key hairs as wisps,
 * and a last collision pass. Same head, parameters and seed: the same hair, bit for bit.
 */
import type { HeadMesh } from './head-mesh.ts';
import type { HairArea } from './hair-area.ts';
import { detectHairArea, validateHairArea } from './hair-area.ts';
import type { GrowthDirections } from './growth-direction.ts';
import { defaultGrowthDirections, facePull } from './growth-direction.ts';

/** The way hair parted from the face is combed as it grows: back over the head, a little down (unit). */
const COMB = [0, -0.316, -0.949] as const;
import type { GrowthMap } from './growth-map.ts';
import { buildGrowthMap } from './growth-map.ts';
import type { ContourBuffers } from './contour-buffers.ts';
import { buildContourBuffers } from './contour-buffers.ts';
import { collisionWith } from './follow-the-leader.ts';
import { bendCantilever } from './cantilever.ts';
import { regrowWisps } from './strand-regrowth.ts';
import type { Cluster } from './cluster.ts';
import type { ModelParams } from './params.ts';
import { createRandom, deriveSeed } from './random.ts';
import { Strands } from './strands.ts';

/** A head ready to grow hair on: its hair area and contour buffers, built once. */
export interface PreparedHead {
  head: HeadMesh;
  hairArea: HairArea;
  directions: GrowthDirections;
  buffers: ContourBuffers;
  bufferResolution: number;
}

export interface HairModel {
  /** One strand per pore, sorted by wisp. */
  strands: Strands;
  /** One key hair per wisp. */
  keys: Strands;
  /** Per strand: its pore in `growth`, wisp, region and grown length (cm). */
  pore: Uint32Array;
  wisp: Uint32Array;
  region: Uint8Array;
  length: Float32Array;
  /** Per strand: the length the scissors left, cm (= length while uncut). */
  cut: Float32Array;
  /** Strands of wisp w: wispOffsets[w] .. wispOffsets[w + 1] - 1. */
  wispOffsets: Uint32Array;
  /**
   * Per wisp: its size along the hair as a share of what it grew to (the length
   * brush; 1 as grown). Its key hair is `params.length` times it long, and strand
   * i, with its cut, `length[i]` and `cut[i]` times it: the strand layout, which
   * only the ratio of cut to length decides, stays as it is.
   */
  lengthScale: Float64Array;
  /**
   * Per wisp, -1..1: how far the clump brush drew its strands toward its key hair
   * (1: the clump degree becomes 1, tips on the key) or loosened them (-1: degree
   * -1); 0 as grown. See wispClump.
   */
  clump: Float64Array;
  clusters: Cluster[];
  growth: GrowthMap;
}

/** Segment length of wisp w's key hair, cm, for key hairs that grew `length` cm in `segments` segments. */
export function keySegment(model: HairModel, w: number, length: number, segments: number): number {
  return (length / segments) * model.lengthScale[w];
}

export interface StageTimes {
  growthMap: number;
  keyHairs: number;
  /** The key hairs shaped further before the strands follow them (a drape), or 0. */
  shape: number;
  /** Strands following their key hairs, with their lengths and collision. */
  strands: number;
  total: number;
}

export function prepareHead(head: HeadMesh, resolution: number, hairArea?: HairArea, directions?: GrowthDirections): PreparedHead {
  const area = hairArea ?? detectHairArea(head);
  validateHairArea(head, area);
  return {
    head, hairArea: area, directions: directions ?? defaultGrowthDirections(),
    buffers: buildContourBuffers(head, resolution), bufferResolution: resolution,
  };
}

/**
 * `shapeKeys`, when given, changes the key hairs of the grown model before its
 * strands are grown from them (the physics layer drapes them there).
 */
export function growHair(
  prepared: PreparedHead, params: ModelParams, now: () => number = () => performance.now(), shapeKeys?: (model: HairModel) => void,
): { model: HairModel; times: StageTimes } {
  const t0 = now();
  const growth = buildGrowthMap(prepared.head, prepared.hairArea, prepared.directions, params.density, params.wispSize, params.seed, params.faceClear);
  const t1 = now();

  const wispCount = growth.wispOffsets.length - 1;
  const nodes = params.segments + 1;
  const keys = Strands.uniform(wispCount, nodes);
  const kp = keys.positionsForWrite();
  const buffers = prepared.buffers;
  const collide = collisionWith(buffers);
  const rootLift = params.rootAngle * Math.PI / 180;
  const gp = growth.positions, gd = growth.directions, gn = growth.normals;
  for (let w = 0; w < wispCount; w++) {
    const c = growth.wispOffsets[w] * 3;
    // Hair parted away from the face leaves the scalp along it and is combed back over the head as it grows, rather
    // than standing up off the forehead, where its weight would tip it forward over the face.
    const f = facePull(gp[c + 2], params.faceClear);
    const lift = rootLift * (1 - f);
    const cl = Math.cos(lift), sl = Math.sin(lift);
    const dl = Math.hypot(f * COMB[0], -(1 - f) + f * COMB[1], f * COMB[2]);
    const down = f > 0 ? [f * COMB[0] / dl, (-(1 - f) + f * COMB[1]) / dl, f * COMB[2] / dl] as const : undefined;
    bendCantilever(kp, w * nodes, gp[c], gp[c + 1], gp[c + 2],
      gd[c] * cl + gn[c] * sl, gd[c + 1] * cl + gn[c + 1] * sl, gd[c + 2] * cl + gn[c + 2] * sl,
      params, collide, down);
  }
  const t2 = now();

  const n = growth.poreCount;
  const length = new Float32Array(n);
  const random = createRandom(deriveSeed(params.seed, 2));
  for (let w = 0; w < wispCount; w++) {
    const c = growth.wispOffsets[w];
    for (let i = c; i < growth.wispOffsets[w + 1]; i++) length[i] = params.length * (i === c ? 1 : 1 - params.lengthVariation * random());
  }
  // Strands are grown in pore order, so strand i comes from pore i.
  const pore = new Uint32Array(n);
  for (let i = 0; i < n; i++) pore[i] = i;
  const model: HairModel = {
    strands: Strands.uniform(n, nodes), keys, growth, length, cut: length.slice(), clusters: [], pore,
    wisp: growth.wisp, region: growth.region, wispOffsets: growth.wispOffsets,
    lengthScale: new Float64Array(wispCount).fill(1), clump: new Float64Array(wispCount),
  };
  const tShape = now();
  shapeKeys?.(model);
  const tShaped = now();
  const all = new Uint32Array(wispCount);
  for (let w = 0; w < wispCount; w++) all[w] = w;
  regrowWisps(model, all, params, buffers);
  const t3 = now();
  return { model, times: { growthMap: t1 - t0, keyHairs: t2 - t1, shape: tShaped - tShape, strands: t3 - t2 - (tShaped - tShape), total: t3 - t0 } };
}
