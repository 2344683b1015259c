/**
 * `coif import`: strands from another tool (cyHair, USC-HairSalon .data,
 * Alembic, PLY strands, USD, OBJ) as the start of a style document that every
 * tool, `coif apply`, `coif export` and the app work on.
 */
import { parseArgs } from 'node:util';
import { dirname, relative, resolve } from 'node:path';
import { prepareHead } from '../core/hair-model.ts';
import { DEFAULT_PARAMS } from '../core/params.ts';
import { StyleSession } from '../style/style-session.ts';
import { headReference, writeStyleDocument, type ImportedHairReference } from '../style/style-document.ts';
import { HAIR_FILE_EXTENSIONS } from '../io/hair-import.ts';
import { axesFrom } from '../core/axes.ts';
import { UsageError } from './usage-error.ts';
import { loadHead, loadImportedHair } from './load-head.ts';
import { checkOutputs, isStdout, writeOutput } from './output-files.ts';
import { paramsFromOptions } from './param-options.ts';

export const IMPORT_USAGE = `usage: coif import HAIR -o STYLE.coif.json [--head FILE] [--made-on FILE] [--units auto|cm|m|mm] [--up AXIS] [--front AXIS] [--wisp-size N]
  HAIR           a strand file: ${HAIR_FILE_EXTENSIONS.join(', ')}
  -o FILE        the style document to write (it names HAIR and the heads by their paths from it)
  --head FILE    the head to style on (default: the mannequin); the roots go onto its scalp
  --made-on FILE the head the strands were made on (.ply, .obj, .glb): they are fitted with it
  --units U      the strands' units when --made-on is not given (default auto: guessed from their size)
  --up AXIS      the strands' (and --made-on's) up: +x, -x, +y, -y, +z or -z (default +y)
  --front AXIS   the way their face looks (default +z; -y for z up, Blender's; CT2Hair's scans: --up=+x --front=-y; a value with a sign goes after =)
  --wisp-size N  strands a wisp (default ${DEFAULT_PARAMS.wispSize}); each wisp's longest strand is its key hair`;

export async function importCommand(argv: string[], print: (line: string) => void, warn: (line: string) => void): Promise<void> {
  let values, positionals;
  try {
    ({ values, positionals } = parseArgs({
      args: argv,
      options: {
        output: { type: 'string', short: 'o' }, head: { type: 'string' }, 'made-on': { type: 'string' }, units: { type: 'string', default: 'auto' },
        up: { type: 'string', default: '+y' }, front: { type: 'string' }, 'wisp-size': { type: 'string' }, help: { type: 'boolean', short: 'h' },
      },
      strict: true, allowPositionals: true,
    }));
  } catch (e) {
    throw new UsageError(`${(e as Error).message}`);
  }
  if (values.help) { print(IMPORT_USAGE); return; }
  if (positionals.length !== 1) throw new UsageError(`give one strand file (got ${positionals.length})`);
  const out = values.output ?? (() => { throw new UsageError(`-o STYLE.coif.json is needed`); })();
  if (!['auto', 'cm', 'm', 'mm'].includes(values.units)) throw new UsageError(`--units must be auto, cm, m or mm (got "${values.units}")`);
  let axes;
  try {
    axes = axesFrom(values.up, values.front);
  } catch (e) {
    throw new UsageError(`--up/--front: ${(e as Error).message}`);
  }
  const params = paramsFromOptions({ wispSize: values['wisp-size'] }, DEFAULT_PARAMS);
  const hairFile = positionals[0];
  await checkOutputs([{ file: out }], [
    { file: hairFile, what: 'the strand file' },
    ...(values.head ? [{ file: values.head, what: 'the head' }] : []),
    ...(values['made-on'] ? [{ file: values['made-on'], what: 'the head the strands were made on' }] : []),
  ]);

  const docDir = dirname(resolve(out));
  const rel = (f: string) => relative(docDir, resolve(f));
  const head = await loadHead(values.head);
  const ref: ImportedHairReference = { file: rel(hairFile), units: values.units as ImportedHairReference['units'], ...axes, strands: 0, points: 0, ...(values['made-on'] ? { madeOn: rel(values['made-on']) } : {}) };
  // Read as the document will read it: relative to the document.
  const imported = (await loadImportedHair(ref, resolve(out)))!;
  ref.strands = imported.strands.offsets.length - 1;
  ref.points = imported.strands.points.length / 3;
  const session = StyleSession.importHair(prepareHead(head, params.collisionResolution), params, headReference(head, values.head ? rel(values.head) : undefined), imported);
  await writeOutput(out, writeStyleDocument(session.document()));
  const m = session.model;
  (await isStdout(out) ? warn : print)(`imported ${ref.strands} strands (${ref.points} points) from ${hairFile} as ${m.strands.strandCount} strands in ${m.keys.strandCount} wisps on ${head.name}; wrote ${out}`);
}
