import { describe, expect, it } from 'vitest';
import { bake, frameCount, type BakeFrame, type BakeOptions } from '../../src/physics/bake.ts';
import { BUILTIN_MOTIONS, recordedMotion, type HeadPose } from '../../src/physics/head-motion.ts';
import { headGroom } from '../tools/fixtures.ts';
import type { Groom } from '../../src/tools/groom.ts';
import { evaluateModifiers, modifiersShaper } from '../../src/tools/modifier-stack.ts';
import { newModifier } from '../../src/tools/modifiers/modifier-params.ts';

let small: Groom | undefined;
/** About 12,000 strands in 1,500 wisps on the mannequin. */
const groom = () => (small ??= headGroom({ density: 20, wispSize: 8, segments: 20 }));

/** Every frame, copied (a bake reuses its points array). */
const frames = (g: Groom, o: BakeOptions): BakeFrame[] => {
  const out = [];
  for (const f of bake(g, o)) out.push({ ...f, points: f.points.slice() });
  return out;
};

/** World points back into the head frame of `pose`. */
function toHead(points: Float32Array, { q: [x, y, z, w], p }: HeadPose): Float64Array {
  const out = new Float64Array(points.length);
  for (let i = 0; i < points.length; i += 3) {
    const vx = points[i] - p[0], vy = points[i + 1] - p[1], vz = points[i + 2] - p[2];
    // Turned by the conjugate.
    const cx = -y * vz + z * vy, cy = -z * vx + x * vz, cz = -x * vy + y * vx;
    out[i] = vx + 2 * (w * cx - y * cz + z * cy);
    out[i + 1] = vy + 2 * (w * cy - z * cx + x * cz);
    out[i + 2] = vz + 2 * (w * cz - x * cy + y * cx);
  }
  return out;
}

const segments = (points: ArrayLike<number>, offsets: Uint32Array) => {
  const out: number[] = [];
  for (let s = 0; s + 1 < offsets.length; s++) {
    for (let i = offsets[s] + 1; i < offsets[s + 1]; i++) out.push(Math.hypot(points[i * 3] - points[i * 3 - 3], points[i * 3 + 1] - points[i * 3 - 2], points[i * 3 + 2] - points[i * 3 - 1]));
  }
  return out;
};

describe('bake', () => {
  const turn: BakeOptions = { motion: BUILTIN_MOTIONS.turntable, fps: 12, frames: 13 };

  it('turns the hair with the head and swings it: the tips lag the turn, the roots stay on the head', () => {
    const g = groom(), m = g.model, so = m.strands.offsets(), rest = m.strands.positions();
    const baked = frames(g, turn);
    expect(baked.map((f) => f.index)).toEqual([...Array(13).keys()]);
    for (let k = 1; k < baked.length; k++) expect(baked[k].points, `frame ${k}`).not.toEqual(baked[k - 1].points);
    // At 1 s the head has turned 32.7° and is speeding up: the hair, seen from the head, trails behind.
    const f = baked[12], head = toHead(f.points, f.pose);
    expect(f.time).toBe(1);
    let rootOff = 0, lag = 0, swing = 0;
    const n = m.strands.strandCount;
    for (let s = 0; s < n; s++) {
      const r = so[s] * 3, t = (so[s + 1] - 1) * 3;
      rootOff = Math.max(rootOff, Math.hypot(head[r] - rest[r], head[r + 1] - rest[r + 1], head[r + 2] - rest[r + 2]));
      // The tip's turn about +Y in the head frame, from where the style put it.
      lag += Math.atan2(rest[t + 2] * head[t] - rest[t] * head[t + 2], rest[t] * head[t] + rest[t + 2] * head[t + 2]);
      swing += Math.hypot(head[t] - rest[t], head[t + 1] - rest[t + 1], head[t + 2] - rest[t + 2]);
    }
    expect(rootOff).toBeLessThan(1e-4);
    expect(swing / n).toBeGreaterThan(0.3);
    expect(lag / n).toBeLessThan(-0.005); // the head turns toward +X about +Y (positive); the tips turn less
    // Frame 0 is the groom as it is.
    expect(baked[0].step).toBe(0);
    expect(Array.from(toHead(baked[0].points, baked[0].pose))).toEqual(Array.from(rest));
  });

  it('keeps every segment\'s length within 0.1% in every frame, strands and guides', () => {
    const g = groom(), m = g.model;
    for (const guides of [false, true]) {
      const offsets = guides ? m.keys.offsets() : m.strands.offsets();
      const rest = segments(guides ? m.keys.positions() : m.strands.positions(), offsets);
      for (const f of frames(g, { ...turn, frames: 8, guides })) {
        const now = segments(f.points, offsets);
        const worst = now.reduce((most, l, i) => Math.max(most, Math.abs(l / rest[i] - 1)), 0);
        expect(worst, `${guides ? 'guides' : 'strands'}, frame ${f.index}`).toBeLessThan(1e-3);
      }
    }
  });

  it('gives the same frames bit for bit, leaves the groom as it was, and holds locked wisps on the head', () => {
    const g = groom(), m = g.model;
    const strands = m.strands.positions().slice(), keys = m.keys.positions().slice();
    const o: BakeOptions = { motion: BUILTIN_MOTIONS.nod, fps: 24, frames: 6 };
    const a = frames(g, o), b = frames(g, o);
    a.forEach((f, k) => expect(Buffer.from(f.points.buffer).equals(Buffer.from(b[k].points.buffer)), `frame ${k}`).toBe(true));
    expect(m.strands.positions()).toEqual(strands);
    expect(m.keys.positions()).toEqual(keys);
    // Locked hair holds its shape on the head; unlocked hair beside it moves.
    const locked = Uint8Array.from({ length: m.keys.strandCount }, (_, w) => (w % 2 === 0 ? 1 : 0));
    const last = frames({ ...g, locked }, { ...o, guides: true }).at(-1)!, head = toHead(last.points, last.pose);
    const ko = m.keys.offsets(), moved = [0, 0];
    for (let w = 0; w < m.keys.strandCount; w++) {
      for (let i = ko[w] * 3; i < ko[w + 1] * 3; i++) moved[w % 2] = Math.max(moved[w % 2], Math.abs(head[i] - keys[i]));
    }
    expect(moved[0]).toBeLessThan(1e-4);
    expect(moved[1]).toBeGreaterThan(0.1);
  });

  it("shows each frame with the style's modifiers, applied to the hair as it moves", () => {
    const g = groom(), mods = [newModifier('frizz', 3), newModifier('noise', 4)];
    expect(modifiersShaper(g, [])).toBeUndefined();
    const o: BakeOptions = { motion: BUILTIN_MOTIONS.turntable, fps: 12, frames: 4 };
    const plain = frames(g, o), shaped = frames(g, { ...o, shape: modifiersShaper(g, mods) });
    const shown = (points: ArrayLike<number>) => { const out = new Float32Array(points.length); evaluateModifiers(g, mods, out, undefined, Float32Array.from(points)); return out; };
    // The head at rest at frame 0: the style as it is shown.
    expect(shaped[0].pose.q).toEqual([0, 0, 0, 1]);
    let worst = 0;
    const style = shown(g.model.strands.positions());
    for (let i = 0; i < style.length; i++) worst = Math.max(worst, Math.abs(shaped[0].points[i] - style[i]));
    expect(worst).toBeLessThan(1e-4);
    for (const k of [1, 3]) {
      // Frizz and noise on the frame's own strands, not the style's: they turn and swing with them.
      const expected = shown(toHead(plain[k].points, plain[k].pose)), got = toHead(shaped[k].points, shaped[k].pose);
      let off = 0, fromPlain = 0;
      for (let i = 0; i < got.length; i++) { off = Math.max(off, Math.abs(got[i] - expected[i])); fromPlain = Math.max(fromPlain, Math.abs(shaped[k].points[i] - plain[k].points[i])); }
      expect(off).toBeLessThan(1e-3);
      expect(fromPlain).toBeGreaterThan(0.1);
    }
    // The guides are the simulation's own: no modifier reaches them.
    const guides = frames(g, { ...o, guides: true, shape: modifiersShaper(g, mods) }), bare = frames(g, { ...o, guides: true });
    expect(Buffer.from(guides[2].points.buffer).equals(Buffer.from(bare[2].points.buffer))).toBe(true);
  });

  it('takes the hair at the step nearest each frame and the pose at the frame\'s own time', () => {
    const f = frames(groom(), { motion: BUILTIN_MOTIONS.turntable, fps: 24, frames: 5, guides: true });
    expect(f.map((x) => x.step)).toEqual([0, 3, 5, 8, 10]);
    f.forEach((x) => expect(x.pose).toEqual(BUILTIN_MOTIONS.turntable.pose(x.index / 24)));
    expect(frameCount(1, 24)).toBe(24);
    expect(frameCount(0.01, 24)).toBe(1);
  });

  /** The most any node moves, seen from the head, from frame 0 to frame 1 of a head held still in `q` at `p`. */
  const startMotion = (q: [number, number, number, number], p: [number, number, number]) => {
    const f = frames(groom(), { motion: recordedMotion([{ t: 0, q, p }], 'still.json'), fps: 24, frames: 2, guides: true });
    const a = toHead(f[0].points, f[0].pose), b = toHead(f[1].points, f[1].pose);
    let most = 0;
    for (let i = 0; i < a.length; i++) most = Math.max(most, Math.abs(a[i] - b[i]));
    return most;
  };

  it('starts a recorded motion at rest wherever the head is turned and moved to', () => {
    const r = Math.SQRT1_2;
    expect(startMotion([0, r, 0, r], [3, 5, -20])).toBeLessThan(1e-3);
  });

  it('reaches a recorded motion\'s first tilt before frame 0, so the hair is not yanked at the start', () => {
    // Tilted 30° back and turned 90°: the hair still settles a little (about 1 cm in the first 1/24 s); thrown into the pose at the first step, 16 cm.
    const s = Math.sin(-Math.PI / 12), c = Math.cos(-Math.PI / 12), r = Math.SQRT1_2;
    expect(startMotion([s * r, c * r, -s * r, c * r], [0, 0, 0])).toBeLessThan(2);
  });
});
