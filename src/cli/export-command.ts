/**
 * `coif export`: replays a style document and writes its hair in an
 * interchange format, with the head beside it in the same frame and units;
 * or, with --scene, the whole scene a render draws as one USD stage.
 */
import { parseArgs } from 'node:util';
import { extname } from 'node:path';
import { prepareHead } from '../core/hair-model.ts';
import { resolveParams } from '../core/params.ts';
import { StyleSession } from '../style/style-session.ts';
import { headReference, type StyleDocument } from '../style/style-document.ts';
import { METERS_PER_UNIT, type Units, type UpAxis } from '../io/strand-export.ts';
import { EXPORT_FORMATS, exportGroom, type ExportFormat } from '../io/groom-export.ts';
import { UsageError } from './usage-error.ts';
import { loadHead, loadImportedHair, loadStyle } from './load-head.ts';
import { checkOutputs, isStdout, isStream, styleInputs, writeOutput } from './output-files.ts';
import { densityForHairs, parseHairs, refuseHairsOnImported } from './param-options.ts';
import { styleHairAreaCm2 } from './style-hair-area.ts';
import { LOOK_OPTIONS, lightPreset, lookSettings } from './render-options.ts';
import { FINAL, resolveRenderSettings } from '../render/render-settings.ts';
import { exportScene } from '../io/scene-export.ts';
import { withStyleColour } from '../render/colour-settings.ts';
import { cameraAxes } from '../io/usd-scene.ts';

export const EXPORT_USAGE = `usage: coif export STYLE.coif.json -o FILE [--format F] [--up y|z] [--units cm|m|mm] [--guides|--all] [--head FILE] [--head-out obj|glb|none] [--hairs N]
       coif export STYLE.coif.json --scene FILE.usda [--lights PRESET] [--hair-color HEX] [--tip-color HEX] [--camera X,Y,Z] [--target X,Y,Z] [--fov DEG]
                   [--size WxH] [--up y|z] [--units cm|m|mm] [--guides|--all] [--head FILE] [--hairs N]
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
  --hairs N      regrow with about N strands (the groom kept), for a lighter file
  --scene FILE   instead of -o: one USD stage of what coif render draws: the hair (its colour and melanin, tipMelanin, roughness,
                 radialRoughness, cuticleTilt and ior as primvars), the head, the camera and a DistantLight per light;
                 --lights, --hair-color, --tip-color, --camera, --target, --fov and the fibre's
                 options (--melanin, --roughness, ...) as coif render takes them; --size the image, WxH (default 512x512)`;

export async function exportCommand(argv: string[], print: (line: string) => void, warn: (line: string) => void): Promise<void> {
  let values, positionals;
  try {
    ({ values, positionals } = parseArgs({
      args: argv,
      options: {
        output: { type: 'string', short: 'o' }, format: { type: 'string' }, up: { type: 'string', default: 'y' }, units: { type: 'string', default: 'cm' },
        guides: { type: 'boolean' }, all: { type: 'boolean' }, head: { type: 'string' }, 'head-out': { type: 'string' }, hairs: { type: 'string' }, help: { type: 'boolean', short: 'h' },
        scene: { type: 'string' }, size: { type: 'string' }, ...LOOK_OPTIONS,
      },
      strict: true, allowPositionals: true,
    }));
  } catch (e) {
    throw new UsageError(`${(e as Error).message}`);
  }
  if (values.help) { print(EXPORT_USAGE); return; }
  if (positionals.length !== 1) throw new UsageError(`give one style document (got ${positionals.length})`);
  if (values.up !== 'y' && values.up !== 'z') throw new UsageError(`--up must be y or z (got "${values.up}")`);
  if (!(values.units in METERS_PER_UNIT)) throw new UsageError(`--units must be cm, m or mm (got "${values.units}")`);
  if (values.guides && values.all) throw new UsageError('--guides and --all: give one');
  if (values.scene !== undefined) return exportSceneCommand(values, positionals[0], print, warn);
  const lookGiven = ['size', ...Object.keys(LOOK_OPTIONS)].filter((k) => values[k as keyof typeof values] !== undefined);
  if (lookGiven.length) throw new UsageError(`${lookGiven.map((k) => `--${k}`).join(', ')}: only a scene (--scene FILE.usda) has a camera, lights and a look`);
  const out = values.output ?? (() => { throw new UsageError(`-o FILE (or --scene FILE.usda) is needed`); })();
  const ext = extname(out).toLowerCase();
  const format = (values.format ?? Object.entries(EXPORT_FORMATS).find(([, e]) => e === ext)?.[0]) as ExportFormat | undefined;
  if (!format || !(format in EXPORT_FORMATS)) throw new UsageError(values.format ? `--format must be one of ${Object.keys(EXPORT_FORMATS).join(', ')} (got "${values.format}")` : `-o ${out}: the extension names no format (${Object.values(EXPORT_FORMATS).join(', ')}); give --format`);
  const headOut = values['head-out'] ?? 'obj';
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
  const { session, head } = await replay(styleFile, doc, values.head ?? headFile, values.head !== undefined, hairs);
  const files = exportGroom(session.shownModel(), head, base, {
    format, units: values.units as Units, up: values.up as UpAxis, curves: values.guides ? 'guides' : values.all ? 'all' : 'strands', head: headOut as 'obj' | 'glb' | 'none',
  }, session.colour);
  if (stream) {
    if (files.length > 1) throw new UsageError(`-o ${out} is a pipe or a device: it takes one file, and ${format} puts the guides in another; give --guides, or --format usd or abc`);
    files[0].name = out;
  }
  // The files beside -o are known only now: checked again, all of them before any is written.
  await checkOutputs(files.map((f) => ({ file: f.name, ...(f.name === `${base}.head.${headOut}` ? { remedy: 'give -o another file or --head-out none' } : {}) })), inputs);
  for (const f of files) await writeOutput(f.name, f.bytes);
  (await isStdout(out) ? warn : print)(`exported ${files.map((f) => `${f.what} to ${f.name} (${f.bytes.length.toLocaleString('en')} bytes)`).join(', ')} (${values.units}, ${values.up} up)`);
}

/** The style replayed on `headFile` (`otherHead`: not the one the style names), regrown with about `hairs` strands where given. */
async function replay(styleFile: string, doc: StyleDocument, headFile: string | undefined, otherHead: boolean, hairs: number | undefined) {
  const head = await loadHead(headFile);
  const prepared = prepareHead(head, doc.params.collisionResolution);
  const params = hairs === undefined ? doc.params : resolveParams({ density: densityForHairs(hairs, styleHairAreaCm2(prepared, doc)) }, doc.params);
  const session = StyleSession.replay(prepared, { ...doc, params, head: otherHead ? headReference(head) : doc.head }, { limit: 1, strandBudget: 0 }, await loadImportedHair(doc.hair, styleFile));
  return { session, head };
}

type ExportValues = Record<string, string | boolean | undefined>;

/** The image size of --size WxH (default the final render's). */
function imageSize(v: string | undefined): { width: number; height: number } {
  if (v === undefined) return { width: FINAL.width, height: FINAL.height };
  const m = /^(\d+)x(\d+)$/.exec(v);
  const [width, height] = m ? [Number(m[1]), Number(m[2])] : [NaN, NaN];
  if (!(width >= 1 && width <= 8192 && height >= 1 && height <= 8192)) throw new UsageError(`--size must be WIDTHxHEIGHT in pixels, each 1 to 8192 (got "${v}")`);
  return { width, height };
}

/** `coif export STYLE --scene FILE.usda`: the hair, the head, the camera and the lights of a render, as one USD stage. */
async function exportSceneCommand(values: ExportValues, styleFile: string, print: (line: string) => void, warn: (line: string) => void): Promise<void> {
  const out = values.scene as string;
  if (values.output !== undefined) throw new UsageError('-o and --scene: give one (the scene holds the hair and the head)');
  if (values['head-out'] !== undefined) throw new UsageError('--head-out: the scene holds the head; leave it out');
  if (values.format !== undefined && values.format !== 'usd') throw new UsageError(`--format: a scene is USD (got "${values.format}")`);
  if (extname(out).toLowerCase() !== '.usda') throw new UsageError(`--scene ${out}: a scene is written as USD text, FILE.usda`);
  const unused = ['specular', 'background'].filter((k) => values[k] !== undefined);
  if (unused.length) throw new UsageError(`${unused.map((k) => `--${k}`).join(', ')}: a scene has no highlight colour nor backdrop (the other renderer's hair shader and world give them)`);
  const hairs = parseHairs(values.hairs as string | undefined);
  const lights = lightPreset(values.lights as string | undefined);
  const asked = { ...(lights ? { lights } : {}), ...lookSettings(values), ...imageSize(values.size as string | undefined) };
  const settings = resolveRenderSettings(asked);
  const { position, target, up = [0, 1, 0] } = settings.camera;
  try {
    cameraAxes(position, target, up);
  } catch (e) {
    throw new UsageError(`--camera ${position.join(',')} and --target ${target.join(',')}: ${(e as Error).message}`);
  }

  const { doc, headFile } = await loadStyle(styleFile);
  if (hairs !== undefined) refuseHairsOnImported(doc.hair);
  const head = values.head as string | undefined;
  const inputs = [...styleInputs(styleFile, doc), ...(head ? [{ file: head, what: 'the head' }] : [])];
  await checkOutputs([{ file: out }], inputs);
  const { session, head: mesh } = await replay(styleFile, doc, head ?? headFile, head !== undefined, hairs);
  // The style's colour where the options give none (as coif render takes it).
  const bytes = exportScene(session.shownModel(), mesh, doc.colour ? resolveRenderSettings(withStyleColour(asked, doc.colour)) : settings, {
    units: values.units as Units, up: values.up as UpAxis, curves: values.guides ? 'guides' : values.all ? 'all' : 'strands',
  });
  await writeOutput(out, bytes);
  (await isStdout(out) ? warn : print)(`exported the scene to ${out} (${bytes.length.toLocaleString('en')} bytes): ${session.model.strands.strandCount} strands, the head, the camera and ${settings.lights.length} light${settings.lights.length === 1 ? '' : 's'} (${values.units}, ${values.up} up)`);
}
