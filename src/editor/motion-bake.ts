/**
 * File → Export's animated Alembic, in the editor worker: the groom's hair
 * moving through a head motion (physics/bake.ts, as `coif simulate` bakes it:
 * world frame, cm, Y up), its frames streamed into one growing byte buffer
 * rather than a file. The page has no disk to stream to, so the whole archive
 * is held in memory: a bake over BAKE_BUDGET_BYTES is refused before it starts.
 */
import type { ExportedFile } from '../io/groom-export.ts';
import { AlembicCurvesWriter } from '../io/alembic-curves.ts';
import type { OgawaSink } from '../io/ogawa.ts';
import { exportGuides, exportStrands } from '../io/strand-export.ts';
import { bake, frameCount, MAX_BAKE_FPS, MAX_BAKE_SECONDS, type BakeGroom } from '../physics/bake.ts';
import { BUILTIN_MOTIONS, parseHeadMotion, recordedMotion, type HeadMotion } from '../physics/head-motion.ts';

/** The most an animated export may hold: a browser tab's memory, with room for the editor beside it. */
export const BAKE_BUDGET_BYTES = 512e6;

/** A built-in motion, or a recorded one (a `coif-head-motion` document and the file it is named after). */
export type BakeMotion = 'turntable' | 'nod' | { name: string; text: string };

export interface MotionBakeOptions {
  motion: BakeMotion;
  /** Above 0, at most MAX_BAKE_SECONDS. */
  seconds: number;
  /** Frames a second, 1 to MAX_BAKE_FPS; frame k at k / fps s, numbered from 1 in the file. */
  fps: number;
  /** The key hairs alone (one a wisp) or every strand. */
  curves: 'guides' | 'strands';
}

/** Told after each frame; the bake stops (with an error) once `cancelled` says so. */
export interface BakeProgress {
  frame(done: number, frames: number): void;
  cancelled(): boolean;
}

export class BakeCancelled extends Error {
  override name = 'BakeCancelled';
  constructor() { super('the bake was cancelled'); }
}

/** About how many bytes an archive of `frames` frames of `points` points takes: 12 a point a frame, and the widths once. */
export function bakeBytes(points: number, frames: number): number {
  return points * (12 * frames + 8);
}

const MB = (bytes: number) => `${Math.ceil(bytes / 1e6).toLocaleString('en')} MB`;

/**
 * Bakes the groom through `o.motion` into an animated Alembic file named
 * `${base}-${motion}.abc`. Refuses, before any work, options out of range, a
 * recorded motion that is not a valid head motion (naming its file), and a
 * bake over BAKE_BUDGET_BYTES (saying what to choose instead). Yields to the
 * worker's other messages after each frame, and stops where `progress` says
 * it is cancelled: before the first frame, or after any. `shape`: the style's
 * modifiers on each frame's strands (see BakeOptions).
 */
export async function bakeAlembic(groom: BakeGroom, base: string, o: MotionBakeOptions, progress: BakeProgress, shape?: (strands: Float32Array) => Float32Array): Promise<ExportedFile> {
  if (!(o.seconds > 0 && o.seconds <= MAX_BAKE_SECONDS)) throw new Error(`seconds is ${o.seconds}: a bake takes above 0 and at most ${MAX_BAKE_SECONDS} s`);
  if (!(o.fps >= 1 && o.fps <= MAX_BAKE_FPS)) throw new Error(`fps is ${o.fps}: a bake takes 1 to ${MAX_BAKE_FPS} frames a second`);
  const motion = motionOf(o.motion);
  const frames = frameCount(o.seconds, o.fps), guides = o.curves === 'guides';
  const data = (guides ? exportGuides : exportStrands)(groom.model, { units: 'cm', up: 'y' });
  const points = data.points.length / 3, bytes = bakeBytes(points, frames);
  if (bytes > BAKE_BUDGET_BYTES) throw new Error(overBudget(groom, o, frames, points));
  // Cancelled while it waited behind other requests.
  if (progress.cancelled()) throw new BakeCancelled();

  const sink = new GrowingSink(bytes + (1 << 20));
  const writer = new AlembicCurvesWriter([{ name: guides ? 'Guides' : 'Strands', data, guide: guides }], sink, { units: 'cm', fps: o.fps, startFrame: 1 });
  for (const f of bake(groom, { motion, fps: o.fps, frames, guides, shape })) {
    // The bake reuses its points; the sink copies what the writer gives it.
    writer.addFrame([f.points]);
    progress.frame(f.index + 1, frames);
    await new Promise((r) => setTimeout(r, 0));
    if (progress.cancelled()) throw new BakeCancelled();
  }
  writer.finish();
  const curves = (data.offsets.length - 1).toLocaleString('en');
  return { name: `${base}-${typeof o.motion === 'string' ? o.motion : 'motion'}.abc`, bytes: sink.bytes(), what: `${frames} frames of ${curves} ${guides ? 'guides' : 'strands'} through ${motion.name}` };
}

function motionOf(m: BakeMotion): HeadMotion {
  if (typeof m === 'string') {
    if (!(m in BUILTIN_MOTIONS)) throw new Error(`motion "${String(m)}" is not one of ${Object.keys(BUILTIN_MOTIONS).join(', ')} nor a recorded head motion`);
    return BUILTIN_MOTIONS[m];
  }
  return recordedMotion(parseHeadMotion(m.text, m.name), m.name);
}

/** Why a bake is too large, and the choices that fit. */
function overBudget(groom: BakeGroom, o: MotionBakeOptions, frames: number, points: number): string {
  const fitting = Math.floor((BAKE_BUDGET_BYTES / points - 8) / 12);
  const seconds = Math.floor((fitting / o.fps) * 100) / 100;
  const what = `${frames.toLocaleString('en')} frames of ${o.curves === 'guides' ? 'the guides' : 'every strand'} (${MB(12 * points)} a frame) is about ${MB(bakeBytes(points, frames))}, more than the ${MB(BAKE_BUDGET_BYTES)} an export in the browser may hold`;
  const less = seconds > 0 ? `at most ${seconds} s at ${o.fps} fps` : 'fewer frames a second';
  if (o.curves === 'guides') return `${what}: choose ${less}, or bake it with coif simulate`;
  const guideBytes = bakeBytes(groom.model.keys.positions().length / 3, frames);
  const guides = guideBytes <= BAKE_BUDGET_BYTES ? `Guides (about ${MB(guideBytes)})` : 'Guides with fewer seconds';
  return `${what}: choose ${guides}, or ${less}, or bake every strand with coif simulate`;
}

/**
 * A sink that copies what an OgawaWriter writes into one buffer, grown as
 * needed (OgawaMemorySink keeps references, and the bake reuses its points).
 */
class GrowingSink implements OgawaSink {
  private buf: Uint8Array;
  private length = 0;

  constructor(capacity: number) { this.buf = new Uint8Array(capacity); }

  write(bytes: Uint8Array, position: number): void {
    const end = position + bytes.byteLength;
    if (position > this.length) throw new Error(`ogawa: a write at byte ${position}, past the ${this.length} written`);
    if (end > this.buf.length) {
      const grown = new Uint8Array(Math.max(end, Math.ceil(this.buf.length * 1.5)));
      grown.set(this.buf.subarray(0, this.length));
      this.buf = grown;
    }
    this.buf.set(bytes, position);
    this.length = Math.max(this.length, end);
  }

  /** The file as written, without a copy where the estimate held. */
  bytes(): Uint8Array { return this.buf.subarray(0, this.length); }
}
