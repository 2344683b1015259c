/**
 * Records the head's pose over time, whichever device turns it (keys, gamepad,
 * phone, tracker, WebXR all end in the view's head orientation), once an
 * animation frame, as a head motion (physics/head-motion.ts): t in seconds
 * from the first frame, q world from head, p 0 (the app turns the head, it
 * never moves it). At MAX_SAMPLES it stops by itself.
 */
import { MAX_SAMPLES, writeHeadMotion, type HeadMotionSample } from '../physics/head-motion.ts';

/** A finished recording: a `coif-head-motion` document and how long it lasts. */
export interface RecordedMotion { name: string; text: string; seconds: number; samples: number }

export const RECORDED_MOTION_FILE = 'head-motion.json';

export class MotionRecorder {
  private samples: HeadMotionSample[] | null = null;
  private start = 0;
  /** The last recording made in this session, for File → Export. */
  last: RecordedMotion | null = null;
  /** Told when a recording stops at MAX_SAMPLES. */
  onFull: (() => void) | null = null;

  get recording(): boolean { return this.samples !== null; }

  begin(): void { this.samples = []; }

  /** Once an animation frame: the head's orientation (world from head, [x, y, z, w]) at `now`, performance.now() ms. */
  frame(now: number, q: readonly number[]): void {
    const s = this.samples;
    if (!s) return;
    if (s.length === 0) this.start = now;
    const t = (now - this.start) / 1000;
    // Times must increase: a frame that comes at the same instant adds nothing.
    if ((s.length > 0 && !(t > s[s.length - 1].t)) || s.length >= MAX_SAMPLES) return;
    s.push({ t, q: [q[0], q[1], q[2], q[3]], p: [0, 0, 0] });
    if (s.length === MAX_SAMPLES) this.onFull?.();
  }

  /** Ends the recording: the motion recorded, kept as `last`; null when no frame came. */
  end(): RecordedMotion | null {
    const s = this.samples;
    this.samples = null;
    if (!s || s.length === 0) return null;
    this.last = { name: RECORDED_MOTION_FILE, text: writeHeadMotion(s), seconds: s[s.length - 1].t, samples: s.length };
    return this.last;
  }
}
