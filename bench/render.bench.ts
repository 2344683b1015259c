/**
 * The paper's Table 1, side by side: 82,571 and 144,360 hairs at 512x512 with
 * 2x2 and 4x4 filters, shadows and back-lighting on, through the same renderer
 * in headless Chromium (WebGL2, SwiftShader on the CPU here, the GPU where there
 * is one: set COIF_GPU=1 to leave the GPU flags to Chromium). Then the
 * interactive preset at 82,571 hairs, 1280x720, as the view orbits (light maps
 * kept from the frame before), and a comb stroke's sample there (patched hair,
 * light maps redrawn). Last, the two engines, WebGPU and WebGL2, on the same
 * frames. Final frames redraw their maps. One JSON object per line:
 * case, ms (median frame), per-pass medians, and the paper's seconds.
 * Run: npm run bench:render
 */
import { openRenderPage } from '../src/cli/render-page-host.ts';
import { requireChromium } from '../src/cli/find-chromium.ts';
import type { RenderRequest } from '../src/render/render-request.ts';
import type { CombResult } from './rendered-shading-page.ts';

const RUNS = Number(process.env.BENCH_RUNS ?? 3);
const COMB_SAMPLES = Number(process.env.BENCH_RUNS ?? 7);
const PAPER_S: Record<string, number> = { '82571 2': 75, '82571 4': 120, '144360 2': 95, '144360 4': 140 };
const median = (xs: number[]) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
const emit = (o: Record<string, unknown>) => process.stdout.write(JSON.stringify(o) + '\n');

const host = await openRenderPage(requireChromium());
try {
  const cases: [string, RenderRequest, string | null][] = [];
  for (const hairs of [82_571, 144_360]) {
    for (const filter of [2, 4] as const) {
      cases.push([`final ${hairs} hairs 512x512 filter ${filter}x${filter}`, { preset: 'final', hairs, freshMaps: true, settings: { width: 512, height: 512, filter } }, `${hairs} ${filter}`]);
    }
  }
  // An orbiting view: the light maps of the previous frame still hold.
  cases.push(['interactive 82571 hairs 1280x720', { preset: 'interactive', hairs: 82_571 }, null]);
  // BENCH_ONLY=interactive runs the cases whose name contains it.
  for (const [name, request, paper] of cases.filter(([n]) => n.includes(process.env.BENCH_ONLY ?? ''))) {
    // The first frame compiles shaders and builds geometry; it is not counted.
    await host.render({ ...request, timePasses: true });
    const frames: number[] = [];
    const passes: Record<string, number[]> = {};
    let strands = 0, segments = 0;
    for (let r = 0; r < RUNS; r++) {
      const t = performance.now();
      const reply = await host.render({ ...request, timePasses: true });
      frames.push(performance.now() - t);
      for (const p of reply.passes) (passes[p.pass] ??= []).push(p.ms);
      strands = reply.strands; segments = reply.segments;
    }
    emit({
      case: name, ms: Math.round(median(frames)), s: Math.round(median(frames)) / 1000, runs: RUNS, strands, segments,
      passes: Object.fromEntries(Object.entries(passes).map(([k, v]) => [k, Math.round(median(v))])),
      ...(paper ? { paperS: PAPER_S[paper] } : {}),
    });
  }
  // A comb stroke in the view's rendered shading: each sample's patch, then the frame that shows it (bench/rendered-shading-page.ts).
  const combCase = 'interactive 1280x720, comb stroke sample in rendered shading';
  // BENCH_ONLY=comb runs both of its rows.
  if (combCase.includes(process.env.BENCH_ONLY ?? '')) {
    const page = await host.page.context().browser()!.newPage();
    await page.goto(new URL('bench/rendered-shading.html', host.page.url()).href);
    await page.waitForFunction(() => (window as unknown as { coifCombReady?: boolean }).coifCombReady, undefined, { timeout: 300_000 });
    const r = await page.evaluate((n) => (window as unknown as { coifComb: { comb(n: number): CombResult } }).coifComb.comb(n), COMB_SAMPLES);
    emit({ case: combCase, ms: Math.round(median(r.ms)), runs: r.ms.length, strands: r.strands, patchedStrands: r.patched });
    emit({ case: 'interactive 1280x720, comb stroke end in rendered shading (the whole hair again)', ms: Math.round(median(r.endMs)), runs: r.endMs.length, strands: r.strands, changedStrands: r.patched });
  }
  // The two engines in one run (timings on a shared machine compare only within a run): the default groom's
  // final frame (80,100 strands, studio lights, 512x512, 4x4, fresh light maps), the table's largest and the interactive preset.
  const engineCases: [string, RenderRequest][] = [
    ['final default groom 512x512 filter 4x4', { preset: 'final', freshMaps: true, settings: { width: 512, height: 512, filter: 4 } }],
    ['final 144360 hairs 512x512 filter 4x4', { preset: 'final', hairs: 144_360, freshMaps: true, settings: { width: 512, height: 512, filter: 4 } }],
    ['interactive 82571 hairs 1280x720', { preset: 'interactive', hairs: 82_571 }],
  ];
  for (const [name, request] of engineCases) {
    for (const engine of ['webgpu', 'webgl'] as const) {
      const label = `${name}, ${engine}`;
      if (!label.includes(process.env.BENCH_ONLY ?? '')) continue;
      await host.render({ ...request, engine, timePasses: true });
      const frames: number[] = [];
      const passes: Record<string, number[]> = {};
      let reply;
      for (let r = 0; r < RUNS; r++) {
        const t = performance.now();
        reply = await host.render({ ...request, engine, timePasses: true });
        frames.push(performance.now() - t);
        for (const p of reply.passes) (passes[p.pass] ??= []).push(p.ms);
      }
      emit({
        case: label, engine: reply!.engine, notices: reply!.notices, ms: Math.round(median(frames)), runs: RUNS, strands: reply!.strands,
        passes: Object.fromEntries(Object.entries(passes).map(([k, v]) => [k, Math.round(median(v))])),
      });
    }
  }
} finally {
  await host.close();
}
