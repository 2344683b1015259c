/**
 * PLY strands in hairutil's layout: a `vertex` element (float x, y, z, and
 * optionally uchar red, green, blue) holding every strand's points in order,
 * and a `strand` element with one `ushort nsegs` each (points = nsegs + 1).
 * Reading takes ascii and both binary encodings and any property types; other
 * elements (edges, faces) are skipped. Units are the file's own.
 */
import { checkStrandData, MAX_POINTS, StrandFileError, type StrandData } from './strand-data.ts';
import { decodeText, Words } from './text-words.ts';

const SIZES: Record<string, number> = {
  char: 1, int8: 1, uchar: 1, uint8: 1, short: 2, int16: 2, ushort: 2, uint16: 2,
  int: 4, int32: 4, uint: 4, uint32: 4, float: 4, float32: 4, double: 8, float64: 8,
};
/** The header ends within this many bytes, or the file is no PLY we read. */
const MAX_HEADER = 64 * 1024;

interface Property { name: string; type: string; list?: string }
interface Element { name: string; count: number; properties: Property[] }

export function readPlyStrands(bytes: Uint8Array, file: string): StrandData {
  const fail = (where: string, reason: string): never => { throw new StrandFileError(file, where, reason); };
  const head = new TextDecoder('latin1').decode(bytes.subarray(0, Math.min(bytes.length, MAX_HEADER)));
  if (!head.startsWith('ply\n') && !head.startsWith('ply\r\n')) fail('byte 0', 'not a PLY file (it does not start with "ply")');
  const end = head.indexOf('end_header');
  if (end < 0) fail('header', `no end_header in the first ${MAX_HEADER} bytes`);
  const lines = head.slice(0, end).split(/\r?\n/);
  let format = '';
  const elements: Element[] = [];
  lines.forEach((line, i) => {
    const w = line.trim().split(/\s+/);
    const where = `header line ${i + 1}`;
    if (w[0] === 'format') format = w[1];
    else if (w[0] === 'element') {
      const count = Number(w[2]);
      if (!Number.isInteger(count) || count < 0 || count > MAX_POINTS) fail(where, `element ${w[1]} has a bad count "${w[2]}"`);
      // Tables are kept by name: a second of one name would take the first's place.
      if (elements.some((e) => e.name === w[1])) fail(where, `a second element named ${w[1]}`);
      elements.push({ name: w[1], count, properties: [] });
    } else if (w[0] === 'property') {
      const el = elements.at(-1) ?? fail(where, 'a property before any element');
      const p: Property = w[1] === 'list' ? { list: w[2], type: w[3], name: w[4] } : { type: w[1], name: w[2] };
      if (!(p.type in SIZES) || (p.list && !(p.list in SIZES))) fail(where, `unknown property type in "${line.trim()}"`);
      if (el.properties.some((q) => q.name === p.name)) fail(where, `a second property named ${p.name} in element ${el.name}`);
      el.properties.push(p);
    }
  });
  if (!['ascii', 'binary_little_endian', 'binary_big_endian'].includes(format)) fail('header', `unknown format "${format}"`);
  const vertex = elements.find((e) => e.name === 'vertex') ?? fail('header', 'no vertex element');
  const strand = elements.find((e) => e.name === 'strand') ?? fail('header', 'no strand element: this PLY is a mesh, not strands');
  for (const axis of ['x', 'y', 'z']) if (!vertex.properties.some((p) => p.name === axis && !p.list)) fail('header', `the vertex element has no ${axis}`);
  if (!strand.properties.some((p) => p.name === 'nsegs' && !p.list)) fail('header', 'the strand element has no nsegs');

  // The values of every element, in order; lists are read past.
  let at = end + 'end_header'.length;
  while (bytes[at] === 0x0d || bytes[at] === 0x0a) { at++; if (bytes[at - 1] === 0x0a) break; }
  const tables = new Map<string, Map<string, Float64Array>>();
  const values = format === 'ascii' ? asciiValues(bytes, at, file) : null;
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const little = format === 'binary_little_endian';
  const read = (type: string): number => {
    if (values) return values();
    const size = SIZES[type];
    if (at + size > bytes.length) fail(`byte ${at}`, 'the file ends inside the data');
    const v = readBinary(view, at, type, little);
    at += size;
    return v;
  };
  const wanted = new Set(['x', 'y', 'z', 'red', 'green', 'blue', 'nsegs']);
  // A row takes at least its scalars' bytes (a list at least its count), an ascii one a character a value, and
  // is counted as a byte at least: the rows of all elements together must fit the data, before any is read.
  let left = bytes.length - at;
  for (const el of elements) {
    const row = Math.max(1, values ? el.properties.length : el.properties.reduce((n, p) => n + SIZES[p.list ?? p.type], 0));
    if (el.count * row > left) fail(`element ${el.name}`, `${el.count} rows do not fit the ${left} bytes left for it`);
    left -= el.count * row;
  }
  for (const el of elements) {
    const columns = new Map(el.properties.filter((p) => !p.list && wanted.has(p.name)).map((p) => [p.name, new Float64Array(el.count)]));
    for (let i = 0; i < el.count; i++) {
      for (const p of el.properties) {
        if (p.list) {
          const n = read(p.list);
          if (!(n >= 0 && n <= 1e6)) fail(`element ${el.name} ${i}`, `a list of ${n} items`);
          for (let k = 0; k < n; k++) read(p.type);
        } else {
          const v = read(p.type), c = columns.get(p.name);
          if (c) c[i] = v;
        }
      }
    }
    tables.set(el.name, columns);
  }

  const v = tables.get('vertex')!, s = tables.get('strand')!.get('nsegs')!;
  const offsets = new Uint32Array(strand.count + 1);
  for (let i = 0; i < strand.count; i++) {
    const n = s[i];
    if (!Number.isInteger(n) || n < 0) fail(`strand ${i}`, `nsegs is ${n}`);
    // Checked before it is added: a lying nsegs must not wrap the offsets.
    if (n + 1 > vertex.count - offsets[i]) fail(`strand ${i}`, `the strands need more points than the ${vertex.count} vertices`);
    offsets[i + 1] = offsets[i] + n + 1;
  }
  if (offsets[strand.count] !== vertex.count) fail('strand', `the strands use ${offsets[strand.count]} of the ${vertex.count} vertices`);
  const points = new Float32Array(vertex.count * 3);
  const x = v.get('x')!, y = v.get('y')!, z = v.get('z')!;
  for (let i = 0; i < vertex.count; i++) {
    points[i * 3] = x[i]; points[i * 3 + 1] = y[i]; points[i * 3 + 2] = z[i];
    if (!Number.isFinite(points[i * 3] + points[i * 3 + 1] + points[i * 3 + 2])) fail(`vertex ${i}`, 'not a finite point');
  }
  const data: StrandData = { points, offsets };
  const r = v.get('red'), g = v.get('green'), b = v.get('blue');
  if (r && g && b) {
    const scale = vertex.properties.find((p) => p.name === 'red')!.type.startsWith('f') ? 1 : 1 / 255;
    data.colors = new Float32Array(vertex.count * 3);
    for (let i = 0; i < vertex.count; i++) data.colors.set([r[i] * scale, g[i] * scale, b[i] * scale], i * 3);
  }
  return data;
}

function readBinary(view: DataView, at: number, type: string, little: boolean): number {
  switch (type) {
    case 'char': case 'int8': return view.getInt8(at);
    case 'uchar': case 'uint8': return view.getUint8(at);
    case 'short': case 'int16': return view.getInt16(at, little);
    case 'ushort': case 'uint16': return view.getUint16(at, little);
    case 'int': case 'int32': return view.getInt32(at, little);
    case 'uint': case 'uint32': return view.getUint32(at, little);
    case 'float': case 'float32': return view.getFloat32(at, little);
    default: return view.getFloat64(at, little);
  }
}

/** The numbers of an ascii PLY's body, one at a time, read as they are asked for. */
function asciiValues(bytes: Uint8Array, at: number, file: string): () => number {
  const words = new Words(decodeText(bytes.subarray(at), file, 'latin1'));
  let k = 0;
  return () => {
    if (!words.next()) throw new StrandFileError(file, 'data', 'the file ends inside the data');
    k++;
    const v = words.number();
    if (Number.isNaN(v)) throw new StrandFileError(file, `data word ${k}`, `"${words.word()}" is not a number`);
    return v;
  };
}

/** Binary little-endian PLY strands, with colours (uchar) when the data has them. */
export function writePlyStrands(d: StrandData): Uint8Array {
  checkStrandData(d);
  const n = d.offsets.length - 1, points = d.points.length / 3;
  for (let i = 0; i < n; i++) {
    const segs = d.offsets[i + 1] - d.offsets[i] - 1;
    if (segs < 0 || segs > 0xffff) throw new Error(`PLY strands: strand ${i} has ${segs + 1} points; nsegs holds 0 to 65,535`);
  }
  const header = ['ply', 'format binary_little_endian 1.0', 'comment Coif strands', `element vertex ${points}`, 'property float x', 'property float y', 'property float z',
    ...(d.colors ? ['property uchar red', 'property uchar green', 'property uchar blue'] : []), `element strand ${n}`, 'property ushort nsegs', 'end_header', ''].join('\n');
  const head = new TextEncoder().encode(header);
  const stride = 12 + (d.colors ? 3 : 0);
  const out = new Uint8Array(head.length + points * stride + n * 2);
  out.set(head);
  const view = new DataView(out.buffer);
  let at = head.length;
  for (let i = 0; i < points; i++) {
    for (let k = 0; k < 3; k++) view.setFloat32(at + k * 4, d.points[i * 3 + k], true);
    if (d.colors) for (let k = 0; k < 3; k++) out[at + 12 + k] = Math.round(Math.min(1, Math.max(0, d.colors[i * 3 + k])) * 255);
    at += stride;
  }
  for (let i = 0; i < n; i++, at += 2) view.setUint16(at, d.offsets[i + 1] - d.offsets[i] - 1, true);
  return out;
}
