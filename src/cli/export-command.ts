/**
 * `coif export`: replays a style document and writes its hair in an
 * interchange format, with the head beside it in the same frame and units.
 */
import { parseArgs } from 'node:util';
import { extname } from 'node:path';
import { prepareHead } from '../core/hair-model.ts';
import { resolveParams } from '../core/params.ts';
import { StyleSession } from '../style/style-session.ts';
import { headReference } from '../style/style-document.ts';
import { METERS_PER_UNIT, type Units, type UpAxis } from '../io/strand-export.ts';
import { EXPORT_FORMATS, exportGroom, type ExportFormat } from '../io/groom-export.ts';
import { UsageError } from './usage-error.ts';
import { loadHead, loadImportedHair, loadStyle } from './load-head.ts';
import { checkOutputs, isStdout, isStream, styleInputs, writeOutput } from './output-files.ts';
import { densityForHairs, parseHairs, refuseHairsOnImported } from './param-options.ts';
import { styleHairAreaCm2 } from './style-hair-area.ts';

export const EXPORT_USAGE = `usage: coif export STYLE.coif.json -o FILE [--format F] [--up y|z] [--units cm|m|mm] [--guides|--all] [--head FILE] [--head-out obj|glb|none] [--hairs N]
  -o FILE        the file to write; its extension gives the format unless --format does
  --format F     usd (.usda: BasisCurves), abc (Alembic with Unreal's groom attributes), hair (cyHair),
                 data (USC-HairSalon), obj (polylines), ply (hairutil strands)
  --up y|z       the up axis (default y, as Coif, Maya and Unreal's importer of Y-up files; z for Blender and Houdini's z-up scenes)
  --units U      cm (default; Unreal's groom units), m or mm
  --guides       the guides (one key hair per wisp) only; --all: strands and guides
                 (USD and Alembic hold both; other formats get FILE.guides.EXT beside)
  --head FILE    replay on this head instead of the one the style names
  --head-out F   the head beside the hair as FILE.head.obj (default; the same frame and units),
                 FILE.head.glb (glTF: y up and metres, as glTF is, its importers turn it as they turn the hair) or none
  --hairs N      regrow with about N strands (the groom kept), for a lighter file`;

export async function exportCommand(argv: string[], print: (line: string) => void, warn: (line: string) => void): Promise<void> {
  let values, positionals;
  try {
    ({ values, positionals } = parseArgs({
      args: argv,
      options: {
        output: { type: 'string', short: 'o' }, format: { type: 'string' }, up: { type: 'string', default: 'y' }, units: { type: 'string', default: 'cm' },
        guides: { type: 'boolean' }, all: { type: 'boolean' }, head: { type: 'string' }, 'head-out': { type: 'string', default: 'obj' }, hairs: { type: 'string' }, help: { type: 'boolean', short: 'h' },
      },
      strict: true, allowPositionals: true,
    }));
  } catch (e) {
    throw new UsageError(`${(e as Error).message}`);
  }
  if (values.help) { print(EXPORT_USAGE); return; }
  if (positionals.length !== 1) throw new UsageError(`give one style document (got ${positionals.length})`);
  const out = values.output ?? (() => { throw new UsageError(`-o FILE is needed`); })();
  const ext = extname(out).toLowerCase();
  const format = (values.format ?? Object.entries(EXPORT_FORMATS).find(([, e]) => e === ext)?.[0]) as ExportFormat | undefined;
  if (!format || !(format in EXPORT_FORMATS)) throw new UsageError(values.format ? `--format must be one of ${Object.keys(EXPORT_FORMATS).join(', ')} (got "${values.format}")` : `-o ${out}: the extension names no format (${Object.values(EXPORT_FORMATS).join(', ')}); give --format`);
  if (values.up !== 'y' && values.up !== 'z') throw new UsageError(`--up must be y or z (got "${values.up}")`);
  if (!(values.units in METERS_PER_UNIT)) throw new UsageError(`--units must be cm, m or mm (got "${values.units}")`);
  if (values.guides && values.all) throw new UsageError('--guides and --all: give one');
  const headOut = values['head-out'];
  if (!['obj', 'glb', 'none'].includes(headOut)) throw new UsageError(`--head-out must be obj, glb or none (got "${headOut}")`);
  const hairs = parseHairs(values.hairs);

  const styleFile = positionals[0];
  const { doc, headFile } = await loadStyle(styleFile);
  if (hairs !== undefined) refuseHairsOnImported(doc.hair);
  const inputs = [...styleInputs(styleFile, doc), ...(values.head ? [{ file: values.head, what: 'the head' }] : [])];
  const base = out.slice(0, out.length - ext.length);
  // A pipe or a device (/dev/stdout, /dev/null) takes the hair under its own name, and nothing beside it.
  const stream = await isStream(out);
  if (stream && headOut !== 'none') throw new UsageError(`-o ${out} is a pipe or a device: it takes the hair alone; give --head-out none`);
  await checkOutputs([{ file: stream ? out : base + EXPORT_FORMATS[format] }], inputs);
  const head = await loadHead(values.head ?? headFile);
  const prepared = prepareHead(head, doc.params.collisionResolution);
  const params = hairs === undefined ? doc.params : resolveParams({ density: densityForHairs(hairs, styleHairAreaCm2(prepared, doc)) }, doc.params);
  const session = StyleSession.replay(prepared, { ...doc, params, head: values.head ? headReference(head) : doc.head }, { limit: 1, strandBudget: 0 }, await loadImportedHair(doc.hair, styleFile));
  const files = exportGroom(session.model, head, base, {
    format, units: values.units as Units, up: values.up as UpAxis, curves: values.guides ? 'guides' : values.all ? 'all' : 'strands', head: headOut as 'obj' | 'glb' | 'none',
  });
  if (stream) {
    if (files.length > 1) throw new UsageError(`-o ${out} is a pipe or a device: it takes one file, and ${format} puts the guides in another; give --guides, or --format usd or abc`);
    files[0].name = out;
  }
  // The files beside -o are known only now: checked again, all of them before any is written.
  await checkOutputs(files.map((f) => ({ file: f.name, ...(f.name === `${base}.head.${headOut}` ? { remedy: 'give -o another file or --head-out none' } : {}) })), inputs);
  for (const f of files) await writeOutput(f.name, f.bytes);
  (await isStdout(out) ? warn : print)(`exported ${files.map((f) => `${f.what} to ${f.name} (${f.bytes.length.toLocaleString('en')} bytes)`).join(', ')} (${values.units}, ${values.up} up)`);
}
