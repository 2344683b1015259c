/** The renderer in real Chromium (WebGL2 on SwiftShader): shadows, back-lighting, supersampling, determinism. */
import { mkdirSync, writeFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { PNG } from 'pngjs';
import type { Page } from 'playwright-core';
import { startApp, type AppHarness } from '../browser/app-harness.ts';

const OUT = 'test-output';
interface Image { width: number; height: number; data: Buffer }

async function render(page: Page, name: string, req: object): Promise<Image> {
  const r = await page.evaluate((q) => (window as unknown as { coifRender: { render(q: object): { width: number; height: number; pixels: string } } }).coifRender.render(q), req);
  const png = new PNG({ width: r.width, height: r.height });
  png.data = Buffer.from(r.pixels, 'base64');
  writeFileSync(`${OUT}/render-${name}.png`, PNG.sync.write(png));
  return { width: r.width, height: r.height, data: png.data };
}

const luma = (im: Image, i: number) => 0.2126 * im.data[i * 4] + 0.7152 * im.data[i * 4 + 1] + 0.0722 * im.data[i * 4 + 2];
const BACKGROUND = [0.16, 0.17, 0.2].map((c) => Math.round(255 * c));
const isBackground = (im: Image, i: number) => [0, 1, 2].every((k) => Math.abs(im.data[i * 4 + k] - BACKGROUND[k]) <= 2);
const mean = (xs: number[]) => xs.reduce((a, b) => a + b, 0) / Math.max(1, xs.length);

describe('the renderer', () => {
  let app: AppHarness;
  let page: Page;
  // The paper's hair (not draped), whose layers stand off the head: what these shading measures were made for.
  const paperHair = { format: 'coif-style', version: 4, head: { name: 'mannequin', vertices: 18500, triangles: 36996 }, params: { settleSteps: 0, faceClear: 0 }, operations: [] };
  const scene = { hairs: 20_000, style: { name: 'paper-hair.coif.json', text: JSON.stringify(paperHair) }, settings: { width: 200, height: 200, filter: 2 } };
  beforeAll(async () => {
    mkdirSync(OUT, { recursive: true });
    app = await startApp();
    page = await app.open('render.html');
    await page.waitForFunction(() => (window as unknown as { coifRenderReady?: boolean }).coifRenderReady, undefined, { timeout: 60_000 });
  });
  afterAll(async () => { await app?.close(); });

  it('writes exactly the size asked, the same image each time, with no black holes', async () => {
    const a = await render(page, 'size', { ...scene, settings: { width: 160, height: 96, filter: 2 } });
    expect([a.width, a.height, a.data.length]).toEqual([160, 96, 160 * 96 * 4]);
    // Again from scratch: light maps redrawn.
    const b = await render(page, 'size-again', { ...scene, freshMaps: true, settings: { width: 160, height: 96, filter: 2 } });
    expect(b.data.equals(a.data)).toBe(true);
    let black = 0;
    for (let i = 0; i < a.width * a.height; i++) if (a.data[i * 4] + a.data[i * 4 + 1] + a.data[i * 4 + 2] < 6 || a.data[i * 4 + 3] !== 255) black++;
    expect(black).toBe(0);
  });

  it('shadows darken the hair and the head under it', async () => {
    const bald = await render(page, 'bald', { ...scene, bald: true });
    const on = await render(page, 'shadows-on', scene);
    const off = await render(page, 'shadows-off', { ...scene, settings: { ...scene.settings, shadows: false } });
    const n = on.width * on.height;
    const hair: number[] = [], skin: number[] = [];
    for (let i = 0; i < n; i++) {
      if (isBackground(bald, i)) continue;
      // Head pixels that the hair leaves uncovered in both images.
      if (Math.abs(luma(bald, i) - luma(off, i)) < 3) skin.push(i); else hair.push(i);
    }
    expect(hair.length).toBeGreaterThan(n * 0.05);
    expect(mean(skin.map((i) => luma(on, i)))).toBeLessThan(mean(skin.map((i) => luma(off, i))) - 3);
    expect(mean(hair.map((i) => luma(on, i)))).toBeLessThan(mean(hair.map((i) => luma(off, i))) - 3);
  });

  it('lights the hair silhouette from behind: a halo brighter than the hair inside it', async () => {
    // The camera in front, the light behind the head.
    const view = { ...scene, lights: 'backlit', settings: { ...scene.settings, camera: { position: [0, 0, 80], target: [0, -1, 0], fov: 35 } } };
    const back = await render(page, 'backlit', view);
    const bald = await render(page, 'backlit-bald', { ...view, bald: true });
    const { width: w, height: h } = back;
    // Distance of each hair pixel to the background, by a few rounds of erosion.
    const depth = new Int32Array(w * h).fill(-1);
    for (let i = 0; i < w * h; i++) if (isBackground(back, i)) depth[i] = 0;
    for (let round = 1; round <= 8; round++) {
      for (let y = 1; y < h - 1; y++) for (let x = 1; x < w - 1; x++) {
        const i = y * w + x;
        if (depth[i] < 0 && [i - 1, i + 1, i - w, i + w].some((j) => depth[j] === round - 1)) depth[i] = round;
      }
    }
    const rim: number[] = [], inner: number[] = [];
    for (let i = 0; i < w * h; i++) {
      const isHair = Math.abs(luma(back, i) - luma(bald, i)) > 3;
      if (!isHair) continue;
      if (depth[i] >= 1 && depth[i] <= 2) rim.push(luma(back, i));
      else if (depth[i] < 0) inner.push(luma(back, i));
    }
    expect(rim.length).toBeGreaterThan(100);
    expect(inner.length).toBeGreaterThan(1000);
    expect(mean(rim)).toBeGreaterThan(1.3 * mean(inner));
    // The halo is light transmitted through the hair (Goldman's rho_transmit): without it the rim goes dark.
    const opaque = await render(page, 'backlit-no-transmit', { ...view, settings: { ...view.settings, transmit: 0 } });
    const rimOpaque: number[] = [];
    for (let i = 0; i < w * h; i++) if (depth[i] >= 1 && depth[i] <= 2 && Math.abs(luma(back, i) - luma(bald, i)) > 3) rimOpaque.push(luma(opaque, i));
    expect(mean(rimOpaque)).toBeLessThan(0.8 * mean(rim));
  });

  it('supersampling 4x4 has less edge aliasing than 1x1, against a finely sampled reference', async () => {
    // Strands 1/16 of a pixel of the 96-pixel image wide in all three (one line of the reference's 1536² hair image),
    // so that they differ in sampling only.
    const small = { hairs: 20_000, settings: { width: 96, height: 96, strandWidth: 1 / 16, camera: { position: [30, 0, 55], target: [0, -2, 0], fov: 35 } } };
    const one = await render(page, 'filter-1', { ...small, settings: { ...small.settings, filter: 1 } });
    const four = await render(page, 'filter-4', { ...small, settings: { ...small.settings, filter: 4 } });
    // The reference: 4x the size at 4x4, averaged down by 4 (16 x 16 samples a pixel).
    const big = await render(page, 'filter-ref', { ...small, settings: { ...small.settings, width: 384, height: 384, filter: 4, strandWidth: 1 / 4 } });
    const ref = new Float64Array(96 * 96);
    for (let y = 0; y < 384; y++) for (let x = 0; x < 384; x++) ref[(y >> 2) * 96 + (x >> 2)] += luma(big, y * 384 + x) / 16;
    // Hair over the backdrop only: the head is drawn at output size at every filter, so its own edge is the same in all.
    const bald = await render(page, 'filter-bald', { ...small, settings: { ...small.settings, filter: 1 }, bald: true });
    const clear = (i: number) => [-97, -96, -95, -1, 0, 1, 95, 96, 97].every((d) => i + d >= 0 && i + d < 96 * 96 && isBackground(bald, i + d));
    const pixels = [...Array(96 * 96).keys()].filter((i) => clear(i) && Math.abs(ref[i] - luma(bald, i)) > 2);
    expect(pixels.length).toBeGreaterThan(300);
    const error = (im: Image) => pixels.reduce((e, i) => e + Math.abs(luma(im, i) - ref[i]), 0) / pixels.length;
    expect(error(four)).toBeLessThan(0.75 * error(one));
  });
});
