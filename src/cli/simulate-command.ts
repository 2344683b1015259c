/**
 * `coif simulate`: bakes a style's hair moving through a head motion into
 * animated Alembic (physics/bake.ts), the frames streamed to a temporary file
 * beside the output and renamed into place once the archive is complete.
 */
import { parseArgs } from 'node:util';
import { extname } from 'node:path';
import { prepareHead } from '../core/hair-model.ts';
import { resolveParams } from '../core/params.ts';
import { StyleSession } from '../style/style-session.ts';
import { modifiersShaper } from '../tools/modifier-stack.ts';
import { headReference } from '../style/style-document.ts';
import { AlembicCurvesWriter } from '../io/alembic-curves.ts';
import { exportGuides, exportStrands } from '../io/strand-export.ts';
import { readInputFile } from '../io/read-input-file.ts';
import { writeAtomicallyStreamed, type PositionedSink } from '../io/write-atomically.ts';
import { bake, frameCount, MAX_BAKE_FPS, MAX_BAKE_SECONDS } from '../physics/bake.ts';
import { BUILTIN_MOTIONS, HeadMotionError, MAX_HEAD_MOTION_BYTES, parseHeadMotion, recordedMotion, type HeadMotion } from '../physics/head-motion.ts';
import { UsageError } from './usage-error.ts';
import { loadHead, loadImportedHair, loadStyle } from './load-head.ts';
import { checkOutputs, isStream, OutputFileError, styleInputs } from './output-files.ts';
import { densityForHairs, parseHairs, refuseHairsOnImported } from './param-options.ts';
import { styleHairAreaCm2 } from './style-hair-area.ts';
import { round } from './hair-stats.ts';

/** Ten minutes at 24 fps: every frame costs simulation steps, however few the strands. */
export const MAX_FRAMES = 14_400;
/** Points over all frames: 6 GB of file (12 bytes a point), about 180 frames of the default 80,000 strands, a few minutes' work. */
export const MAX_POINT_SAMPLES = 500_000_000;

export const SIMULATE_USAGE = `usage: coif simulate STYLE.coif.json -o OUT.abc [--motion turntable|nod|FILE.json] [--seconds S] [--fps F] [--guides] [--hairs N] [--head FILE] [--json]
  -o OUT.abc       the animated Alembic file to write: the hair's points each frame, in the world (cm, y up),
                   the head's motion applied, so it plays as the hair turning with the head and swinging about it
  --motion M       turntable (default: a full turn about +Y every 4 s, still at each whole turn), nod (25° down and up
                   about +X each second), or a recorded head motion (coif-head-motion JSON, docs/head-motion.md)
  --seconds S      how long, above 0 and at most ${MAX_BAKE_SECONDS} (default 4)
  --fps F          frames a second, 1 to ${MAX_BAKE_FPS} (default 24); frame k is at k / F s, numbered from 1 in the file
  --guides         the guides (one key hair per wisp) only, rather than every strand
  --hairs N        regrow with about N strands (the groom kept), for a lighter, faster bake
  --head FILE      replay on this head instead of the one the style names
  --json           print one JSON object`;

export async function simulateCommand(argv: string[], print: (line: string) => void): Promise<void> {
  let values, positionals;
  try {
    ({ values, positionals } = parseArgs({
      args: argv,
      options: {
        output: { type: 'string', short: 'o' }, motion: { type: 'string', default: 'turntable' }, seconds: { type: 'string', default: '4' },
        fps: { type: 'string', default: '24' }, guides: { type: 'boolean' }, hairs: { type: 'string' }, head: { type: 'string' },
        json: { type: 'boolean' }, help: { type: 'boolean', short: 'h' },
      },
      strict: true, allowPositionals: true,
    }));
  } catch (e) {
    throw new UsageError(`${(e as Error).message}`);
  }
  if (values.help) { print(SIMULATE_USAGE); return; }
  if (positionals.length !== 1) throw new UsageError(`give one style document (got ${positionals.length})`);
  const seconds = number(values.seconds, '--seconds', (v) => v > 0 && v <= MAX_BAKE_SECONDS, `above 0 and at most ${MAX_BAKE_SECONDS} (seconds)`);
  const fps = number(values.fps, '--fps', (v) => v >= 1 && v <= MAX_BAKE_FPS, `1 to ${MAX_BAKE_FPS} (frames a second)`);
  const frames = frameCount(seconds, fps);
  if (frames > MAX_FRAMES) throw new UsageError(`--seconds ${seconds} at --fps ${fps} is ${frames.toLocaleString('en')} frames, more than the ${MAX_FRAMES.toLocaleString('en')} a bake may take: lower --seconds or --fps`);
  const out = values.output ?? (() => { throw new UsageError('-o OUT.abc is needed'); })();
  if (await isStream(out)) throw new UsageError(`-o ${out} is a pipe or a device: an Alembic archive is finished at its start, so it needs a file`);
  if (extname(out).toLowerCase() !== '.abc') throw new UsageError(`-o ${out}: coif simulate writes Alembic, OUT.abc`);
  const hairs = parseHairs(values.hairs);

  const styleFile = positionals[0];
  const { doc, headFile } = await loadStyle(styleFile);
  if (hairs !== undefined) refuseHairsOnImported(doc.hair);
  const motion = await loadMotion(values.motion);
  const inputs = [...styleInputs(styleFile, doc), ...(values.head ? [{ file: values.head, what: 'the head' }] : []), ...(motion.name in BUILTIN_MOTIONS ? [] : [{ file: motion.name, what: 'the head motion' }])];
  await checkOutputs([{ file: out }], inputs);

  const t0 = performance.now();
  const head = await loadHead(values.head ?? headFile);
  const prepared = prepareHead(head, doc.params.collisionResolution);
  const params = hairs === undefined ? doc.params : resolveParams({ density: densityForHairs(hairs, styleHairAreaCm2(prepared, doc)) }, doc.params);
  const replayed = { ...doc, params, head: values.head ? headReference(head) : doc.head };
  const session = StyleSession.replay(prepared, replayed, { limit: 1, strandBudget: 0 }, await loadImportedHair(doc.hair, styleFile)), { groom } = session;
  const data = values.guides ? exportGuides(groom.model, { units: 'cm', up: 'y' }) : exportStrands(groom.model, { units: 'cm', up: 'y' });
  const points = data.points.length / 3, curves = data.offsets.length - 1;
  if (points * frames > MAX_POINT_SAMPLES) {
    throw new UsageError(`${frames.toLocaleString('en')} frames of ${points.toLocaleString('en')} points is more than the ${MAX_POINT_SAMPLES.toLocaleString('en')} point samples a bake may write: lower --seconds or --fps, or give --hairs or --guides`);
  }
  const t1 = performance.now();

  let bakeMs = 0, writeMs = 0;
  streamAtomically(out, (sink) => {
    const writer = new AlembicCurvesWriter([{ name: values.guides ? 'Guides' : 'Strands', data, guide: !!values.guides }], sink, { units: 'cm', fps, startFrame: 1 });
    const baked = bake(groom, { motion, fps, frames, guides: values.guides, shape: modifiersShaper(groom, session.modifiers) });
    for (;;) {
      const a = performance.now();
      const next = baked.next();
      const b = performance.now();
      bakeMs += b - a;
      if (next.done) break;
      writer.addFrame([next.value.points]);
      writeMs += performance.now() - b;
      if (process.stderr.isTTY) process.stderr.write(`\rframe ${next.value.index + 1} of ${frames}`);
    }
    writer.finish();
    if (process.stderr.isTTY) process.stderr.write('\r\x1b[K');
  });
  const ms = { replay: round(t1 - t0, 1), bake: round(bakeMs, 1), write: round(writeMs, 1), perFrame: round((bakeMs + writeMs) / frames, 1) };
  const summary = { output: out, motion: motion.name, seconds, fps, frames, [values.guides ? 'guides' : 'strands']: curves, points, frame: 'world', units: 'cm', up: 'y', ms };
  if (values.json) { print(JSON.stringify(summary)); return; }
  print(`simulated ${motion.name} for ${seconds} s at ${fps} fps: ${frames} frames of ${curves.toLocaleString('en')} ${values.guides ? 'guides' : 'strands'} (${points.toLocaleString('en')} points) to ${out} (world frame, cm, y up)`);
  print(`ms: replay ${ms.replay}, bake ${ms.bake}, write ${ms.write} (${ms.perFrame} a frame)`);
}

/** `v` as a number that `ok` accepts, or a UsageError naming `option` and what it must be. */
function number(v: string, option: string, ok: (n: number) => boolean, what: string): number {
  const n = Number(v);
  if (v.trim() === '' || !Number.isFinite(n) || !ok(n)) throw new UsageError(`${option} must be ${what} (got "${v}")`);
  return n;
}

/** A built-in motion by name, or a recorded one read from its file. */
async function loadMotion(name: string): Promise<HeadMotion> {
  if (name in BUILTIN_MOTIONS) return BUILTIN_MOTIONS[name as keyof typeof BUILTIN_MOTIONS];
  if (extname(name).toLowerCase() !== '.json') throw new UsageError(`--motion must be ${Object.keys(BUILTIN_MOTIONS).join(', ')} or a recorded head motion FILE.json (got "${name}")`);
  const bytes = await readInputFile(name, MAX_HEAD_MOTION_BYTES, (reason) => new HeadMotionError(name, '', reason));
  return recordedMotion(parseHeadMotion(new TextDecoder().decode(bytes), name), name);
}

/** writeAtomicallyStreamed, with a failure of the file itself said as coif says it. */
function streamAtomically(file: string, write: (sink: PositionedSink) => void): void {
  try {
    writeAtomicallyStreamed(file, write);
  } catch (e) {
    if (!(e as NodeJS.ErrnoException).code) throw e;
    throw new OutputFileError(`${file}: cannot write it: ${(e as NodeJS.ErrnoException).code === 'ENOSPC' ? 'no space left on the disk' : (e as Error).message}`);
  }
}
