/**
 * A groom's export, as named files: the hair in one of the interchange
 * formats (with the guides, where asked, in the same file or beside it) and
 * the head beside it. The `coif export` command writes them to disk, the app
 * offers them as downloads.
 */
import type { HairModel } from '../core/hair-model.ts';
import type { HeadMesh } from '../core/head-mesh.ts';
import { exportGuides, exportHead, exportStrands, METERS_PER_UNIT, type ExportFrame } from './strand-export.ts';
import type { StrandData } from './strand-data.ts';
import { writeCyHair } from './cyhair.ts';
import { writeUscData } from './usc-data.ts';
import { writePlyStrands } from './ply-strands.ts';
import { writeObjCurves } from './obj-curves.ts';
import { writeUsdCurves } from './usd-curves.ts';
import { writeAlembicCurves } from './alembic-curves.ts';
import { writeHeadGlb, writeHeadObj } from './head-export.ts';
import type { HairColour } from '../core/hair-colour.ts';

/** Formats by name, and the file extension each is known by. */
export const EXPORT_FORMATS = { usd: '.usda', abc: '.abc', hair: '.hair', data: '.data', obj: '.obj', ply: '.ply' } as const;
export type ExportFormat = keyof typeof EXPORT_FORMATS;

export interface GroomExportOptions extends ExportFrame {
  format: ExportFormat;
  /** The strands, the guides (one key hair per wisp), or both. */
  curves: 'strands' | 'guides' | 'all';
  head: 'obj' | 'glb' | 'none';
}

export interface ExportedFile { name: string; bytes: Uint8Array; what: string }

/**
 * The files for `base` (a name without extension): BASE.EXT, BASE.guides.EXT where a format holds one set, BASE.head.obj|glb.
 * With `colour` (the style's), the hair carries it where the format has a place for it (not .data or .obj).
 */
export function exportGroom(model: HairModel, head: HeadMesh, base: string, o: GroomExportOptions, colour?: HairColour): ExportedFile[] {
  const frame: ExportFrame = { units: o.units, up: o.up };
  const sets: { name: string; data: StrandData; guide: boolean }[] = [];
  if (o.curves !== 'guides') sets.push({ name: 'Strands', data: exportStrands(model, frame, colour), guide: false });
  if (o.curves !== 'strands') sets.push({ name: 'Guides', data: exportGuides(model, frame, colour), guide: true });
  const ext = EXPORT_FORMATS[o.format];
  const what = sets.map((s) => `${s.data.offsets.length - 1} ${s.guide ? 'guides' : 'strands'}`).join(' and ');
  const files: ExportedFile[] = [];
  if (o.format === 'usd') files.push({ name: base + ext, what, bytes: writeUsdCurves(sets, { metersPerUnit: METERS_PER_UNIT[o.units], upAxis: o.up === 'z' ? 'Z' : 'Y' }) });
  else if (o.format === 'abc') files.push({ name: base + ext, what, bytes: writeAlembicCurves(sets, { units: o.units }) });
  else {
    const write = { hair: (d: StrandData) => writeCyHair(d), data: writeUscData, obj: (d: StrandData) => writeObjCurves(d), ply: writePlyStrands }[o.format];
    sets.forEach((s, i) => files.push({ name: i === 0 ? base + ext : `${base}.guides${ext}`, what: `${s.data.offsets.length - 1} ${s.guide ? 'guides' : 'strands'}`, bytes: write(s.data) }));
  }
  if (o.head === 'obj') files.push({ name: `${base}.head.obj`, what: 'the head', bytes: writeHeadObj(exportHead(head, frame)) });
  // glTF is y up and in metres by its own rules: its importers turn it into their frame as they turn the hair.
  if (o.head === 'glb') files.push({ name: `${base}.head.glb`, what: 'the head', bytes: writeHeadGlb(exportHead(head, { units: o.units, up: 'y' }), METERS_PER_UNIT[o.units]) });
  return files;
}
