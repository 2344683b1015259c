/**
 * The dataset's per-view maps (src/render/strand-maps.ts) of the default hair
 * (bench/default-hair.ts) at 512x512 on one core: the orientation, depth and
 * mask maps from the render's default camera and from behind, then their PNG
 * encodings. One JSON object per line: case, ms (median wall), cpuMs (median
 * CPU), runs, strands, segments, triangles, hairPixels.
 * Run: npx tsx bench/strand-maps.bench.ts
 */
import { defaultHairs } from './default-hair.ts';
import { FINAL } from '../src/render/render-settings.ts';
import { depthPng, maskPng, orientationPng, strandMaps, type MapCamera, type StrandMaps } from '../src/render/strand-maps.ts';

const RUNS = Number(process.env.BENCH_RUNS ?? 7);
const SIZE = 512;
const median = (xs: number[]) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
const round = (x: number) => Math.round(x * 10) / 10;
const emit = (o: Record<string, unknown>) => process.stdout.write(JSON.stringify(o) + '\n');
/** Median wall and CPU (this process's user time: what the run costs on a machine others share) ms over RUNS, after a warm-up. */
function time(f: () => void): { ms: number; cpuMs: number } {
  f();
  const ms: number[] = [], cpu: number[] = [];
  for (let r = 0; r < RUNS; r++) {
    const t = performance.now(), c = process.cpuUsage().user;
    f();
    ms.push(performance.now() - t);
    cpu.push((process.cpuUsage().user - c) / 1000);
  }
  return { ms: round(median(ms)), cpuMs: round(median(cpu)) };
}

const views: [string, MapCamera][] = [['front', FINAL.camera], ['back', { position: [-42, 4, -78], target: [0, -3, 0], fov: 35 }]];
for (const { name, head, strands } of await defaultHairs()) {
  const size = { strands: strands.strandCount, segments: strands.pointCount - strands.strandCount, triangles: head.indices.length / 3 };
  let maps: StrandMaps | undefined;
  for (const [view, camera] of views) {
    const times = time(() => { maps = strandMaps(head, strands, camera, SIZE, SIZE); });
    let hair = 0;
    for (const h of maps!.hair) hair += h;
    emit({ case: `strand maps ${name} ${SIZE}x${SIZE} ${view}`, ...times, runs: RUNS, ...size, hairPixels: hair });
  }
  emit({ case: `strand maps ${name} ${SIZE}x${SIZE} png encodings`, ...time(() => { orientationPng(maps!); depthPng(maps!); maskPng(maps!); }), runs: RUNS });
}
