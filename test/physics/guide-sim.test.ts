/**
 * The key hairs' dynamics: a styled groom holds its shape with the head still
 * (sag-free), swings when the head turns and comes back to its style, and a
 * drape comes to rest with its lengths kept and its hair out of the body.
 */
import { describe, expect, it } from 'vitest';
import { growHair, type HairModel } from '../../src/core/hair-model.ts';
import { resolveParams } from '../../src/core/params.ts';
import { InsideTest } from '../../src/core/inside-test.ts';
import { spikeShare } from '../../src/core/drape-metrics.ts';
import { Strands } from '../../src/core/strands.ts';
import { regrowWisps } from '../../src/core/strand-regrowth.ts';
import { bodySdf } from '../../src/physics/body-sdf.ts';
import { GuideSim, LIVE_SETTINGS, SIM_DT, type SimSettings } from '../../src/physics/guide-sim.ts';
import { drapeKeys, drapeSettings, DEFAULT_DRAPE } from '../../src/physics/drape.ts';
import { mannequinPrepared, RESOLUTION } from '../tools/fixtures.ts';

const params = resolveParams({ density: 20, wispSize: 8, segments: 16, collisionResolution: RESOLUTION, settleSteps: 0 });
let grown: HairModel | undefined;
/** A fresh copy of the paper's hair on the mannequin (not draped), grown once. */
function model(): HairModel {
  grown ??= growHair(mannequinPrepared(), params).model;
  return { ...grown, keys: new Strands(grown.keys.positions().slice(), grown.keys.offsets()) };
}

function simOf(m: HairModel, settings: SimSettings): GuideSim {
  const prepared = mannequinPrepared(), count = m.keys.strandCount, nodes = params.segments + 1;
  const hair = new Float32Array(count).map((_, w) => m.wispOffsets[w + 1] - m.wispOffsets[w]);
  return new GuideSim({ sdf: bodySdf(prepared.head), buffers: prepared.buffers }, m.keys.positions(), nodes, count, new Uint8Array(count).fill(1), hair, settings);
}

/** Largest distance of a node from where `rest` has it, cm. */
function largestMove(x: ArrayLike<number>, rest: Float32Array): number {
  let most = 0;
  for (let i = 0; i < rest.length; i += 3) most = Math.max(most, Math.hypot(x[i] - rest[i], x[i + 1] - rest[i + 1], x[i + 2] - rest[i + 2]));
  return most;
}

/** Largest relative error of a segment length against the rest's, over every key hair. */
function worstLength(x: ArrayLike<number>, rest: Float32Array, nodes: number): number {
  let worst = 0;
  for (let i = 0; i < rest.length / 3; i++) {
    if (i % nodes === 0) continue;
    const o = i * 3;
    const a = Math.hypot(x[o] - x[o - 3], x[o + 1] - x[o - 2], x[o + 2] - x[o - 1]);
    const b = Math.hypot(rest[o] - rest[o - 3], rest[o + 1] - rest[o - 2], rest[o + 2] - rest[o - 1]);
    worst = Math.max(worst, Math.abs(a - b) / b);
  }
  return worst;
}

const yaw = (deg: number): [number, number, number, number] => [0, Math.sin(deg * Math.PI / 360), 0, Math.cos(deg * Math.PI / 360)];

describe('guide simulation', () => {
  it('holds a styled groom with the head still: no node moves 1 mm in 5 s; without the preload it sags', () => {
    const m = model(), rest = m.keys.positions();
    const still = simOf(m, LIVE_SETTINGS), sagging = simOf(m, { ...LIVE_SETTINGS, sagFree: false });
    for (let s = 0; s < 5 / SIM_DT; s++) { still.step(); sagging.step(); }
    expect(largestMove(still.x, rest)).toBeLessThan(0.1);
    expect(largestMove(sagging.x, rest)).toBeGreaterThan(1);
  });

  it('swings the tips when the head turns 60° and holds, and brings them back within 2 mm of the style 3 s after it stops', () => {
    const m = model(), rest = m.keys.positions(), nodes = params.segments + 1;
    const sim = simOf(m, LIVE_SETTINGS);
    // A turn of 60° about the vertical in half a second, eased, then held.
    const turn = 0.5 / SIM_DT;
    let swing = 0;
    for (let s = 1; s <= turn; s++) {
      sim.setPose(yaw(60 * (1 - Math.cos(Math.PI * s / turn)) / 2));
      sim.step();
      swing = Math.max(swing, largestMove(sim.x, rest));
      expect(worstLength(sim.x, rest, nodes)).toBeLessThan(1e-3);
    }
    // The head frame turns with the head: the hair lags it, so in that frame the tips move.
    expect(swing).toBeGreaterThan(1);
    for (let s = 0; s < 3 / SIM_DT; s++) sim.step();
    expect(largestMove(sim.x, rest)).toBeLessThan(0.2);
  });

  it('drapes grown hair to rest: the energy falls, lengths hold, spikes hang and strands stay out of the body', () => {
    const m = model(), prepared = mannequinPrepared(), nodes = params.segments + 1;
    const rest = m.keys.positions().slice();
    const sim = simOf(m, drapeSettings(DEFAULT_DRAPE, params.gravity));
    let peak = 0, last = 0;
    for (let s = 0; s < 90; s++) { sim.step(); last = sim.kineticEnergy(); peak = Math.max(peak, last); }
    expect(peak).toBeGreaterThan(0);
    expect(last).toBeLessThan(0.02 * peak);
    expect(worstLength(sim.x, rest, nodes)).toBeLessThan(1e-3);
    // The same drape through drapeKeys, with the strands regrown from it: almost no node inside the body by the exact test.
    const draped = model();
    draped.strands = new Strands(grown!.strands.positions().slice(), grown!.strands.offsets().slice());
    drapeKeys(prepared.head, prepared.buffers, draped, new Uint8Array(draped.keys.strandCount).fill(1), DEFAULT_DRAPE, params.gravity, params.length / params.segments);
    expect(largestMove(draped.keys.positions(), rest)).toBeGreaterThan(2);
    regrowWisps(draped, Uint32Array.from({ length: draped.keys.strandCount }, (_, w) => w), params, prepared.buffers);
    const strands = draped.strands;
    // The cantilever's spikes (long strands whose tips stand off the body without hanging) hang after the drape.
    expect(spikeShare(prepared.head, grown!.strands)).toBeGreaterThan(0.01);
    expect(spikeShare(prepared.head, strands)).toBeLessThan(0.005);
    const inside = new InsideTest(prepared.head).countInside(strands.positions(), strands.offsets());
    expect(inside / (strands.pointCount - strands.strandCount)).toBeLessThan(1e-3);
  });

  it('is deterministic: the same drape twice gives the same key hairs, bit for bit', () => {
    const prepared = mannequinPrepared(), a = model(), b = model();
    const all = new Uint8Array(a.keys.strandCount).fill(1);
    for (const m of [a, b]) drapeKeys(prepared.head, prepared.buffers, m, all, { ...DEFAULT_DRAPE, steps: 20 }, params.gravity, params.length / params.segments);
    expect(Buffer.from(a.keys.positions().buffer).equals(Buffer.from(b.keys.positions().buffer))).toBe(true);
  });

  it('keeps volume: a bundle of key hairs pressed together spreads clearly wider with volume preservation than without', () => {
    // 40 key hairs of 20 cm hanging from roots 2 mm apart, far from the body, each standing for 400 strands.
    const keys = 40, nodes = 21, rest = new Float32Array(keys * nodes * 3);
    for (let k = 0; k < keys; k++) {
      const a = 2.4 * k, r = 0.1 * Math.sqrt(k);
      for (let j = 0; j < nodes; j++) rest.set([40 + r * Math.cos(a), 30 - j, r * Math.sin(a)], (k * nodes + j) * 3);
    }
    const prepared = mannequinPrepared();
    const spread = (volume: number) => {
      const sim = new GuideSim({ sdf: bodySdf(prepared.head), buffers: prepared.buffers }, rest, nodes, keys, new Uint8Array(keys).fill(1), new Float32Array(keys).fill(400),
        { ...drapeSettings({ ...DEFAULT_DRAPE, volume }, 9.81), bend: 0.05, rootBend: 0.05, shape: 0 });
      for (let s = 0; s < 120; s++) sim.step();
      // Mean distance of the nodes from the bundle's axis over its lower half.
      let sum = 0, n = 0;
      for (let k = 0; k < keys; k++) for (let j = 10; j < nodes; j++) { const o = (k * nodes + j) * 3; sum += Math.hypot(sim.x[o] - 40, sim.x[o + 2]); n++; }
      return sum / n;
    };
    const loose = spread(0), kept = spread(1);
    expect(kept).toBeGreaterThan(1.5 * loose);
    expect(kept).toBeGreaterThan(loose + 0.3);
  });
});
