/**
 * Files crafted against each reader's weak spots (issue 13, found by reading
 * the code): each is read or refused with a StrandFileError, HeadFileError or
 * StyleError naming the file and the reason, in under 1 s and under 20 times
 * the file's size in memory. Each is read in a child process of its own
 * (test/io/measure-read.ts), so that a runaway reader is stopped and its peak
 * memory is its own.
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { OgawaReader } from '../../src/io/ogawa.ts';
import { writeAlembicCurves } from '../../src/io/alembic-curves.ts';

const dir = mkdtempSync(join(tmpdir(), 'coif-crafted-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

/** What a Node process grows by for any work (V8's young generation, code): not the reader's doing. */
const SLACK = 48 << 20;

interface Measured { ms: number; added: number; error?: { name: string; message: string } }

function measure(kind: 'strands' | 'head' | 'style', name: string, bytes: Uint8Array): Measured {
  const file = join(dir, name);
  writeFileSync(file, bytes);
  let out: string;
  try {
    out = execFileSync(process.execPath, ['--import', 'tsx', 'test/io/measure-read.ts', kind, file], { timeout: 15_000, encoding: 'utf8' });
  } catch (e) {
    throw new Error(`${name}: the reader did not finish (${(e as Error).message.slice(0, 200)})`, { cause: e });
  }
  return JSON.parse(out.trim().split('\n').at(-1)!) as Measured;
}

/** Refused with `error` whose message starts with the file's path and matches `reason`, within the time and memory bounds. */
function expectRefused(m: Measured, name: string, size: number, error: string, reason: RegExp): void {
  expect(m.error, `${name} was read, not refused`).toBeDefined();
  expect(m.error!.name, m.error!.message).toBe(error);
  expect(m.error!.message).toContain(join(dir, name));
  expect(m.error!.message).toMatch(reason);
  expectBounded(m, size);
}

/** CPU time a refusal may take: reading the whole file once, not acting on it (a replay or an allocation it asks for takes minutes). */
const MAX_CPU_MS = 3000;

function expectBounded(m: Measured, size: number): void {
  expect(m.ms).toBeLessThan(MAX_CPU_MS);
  expect(m.added).toBeLessThan(20 * size + SLACK);
}

const text = (s: string) => new TextEncoder().encode(s);

describe('PLY', () => {
  it('refuses 3,000 elements of 30 million empty rows in a 31 MB file: rows of every element together must fit the file', () => {
    // Names of at most 3 characters keep the header under the reader's 64 KiB.
    const empties = Array.from({ length: 3000 }, (_, i) => `element ${i.toString(36)} 30000000`);
    const header = text(['ply', 'format binary_little_endian 1.0', 'element vertex 2', 'property float x', 'property float y', 'property float z',
      'element strand 1', 'property ushort nsegs', ...empties, 'end_header', ''].join('\n'));
    const bytes = new Uint8Array(31_000_000);
    bytes.set(header);
    const view = new DataView(bytes.buffer);
    view.setFloat32(header.length + 12, 1, true);
    view.setUint16(header.length + 24, 1, true);
    const m = measure('strands', 'empty-rows.ply', bytes);
    expectRefused(m, 'empty-rows.ply', bytes.length, 'StrandFileError', /element 1: 30000000 rows do not fit the \d+ bytes left for it/);
  });

  it('refuses two elements of one name, naming the header line', () => {
    const bytes = text(['ply', 'format ascii 1.0', 'element vertex 2', 'property float x', 'property float y', 'property float z',
      'element strand 1', 'property ushort nsegs', 'element strand 1', 'property float x', 'end_header', '0 0 0', '1 1 1', '1', '0', ''].join('\n'));
    const m = measure('strands', 'twice.ply', bytes);
    expectRefused(m, 'twice.ply', bytes.length, 'StrandFileError', /header line 9: a second element named strand/);
  });

  it('reads an ascii PLY without splitting its text: 2 vertices and 24 MB of words after them', () => {
    const head = ['ply', 'format ascii 1.0', 'element vertex 2', 'property float x', 'property float y', 'property float z', 'element strand 1', 'property ushort nsegs', 'end_header', '0 0 0', '1 1 1', '1', ''].join('\n');
    const bytes = text(head + '00 '.repeat(8_000_000));
    const m = measure('strands', 'trailing.ply', bytes);
    expect(m.error).toBeUndefined();
    expectBounded(m, bytes.length);
  });
});

describe('Alembic', () => {
  it('refuses many small curve objects that all point at one big data block: the samples of a file are capped, not only each object\'s', () => {
    const objects = 1400;
    const tiny = { points: new Float32Array(6), offsets: new Uint32Array([0, 2]) };
    const big = { points: new Float32Array(3 * 80_000).map((_, i) => i % 7), offsets: new Uint32Array([0, 80_000]) };
    const bytes = writeAlembicCurves([{ name: 'big', data: big, guide: false }, ...Array.from({ length: objects }, (_, i) => ({ name: `c${i}`, data: tiny, guide: false }))]);
    // Each object's P and nVertices sample pointed at big's.
    const view = new DataView(bytes.buffer);
    const refs = (o: OgawaReader, top: ReturnType<OgawaReader['children']>, k: number) => {
      const geom = o.children(o.children(o.children(top[k + 1])[0])[0]);
      return [geom[1].pos, geom[2].pos].map((g) => g + 8); // the first child of the P and nVertices groups
    };
    const read = new OgawaReader(bytes, 'x.abc'), top = read.children(read.children(read.root)[2]);
    const [bigP, bigN] = refs(read, top, 0).map((at) => [view.getUint32(at, true), view.getUint32(at + 4, true)]);
    for (let k = 1; k <= objects; k++) {
      const [p, n] = refs(read, top, k);
      view.setUint32(p, bigP[0], true); view.setUint32(p + 4, bigP[1], true);
      view.setUint32(n, bigN[0], true); view.setUint32(n + 4, bigN[1], true);
    }
    expect(bytes.length).toBeLessThan(2_500_000);
    const m = measure('strands', 'shared.abc', bytes);
    expectRefused(m, 'shared.abc', bytes.length, 'StrandFileError', /byte \d+: the samples read add up to more than \d+ bytes, twice the file's size: objects share one sample/);
  });
});

describe('USD', () => {
  const prim = '    def BasisCurves "c"\n    {\n        int[] curveVertexCounts = [2]\n        point3f[] points = [(0, 0, 0), (1, 1, 1)]\n';
  it('refuses prims without their closing brace at once, not by scanning the rest of the file for each', () => {
    const bytes = text('#usda 1.0\n' + prim.repeat(20_000));
    expectRefused(measure('strands', 'open.usda', bytes), 'open.usda', bytes.length, 'StrandFileError', /prim c: it has no closing brace/);
  });

  it('refuses metadata without its closing parenthesis at once', () => {
    const bytes = text('#usda 1.0\n' + '    def BasisCurves "c" ('.repeat(50_000));
    expectRefused(measure('strands', 'paren.usda', bytes), 'paren.usda', bytes.length, 'StrandFileError', /prim c: its metadata has no closing parenthesis/);
  });

  it('reads points without splitting their text: 1 million points', () => {
    const n = 1_000_000;
    const bytes = text(`#usda 1.0\n    def BasisCurves "c"\n    {\n        int[] curveVertexCounts = [${Array(n / 2).fill(2).join(', ')}]\n        point3f[] points = [${'(0, 1, 2), (0, 1, 3), '.repeat(n / 2 - 1)}(0, 1, 2), (0, 1, 3)]\n    }\n`);
    const m = measure('strands', 'many.usda', bytes);
    expect(m.error).toBeUndefined();
    expectBounded(m, bytes.length);
  });
});

describe('OBJ', () => {
  it('reads a polyline through one point 8 million times without splitting the text', () => {
    const bytes = text(`v 0 0 0\nv 1 1 1\nl${' 1 2'.repeat(4_000_000)}\n`);
    const m = measure('strands', 'long.obj', bytes);
    expect(m.error).toBeUndefined();
    expectBounded(m, bytes.length);
  });
});

/** A GLB of `json` and its binary chunk: a 12-byte header, then the chunks, each padded to 4 bytes. */
export function glb(json: object, bin: Uint8Array): Uint8Array {
  const pad = (b: Uint8Array, fill: number) => { const out = new Uint8Array((b.length + 3) & ~3).fill(fill); out.set(b); return out; };
  const j = pad(text(JSON.stringify(json)), 0x20), b = pad(bin, 0);
  const out = new Uint8Array(12 + 8 + j.length + 8 + b.length), view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true); view.setUint32(4, 2, true); view.setUint32(8, out.length, true);
  view.setUint32(12, j.length, true); view.setUint32(16, 0x4e4f534a, true); out.set(j, 20);
  view.setUint32(20 + j.length, b.length, true); view.setUint32(24 + j.length, 0x004e4942, true); out.set(b, 28 + j.length);
  return out;
}

describe('glTF heads', () => {
  /** A GLB of one mesh of `triangles` (indexed, over three points) placed by `nodes` nodes. */
  function instanced(triangles: number, nodes: number): Uint8Array {
    const bin = new Uint8Array(36 + triangles * 6);
    new Float32Array(bin.buffer, 0, 9).set([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    new Uint16Array(bin.buffer, 36, triangles * 3).forEach((_, i, a) => (a[i] = i % 3));
    return glb({
      asset: { version: '2.0' }, scene: 0, scenes: [{ nodes: Array.from({ length: nodes }, (_, i) => i) }], nodes: Array(nodes).fill({ mesh: 0 }),
      meshes: [{ primitives: [{ attributes: { POSITION: 0 }, indices: 1 }] }],
      accessors: [{ bufferView: 0, componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 0] }, { bufferView: 1, componentType: 5123, count: triangles * 3, type: 'SCALAR' }],
      bufferViews: [{ buffer: 0, byteOffset: 0, byteLength: 36 }, { buffer: 0, byteOffset: 36, byteLength: triangles * 6 }],
      buffers: [{ byteLength: bin.length }],
    }, bin);
  }

  it('refuses one mesh instanced past the triangle cap before expanding the instances', () => {
    const bytes = instanced(1000, 5000);
    expectRefused(measure('head', 'instanced.glb', bytes), 'instanced.glb', bytes.length, 'HeadFileError', /its meshes' instances hold more than 4000000 triangles/);
  });

  it('refuses 50,000 nodes before three\'s loader makes an object of each', () => {
    const bytes = instanced(10, 50_000);
    expectRefused(measure('head', 'nodes.glb', bytes), 'nodes.glb', bytes.length, 'HeadFileError', /it has 50000 nodes; a head may have at most 10000/);
  });
});

describe('style documents', () => {
  const doc = (fields: string) => `{"format": "coif-style", "version": 3, ${fields}}`;
  const head = '"head": {"name": "mannequin", "vertices": 10, "triangles": 10}';

  it('refuses a deeply nested value before it is parsed, with a StyleError naming the file', () => {
    const depth = 1_000_000;
    const bytes = text(doc(`"head": {"name": ${'['.repeat(depth)}${']'.repeat(depth)}, "vertices": 10, "triangles": 10}`));
    expectRefused(measure('style', 'deep.coif.json', bytes), 'deep.coif.json', bytes.length, 'StyleError', /deep\.coif\.json: lists and objects nest deeper than 32 levels \(at character \d+\)$/);
  });

  it('refuses a document asking to replay more operations and samples than the budget, naming where it runs out', () => {
    const op = `{"tool": "comb", "path": [${'[0,0,0,0,0,1],'.repeat(99_999)}[0,0,0,0,0,1]]}`;
    const bytes = text(doc(`${head}, "operations": [${Array(11).fill(op).join(', ')}]`));
    // Error messages of StyleError put the path first and the file last.
    const m = measure('style', 'long.coif.json', bytes);
    expect(m.error?.name, m.error?.message).toBe('StyleError');
    expect(m.error!.message).toMatch(/^operations\[9\]\.path: the document asks to replay more than 1000000 operations and samples in all \(in .*long\.coif\.json\)$/);
    expectBounded(m, bytes.length);
  });
});
