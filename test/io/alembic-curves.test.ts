import { createHash } from 'node:crypto';
import { closeSync, mkdtempSync, openSync, readFileSync, writeSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { createRandom } from '../../src/core/random.ts';
import { AlembicCurvesWriter, openAlembicCurves, readAlembicCurves, writeAlembicCurves, type AlembicCurvesObject } from '../../src/io/alembic-curves.ts';
import { checkStrandData, StrandFileError, type StrandData } from '../../src/io/strand-data.ts';
import { hasShared, SHARED } from '../shared-assets.ts';

const PEER = join(SHARED, 'fixtures/peer');

/** cyHair: 128-byte header (hair count, point count, array bits), u16 segments if bit 1, then f32 points. */
function readHair(bytes: Uint8Array): { counts: number[]; points: Float32Array } {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const hairs = view.getUint32(4, true), points = view.getUint32(8, true), bits = view.getUint32(12, true);
  const counts = Array.from({ length: hairs }, (_, i) => (bits & 1 ? view.getUint16(128 + 2 * i, true) : view.getUint32(16, true)) + 1);
  const at = 128 + (bits & 1 ? 2 * hairs : 0);
  return { counts, points: new Float32Array(new Uint8Array(bytes.subarray(at, at + 12 * points)).buffer) }; // a copy: a Buffer's slice is a view
}

/** Strands of the given lengths with every attribute the writer carries, values distinct and not round. */
function strands(lengths: number[], seed: number): StrandData {
  const offsets = new Uint32Array(lengths.length + 1);
  lengths.forEach((l, i) => (offsets[i + 1] = offsets[i] + l));
  const n = offsets[lengths.length];
  return {
    points: Float32Array.from({ length: n * 3 }, (_, i) => Math.sin(seed + i * 1.37) * 12.5),
    offsets,
    widths: Float32Array.from({ length: n }, (_, i) => 0.008 + ((seed + i) % 7) * 1e-4),
    rootUV: Float32Array.from({ length: lengths.length * 2 }, (_, i) => ((seed * 31 + i * 17) % 101) / 101),
    wisps: Int32Array.from(lengths, (_, i) => (seed + i) % 3),
  };
}

const bits = (a: Float32Array) => new Uint32Array(a.buffer, a.byteOffset, a.length);

function sample(): AlembicCurvesObject[] {
  return [
    { name: 'strands', data: strands([2, 5, 3, 2, 9, 4], 1), guide: false },
    { name: 'guides', data: strands([2, 6], 2), guide: true },
  ];
}

/** Positions of `data` moved per frame: frame k shifts every point by k/8 along x and swings the tips, so frames differ everywhere but the roots' y and z. */
function motion(data: StrandData, frames: number): Float32Array[] {
  return Array.from({ length: frames }, (_, k) => Float32Array.from(data.points, (v, i) => v + (i % 3 === 0 ? k / 8 : Math.sin(k + i) * 0.01 * (i % 7))));
}

/** An animated pair: strands moving over `frames`, guides standing still. */
function animated(frames: Float32Array[] = motion(sample()[0].data, 6)): AlembicCurvesObject[] {
  const [strands, guides] = sample();
  return [{ ...strands, frames }, guides];
}

/** A sink into an open file descriptor, writing where the writer says. */
function fileSink(fd: number) {
  return { write: (b: Uint8Array, at: number) => void writeSync(fd, b, 0, b.length, at) };
}

const sha256 = (b: Uint8Array) => createHash('sha256').update(b).digest('hex');

/** The reason a StrandFileError gives, after checking its message names the file and a byte. */
function refusal(bytes: Uint8Array, file = 'groom.abc'): string {
  try {
    readAlembicCurves(bytes, file);
  } catch (e) {
    expect(e).toBeInstanceOf(StrandFileError);
    const err = e as StrandFileError;
    expect(err.where).toMatch(/^byte \d+$/);
    expect(err.message).toBe(`${file}: ${err.where}: ${err.reason}`);
    return err.reason;
  }
  throw new Error('expected the file to be refused');
}

describe('Alembic curves', () => {
  it.skipIf(!hasShared)('reads the peer Bangs_100.abc as the same strands as Bangs_100.hair', () => {
    const abc = readAlembicCurves(readFileSync(join(PEER, 'Bangs_100.abc')), 'Bangs_100.abc');
    const hair = readHair(readFileSync(join(PEER, 'Bangs_100.hair')));
    expect(abc.length).toBe(1);
    const { data, guide } = abc[0];
    expect(guide).toBe(false);
    expect(data.offsets.length - 1).toBe(100);
    expect(data.points.length / 3).toBe(1_165);
    expect(Array.from(data.offsets.subarray(1), (o, i) => o - data.offsets[i])).toEqual(hair.counts);
    expect(bits(data.points)).toEqual(bits(hair.points));
  });

  it('round-trips points, counts, widths, root UVs, wisps and the guide flag exactly', () => {
    const objects = sample();
    const back = readAlembicCurves(writeAlembicCurves(objects, { units: 'cm' }), 'groom.abc');
    expect(back.map((o) => [o.name, o.guide])).toEqual([['strands', false], ['guides', true]]);
    back.forEach((o, i) => {
      const d = objects[i].data;
      expect(o.data.offsets).toEqual(d.offsets);
      expect(bits(o.data.points)).toEqual(bits(d.points));
      expect(bits(o.data.widths!)).toEqual(bits(d.widths!));
      expect(bits(o.data.rootUV!)).toEqual(bits(d.rootUV!));
      expect(o.data.wisps).toEqual(d.wisps);
    });
  });

  it('writes strands without optional attributes, and an empty object', () => {
    const bare = { points: new Float32Array([0, 0, 0, 1, 2, 3]), offsets: new Uint32Array([0, 2]) };
    const none = { points: new Float32Array(0), offsets: new Uint32Array([0]) };
    const back = readAlembicCurves(writeAlembicCurves([{ name: 'bare', data: bare, guide: true }, { name: 'none', data: none, guide: false }], {}), 'g.abc');
    expect(back[0].guide).toBe(true);
    expect(back[0].data.points).toEqual(bare.points);
    expect(back[0].data.widths).toBeUndefined();
    expect(back[0].data.rootUV).toBeUndefined();
    expect(back[1].data.offsets).toEqual(none.offsets);
  });

  it('writes a static archive byte for byte as before animation was added', () => {
    // Hashes of the writer's output before AlembicCurvesWriter existed: the static layout (and its readers' view of it) is unchanged.
    expect(sha256(writeAlembicCurves(sample(), { units: 'cm' }))).toBe('cfa3d25ce581037f731302e3655478621b47ac8c876158f642292c8262f24f02');
    expect(sha256(writeAlembicCurves(sample(), {}))).toBe('e517f2d3d6ab3465c90283a6cafcb6f5cec880850279a183818f1fa1e0e25f65');
    const bare = { points: new Float32Array([0, 0, 0, 1, 2, 3]), offsets: new Uint32Array([0, 2]) };
    const none = { points: new Float32Array(0), offsets: new Uint32Array([0]) };
    expect(sha256(writeAlembicCurves([{ name: 'bare', data: bare, guide: true }, { name: 'none', data: none, guide: false }], {}))).toBe('fd8bac191930db5e2fdd8eeb706cfbc929f43cfa571d7f26db13fca524ce70da');
  });

  it('reads a static archive as one sample on the default time sampling', () => {
    const a = openAlembicCurves(writeAlembicCurves(sample(), {}), 'g.abc');
    expect(a.motion).toEqual([{ samples: 1, timePerCycle: 1, startTime: 0 }, { samples: 1, timePerCycle: 1, startTime: 0 }]);
    expect(bits(a.positions(1, 0))).toEqual(bits(sample()[1].data.points));
    expect(() => a.positions(1, 1)).toThrow(/sample 1 of "guides" is not one of its 1 samples/);
    expect(() => a.positions(2, 0)).toThrow(/object 2 is not one of the 2 curve objects/);
  });

  it('round-trips an animation: every frame bit for bit, the sample count and the time sampling', () => {
    const objects = animated();
    const a = openAlembicCurves(writeAlembicCurves(objects, { units: 'cm', fps: 30, startFrame: 10 }), 'anim.abc');
    expect(a.objects.map((o) => o.name)).toEqual(['strands', 'guides']);
    // Frames replace P's samples; a still object is sampled as often, on the same time sampling.
    expect(a.motion).toEqual([{ samples: 6, timePerCycle: 1 / 30, startTime: 10 / 30 }, { samples: 6, timePerCycle: 1 / 30, startTime: 10 / 30 }]);
    objects[0].frames!.forEach((f, k) => expect(bits(a.positions(0, k)), `frame ${k}`).toEqual(bits(f)));
    for (let k = 0; k < 6; k++) expect(bits(a.positions(1, k))).toEqual(bits(objects[1].data.points));
    // readAlembicCurves (and so import) sees frame 0, with the topology and attributes as given.
    const first = readAlembicCurves(writeAlembicCurves(objects, { fps: 30 }), 'anim.abc');
    expect(bits(first[0].data.points)).toEqual(bits(objects[0].frames![0]));
    expect(first[0].data.offsets).toEqual(objects[0].data.offsets);
    expect(bits(first[0].data.widths!)).toEqual(bits(objects[0].data.widths!));
    expect(first[0].data.wisps).toEqual(objects[0].data.wisps);
    expect(first.map((o) => o.guide)).toEqual([false, true]);
  });

  it('stores a repeated frame once, as Alembic does, and reads every sample back', () => {
    const data = sample()[0].data;
    const [a, b, c] = motion(data, 3);
    // Repeats at the start, in the middle and at the end: each pattern moves Alembic's first and last changed samples.
    for (const pattern of [[a, a, a, a], [a, a, b], [a, b, b], [a, b, b, c, c, c], [a, a, b, c, c]]) {
      const bytes = writeAlembicCurves([{ name: 'strands', data, guide: false, frames: pattern }], { fps: 24 });
      const back = openAlembicCurves(bytes, 'r.abc');
      expect(back.motion[0].samples).toBe(pattern.length);
      pattern.forEach((f, k) => expect(bits(back.positions(0, k)), `${pattern.length} frames, sample ${k}`).toEqual(bits(f)));
    }
    const one = writeAlembicCurves([{ name: 'strands', data, guide: false, frames: [a] }], { fps: 24 });
    const still = writeAlembicCurves([{ name: 'strands', data, guide: false, frames: Array(50).fill(a) }], { fps: 24 });
    const moving = writeAlembicCurves([{ name: 'strands', data, guide: false, frames: [a, b] }], { fps: 24 });
    expect(still.length).toBe(one.length); // only the count differs (50 where 1 was, one byte either way): no sample stored twice
    expect(moving.length).toBeGreaterThan(one.length + data.points.byteLength);
  });

  it('writes counts past 255 and 65,535 samples in wider header fields, and empty objects over time', () => {
    const data = { points: new Float32Array([0, 0, 0, 0, 1, 0]), offsets: new Uint32Array([0, 2]) };
    const none = { points: new Float32Array(0), offsets: new Uint32Array([0]) };
    for (const count of [300, 70_000]) {
      const frames = Array.from({ length: count }, (_, k) => new Float32Array([0, 0, 0, k / 1024, 1, 0]));
      const a = openAlembicCurves(writeAlembicCurves([{ name: 'a', data, guide: false, frames }, { name: 'empty', data: none, guide: false, frames: frames.map(() => new Float32Array(0)) }], { fps: 60 }), 'm.abc');
      expect(a.motion.map((m) => m.samples)).toEqual([count, count]);
      expect(bits(a.positions(0, count - 1))).toEqual(bits(frames[count - 1]));
      expect(a.positions(1, count - 1)).toEqual(new Float32Array(0));
    }
  });

  it('uses Alembic\'s default time sampling when the frames fall on it (1 fps from frame 0)', () => {
    const a = openAlembicCurves(writeAlembicCurves(animated(), { fps: 1, startFrame: 0 }), 'd.abc');
    expect(a.motion[0]).toEqual({ samples: 6, timePerCycle: 1, startTime: 0 });
  });

  it('streams frames to a file: the same bytes as in memory, unfinished until finish()', () => {
    const objects = animated();
    const file = join(mkdtempSync(join(tmpdir(), 'coif-abc-')), 'anim.abc');
    const fd = openSync(file, 'w');
    const writer = new AlembicCurvesWriter(objects, fileSink(fd), { fps: 25 });
    // One buffer reused for every frame, as a simulation would: the writer takes each frame when given.
    const buffer = new Float32Array(objects[0].data.points.length);
    objects[0].frames!.forEach((f, k) => {
      buffer.set(f);
      writer.addFrame([buffer, objects[1].data.points]);
      expect(writer.frames).toBe(k + 1);
    });
    expect(refusal(readFileSync(file), 'anim.abc')).toMatch(/not finished by its writer/);
    writer.finish();
    closeSync(fd);
    expect(sha256(readFileSync(file))).toBe(sha256(writeAlembicCurves(objects, { fps: 25 })));
  });

  it('refuses bad frames and timing, naming the field, and keeps the frames written so far', () => {
    const objects = animated();
    const n = objects[0].data.points.length;
    const write = (frames: unknown, options = {}) => () => writeAlembicCurves([{ ...objects[0], frames: frames as Float32Array[] }, objects[1]], options);
    expect(write([new Float32Array(n - 3)])).toThrow(/object "strands": frame 0 holds \d+ numbers, its points \d+/);
    expect(write([new Float32Array(n), new Float32Array(n).fill(Number.NaN)])).toThrow(/object "strands": frame 1: value 0 is NaN/);
    expect(write([Array.from({ length: n }, () => 0)])).toThrow(/frame 0 is not a Float32Array/);
    expect(write([])).toThrow(/no frames/);
    expect(write(objects[0].frames![0])).toThrow(/object "strands": frames is not an array \(one Float32Array a frame\)/);
    for (const fps of [0, -24, Number.NaN, Infinity, '24']) expect(write(objects[0].frames, { fps })).toThrow(/fps is .*, expected a finite number above 0/);
    expect(write(objects[0].frames, { startFrame: Number.NaN })).toThrow(/startFrame is NaN/);
    expect(() => writeAlembicCurves([objects[0], { ...objects[1], frames: [objects[1].data.points] }])).toThrow(/object "guides": frames holds 1 frames, object "strands" 6/);

    const sink = { bytes: [] as Uint8Array[], write(b: Uint8Array) { this.bytes.push(b.slice()); } };
    const writer = new AlembicCurvesWriter(objects, sink, {});
    expect(() => writer.finish()).toThrow(/no frames/);
    writer.addFrame([objects[0].frames![0], objects[1].data.points]);
    const written = sink.bytes.length;
    expect(() => writer.addFrame([objects[0].frames![1]])).toThrow(/frame 1: 1 position arrays for 2 objects/);
    expect(() => writer.addFrame([objects[0].frames![1], new Float32Array(3)])).toThrow(/object "guides": frame 1 holds 3 numbers/);
    expect(sink.bytes.length).toBe(written); // nothing of a refused frame went out
    expect(writer.frames).toBe(1);
    writer.finish();
    expect(() => writer.addFrame([objects[0].frames![1], objects[1].data.points])).toThrow(/after finish/);
    expect(() => writer.finish()).toThrow(/twice/);
    expect(() => writeAlembicCurves(sample(), { fps: 0 })).toThrow(/fps is 0/); // a static archive's timing is checked too
  });

  it('refuses to go on once its sink failed: the file is incomplete', () => {
    const objects = animated();
    let writes = 0;
    // The header is write 1; frame 0 is writes 2 to 13 (each object's P and .selfBnds: a size, the key, the values); frame 1 fails inside the strands' P.
    const writer = new AlembicCurvesWriter(objects, { write: () => { if (++writes === 15) throw new Error('disk full'); } });
    writer.addFrame([objects[0].frames![0], objects[1].data.points]);
    expect(() => writer.addFrame([objects[0].frames![1], objects[1].data.points])).toThrow(/disk full/);
    expect(() => writer.addFrame([objects[0].frames![2], objects[1].data.points])).toThrow(/the sink failed earlier \(Error: disk full\)/);
    expect(() => writer.finish()).toThrow(/the sink failed earlier/);
    expect(writer.frames).toBe(1);
  });

  it('refuses names Alembic cannot hold', () => {
    const d = strands([2], 0);
    expect(() => writeAlembicCurves([{ name: 'a/b', data: d, guide: false }])).toThrow(/name/);
    expect(() => writeAlembicCurves([{ name: 'a', data: d, guide: false }, { name: 'a', data: d, guide: true }])).toThrow(/twice/);
  });

  // A hang fails by the test's timeout. The animated archive's frames are read too, through positions().
  it.each([
    ['static', 3000, () => writeAlembicCurves(sample(), { units: 'cm' })],
    ['animated', 1500, () => writeAlembicCurves(animated(motion(sample()[0].data, 4)), { fps: 30 })],
  ])('survives seeded mutations of a %s archive: well-formed strands or a StrandFileError', { timeout: 30_000 }, (_, trials: number, make: () => Uint8Array) => {
    const valid = make();
    const rand = createRandom(0x5eed);
    const int = (n: number) => Math.floor(rand() * n);
    const huge = [2 ** 32 - 1, 2 ** 31, valid.length, valid.length + 1, 0x7fffffff];
    let refused = 0;
    for (let trial = 0; trial < trials; trial++) {
      let bytes = valid.slice();
      switch (trial % 5) {
        case 0: // flip a few bytes
          for (let k = 1 + int(4); k > 0; k--) bytes[int(bytes.length)] ^= 1 + int(255);
          break;
        case 1: // truncate
          bytes = bytes.slice(0, int(bytes.length));
          break;
        case 2: {
          // a u64 field (or any 8 bytes) set to something huge
          const at = int(bytes.length - 8), view = new DataView(bytes.buffer);
          view.setUint32(at, huge[int(huge.length)], true);
          view.setUint32(at + 4, rand() < 0.5 ? 0 : huge[int(huge.length)], true);
          break;
        }
        case 3: {
          // a range copied over another place
          const from = int(bytes.length), length = 1 + int(64), to = int(bytes.length);
          bytes.copyWithin(to, from, from + length);
          break;
        }
        case 4: {
          // a range duplicated in place, shifting the rest
          const from = int(bytes.length), length = 1 + int(64);
          bytes = Uint8Array.from([...bytes.subarray(0, from + length), ...bytes.subarray(from, from + length), ...bytes.subarray(from + length)]);
          break;
        }
      }
      try {
        const a = openAlembicCurves(bytes, 'fuzz.abc');
        a.objects.forEach((o, i) => {
          checkStrandData(o.data);
          expect(typeof o.guide).toBe('boolean');
          for (let k = 0; k < Math.min(a.motion[i].samples, 8); k++) expect(a.positions(i, k).length).toBe(o.data.points.length);
        });
      } catch (e) {
        if (!(e instanceof StrandFileError)) throw new Error(`trial ${trial}: ${String(e)}`, { cause: e });
        refused++;
      }
    }
    expect(refused).toBeGreaterThan(trials / 6); // the mutations did reach the parser
  });

  it('refuses a truncated file, naming the byte', () => {
    const valid = writeAlembicCurves(sample(), {});
    expect(refusal(valid.subarray(0, valid.length - 40))).toMatch(/past the end of the file/);
    expect(refusal(valid.subarray(0, 10))).toMatch(/shorter than the 16-byte Ogawa header/);
  });

  it('refuses a wrong magic', () => {
    const bytes = writeAlembicCurves(sample(), {});
    bytes[4] = 'b'.charCodeAt(0);
    expect(refusal(bytes)).toMatch(/"Ogawb", not "Ogawa"/);
  });

  it('refuses a count beyond the data', () => {
    const bytes = writeAlembicCurves(sample(), {});
    const view = new DataView(bytes.buffer);
    view.setUint32(view.getUint32(8, true), 1_000_000, true); // the root group's child count
    expect(refusal(bytes)).toMatch(/claims 1000000 children, past the end of the file/);
  });

  it('refuses a cycle', () => {
    const bytes = writeAlembicCurves(sample(), {});
    const view = new DataView(bytes.buffer), root = view.getUint32(8, true);
    view.setUint32(root + 8 + 2 * 8, root, true); // the top object is the root group itself
    expect(refusal(bytes)).toMatch(/reached twice/);
  });
});
