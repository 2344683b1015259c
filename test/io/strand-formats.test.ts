/**
 * The strand formats against files another tool wrote (../shared/fixtures/peer,
 * hairutil's), round trips through each, and a few thousand mutated files
 * per reader: each is read or refused with a StrandFileError, never a hang or
 * another exception.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { readCyHair, writeCyHair } from '../../src/io/cyhair.ts';
import { readUscData, writeUscData } from '../../src/io/usc-data.ts';
import { readPlyStrands, writePlyStrands } from '../../src/io/ply-strands.ts';
import { readObjCurves, writeObjCurves } from '../../src/io/obj-curves.ts';
import { readUsdCurves, writeUsdCurves } from '../../src/io/usd-curves.ts';
import { checkStrandData, StrandFileError, type StrandData } from '../../src/io/strand-data.ts';
import { createRandom } from '../../src/core/random.ts';
import { MAX_TEXT_BYTES } from '../../src/io/text-words.ts';
import { hasShared, PEER } from '../shared-assets.ts';

type Reader = (bytes: Uint8Array, file: string) => StrandData;
const FORMATS: { name: string; read: Reader; write: (d: StrandData) => Uint8Array; keeps: (keyof StrandData)[] }[] = [
  { name: 'cyHair', read: readCyHair, write: (d) => writeCyHair(d), keeps: ['widths', 'colors'] },
  { name: 'USC .data', read: readUscData, write: writeUscData, keeps: [] },
  { name: 'PLY', read: readPlyStrands, write: writePlyStrands, keeps: [] },
  { name: 'OBJ', read: readObjCurves, write: (d) => writeObjCurves(d), keeps: [] },
  { name: 'USD', read: (b, f) => readUsdCurves(b, f)[0].data, write: (d) => writeUsdCurves([{ name: 'Strands', data: d, guide: false }], { metersPerUnit: 0.01, upAxis: 'Y' }), keeps: ['widths', 'rootUV', 'regions', 'wisps', 'colors'] },
];

/** Strands of 2 to 30 points with every attribute, from a seed. */
function sample(seed = 7, strands = 40): StrandData {
  const rand = createRandom(seed);
  const offsets = new Uint32Array(strands + 1);
  for (let i = 0; i < strands; i++) offsets[i + 1] = offsets[i] + 2 + Math.floor(rand() * 29);
  const n = offsets[strands];
  const f = (count: number, scale: number) => Float32Array.from({ length: count }, () => (rand() - 0.5) * scale);
  return {
    points: f(n * 3, 60), offsets, widths: Float32Array.from({ length: n }, () => rand() * 0.01),
    rootUV: Float32Array.from({ length: strands * 2 }, rand), regions: Int32Array.from({ length: strands }, () => Math.floor(rand() * 10)),
    wisps: Int32Array.from({ length: strands }, (_, i) => i >> 2), colors: Float32Array.from({ length: n * 3 }, rand),
  };
}

describe.skipIf(!hasShared)('files another tool wrote', () => {
  const peer = (name: string) => new Uint8Array(readFileSync(join(PEER, name)));
  it('reads Bangs_100 as cyHair and as USC .data: 100 strands, 1,165 points, the same points', () => {
    const hair = readCyHair(peer('Bangs_100.hair'), 'Bangs_100.hair');
    const data = readUscData(peer('Bangs_100.data'), 'Bangs_100.data');
    for (const d of [hair, data]) {
      expect(d.offsets.length - 1).toBe(100);
      expect(d.points.length / 3).toBe(1165);
    }
    expect(Array.from(data.offsets)).toEqual(Array.from(hair.offsets));
    expect(data.points).toEqual(hair.points);
  });

  it('refuses the peer head mesh as strands, saying why', () => {
    expect(() => readPlyStrands(peer('Bangs_head.ply'), 'Bangs_head.ply')).toThrow('Bangs_head.ply: header: no strand element: this PLY is a mesh, not strands');
  });
});

describe('round trips', () => {
  const d = sample();
  it.each(FORMATS)('$name: points and counts come back exactly, and what the format keeps', ({ name, read, write, keeps }) => {
    const back = read(write(d), `x.${name}`);
    expect(Array.from(back.offsets)).toEqual(Array.from(d.offsets));
    expect(back.points).toEqual(d.points);
    for (const k of keeps) {
      // Colours through cyHair stay float; through USD too.
      expect(back[k], k).toEqual(d[k]);
    }
  });

  it('PLY keeps colours to a 255th', () => {
    const back = readPlyStrands(writePlyStrands(d), 'x.ply');
    for (let i = 0; i < d.colors!.length; i++) expect(Math.abs(back.colors![i] - d.colors![i])).toBeLessThanOrEqual(0.5 / 255 + 1e-6);
  });

  it('USD keeps the guides as their own prim', () => {
    const guides = sample(9, 5);
    const sets = readUsdCurves(writeUsdCurves([{ name: 'Strands', data: d, guide: false }, { name: 'Guides', data: guides, guide: true }], { metersPerUnit: 0.01, upAxis: 'Y' }), 'x.usda');
    expect(sets.map((s) => [s.name, s.guide, s.data.offsets.length - 1])).toEqual([['Strands', false, 40], ['Guides', true, 5]]);
    expect(sets[1].data.points).toEqual(guides.points);
  });
});

describe('lying, truncated and broken files', () => {
  const cases: [string, Reader, (b: Uint8Array) => Uint8Array, RegExp][] = [
    ['a cyHair file with the wrong magic', readCyHair, (b) => { const c = b.slice(); c[0] = 0x58; return c; }, /f\.bin: byte 0: not a cyHair file/],
    ['a truncated cyHair file', readCyHair, (b) => b.slice(0, b.length - 10), /f\.bin: byte 128: the file ends before the arrays of 10 hairs and \d+ points/],
    ['a cyHair point count beyond the data', readCyHair, (b) => { const c = b.slice(); new DataView(c.buffer).setUint32(8, 1e7, true); return c; }, /f\.bin: byte 128: the file ends before the arrays of 10 hairs and 10000000 points \(\d+ bytes needed/],
    ['a NaN point in cyHair', readCyHair, (b) => { const c = b.slice(); new DataView(c.buffer).setFloat32(128 + 80 + 4, NaN, true); return c; }, /f\.bin: byte \d+: the points: value \d+ is NaN/],
    ['a .data strand count beyond the file', readUscData, (b) => { const c = b.slice(); new DataView(c.buffer).setInt32(0, 2e9, true); return c; }, /f\.bin: byte 0: the strand count 2000000000 does not fit/],
    ['a .data strand longer than the file', readUscData, (b) => { const c = b.slice(); new DataView(c.buffer).setInt32(4, 1e8, true); return c; }, /f\.bin: byte 4: strand 0 claims 100000000 points/],
  ];
  const writers = new Map<Reader, (d: StrandData) => Uint8Array>([[readCyHair, (d) => writeCyHair(d)], [readUscData, writeUscData]]);
  it.each(cases)('refuses %s, naming the file, the offset and the reason', (_what, read, mutate, message) => {
    const bytes = mutate(writers.get(read)!(sample(3, 10)));
    expect(() => read(bytes, 'f.bin')).toThrow(StrandFileError);
    expect(() => read(bytes, 'f.bin')).toThrow(message);
  });

  it('refuses cyHair header defaults that are not finite, where they would fill the thickness or colours', () => {
    const bare = writeCyHair({ points: sample(3, 10).points, offsets: sample(3, 10).offsets });
    const set = (at: number, v: number) => { const c = bare.slice(); new DataView(c.buffer).setFloat32(at, v, true); return c; };
    expect(() => readCyHair(set(20, NaN), 'f.hair')).toThrow(new StrandFileError('f.hair', 'byte 20', 'the default thickness is NaN'));
    expect(() => readCyHair(set(20, -1), 'f.hair')).toThrow('f.hair: byte 20: the default thickness is -1');
    expect(() => readCyHair(set(32, Infinity), 'f.hair')).toThrow("f.hair: byte 32: the default colour's g is Infinity");
    expect(readCyHair(set(32, 0.5), 'f.hair').colors![1]).toBe(0.5);
  });

  // A hang fails by the test's timeout.
  it.each(FORMATS)('$name: 2,000 mutated files are each read whole or refused with a StrandFileError', { timeout: 30_000 }, ({ name, read, write }) => {
    const rand = createRandom(name.length * 101);
    const good = write(sample(11, 12));
    let refused = 0;
    for (let k = 0; k < 2000; k++) {
      const b = mutation(good, rand);
      try {
        const d = read(b, 'fuzz');
        checkStrandData(d);
        for (const v of d.points) if (!Number.isFinite(v)) throw new Error('a non-finite point got through');
      } catch (e) {
        if (!(e instanceof StrandFileError)) throw new Error(`${name}, mutation ${k}: ${(e as Error).message}`, { cause: e });
        refused++;
      }
    }
    expect(refused).toBeGreaterThan(100);
  });
});

/** One of: flipped bytes, a truncation, a u32 set to a huge value, a copied range. */
function mutation(good: Uint8Array, rand: () => number): Uint8Array {
  const b = good.slice();
  const at = Math.floor(rand() * b.length);
  switch (Math.floor(rand() * 4)) {
    case 0: for (let i = 0; i < 1 + rand() * 4; i++) b[Math.floor(rand() * b.length)] ^= 1 << Math.floor(rand() * 8); return b;
    case 1: return b.slice(0, at);
    case 2: if (at + 4 <= b.length) new DataView(b.buffer).setUint32(at, rand() < 0.5 ? 0xffffffff : Math.floor(rand() * 1e9), true); return b;
    default: { const len = Math.floor(rand() * 64); b.copyWithin(at, Math.floor(rand() * b.length), Math.floor(rand() * b.length) + len); return b; }
  }
}

describe('counts that would wrap or run away', () => {
  it('refuses counts that add up past what a file can hold, before they wrap the offsets', () => {
    const usd = new TextEncoder().encode('#usda 1.0\ndef BasisCurves "a" {\n int[] curveVertexCounts = [4294967295, 2]\n point3f[] points = [(0, 0, 0)]\n}\n');
    expect(() => readUsdCurves(usd, 'a.usda')).toThrow(/curveVertexCounts\[0\] is 4294967295/);
    const ply = new TextEncoder().encode('ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nelement strand 2\nproperty uint nsegs\nend_header\n0 0 0\n1 1 1\n4294967295\n1\n');
    expect(() => readPlyStrands(ply, 'a.ply')).toThrow(/strand 0: the strands need more points than the 2 vertices/);
    const obj = new TextEncoder().encode(`v 0 0 0\nv 1 1 1\n${'l 1 2\n'.repeat(10)}`);
    expect(readObjCurves(obj, 'a.obj').offsets.length).toBe(11);
  });

  it('reads nothing past the vertices a PLY row needs: a huge count of wide rows is refused before it is allocated', () => {
    const props = Array.from({ length: 300 }, (_, i) => `property char c${i}`).join('\n');
    const ply = new TextEncoder().encode(`ply\nformat binary_little_endian 1.0\nelement vertex 1000000\nproperty float x\nproperty float y\nproperty float z\n${props}\nelement strand 1\nproperty ushort nsegs\nend_header\n`);
    const bytes = new Uint8Array(ply.length + 2_000_000);
    bytes.set(ply);
    expect(() => readPlyStrands(bytes, 'wide.ply')).toThrow(/element vertex: 1000000 rows do not fit/);
  });

  it('refuses a text file longer than a string can be, with a StrandFileError rather than a RangeError', () => {
    // Zeroed and never written: the pages are not resident.
    const huge = new Uint8Array(MAX_TEXT_BYTES + 1);
    for (const read of [readObjCurves, readUsdCurves]) expect(() => read(huge, 'huge.txt')).toThrow(`huge.txt: ${MAX_TEXT_BYTES + 1} bytes of text, more than the ${MAX_TEXT_BYTES} this reader takes`);
  });

  // Quadratic backtracking would take minutes here: the test's timeout is the check.
  it('refuses a long whitespace run in USD without backtracking over it', { timeout: 10_000 }, () => {
    const usd = new TextEncoder().encode(`#usda 1.0\ndef BasisCurves "a"${' '.repeat(200_000)}x`);
    expect(() => readUsdCurves(usd, 'a.usda')).toThrow(/no BasisCurves prim/);
  });
});
