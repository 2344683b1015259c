/**
 * Drape: the key hairs run to rest under their weight with softer bending and
 * hair–hair volume, and the result is kept as their new shape (the `settle`
 * operation, and grown hair by default). Segment lengths are restored exactly
 * and the contour buffers keep every node out of the body afterwards, as after any tool.
 */
import type { ContourBuffers } from '../core/contour-buffers.ts';
import { followTheLeader } from '../core/follow-the-leader.ts';
import type { HeadMesh } from '../core/head-mesh.ts';
import type { HairModel } from '../core/hair-model.ts';
import { bodySdf } from './body-sdf.ts';
import { GuideSim, type SimSettings } from './guide-sim.ts';

export interface DrapeParams {
  /** Steps of 1/60 s. */
  steps: number;
  /** 0..1: bending stiffness toward the shape before the drape. */
  bend: number;
  /** 0..1: volume preservation between hairs. */
  volume: number;
}

export const DEFAULT_DRAPE: Readonly<DrapeParams> = { steps: 60, bend: 0.25, volume: 0.5 };

/** The drape's simulation: full weight, no preload, soft bending, hair keeping its volume. */
export function drapeSettings(params: DrapeParams, gravity: number): SimSettings {
  return {
    gravity, sagFree: false, bend: params.bend, rootBend: 0.9, rootReach: 0.3, shape: 0.5, shapeReach: 0.25, drag: 4, ftlDamping: 0.9,
    volume: params.volume, packing: 0.015, friction: 0.15, bodyFriction: 0.5,
  };
}

/**
 * Drapes the key hairs of the wisps where `active` is 1 (all others hold
 * still and are felt by the moving ones) and writes them into the model's key
 * hairs, whose segments are `segment` cm (times the wisp's lengthScale). Returns the simulation, for its energy.
 */
export function drapeKeys(
  head: HeadMesh, buffers: ContourBuffers, model: HairModel, active: Uint8Array, params: DrapeParams, gravity: number, segment: number,
): GuideSim {
  const keys = model.keys, ko = keys.offsets(), count = keys.strandCount;
  const nodes = count > 0 ? ko[1] - ko[0] : 0;
  const hair = new Float32Array(count);
  for (let w = 0; w < count; w++) hair[w] = model.wispOffsets[w + 1] - model.wispOffsets[w];
  const sim = new GuideSim({ sdf: bodySdf(head), buffers }, keys.positions(), nodes, count, active, hair, drapeSettings(params, gravity));
  for (let s = 0; s < params.steps; s++) sim.step();
  const kp = keys.positionsForWrite(), out = sim.headFrame();
  for (let w = 0; w < count; w++) {
    if (!active[w]) continue;
    const a = ko[w] * 3;
    kp.set(out.subarray(a, a + nodes * 3), a);
    // The step keeps lengths to rounding; the key hairs keep them exactly, and the buffers have the last word on collision.
    followTheLeader(kp, ko[w], nodes, segment * model.lengthScale[w], buffers);
  }
  return sim;
}
