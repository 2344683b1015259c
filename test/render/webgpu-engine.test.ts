/**
 * The WebGPU engine in real Chromium (WebGPU on SwiftShader): physical coverage,
 * anti-aliasing against a 16x16 reference, bit-identical repeats, the back-lit rim, hair shadows on the head and the fallback
 * to WebGL2, which draws the default groom in the same place (`coif render`'s options are tested with the command, in test/cli/render-command.test.ts).
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { PNG } from 'pngjs';
import { openRenderPage, type RenderReply } from '../../src/cli/render-page-host.ts';
import { requireChromium } from '../../src/cli/find-chromium.ts';
import type { RenderRequest } from '../../src/render/render-request.ts';
import { ROOT_WIDTH_CM } from '../../src/io/strand-export.ts';
import { startApp } from '../browser/app-harness.ts';

const OUT = 'test-output';
interface Image { width: number; height: number; data: Buffer; reply: RenderReply }

const luma = (im: Image, i: number) => 0.2126 * im.data[i * 4] + 0.7152 * im.data[i * 4 + 1] + 0.0722 * im.data[i * 4 + 2];
const mean = (xs: number[]) => xs.reduce((a, b) => a + b, 0) / Math.max(1, xs.length);
const meanAbsDiff = (a: Float64Array, b: Float64Array) => mean([...a].map((v, i) => Math.abs(v - b[i])));
/** Display colour (0..255) back to light, the inverse of the engines' display curve. */
const light = (v: number) => -Math.log(1 - Math.min(0.999, v / 255) ** 2.2) / 1.3;

interface Layer { left: number; width: number; z: number; thickness: number }

/**
 * Sheets facing +z: `perCm` strands per cm, 8 cm tall, each at a seeded random x
 * (as hair lies, not on a grid), vertical or leaning `slope` cm across per cm
 * down, as the render page takes strands. Each of `layers` spans x from `left`
 * over `width` cm, its strands at seeded depths from `z` to `thickness` cm behind.
 */
function sheet(perCm: number, slope = 0, layers: Layer[] = [{ left: -4, width: 8, z: 0, thickness: 0 }]): RenderRequest['strands'] {
  const n = 9, counts = layers.map((l) => Math.round(l.width * perCm)), count = counts.reduce((a, b) => a + b, 0);
  const points = new Float32Array(count * n * 3), offsets = new Uint32Array(count + 1);
  let seed = 12345, s = 0;
  const random = () => (seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 2 ** 32;
  layers.forEach((layer, j) => {
    for (let c = 0; c < counts[j]; c++, s++) {
      const x = layer.left + layer.width * random();
      const z = layer.thickness > 0 ? layer.z - layer.thickness * random() : layer.z;
      offsets[s + 1] = (s + 1) * n;
      for (let k = 0; k < n; k++) points.set([x + slope * (k - 4), 4 - k, z], (s * n + k) * 3);
    }
  });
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

  it('anti-aliases thin strands and the edge of a sheet at every filter (analytic coverage), better than the 4x4 of WebGL does, against a 16x16 reference', async () => {
    // Sparse leaning strands about 0.1 pixel wide, 0.7 pixel apart, and the sheet's edge in view: the aliasing cases.
    const view = { camera: { position: [3, 0, 10] as [number, number, number], target: [3, 0, 0] as [number, number, number], fov: 20 }, tipWidth: 1, shadows: false };
    const N = 48;
    /** Opacity per pixel, from the light let through over two backgrounds (whatever the hair's colour), averaged over blocks of `block`². */
    async function opacity(name: string, req: RenderRequest, block: number): Promise<Float64Array> {
      const at = async (bg: number) => render(`aa-${name}-${bg}`, { ...req, settings: { ...req.settings, background: [bg, bg, bg] } });
      const dark = await at(0.2), bright = await at(0.8);
      const out = new Float64Array(N * N), w = dark.width;
      for (let y = 0; y < w; y++) for (let x = 0; x < w; x++) {
        const i = (y * w + x) * 4 + 1;
        out[Math.floor(y / block) * N + Math.floor(x / block)] += (1 - (light(bright.data[i]) - light(dark.data[i])) / (light(0.8 * 255) - light(0.2 * 255))) / block ** 2;
      }
      return out;
    }
    const strands = sheet(20, 0.4);
    const errors: Record<string, number> = {};
    for (const engine of ['webgpu', 'webgl'] as const) {
      const req = (size: number, filter: 1 | 2 | 4, strandWidth: number): RenderRequest => ({ engine, strands, noHead: true, settings: { ...view, width: size, height: size, filter, strandWidth } });
      // The reference: 4x4 supersampling of an image 4x the size, averaged over 4x4 blocks (16x16 samples a pixel), the
      // engine's own: the two engines model a strand differently (WebGL a line of strandWidth pixels and strandOpacity),
      // so against one reference the other's error would be that difference, not aliasing. strandWidth is in output
      // pixels: 4x at 4x the size is the same strand.
      const reference = await opacity(`${engine}-reference`, req(N * 4, 4, 1), 4);
      errors[`${engine} 4x4`] = meanAbsDiff(await opacity(`${engine}-4`, req(N, 4, 0.25), 1), reference);
      if (engine === 'webgpu') errors['webgpu 1x1'] = meanAbsDiff(await opacity(`${engine}-1`, req(N, 1, 0.25), 1), reference);
    }
    console.log('mean |opacity - 16x16 reference|:', JSON.stringify(Object.fromEntries(Object.entries(errors).map(([k, v]) => [k, +v.toFixed(4)]))));
    // A strand's coverage of a pixel is its area there whatever the filter (which supersamples the head only),
    // close to the reference's and well under the aliasing of WebGL's 4x4.
    expect(errors['webgpu 1x1']).toBe(errors['webgpu 4x4']);
    expect(errors['webgpu 4x4']).toBeLessThan(0.025);
    expect(errors['webgpu 4x4']).toBeLessThan(errors['webgl 4x4'] / 4);
  }, 300_000);

  it("anti-aliases the head's edge, and the hair that passes behind it, with the filter", async () => {
    // A dense sheet behind the head: its edge cuts the hair, and elsewhere the background.
    const N = 64;
    const strands = sheet(300, 0, [{ left: -20, width: 40, z: -15, thickness: 0 }]);
    const req = (size: number, filter: 1 | 4): RenderRequest => ({ strands, settings: { camera: { position: [0, 2, 60], target: [0, 2, 0], fov: 30 }, shadows: false, width: size, height: size, filter } });
    /** Light per pixel (green), averaged over blocks of `block`², and its range in each block. */
    const lightOf = (im: Image, block: number) => {
      const mean = new Float64Array(N * N), lo = new Float64Array(N * N).fill(Infinity), hi = new Float64Array(N * N).fill(-Infinity);
      for (let y = 0; y < im.height; y++) for (let x = 0; x < im.width; x++) {
        const b = Math.floor(y / block) * N + Math.floor(x / block), v = light(im.data[(y * im.width + x) * 4 + 1]);
        mean[b] += v / block ** 2; lo[b] = Math.min(lo[b], v); hi[b] = Math.max(hi[b], v);
      }
      return { mean, range: hi.map((h, b) => h - lo[b]) };
    };
    const reference = lightOf(await render('head-edge-reference', req(N * 4, 4)), 4);
    // The edges: pixels whose 16x16 samples differ by a third of the image's light or more.
    const edges = [...reference.range.keys()].filter((b) => reference.range[b] > 0.3 * Math.max(...reference.mean));
    const error = async (filter: 1 | 4) => {
      const { mean: m } = lightOf(await render(`head-edge-${filter}`, req(N, filter)), 1);
      return mean(edges.map((b) => Math.abs(m[b] - reference.mean[b])));
    };
    const e1 = await error(1), e4 = await error(4);
    console.log(`head's edge (${edges.length} pixels), mean |light - 16x16 reference|: 1x1 ${e1.toFixed(4)}, 4x4 ${e4.toFixed(4)}`);
    expect(e4).toBeLessThan(0.75 * e1);
  }, 300_000);

  it('draws hair of less melanin brighter under the same light (the settings coif render\'s --melanin gives)', async () => {
    const dark = await render('melanin-dark', { ...scene, settings: { ...scene.settings, melanin: 0.9, redness: 0 } });
    const blond = await render('melanin-blond', { ...scene, settings: { ...scene.settings, melanin: 0.2, redness: 0.3 } });
    // The hair: the pixels the two melanins tell apart (the head and the backdrop are the same in both).
    const hair = [...Array(dark.width * dark.height).keys()].filter((i) => Math.abs(luma(dark, i) - luma(blond, i)) > 8);
    expect(hair.length).toBeGreaterThan(dark.width * dark.height * 0.05);
    expect(mean(hair.map((i) => luma(blond, i)))).toBeGreaterThan(1.5 * mean(hair.map((i) => luma(dark, i))));
  });

  it('draws the default groom where WebGL draws it, from the same settings (camera, size, backdrop)', async () => {
    const settings = { width: 64, height: 64, filter: 1 as const, background: [0.125, 0.25, 0.375] as [number, number, number] };
    const [gpu, gl] = [await render('same-place', { ...scene, settings }), await render('same-place-webgl', { ...scene, engine: 'webgl', settings })];
    // The head and hair over the backdrop: how much of the image, and its centre.
    const covered = (im: Image) => {
      let n = 0, x = 0, y = 0;
      for (let i = 0; i < im.width * im.height; i++) {
        if (![0, 1, 2].some((c) => Math.abs(im.data[i * 4 + c] - im.data[c]) > 20)) continue;
        n++; x += i % im.width; y += Math.floor(i / im.width);
      }
      return { n, x: x / n, y: y / n };
    };
    const [a, b] = [covered(gpu), covered(gl)];
    for (const c of [a, b]) expect(c.n).toBeGreaterThan(64 * 64 * 0.1);
    expect(Math.hypot(a.x - b.x, a.y - b.y)).toBeLessThan(2);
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

  it('lets a thin outer layer of hair keep its light, and shadows the hair behind it', async () => {
    // Lit from the front and right (45°); strands spread 0.5 cm deep, within the maps' first layer (0.6 cm).
    const key = { direction: [1, 0, 1] as [number, number, number], color: [1, 1, 1] as [number, number, number], intensity: 1, shadows: true };
    const settings = { camera: { position: [0, 0, 40] as [number, number, number], target: [0, 0, 0] as [number, number, number], fov: 20 }, tipWidth: 1, width: 96, height: 96, filter: 2 as const, background: [0, 0, 0] as [number, number, number], lights: [key] };
    const brightness = (im: Image, fromCm: number, toCm: number) => {
      // Screen x in cm at the sheets (14 cm across the frame), rows over the middle 6 cm.
      const xs: number[] = [];
      for (let y = 14; y < 82; y++) for (let x = 0; x < im.width; x++) {
        const cm = (x + 0.5) / im.width * 14 - 7;
        if (cm >= fromCm && cm <= toCm) xs.push(light(luma(im, y * im.width + x)));
      }
      return mean(xs);
    };
    const ratio = async (name: string, layers: Layer[], from: number, to: number) => {
      const req = (shadows: boolean): RenderRequest => ({ strands: sheet(40, 0, layers), noHead: true, settings: { ...settings, shadows } });
      return brightness(await render(`${name}-on`, req(true)), from, to) / brightness(await render(`${name}-off`, req(false)), from, to);
    };
    const outer = { left: -4, width: 8, z: 0, thickness: 0.5 };
    const single = await ratio('one-layer', [outer], -3, 3);
    // A layer over the right half, 3 cm in front of a full one: its shadow falls 3 cm left, on the back layer's left half.
    const behind = await ratio('layer-behind', [{ ...outer, left: 0, width: 4 }, { ...outer, z: -3 }], -2.3, -0.5);
    console.log('shadows on / off: one thin layer', single.toFixed(3), 'behind another', behind.toFixed(3));
    expect(single).toBeGreaterThan(0.97);
    expect(behind).toBeLessThan(0.85);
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
});

