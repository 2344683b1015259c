/**
 * Benchmark of the modeling stage on the mannequin: for each strand count, the
 * median time of each stage over several runs. One JSON object per line:
 * {"case", "stage", "ms" (median), "min", "runs", ...}. Run: npm run bench
 */
import { createMannequin } from '../src/core/mannequin.ts';
import { hairAreaCm2 } from '../src/core/hair-area.ts';
import { prepareHead, type StageTimes } from '../src/core/hair-model.ts';
import { growDrapedHair } from '../src/physics/grown-hair.ts';
import { DEFAULT_PARAMS, resolveParams } from '../src/core/params.ts';

const COUNTS = [20_000, 82_571, 144_360];
const RUNS = Number(process.env.BENCH_RUNS ?? 7);

const median = (xs: number[]) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
const round = (x: number) => Math.round(x * 10) / 10;
const emit = (o: Record<string, unknown>) => process.stdout.write(JSON.stringify(o) + '\n');

const headTimes: number[] = [], prepTimes: number[] = [];
let prepared = prepareHead(createMannequin(), DEFAULT_PARAMS.collisionResolution);
for (let r = 0; r < RUNS; r++) {
  let t = performance.now();
  const head = createMannequin();
  headTimes.push(performance.now() - t);
  t = performance.now();
  prepared = prepareHead(head, DEFAULT_PARAMS.collisionResolution);
  prepTimes.push(performance.now() - t);
}
emit({ case: 'mannequin', stage: 'head', ms: round(median(headTimes)), min: round(Math.min(...headTimes)), runs: RUNS, triangles: prepared.head.indices.length / 3 });
emit({ case: 'mannequin', stage: 'hairArea+contourBuffers', ms: round(median(prepTimes)), min: round(Math.min(...prepTimes)), runs: RUNS, resolution: DEFAULT_PARAMS.collisionResolution });

const area = hairAreaCm2(prepared.head, prepared.hairArea);
for (const strands of COUNTS) {
  const params = resolveParams({ density: strands / area, segments: 24 });
  growDrapedHair(prepared, params); // warm-up: JIT
  const runs: StageTimes[] = [];
  let made = 0;
  for (let r = 0; r < RUNS; r++) {
    const { model, times } = growDrapedHair(prepared, params);
    made = model.strands.strandCount;
    runs.push(times);
  }
  for (const stage of ['growthMap', 'keyHairs', 'shape', 'strands', 'total'] as const) {
    const xs = runs.map((t) => t[stage]);
    emit({ case: `model ${strands} strands x 24 segments`, stage: stage === 'shape' ? 'drape' : stage, ms: round(median(xs)), min: round(Math.min(...xs)), runs: RUNS, strands: made });
  }
}
