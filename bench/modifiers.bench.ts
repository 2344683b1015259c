/**
 * Benchmark of the modifier stack on the 144,360-strand mannequin groom
 * (as bench/styling.bench.ts grows it): the median time to re-evaluate
 * after editing a modifier's parameter (the session's setModifiers and the
 * strands as shown; no stroke replays), for each modifier alone and the five
 * together, and for a stroke's patch of 64 wisps. One JSON object per line
 * with "case" and "ms" (the median). Run: npm run bench:modifiers
 */
import { createMannequin } from '../src/core/mannequin.ts';
import { prepareHead } from '../src/core/hair-model.ts';
import { hairAreaCm2 } from '../src/core/hair-area.ts';
import { resolveParams } from '../src/core/params.ts';
import { StyleSession } from '../src/style/style-session.ts';
import { headReference } from '../src/style/style-document.ts';
import { MODIFIER_KINDS, newModifier, type Modifier } from '../src/tools/modifiers/modifier-params.ts';

const RUNS = Number(process.env.BENCH_RUNS ?? 9);
const emit = (o: Record<string, unknown>) => process.stdout.write(JSON.stringify(o) + '\n');
const median = (xs: number[]) => Math.round([...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)] * 100) / 100;

const STRANDS = 144_360;
const head = createMannequin();
const prepared = prepareHead(head, 256);
const params = resolveParams({ density: STRANDS / hairAreaCm2(head, prepared.hairArea) });
const session = StyleSession.grow(prepared, params, headReference(head), { strandBudget: 0 });
const strands = session.model.strands.strandCount, points = session.model.strands.pointCount;

/** Re-evaluation after editing the seed of the list's first modifier, RUNS times. */
function edits(list: Modifier[]): number[] {
  const times: number[] = [];
  for (let r = 0; r <= RUNS; r++) {
    const edited = list.map((m, k) => (k === 0 ? { ...m, seed: m.seed + r + 1 } : m));
    const t = performance.now();
    session.setModifiers(edited);
    session.shownPoints();
    if (r > 0) times.push(performance.now() - t);
  }
  return times;
}

for (const kind of MODIFIER_KINDS) emit({ case: `edit ${kind}`, ms: median(edits([newModifier(kind)])), strands, points });
const all = MODIFIER_KINDS.map((k, i) => newModifier(k, i + 1));
emit({ case: 'edit all five', ms: median(edits(all)), strands, points });

// A stroke's patch: the strands of 64 wisps, evaluated alone.
const wo = session.model.wispOffsets, w0 = Math.floor((wo.length - 1) / 2);
const runs = Uint32Array.of(wo[w0], wo[w0 + 64] - wo[w0]);
const patch: number[] = [];
for (let r = 0; r <= RUNS; r++) { const t = performance.now(); session.shownPoints(runs); if (r > 0) patch.push(performance.now() - t); }
emit({ case: 'patch of 64 wisps, all five', ms: median(patch), strands: runs[1] });
