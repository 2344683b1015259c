/**
 * Loopback latency of the tracker path: a paired device's head pose, sent
 * through the server's relay, to the head turned in the page (and to the next
 * animation frame, which draws it). The device sends 100 poses a second, as a
 * rotor would; both ends read the same clock (ms since the epoch, sub-ms).
 * Cases with the default hair drawn (SwiftShader here; COIF_GPU=1 leaves the
 * GPU to Chromium) and with it hidden, which leaves the transport and input
 * path alone. One JSON object per line: case, ms (median), p99, runs.
 * Run: npm run bench (or tsx bench/tracker.bench.ts)
 */
import { chromium } from 'playwright-core';
import type { AddressInfo } from 'node:net';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { build } from 'vite';
import { WebSocket } from 'ws';
import { createStaticServer } from '../src/server/static-server.ts';
import { requireChromium } from '../src/cli/find-chromium.ts';
import { createTrackerRelay } from '../src/server/tracker-relay.ts';

const POSES = Number(process.env.BENCH_POSES ?? 500);
const quantile = (xs: number[], q: number) => { const s = [...xs].sort((a, b) => a - b); return s[Math.min(s.length - 1, Math.floor(s.length * q))]; };
const emit = (o: Record<string, unknown>) => process.stdout.write(JSON.stringify(o) + '\n');
const round = (x: number) => Math.round(x * 100) / 100;
type Coif = {
  state(): { busy: boolean; hairFrames: number; strands: number };
  pairing(): { code: string | null };
  trackerLatency(): { pose: number[]; frame: number[] };
  setHairVisible(v: boolean): void;
};

const outDir = mkdtempSync(join(tmpdir(), 'coif-bench-'));
await build({ logLevel: 'warn', build: { outDir, emptyOutDir: true } });
const server = createStaticServer(outDir);
const relay = createTrackerRelay({ log: () => {} });
relay.attach(server);
await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
const port = (server.address() as AddressInfo).port;
const gpu = process.env.COIF_GPU === '1';
const browser = await chromium.launch({ executablePath: requireChromium(), args: gpu ? ['--ignore-gpu-blocklist'] : ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'] });
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(`http://127.0.0.1:${port}/`);
  await page.waitForFunction(() => { const c = (window as unknown as { coif?: Coif }).coif; return !!c && !c.state().busy && c.state().hairFrames >= 1 && !!c.pairing().code; }, undefined, { timeout: 300_000, polling: 50 });
  const strands = await page.evaluate(() => (window as unknown as { coif: Coif }).coif.state().strands);
  const code = await page.evaluate(() => (window as unknown as { coif: Coif }).coif.pairing().code);
  const device = new WebSocket(`ws://127.0.0.1:${port}/relay`);
  await new Promise((r) => device.once('open', r));
  device.send(JSON.stringify({ type: 'hello', code, name: 'latency bench' }));
  await new Promise((r) => device.once('message', r));

  for (const hair of [true, false]) {
    await page.evaluate((v) => (window as unknown as { coif: Coif }).coif.setHairVisible(v), hair);
    const before = await page.evaluate(() => (window as unknown as { coif: Coif }).coif.trackerLatency().pose.length);
    for (let i = 0; i < POSES; i++) {
      const a = (i / POSES) * Math.PI;
      device.send(JSON.stringify({ type: 'pose', role: 'head', sensor: 'rotor', t: performance.timeOrigin + performance.now(), q: [0, Math.sin(a / 2), 0, Math.cos(a / 2)] }));
      await new Promise((r) => setTimeout(r, 10));
    }
    await new Promise((r) => setTimeout(r, 3000));
    const { pose, frame } = await page.evaluate(() => (window as unknown as { coif: Coif }).coif.trackerLatency());
    const p = pose.slice(before), f = frame.slice(before);
    const what = hair ? `${strands} strands drawn` : 'hair hidden';
    emit({ case: `tracker message to head pose in the page, ${what}`, ms: round(quantile(p, 0.5)), p99: round(quantile(p, 0.99)), runs: p.length, gpu });
    emit({ case: `tracker message to the frame that shows it, ${what}`, ms: round(quantile(f, 0.5)), p99: round(quantile(f, 0.99)), runs: f.length, gpu });
  }
  device.close();
} finally {
  await browser.close();
  relay.close();
  server.close();
}
