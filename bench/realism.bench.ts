/**
 * The realism benchmark (issue 15): the same scene rendered by our renderer
 * (`coif render`) and by Blender Cycles, compared with NVIDIA FLIP. For a dark
 * and a blond colouring of examples/braid.coif.json under the studio lights,
 * `coif export --scene` writes the stage Cycles renders (bench/realism/
 * cycles_render.py: Principled Hair BSDF, Chiang, at the stage's look), with
 * the same look, camera and light options as our render. Cycles' linear light
 * goes through our display curve; the reference is Cycles at 256 spp,
 * denoised; 16 and 64 spp are timed beside it. One JSON object per line:
 * case, ms (a single run each, said in `timing`), and for comparisons with the
 * reference `flip` (mean FLIP over the frame) and `flipHair` (over the pixels
 * the hair covers). Writes docs/realism-STYLE.png: ours | Cycles 256 spp | FLIP.
 *
 * Run: npm run bench:realism [-- --quick] [-- --engine webgpu|webgl|auto[,…]]
 * --quick: 8,000 strands at 128², Cycles at 4, 8 and 16 (the reference) spp,
 * the side-by-sides kept in the work folder instead of docs/. Needs
 * .venv-clients (npm run setup:clients) or COIF_PYTHON, and Chromium.
 */
import { execFile } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { parseArgs, promisify } from 'node:util';
import { lightPreset, lookSettings } from '../src/cli/render-options.ts';
import { resolveRenderSettings } from '../src/render/render-settings.ts';

const run = promisify(execFile);
const STYLE = 'examples/braid.coif.json';
const PYTHON = process.env.COIF_PYTHON ?? '.venv-clients/bin/python';
const SCRIPTS = 'bench/realism';
/** Hair colours (#rrggbb display colours, root and tip) of the two cases; no melanin, so Cycles colours them directly. */
const STYLES: Record<string, Record<string, string>> = {
  dark: { 'hair-color': '#2b1a10', 'tip-color': '#3d2616' },
  blond: { 'hair-color': '#b8925a', 'tip-color': '#d9bd85' },
};
const LIGHTS = 'studio';

const fail = (message: string): never => {
  process.stderr.write(`bench:realism: ${message}\n`);
  process.exit(1);
};
const emit = (o: Record<string, unknown>) => process.stdout.write(JSON.stringify(o) + '\n');

let values;
try {
  ({ values } = parseArgs({ options: { quick: { type: 'boolean' }, engine: { type: 'string' } }, strict: true }));
} catch (e) {
  fail(`${(e as Error).message} (options: --quick, --engine E[,E…])`);
}
const quick = values!.quick ?? false;
/** Each engine named, in turn; none named: coif render's default. */
const engines: (string | undefined)[] = values!.engine ? values!.engine.split(',') : [undefined];
const setup = quick ? { size: 128, hairs: '8000', spp: [4, 8, 16] } : { size: 512, hairs: undefined, spp: [16, 64, 256] };
const referenceSpp = setup.spp.at(-1)!;

if (!existsSync(PYTHON)) fail(`no ${PYTHON}: run npm run setup:clients (it makes .venv-clients with Blender's bpy and flip-evaluator), or set COIF_PYTHON`);
try {
  await run(PYTHON, ['-c', 'import bpy, flip_evaluator, numpy']);
} catch (e) {
  fail(`${PYTHON} lacks bpy, flip-evaluator or numpy (${(e as { stderr?: string }).stderr?.trim().split('\n').at(-1) ?? (e as Error).message}): run npm run setup:clients`);
}

/** Runs a child to its end; a failure ends the bench with the last lines it printed. */
async function child(what: string, file: string, args: string[]): Promise<{ stdout: string; stderr: string }> {
  try {
    return await run(file, args, { maxBuffer: 1 << 28 });
  } catch (e) {
    const err = e as { stderr?: string; stdout?: string; message: string };
    return fail(`${what} failed: ${(err.stderr || err.stdout || err.message).trim().split('\n').slice(-8).join('\n')}`);
  }
}
/** The JSON objects among a child's output lines (Blender prints its own lines beside them). */
const jsonLines = ({ stdout }: { stdout: string }) => stdout.split('\n').filter((l) => l.startsWith('{')).map((l) => JSON.parse(l) as Record<string, unknown>);

const work = mkdtempSync(join(tmpdir(), 'coif-realism-'));
const coif = (...args: string[]) => child(`coif ${args[0]}`, process.execPath, ['bin/coif.mjs', ...args]);

for (const [style, colours] of Object.entries(STYLES)) {
  // The options both renderers take, so the look, the camera and the lights match.
  const look = { lights: LIGHTS, ...colours };
  const lookArgs = [...Object.entries(look).flatMap(([k, v]) => [`--${k}`, v]), ...(setup.hairs ? ['--hairs', setup.hairs] : [])];
  const settings = resolveRenderSettings({ lights: lightPreset(LIGHTS), ...lookSettings(look), width: setup.size, height: setup.size });
  const dir = join(work, style);
  const scene = join(dir, 'scene.usda');
  mkdirSync(dir);
  await coif('export', STYLE, '--scene', scene, '--size', `${setup.size}x${setup.size}`, '--up', 'z', '--units', 'm', ...lookArgs);
  // What the stage leaves to the renderer: the image, the backdrop (a display colour) and the look's constants.
  const lookFile = join(dir, 'look.json');
  writeFileSync(lookFile, JSON.stringify({
    width: settings.width, height: settings.height, background: settings.background, cuticleTilt: settings.cuticleTilt, ior: settings.ior,
    melanin: settings.melanin, redness: settings.redness, melaninVariation: settings.melaninVariation,
    roughness: settings.roughness, radialRoughness: settings.radialRoughness,
  }));

  const ours: { asked: string | undefined; engine: string; png: string; ms: number; commandMs: number; strands: number; notices: string[] }[] = [];
  for (const engine of engines) {
    const png = join(dir, `ours-${engine ?? 'default'}.png`);
    const t0 = performance.now();
    const out = await coif('render', STYLE, '-o', png, '--size', String(setup.size), ...lookArgs, ...(engine ? ['--engine', engine] : []), '--json');
    const commandMs = performance.now() - t0;
    const stats = jsonLines(out).at(-1) as { engine: string; strands: number; passes: { ms: number }[] };
    // An engine that failed and handed over says so: the line must show which engine drew the image, and why.
    const notices = out.stderr.split('\n').filter((l) => l.startsWith('notice: ')).map((l) => l.slice('notice: '.length));
    // The frame: its passes, without Chromium's start and the hair's growth.
    ours.push({ asked: engine, engine: stats.engine, png, ms: stats.passes.reduce((s, p) => s + p.ms, 0), commandMs: Math.round(commandMs), strands: stats.strands, notices });
  }

  const cycles = jsonLines(await child('Cycles', PYTHON, [join(SCRIPTS, 'cycles_render.py'), scene, lookFile, dir, setup.spp.join(','), '--mask'])) as { spp: number; ms: number }[];
  rmSync(scene);
  const cyclesMs = new Map(cycles.map((c) => [c.spp, c.ms]));

  for (const [i, o] of ours.entries()) {
    // Each engine asked for its own image where several are; `auto` names what it chose.
    const name = `ours (${o.engine}${o.asked && o.asked !== o.engine ? `, asked for ${o.asked}` : ''})`;
    const file = ours.length > 1 ? `realism-${style}-${o.asked}.png` : `realism-${style}.png`;
    const side = quick ? join(dir, file) : join('docs', file);
    const others = i === 0 ? setup.spp.slice(0, -1).map(String) : [];
    const rows = jsonLines(await child('FLIP', PYTHON, [join(SCRIPTS, 'compare.py'), o.png, dir, String(referenceSpp), side, ...others]));
    const flip = (image: string) => {
      const row = rows.find((r) => r.image === image) as { flip: number; flipHair: number };
      return { flip: row.flip, flipHair: row.flipHair };
    };
    const { flip: f, flipHair } = flip('ours');
    emit({ case: `${style}: ${name}`, ms: o.ms, timing: 'single run', commandMs: o.commandMs, strands: o.strands, size: setup.size, flip: f, flipHair, sideBySide: side, ...(o.notices.length ? { notices: o.notices } : {}) });
    if (i === 0) {
      for (const spp of setup.spp.slice(0, -1)) {
        emit({ case: `${style}: cycles ${spp} spp`, ms: cyclesMs.get(spp), timing: 'single run', spp, ...flip(`cycles-${spp}`) });
      }
      emit({ case: `${style}: cycles ${referenceSpp} spp (reference)`, ms: cyclesMs.get(referenceSpp), timing: 'single run', spp: referenceSpp, hairShare: rows.find((r) => 'maskShare' in r)?.maskShare });
    }
    const middle = setup.spp[1];
    emit({ case: `${style}: ${name} vs cycles ${middle} spp`, ms: o.ms, cyclesMs: cyclesMs.get(middle), speedup: Math.round((cyclesMs.get(middle)! / o.ms) * 100) / 100 });
  }
}
emit({ case: 'work folder', dir: work });
