/**
 * `coif apply`: replays a style document (grows its hair, applies its operations
 * in order) and prints statistics of the result.
 */
import { parseArgs } from 'node:util';
import { prepareHead } from '../core/hair-model.ts';
import { hairAreaCm2 } from '../core/hair-area.ts';
import { StyleSession } from '../style/style-session.ts';
import { headReference } from '../style/style-document.ts';
import { UsageError } from './usage-error.ts';
import { loadHead, loadImportedHair, loadStyle } from './load-head.ts';
import { hairStats, round } from './hair-stats.ts';

export const APPLY_USAGE = `usage: coif apply STYLE.coif.json [--head FILE] [--json]
  --head FILE   replay on this head instead of the one the style names
  --json        print one JSON object`;

export async function applyCommand(argv: string[], print: (line: string) => void): Promise<void> {
  let values, positionals;
  try {
    ({ values, positionals } = parseArgs({
      args: argv,
      options: { head: { type: 'string' }, json: { type: 'boolean' }, help: { type: 'boolean', short: 'h' } },
      strict: true, allowPositionals: true,
    }));
  } catch (e) {
    throw new UsageError(`${(e as Error).message}`);
  }
  if (values.help) { print(APPLY_USAGE); return; }
  if (positionals.length !== 1) throw new UsageError(`give one style document (got ${positionals.length})`);
  const file = positionals[0];
  const times: Record<string, number> = {};
  let t = performance.now();
  const { doc, headFile } = await loadStyle(file);
  const head = await loadHead(values.head ?? headFile);
  times.load = performance.now() - t;
  t = performance.now();
  const prepared = prepareHead(head, doc.params.collisionResolution);
  times.contourBuffers = performance.now() - t;
  t = performance.now();
  const session = StyleSession.replay(prepared, values.head ? { ...doc, head: headReference(head) } : doc, { limit: 1, strandBudget: 0 }, await loadImportedHair(doc.hair, file));
  times.replay = performance.now() - t;
  t = performance.now();
  const hair = hairStats(head, session.model);
  times.check = performance.now() - t;
  const tools: Record<string, number> = {};
  for (const op of doc.operations) tools[op.tool] = (tools[op.tool] ?? 0) + 1;
  const stats = {
    style: file,
    head: head.name,
    hairAreaCm2: round(hairAreaCm2(head, session.prepared.hairArea), 1),
    operations: doc.operations.length,
    tools,
    ...hair,
    seed: doc.params.seed,
    ms: Object.fromEntries(Object.entries(times).map(([k, v]) => [k, round(v, 1)])),
  };
  if (values.json) { print(JSON.stringify(stats)); return; }
  print(`style         ${file}: ${stats.operations} operations (${Object.entries(tools).map(([k, v]) => `${v} ${k}`).join(', ') || 'none'})`);
  print(`head          ${stats.head} (hair area ${stats.hairAreaCm2} cm²)`);
  print(`strands       ${stats.strands} (${stats.cutStrands} cut; mean length ${stats.meanLengthCm} cm, longest ${stats.maxLengthCm} cm)`);
  print(`key hairs     ${stats.keyHairs}, ${stats.clusters} braid clusters`);
  print(`nodes inside  ${stats.nodesInside} of ${stats.nodesChecked} above the roots (exact test)`);
  print('times (ms)');
  for (const [k, v] of Object.entries(stats.ms)) print(`  ${k.padEnd(15)} ${v.toFixed(1).padStart(8)}`);
}
