/**
 * Benchmark of hair physics (issue 16) on the default hair of the mannequin and
 * the Lee Perry-Smith scan: how it drapes (spikes, face covered; drape-metrics.ts)
 * and the time each measurement takes. One JSON object per line: {"case", "ms"
 * (median over the runs), "runs", and the case's values}. Run: npm run bench:physics
 */
import { FACE_OVAL, faceCoverage, faceRaster, spikeShare } from '../src/core/drape-metrics.ts';
import { defaultHairs, type DefaultHair } from './default-hair.ts';

const RUNS = Number(process.env.BENCH_RUNS ?? 5);

/** A row: `measure` is timed RUNS times and its last values are printed. */
interface BenchCase {
  name: string;
  measure(): Record<string, number>;
}

const round = (x: number, digits: number) => Math.round(x * 10 ** digits) / 10 ** digits;
const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const emit = (o: Record<string, unknown>) => process.stdout.write(JSON.stringify(o) + '\n');

/** The drape of one head's hair; each call builds what it needs (the head's BVH, the face seen from the front) itself. */
const drapeCases = ({ name, head, strands }: DefaultHair, hair: string): BenchCase[] => [
  { name: `spikes ${name}${hair}`, measure: () => ({ share: round(spikeShare(head, strands), 4), strands: strands.strandCount }) },
  // The words read literally (a spike drops less than 35° below the horizontal), for comparison.
  { name: `spikes 35° ${name}${hair}`, measure: () => ({ share: round(spikeShare(head, strands, undefined, 35), 4), strands: strands.strandCount }) },
  { name: `face covered ${name}${hair}`, measure: () => ({ share: round(faceCoverage(head, strands, faceRaster(head, undefined, FACE_OVAL)), 4), strands: strands.strandCount }) },
  { name: `eyes nose mouth covered ${name}${hair}`, measure: () => ({ share: round(faceCoverage(head, strands), 4), strands: strands.strandCount }) },
];

// The paper's hair (not draped, as before issue 16) beside the default, draped hair.
const cases: BenchCase[] = [
  ...(await defaultHairs({ settleSteps: 0 })).flatMap((h) => drapeCases(h, ' undraped')),
  ...(await defaultHairs()).flatMap((h) => drapeCases(h, '')),
];
for (const c of cases) {
  c.measure(); // warm-up: JIT
  const times: number[] = [];
  let values: Record<string, number> = {};
  for (let r = 0; r < RUNS; r++) {
    const t = performance.now();
    values = c.measure();
    times.push(performance.now() - t);
  }
  emit({ case: c.name, ms: round(median(times), 1), runs: RUNS, ...values });
}
