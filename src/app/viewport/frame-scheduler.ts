/**
 * When the view draws and how much of the hair: a frame is drawn when something
 * changed, and where a full frame is too slow to be fluid (a software GPU),
 * every stride-th strand is drawn while the view moves (LOD_STRIDES), all of
 * them once it has rested REST_MS. Times are performance.now() milliseconds.
 */
import { LOD_STRIDES } from '../../render/hair-lines.ts';

/** A full frame slower than this is replaced by fewer strands while the view moves. */
const FLUID_MS = 50;
/** The view rests this long after the last change before a full frame is drawn. */
const REST_MS = 300;

/** What a frame draws: `reduce`, every `stride`-th strand; `all`, every strand; `timed`, all of them and to be timed (see finish). */
export interface FramePlan { reduce: boolean; stride: number; all: boolean; timed: boolean }

export class FrameScheduler {
  /** A stroke or a brush is being dragged: the view is not at rest, however long the pointer pauses. */
  interacting = false;
  /** GPU time of the last full frame, ms. */
  fullMs = 0;
  /** Frames drawn, frames drawn with every strand, time of the last frame (ms). */
  frames = 0;
  hairFrames = 0;
  frameMs = 0;
  /** While the view moves, every lodStride-th strand is drawn. */
  private lodStride = 1;
  /** A reduced frame is showing: a full one is due once the view rests. */
  private reduced = false;
  private dirty = true;
  private lastChange = 0;

  /** Every how many strands a frame draws while the view moves. */
  get movingStride(): number { return this.lodStride; }

  /** Something shown changed, or the view moved: draw again, and the view is moving for REST_MS. */
  invalidate(now = performance.now()): void {
    this.dirty = true;
    this.lastChange = now;
  }

  /**
   * The frame due at `now`, or null when nothing is. A headset (`xr`) shows
   * each frame once: there every frame is drawn, fluid, and not timed.
   */
  plan(now: number, xr: boolean, hairShown: boolean): FramePlan | null {
    const moving = xr || this.interacting || now - this.lastChange < REST_MS;
    if (!xr && !this.dirty && !(this.reduced && !moving)) return null;
    this.dirty = false;
    const reduce = hairShown && moving && this.lodStride > 1;
    return { reduce, stride: reduce ? this.lodStride : 1, all: hairShown && !reduce, timed: hairShown && !reduce && !xr };
  }

  /** A timed frame drawn, the GPU waited on: `ms`, what it cost, sets the stride of the frames while moving. */
  timeFull(ms: number): void {
    this.fullMs = ms;
    // A moving view draws what a fluid frame allows of the strands.
    const want = ms / FLUID_MS;
    this.lodStride = want <= 1 ? 1 : LOD_STRIDES.find((s, k) => s >= want && (LOD_STRIDES[k + 1] ?? 0) < want) ?? LOD_STRIDES[0];
  }

  /** The planned frame drawn, `ms` after it began. */
  finish(plan: FramePlan, ms: number): void {
    this.frameMs = ms;
    this.reduced = plan.reduce;
    this.frames++;
    if (plan.all) this.hairFrames++;
  }
}
