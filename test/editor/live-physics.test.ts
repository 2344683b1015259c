import { describe, expect, it } from 'vitest';
import { EditorEngine } from '../../src/editor/editor-engine.ts';
import type { FromWorker, HairMotionMessage, PoseMessage } from '../../src/editor/editor-protocol.ts';
import { MAX_STEPS, REST_STEPS } from '../../src/editor/live-physics.ts';
import { resolveParams } from '../../src/core/params.ts';
import { writeStyleDocument } from '../../src/style/style-document.ts';
import { defaultToolParams } from '../../src/tools/tool-params.ts';
import type { Operation } from '../../src/style/operation.ts';
import { defaultModifierParams } from '../../src/tools/modifiers/modifier-params.ts';
import { RESOLUTION } from '../tools/fixtures.ts';

const PARAMS = resolveParams({ density: 12, wispSize: 8, length: 24, segments: 16, collisionResolution: RESOLUTION });
const FRAME_MS = 1000 / 60;
const yaw = (deg: number): PoseMessage['q'] => [0, Math.sin(deg * Math.PI / 360), 0, Math.cos(deg * Math.PI / 360)];

/** An engine on the mannequin with physics on, and a pose sender that returns the answer. */
async function live(stride = 2) {
  const out: FromWorker[] = [];
  const engine = new EditorEngine((m) => out.push(m));
  await engine.request({ type: 'init', params: PARAMS });
  await engine.request({ type: 'physics', on: true });
  let time = 1000;
  const pose = (q: PoseMessage['q'], extra: Partial<PoseMessage> = {}): HairMotionMessage => {
    time += extra.time ?? FRAME_MS;
    const before = out.length;
    engine.pose({ type: 'pose', q, stride, ...extra, time });
    const answers = out.slice(before);
    expect(answers.map((m) => m.type)).toEqual(['hairMotion']);
    return answers[0] as HairMotionMessage;
  };
  const styled = () => writeStyleDocument(engine.session!.document());
  const strands = () => engine.session!.model.strands.positions().slice();
  return { engine, out, pose, styled, strands };
}

/** The followed strands of a motion answer (0, stride, …) against the style's, largest distance of a node, cm. */
function farthest(points: Float32Array, all: Float32Array, offsets: Uint32Array, stride: number): number {
  let at = 0, max = 0;
  for (let i = 0; i + 1 < offsets.length; i += stride) {
    for (let k = offsets[i] * 3; k < offsets[i + 1] * 3; k += 3, at += 3) {
      max = Math.max(max, Math.hypot(points[at] - all[k], points[at + 1] - all[k + 1], points[at + 2] - all[k + 2]));
    }
  }
  expect(at).toBe(points.length);
  return max;
}

describe('live physics in the editor', () => {
  it('moves nothing while the head is still, swings the hair while it turns, and shows the style again once it rests, never changing the style', async () => {
    const { engine, pose, styled, strands } = await live();
    const doc = styled(), before = strands(), offsets = engine.session!.model.strands.offsets();
    // A head already turned when physics starts is its rest: no jolt.
    for (let f = 0; f < 10; f++) expect(pose(yaw(30))).toMatchObject({ moving: false, points: null });
    // Turning 60° in half a second: the hair moves, differently from frame to frame.
    const shown: Float32Array[] = [];
    for (let f = 1; f <= 30; f++) {
      const a = pose(yaw(30 + 2 * f));
      expect(a.moving).toBe(true);
      if (a.points) shown.push(a.points);
    }
    expect(shown.length).toBeGreaterThan(20);
    // The first 2° moves the tips a little, not as a jolt from the unturned head would.
    expect(farthest(shown[0], before, offsets, 2)).toBeLessThan(1.5);
    const swing = farthest(shown.at(-1)!, before, offsets, 2);
    expect(swing).toBeGreaterThan(0.5);
    const a = shown.at(-2)!, b = shown.at(-1)!;
    expect(a.reduce((m, v, k) => Math.max(m, Math.abs(v - b[k])), 0)).toBeGreaterThan(0.01);
    // Held still: within 3 s the view is back to the style's own strands.
    let frames = 0;
    while (pose(yaw(90)).moving) expect(++frames).toBeLessThan(180);
    expect(frames).toBeGreaterThan(REST_STEPS);
    expect(pose(yaw(90))).toMatchObject({ moving: false, points: null });
    expect(styled()).toBe(doc);
    expect(strands()).toEqual(before);
  });

  it('catches up by whole steps, at most MAX_STEPS for a stall', async () => {
    const { pose } = await live();
    pose(yaw(0));
    expect(pose(yaw(5), { time: FRAME_MS * 2.5 }).ms.steps).toBe(2);
    expect(pose(yaw(10), { time: 1000 }).ms.steps).toBe(MAX_STEPS);
    // What the stall dropped is not owed: the next frame is one step again.
    expect(pose(yaw(12)).ms.steps).toBe(1);
  });

  it('blows the hair in the dryer’s wind while it is held, and rests once it stops', async () => {
    const { engine, pose } = await live();
    const wind = { sample: { position: [20, 5, 0] as [number, number, number], direction: [-1, 0, 0] as [number, number, number] }, params: defaultToolParams('dryer') };
    pose(yaw(0));
    let last: HairMotionMessage | null = null;
    for (let f = 0; f < 30; f++) last = pose(yaw(0), { wind });
    expect(last!.moving).toBe(true);
    const m = engine.session!.model;
    expect(farthest(last!.points!, m.strands.positions(), m.strands.offsets(), 2)).toBeGreaterThan(0.3);
    let frames = 0;
    while (pose(yaw(0)).moving) expect(++frames).toBeLessThan(240);
  });

  it('rests on the new style after an operation, and shows the style with physics off', async () => {
    const { engine, pose, out } = await live();
    pose(yaw(0));
    for (let f = 1; f <= 10; f++) pose(yaw(4 * f));
    expect(pose(yaw(40)).moving).toBe(true);
    const comb = { tool: 'comb', params: defaultToolParams('comb'), symmetry: false, path: [0, 1, 2].map((k) => ({ position: [5, 12 - 6 * k, 4 - 3 * k], direction: [0, 0, 1] })) } as Operation;
    await engine.request({ type: 'apply', operation: comb });
    expect(out.at(-1)).toMatchObject({ type: 'hair', cause: 'comb' });
    // The combed hair, held still, is the new rest: nothing moves.
    expect(pose(yaw(40))).toMatchObject({ moving: false, points: null });
    pose(yaw(60));
    await engine.request({ type: 'physics', on: false });
    for (let f = 0; f < 3; f++) expect(pose(yaw(80 + 10 * f))).toMatchObject({ moving: false, points: null });
  });

  it('shows the moving strands with the style’s modifiers on them: at rest the strands the style shows, with or without', async () => {
    const { engine, pose } = await live();
    const offsets = engine.session!.model.strands.offsets();
    /** The first frame of a turn too small to move the hair visibly. */
    const barelyTurned = (degrees: number) => {
      pose(yaw(degrees));
      const a = pose(yaw(degrees + 0.001));
      expect(a.moving).toBe(true);
      return a.points!;
    };
    const base = engine.session!.model.strands.positions().slice();
    expect(farthest(barelyTurned(0), base, offsets, 2)).toBeLessThan(1e-3);
    await engine.request({ type: 'modifiers', modifiers: [{ kind: 'frizz', enabled: true, seed: 1, params: { ...defaultModifierParams('frizz'), amount: 1 } }] });
    const frizzed = engine.session!.shownPoints().slice();
    // The frizz moves the nodes by far more than the tolerance: the check tells the two apart.
    expect(farthest(packedOf(frizzed, offsets, 2), base, offsets, 2)).toBeGreaterThan(0.1);
    expect(farthest(barelyTurned(10), frizzed, offsets, 2)).toBeLessThan(1e-3);
  });
});

/** Strands 0, stride, … of `all`, packed as a motion answer has them. */
function packedOf(all: Float32Array, offsets: Uint32Array, stride: number): Float32Array {
  const out: number[] = [];
  for (let i = 0; i + 1 < offsets.length; i += stride) out.push(...all.subarray(offsets[i] * 3, offsets[i + 1] * 3));
  return Float32Array.from(out);
}
