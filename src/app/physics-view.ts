/**
 * Live physics in the page: while it is on, each animation frame sends the
 * editor worker the head's pose (from whichever device turns it) and the
 * dryer's nozzle while its button is held, one pose at a time (the next waits
 * for the answer, so a slow step never queues poses up), and shows the hair in
 * motion it answers with, or the style's strands once the hair is still.
 * With it off nothing is sent and the pose path is as it was.
 */
import type { HairMotionMessage, PoseMessage, ToWorker } from '../editor/editor-protocol.ts';
import type { Viewport } from './viewport.ts';

/**
 * The most the hair in motion shows is every MOTION_STRIDE-th strand, even
 * where the view draws them all while moving (a real GPU): the worker follows
 * the default groom's 80,000 strands in about 120 ms and a quarter of them in
 * about 30 (both on a loaded core), and a frame has 16.
 */
const MOTION_STRIDE = 4;

export interface PhysicsHost {
  viewport: Viewport;
  /** A request to the editor (answered `done`). */
  post(msg: ToWorker): void;
  /** A pose, beside the requests. */
  postPose(msg: PoseMessage): void;
  /** The dryer blowing now, if it is. */
  wind(): PoseMessage['wind'];
  /** The hair has arrived. */
  hasHair(): boolean;
  /** Told when physics is turned on or off. */
  changed(on: boolean): void;
}

export interface PhysicsView {
  readonly on: boolean;
  set(on: boolean): void;
  /** Once an animation frame. */
  frame(): void;
  arrived(msg: HairMotionMessage): void;
  /** The times of the last answer that moved the hair, ms, and how many answers showed motion. */
  readonly last: HairMotionMessage['ms'] & { frames: number };
}

export function createPhysicsView(host: PhysicsHost): PhysicsView {
  const { viewport } = host;
  let on = false, waiting = false;
  const last = { steps: 0, stepMs: 0, followMs: 0, frames: 0 };
  return {
    get on() { return on; },
    last,
    set(v) {
      if (v === on) return;
      on = v;
      // Off: the style's strands at once; either way the worker starts again from rest.
      if (!on) viewport.setMotion(null, 1);
      host.post({ type: 'physics', on });
      host.changed(on);
    },
    frame() {
      if (!on || waiting || !host.hasHair()) return;
      waiting = true;
      const wind = host.wind();
      host.postPose({ type: 'pose', q: viewport.headOrientation().toArray() as PoseMessage['q'], time: performance.now(), stride: Math.max(MOTION_STRIDE, viewport.movingStride), ...(wind ? { wind } : {}) });
    },
    arrived(msg) {
      waiting = false;
      if (!on) return;
      if (msg.points) { Object.assign(last, msg.ms); last.frames++; }
      if (!msg.moving) viewport.setMotion(null, msg.stride);
      else if (msg.points) viewport.setMotion(msg.points, msg.stride);
    },
  };
}
