/**
 * `coif model`: grows the default hairstyle on the mannequin or a given head and
 * prints its statistics and the time of each stage.
 */
import { readFile } from 'node:fs/promises';
import { parseArgs } from 'node:util';
import { createMannequin } from '../core/mannequin.ts';
import { measureLandmarks } from '../core/head-frame.ts';
import { parseHeadFile, HeadFileError } from '../io/head-file.ts';
import { DEFAULT_PARAMS, resolveParams } from '../core/params.ts';
import { hairAreaCm2 } from '../core/hair-area.ts';
import { growHair, prepareHead } from '../core/hair-model.ts';
import { InsideTest } from '../core/inside-test.ts';
import type { HeadMesh } from '../core/head-mesh.ts';
import { UsageError } from './usage-error.ts';

export const MODEL_USAGE = `usage: coif model [--head FILE] [--hairs N] [--seed S] [--json]
  --head FILE   grow on this head (.glb, .gltf or .obj) instead of the mannequin
  --hairs N     number of strands (default: ${DEFAULT_PARAMS.density} per cm² of hair area)
  --seed S      seed of every random choice (default ${DEFAULT_PARAMS.seed})
  --json        print one JSON object`;

export async function modelCommand(argv: string[], print: (line: string) => void): Promise<void> {
  let values;
  try {
    ({ values } = parseArgs({
      args: argv,
      options: { head: { type: 'string' }, hairs: { type: 'string' }, seed: { type: 'string' }, json: { type: 'boolean' }, help: { type: 'boolean', short: 'h' } },
      strict: true, allowPositionals: false,
    }));
  } catch (e) {
    throw new UsageError(`${(e as Error).message}\n${MODEL_USAGE}`);
  }
  if (values.help) { print(MODEL_USAGE); return; }
  const hairs = values.hairs === undefined ? undefined : Number(values.hairs);
  if (hairs !== undefined && !(Number.isInteger(hairs) && hairs >= 1 && hairs <= 2_000_000)) {
    throw new UsageError(`--hairs must be an integer between 1 and 2000000 (got "${values.hairs}")`);
  }
  let params = resolveParams({ seed: values.seed });

  const times: Record<string, number> = {};
  const time = <T>(stage: string, f: () => T): T => {
    const t = performance.now();
    const r = f();
    times[stage] = performance.now() - t;
    return r;
  };
  let head: HeadMesh;
  const t0 = performance.now();
  const mannequin = createMannequin();
  if (values.head) {
    const file = values.head;
    const data = await readFile(file).catch((e: NodeJS.ErrnoException) => {
      throw new HeadFileError(file, e.code === 'ENOENT' ? 'file not found' : e.code === 'EISDIR' ? 'is a directory, not a file' : e.message);
    });
    head = await parseHeadFile(file, data, measureLandmarks(mannequin.positions));
  } else {
    head = mannequin;
  }
  times.head = performance.now() - t0;
  const prepared = time('contourBuffers', () => prepareHead(head, params.collisionResolution));
  const area = hairAreaCm2(head, prepared.hairArea);
  if (hairs !== undefined) params = resolveParams({ density: Math.min(1000, hairs / area) }, params);
  const { model, times: stages } = growHair(prepared, params);
  Object.assign(times, { growthMap: stages.growthMap, keyHairs: stages.keyHairs, wisps: stages.wisps, collision: stages.collision, model: stages.total });
  // Roots lie on the skin itself, where inside and outside are undecidable; every other node is tested.
  const inside = time('check', () => new InsideTest(head).countInside(model.strands.positions(), params.segments + 1));

  const stats = {
    head: head.name,
    triangles: head.indices.length / 3,
    hairAreaCm2: round(area, 1),
    hairTriangles: prepared.hairArea.triangles.length,
    strands: model.strands.strandCount,
    keyHairs: model.keys.strandCount,
    nodes: model.strands.pointCount,
    nodesInside: inside,
    nodesChecked: model.strands.pointCount - model.strands.strandCount,
    seed: params.seed,
    ms: Object.fromEntries(Object.entries(times).map(([k, v]) => [k, round(v, 1)])),
  };
  if (values.json) { print(JSON.stringify(stats)); return; }
  print(`head          ${stats.head} (${stats.triangles} triangles, hair area ${stats.hairAreaCm2} cm² on ${stats.hairTriangles} triangles)`);
  print(`strands       ${stats.strands}`);
  print(`key hairs     ${stats.keyHairs}`);
  print(`nodes         ${stats.nodes}`);
  print(`nodes inside  ${stats.nodesInside} of ${stats.nodesChecked} above the roots (${round((100 * inside) / stats.nodesChecked, 3)}%, exact test)`);
  print('stage times (ms)');
  for (const [k, v] of Object.entries(stats.ms)) print(`  ${k.padEnd(15)} ${v.toFixed(1).padStart(8)}`);
}

function round(x: number, digits: number): number {
  const f = 10 ** digits;
  return Math.round(x * f) / f;
}
