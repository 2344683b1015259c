/**
 * The editor in headless Chromium (SwiftShader here; COIF_GPU=1 leaves the GPU
 * to Chromium) at the default 80,000 strands, 1280x800: the viewport's full
 * frame at rest and its frame while the view orbits (fewer strands), and a comb
 * stroke's sample from the pointer to the hair drawn again. One JSON object per
 * line: case, ms (median), runs. Run: npm run bench:app
 */
import { chromium } from 'playwright-core';
import type { AddressInfo } from 'node:net';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { build } from 'vite';
import { createStaticServer } from '../src/server/static-server.ts';
import { requireChromium } from '../src/cli/find-chromium.ts';

const RUNS = Number(process.env.BENCH_RUNS ?? 7);
const median = (xs: number[]) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
const emit = (o: Record<string, unknown>) => process.stdout.write(JSON.stringify(o) + '\n');
type Coif = { state(): { busy: boolean; hairFrames: number; strands: number; fullFrameMs: number }; nearestNode(x: number, y: number, z: number): number[]; project(x: number, y: number, z: number): [number, number] };

const outDir = mkdtempSync(join(tmpdir(), 'coif-bench-'));
await build({ logLevel: 'warn', build: { outDir, emptyOutDir: true } });
const server = createStaticServer(outDir);
await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
const gpu = process.env.COIF_GPU === '1';
const browser = await chromium.launch({ executablePath: requireChromium(), args: gpu ? ['--ignore-gpu-blocklist'] : ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'] });
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(`http://127.0.0.1:${(server.address() as AddressInfo).port}/`);
  const settled = () => page.waitForFunction(() => { const s = (window as unknown as { coif?: Coif }).coif?.state(); return !!s && !s.busy && s.hairFrames >= 1; }, undefined, { timeout: 300_000, polling: 50 });
  await settled();
  const strands = await page.evaluate(() => (window as unknown as { coif: Coif }).coif.state().strands);
  // Three animation frames: the one drawn after the input, and the GPU done with it.
  const frames = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => requestAnimationFrame(r)))));

  const rest: number[] = [], orbit: number[] = [];
  for (let k = 0; k < RUNS; k++) {
    // Counted before the key: the full frame that follows the reduced ones may come within the orbit's frames.
    const before = await page.evaluate(() => (window as unknown as { coif: Coif }).coif.state().hairFrames);
    const t = performance.now();
    await page.keyboard.press('ArrowLeft');
    await frames();
    orbit.push(performance.now() - t);
    // The view rests: a full frame follows the reduced ones.
    await page.waitForFunction((n) => (window as unknown as { coif: Coif }).coif.state().hairFrames !== n, before, { polling: 10, timeout: 120_000 });
    // The view times its own full frames (it waits for the GPU on them).
    rest.push(await page.evaluate(() => (window as unknown as { coif: Coif }).coif.state().fullFrameMs));
  }
  emit({ case: `viewport frame while orbiting, ${strands} strands, 1280x800`, ms: Math.round(median(orbit)), runs: RUNS, gpu });
  emit({ case: `viewport full frame at rest, ${strands} strands, 1280x800`, ms: Math.round(median(rest)), runs: RUNS, gpu });

  // A comb stroke: each pointer move until the worker has applied it and the hair is back on screen.
  const at = async (x: number, y: number, z: number) => page.evaluate(([x, y, z]) => { const c = (window as unknown as { coif: Coif }).coif; const n = c.nearestNode(x, y, z); return c.project(n[0], n[1], n[2]); }, [x, y, z]);
  const a = await at(-6, 16, 8), b = await at(8, 10, -6);
  await page.mouse.move(a[0], a[1]);
  await page.mouse.down();
  const samples: number[] = [];
  for (let k = 1; k <= RUNS + 1; k++) {
    const t = performance.now();
    await page.mouse.move(a[0] + ((b[0] - a[0]) * k) / (RUNS + 1), a[1] + ((b[1] - a[1]) * k) / (RUNS + 1));
    await page.waitForFunction(() => !(window as unknown as { coif: Coif }).coif.state().busy, undefined, { polling: 10 });
    await frames();
    // The first move starts the stroke as well.
    if (k > 1) samples.push(performance.now() - t);
  }
  await page.mouse.up();
  emit({ case: 'comb stroke sample, pointer to hair on screen', ms: Math.round(median(samples)), runs: samples.length, gpu });
} finally {
  await browser.close();
  server.close();
}
