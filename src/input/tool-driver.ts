/**
 * Tool poses and the apply button to strokes: the one place where any device's
 * input becomes styling. A stroke begins when the tool moves with the button
 * held and ends when it is let go; a press without a move is a click, which
 * applies the curler, dryer, fluff, length, puff, smooth and clump tools once. Painting tools (select, scalp)
 * dab the head at the point the device gives for the pose.
 *
 * A device sends a frame when its tool has moved enough to matter (pixels for
 * a mouse, millimetres for a tracker), so every frame held down is a sample.
 */
import { Quaternion, Vector3 } from 'three';
import type { StrokeTool } from '../tools/stroke.ts';
import type { ToolSample } from '../tools/tool-sample.ts';
import { forwardOf, rightOf, toQuaternion, type Pose } from './pose.ts';

/** A point on the head, in the head frame, and its triangle where known. */
export interface HeadPoint {
  point: Vector3;
  face?: number;
}

/** What the tool does with the apply button, for the tool chosen now. */
export type ToolMode =
  | { kind: 'stroke'; tool: StrokeTool }
  | { kind: 'paint' }
  | { kind: 'growth' }
  | { kind: 'none' };

export interface ToolTarget {
  mode(): ToolMode;
  beginStroke(tool: StrokeTool): void;
  sample(s: ToolSample): void;
  endStroke(commit: boolean): void;
  /** A dab of the select or scalp brush. */
  paint(at: HeadPoint): void;
  /** The scalp tool's growth drag, from where it was pressed to a head-frame point; `done` once let go. */
  growthDrag(from: HeadPoint, to: Vector3, done: boolean): void;
  /** The button is up again, or the press was cancelled: previews (the growth arrow) go. */
  idle(): void;
}

/** One reading of a device's tool, in the head frame. */
export interface ToolFrame {
  pose: Pose;
  apply: boolean;
  /** Where this pose paints the head (the pointer's pick, the scalp point nearest a 6-DOF tool), if it reaches it. */
  head?: HeadPoint;
}

/** Tools a click applies; the others only act along a drag. */
const CLICK_TOOLS: ReadonlySet<StrokeTool> = new Set(['curler', 'dryer', 'fluff', 'length', 'puff', 'smooth', 'clump']);

const q = new Quaternion(), v = new Vector3();

/**
 * A pose as the tool's sample: the comb, scissors, dryer and the brushes (grab,
 * length, puff, smooth, clump: its axis) point along the tool, the curler winds toward its back (toward the user), the round brush's
 * barrel lies along the tool's right.
 */
export function sampleAt(tool: StrokeTool, pose: Pose): ToolSample {
  const r = toQuaternion(pose.orientation, q).normalize();
  if (tool === 'brush') rightOf(r, v);
  else if (tool === 'curler') forwardOf(r, v).negate();
  else forwardOf(r, v);
  return { position: [...pose.position], direction: [v.x, v.y, v.z] };
}

/**
 * One tool at a time: devices used together (the mouse while a tracker is
 * paired) share a hold, and a press while another device holds the tool is ignored.
 */
export class ToolHold {
  holder: ToolDriver | null = null;
}

export class ToolDriver {
  private down: ToolFrame | null = null;
  private last: ToolFrame | null = null;
  private stroking: StrokeTool | null = null;
  /** Cancelled while held: frames are ignored until the button is let go. */
  private cancelled = false;

  constructor(private readonly target: ToolTarget, private readonly hold = new ToolHold()) {}

  /** The button is held (a stroke or a drag may be under way). */
  get pressed(): boolean { return this.down !== null; }
  /** The tool's latest pose while the button is held (moving or not), else null. */
  get held(): Pose | null { return this.last?.pose ?? null; }

  update(frame: ToolFrame): void {
    const mode = this.target.mode();
    if (this.cancelled) {
      if (!frame.apply) this.cancelled = false;
      return;
    }
    if (frame.apply && !this.down) {
      if (this.hold.holder && this.hold.holder !== this) return;
      this.hold.holder = this;
      this.down = this.last = frame;
      if (mode.kind === 'paint' && frame.head) this.target.paint(frame.head);
      return;
    }
    if (!this.down) return;
    if (!frame.apply) {
      this.release(mode, frame);
      return;
    }
    if (mode.kind === 'paint') {
      if (frame.head) this.target.paint(frame.head);
    } else if (mode.kind === 'growth') {
      if (this.down.head) this.target.growthDrag(this.down.head, new Vector3(...frame.pose.position), false);
    } else if (mode.kind === 'stroke') {
      if (!this.stroking) {
        this.stroking = mode.tool;
        this.target.beginStroke(mode.tool);
        this.target.sample(sampleAt(mode.tool, this.down.pose));
      }
      this.target.sample(sampleAt(this.stroking, frame.pose));
    }
    this.last = frame;
  }

  /** The stroke in progress is rolled back (Escape; a device gone mid-stroke keeps it: see release); the rest of the press does nothing. */
  cancel(): void {
    if (!this.down) return;
    this.cancelled = true;
    this.end(false);
  }

  /** The device stopped reporting with the button held (disconnected, focus lost): what was done so far is kept. */
  release(mode = this.target.mode(), frame: ToolFrame | null = this.last): void {
    if (!this.down) return;
    if (mode.kind === 'growth' && this.down.head && frame) this.target.growthDrag(this.down.head, new Vector3(...frame.pose.position), true);
    if (mode.kind === 'stroke' && !this.stroking && CLICK_TOOLS.has(mode.tool)) {
      this.stroking = mode.tool;
      this.target.beginStroke(mode.tool);
      this.target.sample(sampleAt(mode.tool, this.down.pose));
    }
    this.end(true);
  }

  private end(commit: boolean): void {
    if (this.stroking) this.target.endStroke(commit);
    this.stroking = null;
    this.down = this.last = null;
    if (this.hold.holder === this) this.hold.holder = null;
    this.target.idle();
  }
}
