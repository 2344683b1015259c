import { describe, expect, it } from 'vitest';
import {
  BUILTIN_MOTIONS, HeadMotionError, MAX_SAMPLES, parseHeadMotion, poseAt, writeHeadMotion, type HeadMotionSample, type HeadPose,
} from '../../src/physics/head-motion.ts';

/** The angle between two rotations, radians. */
const angleBetween = (a: HeadPose, b: HeadPose) => {
  const d = Math.abs(a.q[0] * b.q[0] + a.q[1] * b.q[1] + a.q[2] * b.q[2] + a.q[3] * b.q[3]);
  return 2 * Math.acos(Math.min(1, d));
};
const length = (q: readonly number[]) => Math.hypot(...q);
const yaw = (deg: number): [number, number, number, number] => [0, Math.sin(deg * Math.PI / 360), 0, Math.cos(deg * Math.PI / 360)];

describe('built-in head motions', () => {
  const periods = { turntable: 4, nod: 1 };
  it.each(Object.entries(periods))('%s: unit quaternions, continuous, still at the start and at the end of its period', (name, period) => {
    const m = BUILTIN_MOTIONS[name as keyof typeof BUILTIN_MOTIONS];
    const dt = 1e-3;
    let fastest = 0;
    for (let t = 0; t <= 2 * period; t += period / 200) {
      expect(length(m.pose(t).q)).toBeCloseTo(1, 12);
      expect(m.pose(t).p).toEqual([0, 0, 0]);
      fastest = Math.max(fastest, angleBetween(m.pose(t), m.pose(t + dt)) / dt);
    }
    // Continuous: at most a few turns a second anywhere; still (well under 1°/s) at 0 and at the period's end.
    expect(fastest).toBeLessThan(4 * Math.PI);
    expect(fastest).toBeGreaterThan(1);
    for (const t of [0, period]) expect(angleBetween(m.pose(t), m.pose(t + dt)) / dt, `at ${t} s`).toBeLessThan(1e-2);
    expect(angleBetween(m.pose(0), { q: [0, 0, 0, 1], p: [0, 0, 0] })).toBe(0);
  });

  it('turntable turns about +Y once in 4 s, toward +X first; nod pitches about +X, 25° each way', () => {
    const t = BUILTIN_MOTIONS.turntable;
    expect(angleBetween(t.pose(2), { q: yaw(180), p: [0, 0, 0] })).toBeCloseTo(0, 9);
    expect(angleBetween(t.pose(4), { q: [0, 0, 0, 1], p: [0, 0, 0] })).toBeCloseTo(0, 6);
    expect(t.pose(1).q[1]).toBeGreaterThan(0);
    const n = BUILTIN_MOTIONS.nod, peak = (s: number) => 2 * Math.asin(n.pose(s).q[0]) * 180 / Math.PI;
    expect(peak(0.25)).toBeCloseTo(25, 9);
    expect(peak(0.75)).toBeCloseTo(-25, 9);
    expect(n.pose(0.3).q[1]).toBe(0);
  });
});

describe('recorded head motions', () => {
  const samples: HeadMotionSample[] = [
    { t: 0.5, q: [0, 0, 0, 1], p: [0, 0, 0] },
    { t: 1.5, q: yaw(90), p: [2, 0, -4] },
    { t: 1.75, q: [0.1, 0.2, 0.3, Math.sqrt(1 - 0.14)], p: [1.25, 3, 0.1] },
  ];

  it('round-trips through its JSON bit for bit', () => {
    const text = writeHeadMotion(samples);
    expect(JSON.parse(text)).toMatchObject({ format: 'coif-head-motion', version: 1 });
    expect(parseHeadMotion(text, 'm.json')).toEqual(samples);
    // p may be left out: a rotor gives no position.
    expect(parseHeadMotion('{"format":"coif-head-motion","version":1,"samples":[{"t":0,"q":[0,0,0,1]}]}', 'm.json')[0].p).toEqual([0, 0, 0]);
  });

  it('is sampled by time: slerped the shorter way between samples, held before the first and after the last', () => {
    const mid = poseAt(samples, 1);
    expect(angleBetween(mid, { q: yaw(45), p: [0, 0, 0] })).toBeCloseTo(0, 9);
    expect(mid.p).toEqual([1, 0, -2]);
    expect(poseAt(samples, 0)).toEqual({ q: [0, 0, 0, 1], p: [0, 0, 0] });
    expect(poseAt(samples, 9).p).toEqual(samples[2].p);
    expect(angleBetween(poseAt(samples, 9), { q: samples[2].q, p: [0, 0, 0] })).toBeCloseTo(0, 12);
    // The same rotation written with the other sign is no turn at all.
    const flipped: HeadMotionSample[] = [{ t: 0, q: yaw(10), p: [0, 0, 0] }, { t: 1, q: [0, -yaw(20)[1], 0, -yaw(20)[3]], p: [0, 0, 0] }];
    expect(angleBetween(poseAt(flipped, 0.5), { q: yaw(15), p: [0, 0, 0] })).toBeCloseTo(0, 9);
    // Slightly off unit length, as a device may write: used as unit quaternions.
    const loose: HeadMotionSample[] = [{ t: 0, q: [0, 0, 0, 1.0005], p: [0, 0, 0] }];
    expect(length(poseAt(loose, 0).q)).toBeCloseTo(1, 15);
  });

  const doc = (s: unknown[], extra: object = {}) => JSON.stringify({ format: 'coif-head-motion', version: 1, samples: s, ...extra });
  const ok = { t: 0, q: [0, 0, 0, 1], p: [0, 0, 0] };
  it.each([
    ['not JSON', '{"format":', /^bad\.json: not JSON/],
    ['another format', JSON.stringify({ format: 'coif-style', version: 1, samples: [ok] }), /^bad\.json: format: expected "coif-head-motion"/],
    ['a newer version', doc([ok], { version: 2 }), /^bad\.json: version: 2 is newer than this Coif reads/],
    ['an unknown field', doc([ok], { fps: 30 }), /^bad\.json: fps: unknown field/],
    ['no samples', doc([]), /^bad\.json: samples: no samples/],
    ['a sample that is not an object', doc([ok, 3]), /^bad\.json: samples\[1\]: expected an object/],
    ['a time that does not increase', doc([ok, { ...ok, t: 1 }, { ...ok, t: 1 }]), /^bad\.json: samples\[2\]\.t: 1 s does not come after the sample before \(1 s\)/],
    ['a negative time', doc([{ ...ok, t: -1 }]), /^bad\.json: samples\[0\]\.t: expected seconds/],
    ['a quaternion not of unit length', doc([ok, { ...ok, t: 1, q: [0, 0, 0, 0.5] }]), /^bad\.json: samples\[1\]\.q: not a unit quaternion \[x, y, z, w\] \(its length is 0\.5\)/],
    ['an infinite number', doc([ok]).replace('"q":[0,0,0,1]', '"q":[0,0,0,1e999]'), /^bad\.json: samples\[0\]\.q\[3\]: expected a finite number/],
    ['three numbers for a quaternion', doc([{ ...ok, q: [0, 0, 1] }]), /^bad\.json: samples\[0\]\.q: expected 4 numbers/],
    ['a position in another room', doc([{ ...ok, p: [0, 1e6, 0] }]), /^bad\.json: samples\[0\]\.p\[1\]: 1000000 cm is farther than/],
    ['a misspelt field', doc([{ t: 0, q: [0, 0, 0, 1], pos: [0, 0, 0] }]), /^bad\.json: samples\[0\]\.pos: unknown field/],
  ])('refuses %s, naming the file and the JSON path', (_, text, message) => {
    expect(() => parseHeadMotion(text, 'bad.json')).toThrow(HeadMotionError);
    expect(() => parseHeadMotion(text, 'bad.json')).toThrow(message);
  });

  it(`refuses more than ${MAX_SAMPLES} samples`, () => {
    const text = doc(Array.from({ length: MAX_SAMPLES + 1 }, (_, i) => ({ t: i / 240, q: [0, 0, 0, 1] })));
    expect(() => parseHeadMotion(text, 'long.json')).toThrow(/^long\.json: samples: 144001 samples, more than the 144000 this reads/);
  });
});
