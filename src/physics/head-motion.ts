/**
 * A head motion: the head's pose in the world over time, for a bake
 * (`coif simulate --motion`). A pose maps the head frame to the world:
 * world = rotate(q, head) + p, q = [x, y, z, w] a unit quaternion, p in cm;
 * the identity is the pose a style is made in (Y up, facing +Z).
 *
 * Built-ins, each still at its start and at the end of every period, so that
 * the hair starts at rest and swings as the head speeds up and stops:
 * - `turntable`: a full turn about +Y every 4 s, cycloidal (the angle is
 *   2π (u − sin(2πu) / 2π), u = t / 4 s): still at each whole turn, 180°/s
 *   half way. A whole turn shows the hair from every side, and the stop after
 *   each turn is where it swings most.
 * - `nod`: a pitch about +X of 25° sin³(2π t / 1 s): down 25°, level, up 25°,
 *   level again each second, still at every level crossing (C∞, no jerk).
 *
 * A recorded motion (`coif-head-motion` JSON, version 1; the app records one
 * from any device):
 *
 *     { "format": "coif-head-motion", "version": 1,
 *       "samples": [ { "t": 0, "q": [0, 0, 0, 1], "p": [0, 0, 0] }, ... ] }
 *
 * `t` in seconds from the motion's start, at least 0 and strictly
 * increasing; `q` [x, y, z, w], of length 1 within 1e-3 (kept as written,
 * normalised where it is used);
 * `p` in cm, optional (0 0 0; a rotor or a phone gives no position), each
 * coordinate within ±MAX_OFFSET_CM. At most MAX_SAMPLES samples, no other
 * fields. Between samples the pose is slerped (the shorter way) and p
 * interpolated linearly; before the first sample and after the last it holds.
 */
import type { Quat, Vec3 } from './guide-sim.ts';

export interface HeadPose {
  q: Quat;
  p: Vec3;
}

export interface HeadMotion {
  /** `turntable`, `nod`, or the file a recorded motion came from. */
  name: string;
  /** The pose at `t` seconds (any t: built-ins go on, a recording holds its ends). */
  pose(t: number): HeadPose;
}

/** A recorded motion's samples: times in seconds, strictly increasing; q unit quaternions; p cm. */
export interface HeadMotionSample {
  t: number;
  q: Quat;
  p: Vec3;
}

export const HEAD_MOTION_FORMAT = 'coif-head-motion';
export const HEAD_MOTION_VERSION = 1;
/** Ten minutes at 240 Hz, a tracker's rate: about 20 MB of JSON. */
export const MAX_SAMPLES = 144_000;
export const MAX_HEAD_MOTION_BYTES = 32 * 1024 * 1024;
/** How far the head may move from the origin, cm: a room. */
export const MAX_OFFSET_CM = 10_000;
const UNIT_TOLERANCE = 1e-3;

const TURN_SECONDS = 4;
const NOD_SECONDS = 1;
const NOD_DEGREES = 25;

const about = (axis: 0 | 1 | 2, angle: number): HeadPose => {
  const q: [number, number, number, number] = [0, 0, 0, Math.cos(angle / 2)];
  q[axis] = Math.sin(angle / 2);
  return { q, p: [0, 0, 0] };
};

export const BUILTIN_MOTIONS: Readonly<Record<'turntable' | 'nod', HeadMotion>> = {
  turntable: {
    name: 'turntable',
    pose: (t) => { const u = t / TURN_SECONDS; return about(1, 2 * Math.PI * u - Math.sin(2 * Math.PI * u)); },
  },
  nod: {
    name: 'nod',
    pose: (t) => about(0, NOD_DEGREES * Math.PI / 180 * Math.sin(2 * Math.PI * t / NOD_SECONDS) ** 3),
  },
};

export class HeadMotionError extends Error {
  override name = 'HeadMotionError';
  /** `path`: the JSON path of the bad value ("samples[3].q"), empty for the file as a whole. */
  constructor(readonly file: string, readonly path: string, readonly reason: string) {
    super(`${file}: ${path ? `${path}: ` : ''}${reason}`);
  }
}

type Json = unknown;
const isObject = (v: Json): v is Record<string, Json> => typeof v === 'object' && v !== null && !Array.isArray(v);
const show = (v: Json) => { const s = JSON.stringify(v); return s === undefined ? String(v) : s.length > 40 ? `${s.slice(0, 40)}…` : s; };

/** Checks a `coif-head-motion` document (`file` names it in errors) and gives its samples, as written. */
export function parseHeadMotion(text: string, file: string): HeadMotionSample[] {
  const fail = (path: string, reason: string): never => { throw new HeadMotionError(file, path, reason); };
  let doc: Json;
  try {
    doc = JSON.parse(text);
  } catch (e) {
    return fail('', `not JSON (${(e as Error).message})`);
  }
  if (!isObject(doc)) return fail('', 'not a head motion: expected a JSON object');
  if (doc.format !== HEAD_MOTION_FORMAT) fail('format', `expected "${HEAD_MOTION_FORMAT}" (got ${show(doc.format)})`);
  if (!Number.isInteger(doc.version) || (doc.version as number) < 1) fail('version', `expected a whole number from 1 (got ${show(doc.version)})`);
  if ((doc.version as number) > HEAD_MOTION_VERSION) fail('version', `${doc.version as number} is newer than this Coif reads (${HEAD_MOTION_VERSION}): update Coif`);
  for (const k of Object.keys(doc)) if (!['format', 'version', 'samples'].includes(k)) fail(k, 'unknown field');
  const list = doc.samples;
  if (!Array.isArray(list)) return fail('samples', `expected an array of samples (got ${show(list)})`);
  if (list.length === 0) fail('samples', 'no samples: a motion needs at least one');
  if (list.length > MAX_SAMPLES) fail('samples', `${list.length} samples, more than the ${MAX_SAMPLES} this reads`);
  const numbers = (v: Json, n: number, path: string): number[] => {
    if (!Array.isArray(v) || v.length !== n) return fail(path, `expected ${n} numbers (got ${show(v)})`);
    v.forEach((x, i) => { if (typeof x !== 'number' || !Number.isFinite(x)) fail(`${path}[${i}]`, `expected a finite number (got ${show(x)})`); });
    return v as number[];
  };
  return list.map((s: Json, i): HeadMotionSample => {
    const at = `samples[${i}]`;
    if (!isObject(s)) return fail(at, `expected an object with t, q and p (got ${show(s)})`);
    for (const k of Object.keys(s)) if (!['t', 'q', 'p'].includes(k)) fail(`${at}.${k}`, 'unknown field');
    const t = s.t;
    if (typeof t !== 'number' || !Number.isFinite(t) || t < 0) fail(`${at}.t`, `expected seconds, a finite number from 0 (got ${show(t)})`);
    if (i > 0 && !((t as number) > (list[i - 1] as { t: number }).t)) fail(`${at}.t`, `${t as number} s does not come after the sample before (${(list[i - 1] as { t: number }).t} s): times must increase`);
    const [x, y, z, w] = numbers(s.q, 4, `${at}.q`);
    const len = Math.sqrt(x * x + y * y + z * z + w * w);
    if (!(Math.abs(len - 1) <= UNIT_TOLERANCE)) fail(`${at}.q`, `not a unit quaternion [x, y, z, w] (its length is ${len})`);
    const p = s.p === undefined ? [0, 0, 0] : numbers(s.p, 3, `${at}.p`);
    p.forEach((v, k) => { if (Math.abs(v) > MAX_OFFSET_CM) fail(`${at}.p[${k}]`, `${v} cm is farther than ${MAX_OFFSET_CM} cm from the origin`); });
    return { t: t as number, q: [x, y, z, w], p: [p[0], p[1], p[2]] };
  });
}

/** A `coif-head-motion` document of `samples` (checked as parseHeadMotion checks a file). */
export function writeHeadMotion(samples: readonly HeadMotionSample[]): string {
  const text = JSON.stringify({ format: HEAD_MOTION_FORMAT, version: HEAD_MOTION_VERSION, samples: samples.map((s) => ({ t: s.t, q: [...s.q], p: [...s.p] })) });
  parseHeadMotion(text, 'the head motion written');
  return text;
}

/** The pose at `t` seconds, q of length 1: slerped between the samples around it, held before the first and after the last. */
export function poseAt(samples: readonly HeadMotionSample[], t: number): HeadPose {
  const n = samples.length;
  if (!(t > samples[0].t)) return { q: unit(samples[0].q), p: samples[0].p };
  if (t >= samples[n - 1].t) return { q: unit(samples[n - 1].q), p: samples[n - 1].p };
  // The last sample at or before t.
  let lo = 0, hi = n - 1;
  while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (samples[mid].t <= t) lo = mid; else hi = mid; }
  const a = samples[lo], b = samples[hi], u = (t - a.t) / (b.t - a.t);
  return { q: slerp(a.q, b.q, u), p: [a.p[0] + (b.p[0] - a.p[0]) * u, a.p[1] + (b.p[1] - a.p[1]) * u, a.p[2] + (b.p[2] - a.p[2]) * u] };
}

/** A recorded motion as a HeadMotion named after its file. */
export function recordedMotion(samples: readonly HeadMotionSample[], name: string): HeadMotion {
  return { name, pose: (t) => poseAt(samples, t) };
}

/** The unit quaternion u of the way from a to b (either of length near 1), the shorter way round. */
export function slerp(a: Quat, b: Quat, u: number): Quat {
  let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const sign = d < 0 ? -1 : 1;
  d *= sign;
  let wa: number, wb: number;
  if (d > 0.9995) {
    // Nearly one rotation: linear, then normalised (sin θ would lose the digits).
    wa = 1 - u; wb = u * sign;
  } else {
    const th = Math.acos(d), s = Math.sin(th);
    wa = Math.sin((1 - u) * th) / s; wb = Math.sin(u * th) / s * sign;
  }
  return unit([a[0] * wa + b[0] * wb, a[1] * wa + b[1] * wb, a[2] * wa + b[2] * wb, a[3] * wa + b[3] * wb]);
}

function unit(q: Quat): Quat {
  const len = Math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  return [q[0] / len, q[1] / len, q[2] / len, q[3] / len];
}
