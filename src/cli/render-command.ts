/**
 * `coif render`: renders the default hairstyle, or a style document's, with the
 * app's own renderers (WebGPU splatting or WebGL2) in headless Chromium (playwright-core) and writes a PNG.
 * The render page is served from the sources by Vite, so no build step is needed.
 */
import { parseArgs } from 'node:util';
import { PNG } from 'pngjs';
import { UsageError } from './usage-error.ts';
import { densityForHairs, parseHairs, refuseHairsOnImported } from './param-options.ts';
import { createMannequin } from '../core/mannequin.ts';
import { detectHairArea, hairAreaCm2 } from '../core/hair-area.ts';
import { FINAL, LIGHT_PRESETS } from '../render/render-settings.ts';
import { FIBRE_USAGE, LOOK_OPTIONS, lookSettings } from './render-options.ts';
import { loadImportedHair, loadStyle } from './load-head.ts';
import { requireChromium } from './find-chromium.ts';
import { openRenderPage, RenderError } from './render-page-host.ts';
import { checkOutputs, isStdout, styleInputs, writeOutput } from './output-files.ts';
import type { RenderEngine, RenderRequest } from '../render/render-request.ts';

const ENGINES: RenderEngine[] = ['auto', 'webgpu', 'webgl'];

export const RENDER_USAGE = `usage: coif render [STYLE.coif.json] -o OUT.png [--size N] [--filter 1|2|4] [--hairs N] [--lights PRESET] [--engine E]
       [--hair-color HEX] [--tip-color HEX] [--specular HEX] [--background HEX] [--camera X,Y,Z] [--target X,Y,Z] [--fov DEG] [--json]
       [--melanin M] [--tip-melanin M] [--redness R] [--roughness B] [--radial-roughness B] [--cuticle-tilt D] [--ior N]
       [--melanin-variation V] [--roughness-variation V]
  -o, --out FILE    the PNG to write
  --size N          width and height in pixels (default 512)
  --filter F        supersampling, 1, 2 or 4 (default 4): WebGL draws the hair at F x the size; WebGPU takes each
                    strand's area in a pixel and F x F samples of the head's edge
  --hairs N         about N strands on the mannequin (the density range times its hair area; default: the style's or the default density)
  --lights PRESET   ${Object.keys(LIGHT_PRESETS).join(', ')} (default studio)
  --engine E        auto (WebGPU where the browser gives an adapter, else WebGL2; default), webgpu (strands splatted in
                    compute at their real width) or webgl (the WebGL2 rasteriser); an engine that fails hands over to WebGL2 with a notice
  --hair-color HEX  hair colour at the root, #rrggbb (display colour); --tip-color at the tip
  --specular HEX    colour of the highlight; --background HEX the backdrop
${FIBRE_USAGE}
  --camera X,Y,Z    camera position, head frame in cm (default ${FINAL.camera.position.join(',')}); --target X,Y,Z where it looks
  --fov DEG         vertical field of view (default ${FINAL.camera.fov})
  --json            print one JSON object at the end
  Chromium: CHROMIUM_PATH, or /usr/bin/chromium (or Chrome) where installed; WebGPU and WebGL2 run on the CPU unless COIF_GPU=1`;


function integer(v: string | undefined, name: string, min: number, max: number, fallback: number): number {
  if (v === undefined) return fallback;
  const n = Number(v);
  if (!Number.isInteger(n) || n < min || n > max) throw new UsageError(`--${name} must be an integer between ${min} and ${max} (got "${v}")`);
  return n;
}

export async function renderCommand(argv: string[], print: (line: string) => void, progress: (line: string) => void): Promise<void> {
  let values, positionals;
  try {
    ({ values, positionals } = parseArgs({
      args: argv,
      options: {
        out: { type: 'string', short: 'o' }, size: { type: 'string' }, filter: { type: 'string' }, hairs: { type: 'string' },
        json: { type: 'boolean' }, help: { type: 'boolean', short: 'h' }, engine: { type: 'string' }, ...LOOK_OPTIONS,
      },
      strict: true, allowPositionals: true,
    }));
  } catch (e) {
    throw new UsageError(`${(e as Error).message}`);
  }
  if (values.help) { print(RENDER_USAGE); return; }
  if (!values.out) throw new UsageError(`give the PNG to write with -o`);
  if (positionals.length > 1) throw new UsageError(`give at most one style document (got ${positionals.length})`);
  const size = integer(values.size, 'size', 16, 4096, 512);
  const filter = integer(values.filter, 'filter', 1, 4, 4);
  if (filter === 3) throw new UsageError('--filter must be 1, 2 or 4 (got "3")');
  // The render page grows on the mannequin's hair area: --hairs is checked against it here, not clamped there.
  const hairs = parseHairs(values.hairs);
  if (hairs !== undefined) {
    const mannequin = createMannequin();
    densityForHairs(hairs, hairAreaCm2(mannequin, detectHairArea(mannequin)));
  }
  if (values.lights !== undefined && !(values.lights in LIGHT_PRESETS)) throw new UsageError(`--lights must be one of ${Object.keys(LIGHT_PRESETS).join(', ')} (got "${values.lights}")`);
  const engine = values.engine ?? 'auto';
  if (!ENGINES.includes(engine as RenderEngine)) throw new UsageError(`--engine must be one of ${ENGINES.join(', ')} (got "${engine}")`);
  const look = lookSettings(values);
  const styleFile = positionals[0];
  const loaded = styleFile ? await loadStyle(styleFile) : undefined;
  const doc = loaded?.doc;
  const style = loaded && { name: styleFile, text: loaded.text };
  if (hairs !== undefined) refuseHairsOnImported(doc?.hair);
  // Before Chromium starts: a render takes a while, and the PNG must not end up over a file it read.
  await checkOutputs([{ file: values.out }], doc ? styleInputs(styleFile, doc) : []);

  const chromium = requireChromium(process.env, undefined, (message) => new RenderError(message));
  const t0 = performance.now();
  progress('starting the render page…');
  const host = await openRenderPage(chromium);
  try {
    progress(`growing ${style ? `the hair of ${styleFile}` : 'the default hair'} and rendering ${size}×${size} with a ${filter}×${filter} filter…`);
    // A style on imported hair brings its strands along: the page cannot read files.
    const hair = doc ? await loadImportedHair(doc.hair, styleFile) : undefined;
    const imported = hair ? { points: Buffer.from(hair.strands.points.buffer).toString('base64'), offsets: Buffer.from(hair.strands.offsets.buffer).toString('base64') } : undefined;
    // The page draws the style's colour, strand by strand, where the options give no colour of their own.
    const request: RenderRequest = { preset: 'final', engine: engine as RenderEngine, lights: values.lights, hairs, style, imported, settings: { ...look, width: size, height: size, filter: filter as 1 | 2 | 4 } };
    const result = await host.render(request);
    for (const notice of result.notices) progress(`notice: ${notice}`);
    const png = new PNG({ width: result.width, height: result.height });
    png.data = Buffer.from(result.pixels, 'base64');
    await writeOutput(values.out, PNG.sync.write(png));
    const ms = performance.now() - t0;
    const stats = { out: values.out, engine: result.engine, width: result.width, height: result.height, filter, strands: result.strands, segments: result.segments, modelMs: Math.round(result.modelMs), passes: result.passes.map((p) => ({ pass: p.pass, ms: Math.round(p.ms) })), ms: Math.round(ms) };
    const say = await isStdout(values.out) ? progress : print;
    if (values.json) say(JSON.stringify(stats));
    else say(`wrote ${values.out}: ${result.width}×${result.height}, ${result.strands.toLocaleString('en')} strands, ${result.engine === 'webgpu' ? 'WebGPU' : 'WebGL2'}, ${(ms / 1000).toFixed(1)} s`);
  } finally {
    await host.close();
  }
}
