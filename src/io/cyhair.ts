/**
 * cyHair `.hair` (Cem Yuksel's format), little-endian: a 128-byte header
 * ("HAIR", hair count, point count, a bitfield of the arrays present: 1
 * segments, 2 points, 4 thickness, 8 transparency, 16 colours; the defaults for
 * absent ones; 88 bytes of text), then the arrays in that order: u16 segments
 * per hair (points = segments + 1), f32 xyz points, f32 thickness and
 * transparency per point, f32 rgb per point. Units are the file's own.
 */
import { ByteReader, ByteWriter } from './byte-reader.ts';
import { checkStrandData, MAX_POINTS, type StrandData } from './strand-data.ts';

const HEADER = 128;
const SEGMENTS = 1, POINTS = 2, THICKNESS = 4, TRANSPARENCY = 8, COLORS = 16;

export function readCyHair(bytes: Uint8Array, file: string): StrandData {
  const r = new ByteReader(bytes, file);
  r.need(HEADER, 'the 128-byte header');
  if (String.fromCharCode(...bytes.subarray(0, 4)) !== 'HAIR') r.fail('not a cyHair file (it does not start with "HAIR")', 0);
  r.offset = 4;
  const hairs = r.u32('the hair count'), points = r.u32('the point count'), arrays = r.u32('the arrays bitfield');
  const defaultSegments = r.u32('the default segment count'), defaultThickness = r.f32('the default thickness');
  r.f32('the default transparency');
  const defaultColor = [r.f32('the default colour'), r.f32('the default colour'), r.f32('the default colour')];
  r.offset = HEADER;
  // The defaults fill whole arrays where the file has none: a NaN there would reach every point.
  if (!(arrays & THICKNESS) && !(defaultThickness >= 0 && Number.isFinite(defaultThickness))) r.fail(`the default thickness is ${defaultThickness}`, 20);
  if (!(arrays & COLORS)) defaultColor.forEach((c, i) => { if (!Number.isFinite(c)) r.fail(`the default colour's ${'rgb'[i]} is ${c}`, 28 + i * 4); });
  if (!(arrays & POINTS)) r.fail('the file has no points array (bit 2 of the arrays bitfield is clear)', 12);
  if (points > MAX_POINTS) r.fail(`${points} points is more than this reader takes (${MAX_POINTS})`, 8);
  // Each hair has at least one point: a count beyond the points is a lie, found before any allocation.
  if (hairs > points) r.fail(`${hairs} hairs but only ${points} points`, 4);
  // The arrays must fit the file before anything is allocated for them.
  const perPoint = 12 + (arrays & THICKNESS ? 4 : 0) + (arrays & TRANSPARENCY ? 4 : 0) + (arrays & COLORS ? 12 : 0);
  r.need((arrays & SEGMENTS ? hairs * 2 : 0) + points * perPoint, `the arrays of ${hairs} hairs and ${points} points`);
  if (!(arrays & SEGMENTS) && hairs * (defaultSegments + 1) !== points) r.fail(`${hairs} hairs of ${defaultSegments + 1} points are not the ${points} points the header says`, 16);
  const offsets = new Uint32Array(hairs + 1);
  if (arrays & SEGMENTS) {
    r.need(hairs * 2, `${hairs} segment counts`);
    for (let i = 0; i < hairs; i++) offsets[i + 1] = offsets[i] + r.u16('a segment count') + 1;
  } else {
    for (let i = 0; i < hairs; i++) offsets[i + 1] = offsets[i] + defaultSegments + 1;
  }
  if (offsets[hairs] !== points) r.fail(`the segment counts add up to ${offsets[hairs]} points, the header says ${points}`, 8);
  const data: StrandData = { points: r.f32s(points * 3, 'the points'), offsets };
  if (arrays & THICKNESS) data.widths = r.f32s(points, 'the thickness array');
  else if (defaultThickness !== 1) data.widths = new Float32Array(points).fill(defaultThickness);
  if (arrays & TRANSPARENCY) r.f32s(points, 'the transparency array');
  if (arrays & COLORS) data.colors = r.f32s(points * 3, 'the colour array');
  else if (defaultColor.some((c) => c !== 0)) data.colors = new Float32Array(points * 3).map((_, i) => defaultColor[i % 3]);
  return data;
}

export function writeCyHair(d: StrandData, info = 'Coif'): Uint8Array {
  checkStrandData(d);
  const hairs = d.offsets.length - 1, points = d.points.length / 3;
  for (let i = 0; i < hairs; i++) {
    const segments = d.offsets[i + 1] - d.offsets[i] - 1;
    if (segments < 0 || segments > 0xffff) throw new Error(`cyHair: strand ${i} has ${segments + 1} points; the format holds 1 to 65,536`);
  }
  const arrays = SEGMENTS | POINTS | (d.widths ? THICKNESS : 0) | (d.colors ? COLORS : 0);
  const w = new ByteWriter(HEADER + hairs * 2 + points * 12 + (d.widths ? points * 4 : 0) + (d.colors ? points * 12 : 0));
  w.ascii('HAIR');
  w.u32(hairs); w.u32(points); w.u32(arrays); w.u32(0);
  w.f32(1); w.f32(0); w.f32(0); w.f32(0); w.f32(0);
  w.ascii(info, 88);
  for (let i = 0; i < hairs; i++) w.u16(d.offsets[i + 1] - d.offsets[i] - 1);
  w.f32s(d.points);
  if (d.widths) w.f32s(d.widths);
  if (d.colors) w.f32s(d.colors);
  return w.bytes;
}
