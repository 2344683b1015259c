/**
 * Strand files in (cyHair, USC-HairSalon .data, Alembic, PLY strands, USD,
 * OBJ polylines) as strands in the head frame (cm, y up): read by their
 * extension, turned from the file's axes into Coif's, their units taken as
 * given or guessed from the hair's size, or, where the head they were made on
 * is known, moved as that head was moved to fit the head frame.
 */
import type { ImportedStrands } from '../core/strand-import.ts';
import { readAlembicCurves } from './alembic-curves.ts';
import { readCyHair } from './cyhair.ts';
import { readObjCurves } from './obj-curves.ts';
import { readPlyStrands } from './ply-strands.ts';
import { StrandFileError, type StrandData } from './strand-data.ts';
import type { Units } from './strand-export.ts';
import { readUscData } from './usc-data.ts';
import { readUsdCurves } from './usd-curves.ts';
import { toCoifAxes, type Axes } from '../core/axes.ts';

export const HAIR_FILE_EXTENSIONS = ['.hair', '.data', '.abc', '.ply', '.usda', '.obj'] as const;

export interface HairImportOptions {
  units: Units | 'auto';
  axes: Axes;
  /** The fit of the head the strands were made on (readHeadFile's toFrame, after the same axes): it takes the place of units. */
  madeOn?: (points: Float32Array) => void;
  /** The strand file, to name in errors. */
  file?: string;
}

/** The strands of a strand file (USD and Alembic: all their non-guide curves, or the guides where that is all they hold). */
export function readStrandFile(file: string, bytes: Uint8Array): StrandData {
  const data = readByExtension(file, bytes);
  // Whatever the reader, strands the model can take: offsets in order within the points, one strand at least of two points.
  const o = data.offsets, n = o.length - 1;
  if (o[0] !== 0 || o[n] * 3 !== data.points.length) throw new StrandFileError(file, '', 'its strand counts do not add up to its points');
  let usable = 0;
  for (let s = 0; s < n; s++) {
    if (o[s + 1] < o[s]) throw new StrandFileError(file, `strand ${s}`, 'its points run backwards');
    if (o[s + 1] - o[s] >= 2 && !allInOnePlace(data.points, o[s], o[s + 1])) usable++;
  }
  if (!usable) throw new StrandFileError(file, '', 'none of its strands has a length (two points or more, not all in one place)');
  return data;
}

function allInOnePlace(p: Float32Array, from: number, to: number): boolean {
  for (let i = from + 1; i < to; i++) if (p[i * 3] !== p[from * 3] || p[i * 3 + 1] !== p[from * 3 + 1] || p[i * 3 + 2] !== p[from * 3 + 2]) return false;
  return true;
}

function readByExtension(file: string, bytes: Uint8Array): StrandData {
  const ext = file.slice(file.lastIndexOf('.')).toLowerCase();
  switch (ext) {
    case '.hair': return readCyHair(bytes, file);
    case '.data': return readUscData(bytes, file);
    case '.ply': return readPlyStrands(bytes, file);
    case '.obj': return readObjCurves(bytes, file);
    case '.abc': return joinSets(readAlembicCurves(bytes, file), file);
    case '.usda': return joinSets(readUsdCurves(bytes, file), file);
    default: throw new StrandFileError(file, '', `not a strand file Coif reads (${HAIR_FILE_EXTENSIONS.join(', ')})`);
  }
}

function joinSets(sets: { data: StrandData; guide: boolean }[], file: string): StrandData {
  const strands = sets.filter((s) => !s.guide);
  const use = strands.length ? strands : sets;
  if (!use.length) throw new StrandFileError(file, '', 'it holds no curves');
  const total = use.reduce((n, s) => n + s.data.points.length, 0);
  const points = new Float32Array(total), offsets: number[] = [0];
  let at = 0;
  for (const s of use) {
    points.set(s.data.points, at);
    const base = at / 3;
    for (let i = 1; i < s.data.offsets.length; i++) offsets.push(base + s.data.offsets[i]);
    at += s.data.points.length;
  }
  return { points, offsets: Uint32Array.from(offsets), ...joined(use, 'colors'), ...joined(use, 'pigment') };
}

/** The sets' colours (or pigment) one after another, where every set has them. */
function joined(sets: { data: StrandData }[], key: 'colors' | 'pigment'): Partial<StrandData> {
  if (!sets.every((s) => s.data[key])) return {};
  const out = new Float32Array(sets.reduce((n, s) => n + s.data[key]!.length, 0));
  let at = 0;
  for (const s of sets) { out.set(s.data[key]!, at); at += s.data[key]!.length; }
  return { [key]: out };
}

/** cm, m or mm from the hair's extent: a head of hair spans tens of centimetres. */
export function guessUnits(points: Float32Array): Units {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < points.length; i++) { lo[i % 3] = Math.min(lo[i % 3], points[i]); hi[i % 3] = Math.max(hi[i % 3], points[i]); }
  const span = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  return span > 150 ? 'mm' : span < 1.5 ? 'm' : 'cm';
}

/** The strands in the head frame (a copy); a StrandFileError where a point leaves float32's range on the way (metres far out, a tiny head). */
export function strandsInHeadFrame(data: StrandData, o: HairImportOptions): ImportedStrands {
  const p = data.points.slice();
  toCoifAxes(p, o.axes);
  let how = 'fitted with the head it was made on';
  if (o.madeOn) o.madeOn(p);
  else {
    const units = o.units === 'auto' ? guessUnits(p) : o.units;
    const s = units === 'mm' ? 0.1 : units === 'm' ? 100 : 1;
    if (s !== 1) for (let i = 0; i < p.length; i++) p[i] *= s;
    how = `in ${units}`;
  }
  for (let i = 0; i < p.length; i++) {
    if (!Number.isFinite(p[i])) throw new StrandFileError(o.file ?? 'the strands', `point ${Math.floor(i / 3)}`, `${how}, it lies beyond what a float32 holds in cm`);
  }
  return { points: p, offsets: data.offsets.slice() };
}
