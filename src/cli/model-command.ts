/**
 * `coif model`: grows the default hairstyle (or a style document's hair) on the
 * mannequin or a given head and prints its statistics and the time of each stage.
 */
import { parseArgs } from 'node:util';
import { DEFAULT_PARAMS, resolveParams } from '../core/params.ts';
import { hairAreaCm2 } from '../core/hair-area.ts';
import { prepareHead } from '../core/hair-model.ts';
import { growDrapedHair } from '../physics/grown-hair.ts';
import { StyleSession } from '../style/style-session.ts';
import { headReference } from '../style/style-document.ts';
import { UsageError } from './usage-error.ts';
import { loadHead, loadImportedHair, loadStyle } from './load-head.ts';
import { hairStats, round } from './hair-stats.ts';
import { densityForHairs, paramsFromOptions, parseHairs, refuseHairsOnImported } from './param-options.ts';
import { styleHairAreaCm2 } from './style-hair-area.ts';

export const MODEL_USAGE = `usage: coif model [--head FILE] [--style FILE] [--hairs N] [--seed S] [--json]
  --head FILE   grow on this head (.glb, .gltf or .obj) instead of the mannequin (or the style's head)
  --style FILE  grow the hair of this style document (.coif.json) and apply its operations;
                --hairs and --seed then change the hair and keep the groom
  --hairs N     number of strands (default: ${DEFAULT_PARAMS.density} per cm² of hair area)
  --seed S      seed of every random choice (default ${DEFAULT_PARAMS.seed})
  --json        print one JSON object`;

export async function modelCommand(argv: string[], print: (line: string) => void): Promise<void> {
  let values;
  try {
    ({ values } = parseArgs({
      args: argv,
      options: { head: { type: 'string' }, style: { type: 'string' }, hairs: { type: 'string' }, seed: { type: 'string' }, json: { type: 'boolean' }, help: { type: 'boolean', short: 'h' } },
      strict: true, allowPositionals: false,
    }));
  } catch (e) {
    throw new UsageError(`${(e as Error).message}`);
  }
  if (values.help) { print(MODEL_USAGE); return; }
  const hairs = parseHairs(values.hairs);
  const style = values.style ? await loadStyle(values.style) : undefined;
  if (hairs !== undefined) refuseHairsOnImported(style?.doc.hair);
  let params = paramsFromOptions({ seed: values.seed }, style?.doc.params ?? DEFAULT_PARAMS);

  const times: Record<string, number> = {};
  const time = <T>(stage: string, f: () => T): T => {
    const t = performance.now();
    const r = f();
    times[stage] = performance.now() - t;
    return r;
  };
  const t0 = performance.now();
  const head = await loadHead(values.head ?? style?.headFile);
  times.head = performance.now() - t0;
  const prepared = time('contourBuffers', () => prepareHead(head, params.collisionResolution));
  if (hairs !== undefined) params = resolveParams({ density: densityForHairs(hairs, styleHairAreaCm2(prepared, style?.doc)) }, params);
  // The head the hair grew on: a style's edited scalp is part of it.
  let model, grownOn = prepared, operations = 0;
  if (style) {
    const doc = { ...style.doc, params, head: values.head ? headReference(head) : style.doc.head };
    const imported = await loadImportedHair(doc.hair, values.style!);
    ({ model, prepared: grownOn } = time('model', () => StyleSession.replay(prepared, doc, { limit: 1, strandBudget: 0 }, imported)));
    operations = doc.operations.length;
  } else {
    const grown = growDrapedHair(prepared, params);
    model = grown.model;
    Object.assign(times, { growthMap: grown.times.growthMap, keyHairs: grown.times.keyHairs, drape: grown.times.shape, strands: grown.times.strands, model: grown.times.total });
  }
  const t1 = performance.now();
  const hair = hairStats(head, model);
  times.check = performance.now() - t1;

  const stats = {
    head: head.name,
    triangles: head.indices.length / 3,
    hairAreaCm2: round(hairAreaCm2(head, grownOn.hairArea), 1),
    hairTriangles: grownOn.hairArea.triangles.length,
    ...hair,
    ...(style ? { style: values.style, operations } : {}),
    seed: params.seed,
    ms: Object.fromEntries(Object.entries(times).map(([k, v]) => [k, round(v, 1)])),
  };
  if (values.json) { print(JSON.stringify(stats)); return; }
  print(`head          ${stats.head} (${stats.triangles} triangles, hair area ${stats.hairAreaCm2} cm² on ${stats.hairTriangles} triangles)`);
  if (style) print(`style         ${values.style} (${operations} operations)`);
  print(`strands       ${stats.strands} (${stats.cutStrands} cut; mean length ${stats.meanLengthCm} cm, longest ${stats.maxLengthCm} cm)`);
  print(`key hairs     ${stats.keyHairs}`);
  print(`nodes         ${stats.nodes}`);
  print(`nodes inside  ${stats.nodesInside} of ${stats.nodesChecked} above the roots (${round((100 * stats.nodesInside) / stats.nodesChecked, 3)}%, exact test)`);
  print('stage times (ms)');
  for (const [k, v] of Object.entries(stats.ms)) print(`  ${k.padEnd(15)} ${v.toFixed(1).padStart(8)}`);
}
