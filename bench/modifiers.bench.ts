/**
 * Benchmark of the modifier stack on the 144,360-strand mannequin groom
 * (as bench/styling.bench.ts grows it): the median time to re-evaluate
 * after editing a modifier's parameter (the session's setModifiers and the
 * strands as shown; no stroke replays), for each modifier alone, the first
 * and the last of the five together (the last runs alone, from the first
 * four's kept result), for a stroke's patch of 64 wisps, and after a comb
 * stroke (its wisps alone, with the stroke applied); beside them, once, what
 * replaying the document (growing the hair again, three strokes, the five
 * modifiers) takes, which an edit does not need. One JSON object per line
 * with "case" and "ms" (the median wall time) and "cpuMs" (the median time
 * on this thread's CPU, which a machine shared with other work inflates less).
 * Run: npm run bench:modifiers
 */
import { createMannequin } from '../src/core/mannequin.ts';
import { prepareHead } from '../src/core/hair-model.ts';
import { hairAreaCm2 } from '../src/core/hair-area.ts';
import { resolveParams } from '../src/core/params.ts';
import { StyleSession } from '../src/style/style-session.ts';
import { headReference } from '../src/style/style-document.ts';
import { MODIFIER_KINDS, newModifier, type Modifier } from '../src/tools/modifiers/modifier-params.ts';
import { defaultToolParams } from '../src/tools/tool-params.ts';

const RUNS = Number(process.env.BENCH_RUNS ?? 9);
const emit = (o: Record<string, unknown>) => process.stdout.write(JSON.stringify(o) + '\n');
const median = (xs: number[]) => Math.round([...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)] * 100) / 100;

const STRANDS = 144_360;
const head = createMannequin();
const prepared = prepareHead(head, 256);
const params = resolveParams({ density: STRANDS / hairAreaCm2(head, prepared.hairArea) });
const session = StyleSession.grow(prepared, params, headReference(head), { strandBudget: 0 });
const strands = session.model.strands.strandCount, points = session.model.strands.pointCount;

/** The median wall and CPU times of `run(r)` for r = 1 .. RUNS, after one run to warm up; `before(r)` runs untimed first. */
function timed(run: (r: number) => void, before?: (r: number) => void): { ms: number; cpuMs: number } {
  const wall: number[] = [], cpu: number[] = [];
  for (let r = 0; r <= RUNS; r++) {
    before?.(r);
    const t = performance.now(), c = process.cpuUsage();
    run(r);
    const used = process.cpuUsage(c);
    if (r > 0) { wall.push(performance.now() - t); cpu.push((used.user + used.system) / 1000); }
  }
  return { ms: median(wall), cpuMs: median(cpu) };
}

/** Re-evaluation after editing the seed of the list's modifier `at`. */
const edits = (list: Modifier[], at = 0) => timed((r) => {
  session.setModifiers(list.map((m, k) => (k === at ? { ...m, seed: m.seed + r + 1 } : m)));
  session.shownPoints();
});

for (const kind of MODIFIER_KINDS) emit({ case: `edit ${kind}`, ...edits([newModifier(kind)]), strands, points });
const all = MODIFIER_KINDS.map((k, i) => newModifier(k, i + 1));
emit({ case: 'edit the first of five', ...edits(all), strands, points });
emit({ case: 'edit the last of five', ...edits(all, all.length - 1), strands, points });

// A stroke's patch: the strands of 64 wisps, evaluated alone.
const wo = session.model.wispOffsets, w0 = Math.floor((wo.length - 1) / 2);
const runs = Uint32Array.of(wo[w0], wo[w0 + 64] - wo[w0]);
emit({ case: 'patch of 64 wisps, all five', ...timed(() => session.shownPoints(runs)), strands: runs[1] });

// After a comb stroke, only the wisps it changed are evaluated again.
const comb = { tool: 'comb', params: defaultToolParams('comb'), symmetry: false } as const;
const stroke = (x: number) => session.apply({ ...comb, path: [{ position: [x, 12, 6], direction: [0, 0, 1] }, { position: [x, 4, -6], direction: [0, 0, 1] }] });
emit({ case: 'after a comb stroke, all five', ...timed(() => session.shownPoints(), (r) => stroke((r % 7) * 3 - 9)), strands, points });

// What an edit would cost were it replayed: the hair grown again, the strokes applied, the modifiers evaluated.
const t = performance.now(), c = process.cpuUsage();
StyleSession.replay(prepared, session.document(), { strandBudget: 0 }).shownPoints();
const used = process.cpuUsage(c);
emit({ case: 'replay of the document (for comparison)', ms: Math.round(performance.now() - t), cpuMs: Math.round((used.user + used.system) / 1000), runs: 1 });
