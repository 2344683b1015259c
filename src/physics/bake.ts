/**
 * A bake: a styled groom's hair moving through a head motion, a frame at a
 * time, for an animated file (`coif simulate`). The key hairs are simulated
 * (GuideSim, LIVE_SETTINGS: the style is the rest shape and holds against
 * gravity in the style's pose) at the fixed step SIM_DT, and each frame the
 * strands are regrown from them exactly (regrowWisps, on a copy of the model:
 * the groom is not changed), or the key hairs themselves are the frame (the guides).
 *
 * Frames are in the world: the head frame carried by the motion's pose at the
 * frame's time (world = rotate(q, head) + p, cm, Y up), so that a file plays
 * as the hair turning with the head and swinging about it. Frame k is at
 * k / fps seconds. The hair's shape on the head is the simulation's at the
 * step nearest that time (at most half a step, 1/120 s, off where fps does
 * not divide 60), and the pose is the motion's at the time itself: the roots
 * stay on the head and the turn plays evenly at any fps.
 *
 * A motion need not start in the style's pose (the identity): a recording
 * starts wherever the head was. The simulation sees every pose with the
 * start's turn about +Y and its offset taken out, which changes nothing it
 * feels (gravity is along Y; inertia comes from changes of pose), so a head
 * that starts turned starts at rest. A start tilted off the vertical makes
 * the hair hang otherwise, so the head eases to that tilt before frame 0 over
 * PREROLL_EASE_S and holds it PREROLL_HOLD_S: the hair starts hanging as it
 * does there, rather than yanked at the first step.
 *
 * Locked wisps hold their shape on the head, as they do under every tool.
 * No randomness and a fixed order: the same groom, motion and options give
 * the same frames, bit for bit.
 */
import type { HairModel, PreparedHead } from '../core/hair-model.ts';
import type { ModelParams } from '../core/params.ts';
import { Strands } from '../core/strands.ts';
import { regrowWisps } from '../core/strand-regrowth.ts';
import { bodySdf } from './body-sdf.ts';
import { GuideSim, LIVE_SETTINGS, SIM_DT, type Quat, type Vec3 } from './guide-sim.ts';
import { slerp, type HeadMotion, type HeadPose } from './head-motion.ts';

/** What a bake reads of a groom (src/tools/groom.ts's Groom has it all). */
export interface BakeGroom {
  prepared: PreparedHead;
  params: ModelParams;
  /** Its strands as regrown from its key hairs. */
  model: HairModel;
  /** 1 per locked wisp. */
  locked: Uint8Array;
}

export interface BakeOptions {
  motion: HeadMotion;
  /** Frames a second, above 0. */
  fps: number;
  /** Frames to bake, from 1. */
  frames: number;
  /** The key hairs (one a wisp, the model's key layout) rather than every strand. */
  guides?: boolean;
  /**
   * The strands as the style shows them, from each frame's regrown strands (the
   * head frame, the model's layout): its modifiers (tools/modifier-stack.ts's
   * modifiersShaper), which physics knows nothing of. Not applied to guides.
   */
  shape?: (strands: Float32Array) => Float32Array;
}

export interface BakeFrame {
  /** 0 to frames - 1. */
  index: number;
  /** Seconds into the motion: index / fps. */
  time: number;
  /** The simulation step whose hair this is (step s is at s · SIM_DT). */
  step: number;
  pose: HeadPose;
  /** World cm, the model's strand layout (or key layout for guides); the same array every frame: copy it to keep it. */
  points: Float32Array;
}

export const PREROLL_EASE_S = 1;
export const PREROLL_HOLD_S = 1;
const STEPS_PER_SECOND = Math.round(1 / SIM_DT);

/** The longest bake and the most frames a second, for the command line and the app alike. */
export const MAX_BAKE_SECONDS = 600;
export const MAX_BAKE_FPS = 240;

/** The frames `seconds` at `fps` make: one every 1 / fps s from 0, at least one. */
export function frameCount(seconds: number, fps: number): number {
  return Math.max(1, Math.round(seconds * fps));
}

/** Bakes `o.frames` frames of the groom's hair through the motion, one at a time (see the file's comment). */
export function* bake(groom: BakeGroom, o: BakeOptions): Generator<BakeFrame, void, void> {
  if (!(o.fps > 0 && Number.isFinite(o.fps))) throw new Error(`bake: fps is ${o.fps}, expected a finite number above 0`);
  if (!(Number.isInteger(o.frames) && o.frames >= 1)) throw new Error(`bake: frames is ${o.frames}, expected a whole number from 1`);
  const { prepared, params, model, locked } = groom;
  const keys = model.keys, count = keys.strandCount;
  const nodes = count > 0 ? keys.offsets()[1] - keys.offsets()[0] : 0;
  const active = Uint8Array.from(locked, (l) => (l ? 0 : 1));
  const hair = Float32Array.from({ length: count }, (_, w) => model.wispOffsets[w + 1] - model.wispOffsets[w]);
  const sim = new GuideSim({ sdf: bodySdf(prepared.head), buffers: prepared.buffers }, keys.positions(), nodes, count, active, hair, { ...LIVE_SETTINGS, gravity: params.gravity });
  const start = o.motion.pose(0), seen = startFrame(start);
  const moveTo = (pose: HeadPose) => { const p = seen(pose); sim.setPose(p.q, p.p); sim.step(); };
  preroll(seen(start).q, (q) => { sim.setPose(q); sim.step(); });

  // The strands are regrown on a copy, from the key hairs as they were last regrown from (only moved wisps are redone).
  const copy: HairModel = { ...model, strands: new Strands(model.strands.positions().slice(), model.strands.offsets()), keys: new Strands(keys.positions().slice(), keys.offsets()) };
  const grown = keys.positions().slice();
  const moved = Uint32Array.from({ length: count }, (_, w) => w).filter((w) => active[w]);
  const headPoints = o.guides ? copy.keys.positionsForWrite() : copy.strands.positions();
  const points = new Float32Array(headPoints.length), simulated = new Float32Array(count * nodes * 3);
  let step = 0;
  for (let index = 0; index < o.frames; index++) {
    const time = index / o.fps;
    const target = Math.round(index * STEPS_PER_SECOND / o.fps);
    while (step < target) moveTo(o.motion.pose(++step * SIM_DT));
    copy.keys.positionsForWrite().set(sim.headFrame(simulated));
    if (!o.guides) regrowWisps(copy, moved, params, prepared.buffers, grown);
    const pose = o.motion.pose(time);
    const shown = o.shape && !o.guides ? o.shape(headPoints) : headPoints;
    yield { index, time, step, pose, points: toWorld(shown, pose, points) };
  }
}

/**
 * Poses as the simulation sees them: with `start`'s turn about +Y (the twist
 * of its swing-twist split) and its offset taken out, so that the start is a
 * tilt alone, about an axis in the horizontal plane.
 */
function startFrame(start: HeadPose): (pose: HeadPose) => HeadPose {
  const [, y, , w] = start.q, l = Math.sqrt(y * y + w * w);
  // Upside down (y = w = 0) the twist is undefined: none is taken out.
  const undo: Quat = l > 1e-9 ? [0, -y / l, 0, w / l] : [0, 0, 0, 1];
  const [px, py, pz] = start.p;
  return (pose) => ({ q: multiply(undo, pose.q), p: turn(undo, pose.p[0] - px, pose.p[1] - py, pose.p[2] - pz) });
}

/**
 * Brings the simulation from the style's pose to the tilt `q` before frame 0:
 * eased (quintic: still at both ends) over PREROLL_EASE_S, then held
 * PREROLL_HOLD_S. Nothing where `q` is no tilt.
 */
function preroll(q: Quat, moveTo: (q: Quat) => void): void {
  if (Math.abs(q[3]) >= 1 - 1e-12) return;
  const ease = Math.round(PREROLL_EASE_S * STEPS_PER_SECOND), hold = Math.round(PREROLL_HOLD_S * STEPS_PER_SECOND);
  for (let s = 1; s <= ease + hold; s++) {
    const u = Math.min(1, s / ease);
    moveTo(slerp([0, 0, 0, 1], q, u * u * u * (10 + u * (6 * u - 15))));
  }
}

/** a b, quaternions [x, y, z, w]. */
function multiply([ax, ay, az, aw]: Quat, [bx, by, bz, bw]: Quat): Quat {
  return [aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz];
}

/** (x, y, z) turned by the unit quaternion q. */
function turn([qx, qy, qz, qw]: Quat, x: number, y: number, z: number): Vec3 {
  // v + 2w (q × v) + 2 q × (q × v)
  const cx = qy * z - qz * y, cy = qz * x - qx * z, cz = qx * y - qy * x;
  return [x + 2 * (qw * cx + qy * cz - qz * cy), y + 2 * (qw * cy + qz * cx - qx * cz), z + 2 * (qw * cz + qx * cy - qy * cx)];
}

/** `head` (head frame cm) carried into the world by `pose`, into `out`. */
function toWorld(head: Float32Array, { q: [qx, qy, qz, qw], p: [tx, ty, tz] }: HeadPose, out: Float32Array): Float32Array {
  for (let i = 0; i < head.length; i += 3) {
    const x = head[i], y = head[i + 1], z = head[i + 2];
    // v + 2w (q × v) + 2 q × (q × v)
    const cx = qy * z - qz * y, cy = qz * x - qx * z, cz = qx * y - qy * x;
    out[i] = x + 2 * (qw * cx + qy * cz - qz * cy) + tx;
    out[i + 1] = y + 2 * (qw * cy + qz * cx - qx * cz) + ty;
    out[i + 2] = z + 2 * (qw * cz + qx * cy - qy * cx) + tz;
  }
  return out;
}
