/**
 * The WebGPU engine in real Chromium (WebGPU on SwiftShader): physical coverage,
 * bit-identical repeats, the back-lit rim, hair shadows on the head, the fallback
 * to WebGL2 and `coif render --engine`.
 */
import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { PNG } from 'pngjs';
import { openRenderPage, type RenderReply } from '../../src/cli/render-page-host.ts';
import { requireChromium } from '../../src/cli/find-chromium.ts';
import type { RenderRequest } from '../../src/render/render-request.ts';
import { ROOT_WIDTH_CM } from '../../src/io/strand-export.ts';
import { startApp } from '../browser/app-harness.ts';
import { coif, fails } from '../cli/run-coif.ts';

const OUT = 'test-output';
interface Image { width: number; height: number; data: Buffer; reply: RenderReply }

const luma = (im: Image, i: number) => 0.2126 * im.data[i * 4] + 0.7152 * im.data[i * 4 + 1] + 0.0722 * im.data[i * 4 + 2];
const mean = (xs: number[]) => xs.reduce((a, b) => a + b, 0) / Math.max(1, xs.length);
/** Display colour (0..255) back to light, the inverse of the engines' display curve. */
const light = (v: number) => -Math.log(1 - Math.min(0.999, v / 255) ** 2.2) / 1.3;

/**
 * A flat sheet facing +z: `perCm` vertical strands per cm over 8 × 8 cm, each at
 * a seeded random x (as hair lies, not on a grid), as the render page takes strands.
 */
function sheet(perCm: number): RenderRequest['strands'] {
  const count = Math.round(8 * perCm), n = 9;
  const points = new Float32Array(count * n * 3), offsets = new Uint32Array(count + 1);
  let seed = 12345;
  for (let s = 0; s < count; s++) {
    seed = (Math.imul(seed, 1103515245) + 12345) >>> 0;
    const x = -4 + 8 * (seed / 2 ** 32);
    offsets[s + 1] = (s + 1) * n;
    for (let k = 0; k < n; k++) points.set([x, 4 - k, 0], (s * n + k) * 3);
  }
  return { points: Buffer.from(points.buffer).toString('base64'), offsets: Buffer.from(offsets.buffer).toString('base64') };
}

describe('the WebGPU engine', () => {
  let host: Awaited<ReturnType<typeof openRenderPage>>;
  async function render(name: string, req: RenderRequest): Promise<Image> {
    const reply = await host.render({ engine: 'webgpu', ...req });
    expect(reply.notices).toEqual([]);
    expect(reply.engine).toBe(req.engine ?? 'webgpu');
    const png = new PNG({ width: reply.width, height: reply.height });
    png.data = Buffer.from(reply.pixels, 'base64');
    writeFileSync(`${OUT}/webgpu-${name}.png`, PNG.sync.write(png));
    return { width: reply.width, height: reply.height, data: png.data, reply };
  }
  const scene: RenderRequest = { hairs: 20_000, settings: { width: 160, height: 160, filter: 2 } };

  beforeAll(async () => {
    mkdirSync(OUT, { recursive: true });
    host = await openRenderPage(requireChromium());
  });
  afterAll(async () => { await host?.close(); });

  it('gives a sheet of thin strands the opacity of its density and width, at every filter', async () => {
    // 80 µm strands seen 40 cm away: about 0.07 of a pixel each, several to a pixel.
    const view = { camera: { position: [0, 0, 40] as [number, number, number], target: [0, 0, 0] as [number, number, number], fov: 20 }, tipWidth: 1, shadows: false };
    for (const [perCm, filter] of [[40, 1], [40, 4], [120, 2]] as const) {
      const req: RenderRequest = { strands: sheet(perCm), noHead: true, settings: { ...view, width: 96, height: 96, filter } };
      const dark = await render(`sheet-${perCm}-${filter}-dark`, { ...req, settings: { ...req.settings, background: [0.2, 0.2, 0.2] } });
      const bright = await render(`sheet-${perCm}-${filter}-bright`, { ...req, settings: { ...req.settings, background: [0.8, 0.8, 0.8] } });
      // Over two backgrounds, the light let through is (1 - opacity) times their difference, whatever the hair's colour.
      const through: number[] = [];
      for (let y = 24; y < 72; y++) for (let x = 24; x < 72; x++) {
        const i = (y * 96 + x) * 4 + 1;
        through.push((light(bright.data[i]) - light(dark.data[i])) / (light(0.8 * 255) - light(0.2 * 255)));
      }
      const opacity = 1 - mean(through);
      // Strands at independent positions: 1 - exp(-density x width) (REFERENCE, analytic coverage).
      const want = 1 - Math.exp(-perCm * ROOT_WIDTH_CM);
      expect(Math.abs(opacity - want) / want, `${perCm} strands per cm, filter ${filter}: opacity ${opacity.toFixed(3)}, want ${want.toFixed(3)}`).toBeLessThan(0.05);
    }
  });

  it('gives the same pixels bit for bit on a repeat from fresh light maps', async () => {
    const a = await render('repeat', scene);
    const b = await render('repeat-again', { ...scene, freshMaps: true });
    expect(b.data.equals(a.data)).toBe(true);
    expect(a.reply.passes.map((p) => p.pass)).toEqual(['geometry', 'light maps', 'head', 'hair', 'filter']);
  });

  it('hair shadows the head, and itself', async () => {
    const unshadowed = { ...scene.settings, shadows: false };
    const baldOff = await render('bald-off', { ...scene, bald: true, settings: unshadowed });
    const baldOn = await render('bald', { ...scene, bald: true });
    const on = await render('shadows-on', scene);
    const off = await render('shadows-off', { ...scene, settings: unshadowed });
    const background = baldOff.data[0];
    const hair: number[] = [], skin: number[] = [];
    for (let i = 0; i < on.width * on.height; i++) {
      if (Math.abs(baldOff.data[i * 4] - background) <= 2) continue;
      // Head pixels that the hair leaves uncovered, and hair.
      if (Math.abs(luma(baldOff, i) - luma(off, i)) < 3) skin.push(i); else hair.push(i);
    }
    expect(hair.length).toBeGreaterThan(on.width * on.height * 0.05);
    // The same shadows on but the hair gone: the difference on the skin is the hair's shadow.
    const shaded = skin.filter((i) => luma(on, i) < luma(baldOn, i) - 4);
    expect(shaded.length).toBeGreaterThan(skin.length * 0.03);
    expect(mean(skin.map((i) => luma(on, i)))).toBeLessThan(mean(skin.map((i) => luma(baldOn, i))) - 1);
    expect(mean(hair.map((i) => luma(on, i)))).toBeLessThan(mean(hair.map((i) => luma(off, i))) - 3);
  });

  it('lights the rim from behind: the back light brightens the silhouette', async () => {
    const back = { direction: [0, 0.25, -1] as [number, number, number], color: [1, 0.95, 0.85] as [number, number, number], intensity: 1.8, shadows: true };
    const front = { direction: [0, 0.3, 1] as [number, number, number], color: [0.7, 0.75, 0.85] as [number, number, number], intensity: 0.2, shadows: false };
    const view = { ...scene.settings, camera: { position: [0, 0, 80] as [number, number, number], target: [0, -1, 0] as [number, number, number], fov: 35 } };
    const lit = await render('rim-backlit', { ...scene, settings: { ...view, lights: [back, front] } });
    const unlit = await render('rim-front-only', { ...scene, settings: { ...view, lights: [front] } });
    const bald = await render('rim-bald', { ...scene, bald: true, settings: { ...view, lights: [back, front] } });
    const { width: w, height: h } = lit;
    const background = lit.data[0];
    const isBackground = (i: number) => Math.abs(unlit.data[i * 4] - background) <= 2 && Math.abs(lit.data[i * 4] - background) <= 2;
    // The silhouette's hair: pixels beside the background that differ from the bald head's.
    const rim: number[] = [];
    for (let y = 1; y < h - 1; y++) for (let x = 1; x < w - 1; x++) {
      const i = y * w + x;
      if (!isBackground(i) && [i - 1, i + 1, i - w, i + w].some(isBackground) && Math.abs(luma(lit, i) - luma(bald, i)) > 3) rim.push(i);
    }
    expect(rim.length).toBeGreaterThan(100);
    // Light through the hair (TT) toward the camera: the back light brightens the rim by a quarter at least.
    expect(mean(rim.map((i) => luma(lit, i)))).toBeGreaterThan(1.25 * mean(rim.map((i) => luma(unlit, i))));
  });
});

describe('engines', () => {
  it('auto falls back to WebGL2 with a notice where the browser gives no WebGPU adapter', async () => {
    // The app's test browser runs without the WebGPU flags.
    const app = await startApp();
    try {
      const page = await app.open('render.html');
      await page.waitForFunction(() => (window as unknown as { coifRenderReady?: boolean }).coifRenderReady, undefined, { timeout: 60_000 });
      const reply = await page.evaluate((q) => (window as unknown as { coifRender: { render(q: object): Promise<RenderReply> } }).coifRender.render(q),
        { engine: 'auto', hairs: 6000, settings: { width: 48, height: 48, filter: 1 } });
      expect(reply.engine).toBe('webgl');
      expect(reply.notices).toEqual(['this browser gives no WebGPU adapter: drawing with WebGL2']);
    } finally {
      await app.close();
    }
  });

  it('coif render --engine webgpu writes the default groom, and --engine webgl still does', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'coif-engine-'));
    const images: PNG[] = [];
    for (const engine of ['webgpu', 'webgl']) {
      const out = join(dir, `${engine}.png`);
      const { stdout } = await coif('render', '-o', out, '--engine', engine, '--size', '96', '--filter', '1', '--json');
      expect(JSON.parse(stdout)).toMatchObject({ engine, width: 96, height: 96 });
      const png = PNG.sync.read(readFileSync(out));
      writeFileSync(`${OUT}/webgpu-cli-${engine}.png`, readFileSync(out));
      images.push(png);
    }
    // Both show the head and hair over the background, in the same place.
    const covered = (p: PNG) => {
      let n = 0, x = 0, y = 0;
      for (let i = 0; i < p.data.length; i += 4) if (Math.abs(p.data[i] - p.data[0]) > 20) { n++; x += (i / 4) % 96; y += Math.floor(i / 4 / 96); }
      return { n, x: x / n, y: y / n };
    };
    const [gpu, gl] = images.map(covered);
    for (const c of [gpu, gl]) expect(c.n).toBeGreaterThan(96 * 96 * 0.1);
    expect(Math.hypot(gpu.x - gl.x, gpu.y - gl.y)).toBeLessThan(3);
    expect((await fails('render', '-o', join(dir, 'x.png'), '--engine', 'vulkan')).stderr).toMatch(/--engine must be one of auto, webgpu, webgl \(got "vulkan"\)/);
  }, 400_000);
});
