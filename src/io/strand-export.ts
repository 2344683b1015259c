/**
 * A groom as interchange files want it: the strands (and the guides, the key
 * hairs) of a HairModel, taken from the head frame (cm, y up, +z the face) to
 * the units and up axis asked for, with widths (root to tip), root UVs, region
 * and wisp per strand, and where a colour is given each point's colour and each
 * strand's pigment. The head mesh goes the same way, so the two line up.
 *
 * Root UV: u goes once round the head (0 at the back, 0.5 at the face, from
 * the angle about the vertical), v from the lowest root (0) to the highest (1).
 */
import type { HairModel } from '../core/hair-model.ts';
import type { HeadMesh } from '../core/head-mesh.ts';
import type { Strands } from '../core/strands.ts';
import type { StrandData } from './strand-data.ts';
import { pointColours, strandPigments, type HairColour } from '../core/hair-colour.ts';

export type Units = 'cm' | 'm' | 'mm';
export type UpAxis = 'y' | 'z';

export interface ExportFrame {
  units: Units;
  up: UpAxis;
}

export const METERS_PER_UNIT: Record<Units, number> = { cm: 0.01, m: 1, mm: 0.001 };

/** A strand's width at the root, cm (80 µm: a typical scalp hair). */
export const ROOT_WIDTH_CM = 0.008;
/** Its width at the tip, as a share of the root's (the renderer's tip width). */
export const TIP_WIDTH = 0.35;

/** Head-frame cm to the frame asked for, in place: scaled, and for z up turned +90° about x (y becomes z, z becomes -y). */
export function toFrame(points: Float32Array, frame: ExportFrame): Float32Array {
  const s = 0.01 / METERS_PER_UNIT[frame.units];
  for (let i = 0; i < points.length; i += 3) {
    const x = points[i] * s, y = points[i + 1] * s, z = points[i + 2] * s;
    points[i] = x;
    if (frame.up === 'z') { points[i + 1] = -z; points[i + 2] = y; } else { points[i + 1] = y; points[i + 2] = z; }
  }
  return points;
}

/** Widths along each strand, from ROOT_WIDTH_CM to TIP_WIDTH of it, in the frame's units. */
function widthsOf(strands: Strands, frame: ExportFrame): Float32Array {
  const o = strands.offsets(), out = new Float32Array(strands.pointCount);
  const root = ROOT_WIDTH_CM * 0.01 / METERS_PER_UNIT[frame.units];
  for (let s = 0; s + 1 < o.length; s++) {
    const n = o[s + 1] - o[s];
    for (let k = 0; k < n; k++) out[o[s] + k] = root * (1 - (1 - TIP_WIDTH) * (n > 1 ? k / (n - 1) : 0));
  }
  return out;
}

function rootUVs(strands: Strands): Float32Array {
  const p = strands.positions(), o = strands.offsets(), n = o.length - 1;
  let lo = Infinity, hi = -Infinity;
  for (let s = 0; s < n; s++) { const y = p[o[s] * 3 + 1]; lo = Math.min(lo, y); hi = Math.max(hi, y); }
  const uv = new Float32Array(n * 2);
  for (let s = 0; s < n; s++) {
    const i = o[s] * 3;
    uv[s * 2] = 0.5 + Math.atan2(p[i], p[i + 2]) / (2 * Math.PI);
    uv[s * 2 + 1] = hi > lo ? (p[i + 1] - lo) / (hi - lo) : 0;
  }
  return uv;
}

/** Each point's colour and each strand's pigment (root then tip melanin and redness) of `colour` on `strands` (head frame: the paint's frame). */
function colourOf(strands: Strands, colour: HairColour): Pick<StrandData, 'colors' | 'pigment'> {
  const p = strandPigments(colour, strands.positions(), strands.offsets()), n = p.melanin.length;
  const pigment = new Float32Array(n * 4);
  for (let i = 0; i < n; i++) pigment.set([p.melanin[i], p.redness[i], p.tipMelanin[i], p.tipRedness[i]], i * 4);
  return { colors: pointColours(p, strands.offsets()), pigment };
}

/** The model's strands with their attributes, in `frame`; with `colour`, their colours too. */
export function exportStrands(model: HairModel, frame: ExportFrame, colour?: HairColour): StrandData {
  const s = model.strands;
  return {
    points: toFrame(s.positions().slice(), frame), offsets: s.offsets().slice(), widths: widthsOf(s, frame),
    rootUV: rootUVs(s), regions: Int32Array.from(model.region), wisps: Int32Array.from(model.wisp), ...(colour ? colourOf(s, colour) : {}),
  };
}

/** The guides: one key hair per wisp (wisp w's is guide w), in `frame`; with `colour`, each coloured as a strand rooted where it is. */
export function exportGuides(model: HairModel, frame: ExportFrame, colour?: HairColour): StrandData {
  const k = model.keys, wisps = k.strandCount;
  // A wisp's region is its strands' (they all grow from one patch of scalp).
  const regions = new Int32Array(wisps);
  for (let w = 0; w < wisps; w++) regions[w] = model.wispOffsets[w] < model.wispOffsets[w + 1] ? model.region[model.wispOffsets[w]] : 0;
  return {
    points: toFrame(k.positions().slice(), frame), offsets: k.offsets().slice(), widths: widthsOf(k, frame),
    rootUV: rootUVs(k), regions, wisps: Int32Array.from({ length: wisps }, (_, w) => w), ...(colour ? colourOf(k, colour) : {}),
  };
}

/** The head mesh in `frame`: positions moved as the strands are, normals turned with them. */
export function exportHead(head: HeadMesh, frame: ExportFrame): HeadMesh {
  const normals = head.normals.slice();
  if (frame.up === 'z') for (let i = 0; i < normals.length; i += 3) { const y = normals[i + 1]; normals[i + 1] = -normals[i + 2]; normals[i + 2] = y; }
  return { ...head, positions: toFrame(head.positions.slice(), frame), normals };
}
