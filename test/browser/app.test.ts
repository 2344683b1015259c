/** The real app in real Chromium: first frame, hair drawn, head loading and its errors. */
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { PNG } from 'pngjs';
import type { Page } from 'playwright-core';
import { startApp, waitForHair, type AppHarness } from './app-harness.ts';
import { LIGHT_DENSITY, reloadSaved, setDensity, state } from './page-steps.ts';
import { hasShared, LEE_PERRY_SMITH } from '../shared-assets.ts';

const OUT = 'test-output';

/** Pixels that differ by more than `threshold` in any channel, inside the canvas. */
function countDifferent(a: Buffer, b: Buffer, threshold = 24): number {
  const pa = PNG.sync.read(a), pb = PNG.sync.read(b);
  let n = 0;
  for (let i = 0; i < pa.data.length; i += 4) {
    if (Math.abs(pa.data[i] - pb.data[i]) > threshold || Math.abs(pa.data[i + 1] - pb.data[i + 1]) > threshold || Math.abs(pa.data[i + 2] - pb.data[i + 2]) > threshold) n++;
  }
  return n;
}

/** Share of pixels that are hair-coloured (dark, warm) in a region of the screenshot. */
function hairShare(png: Buffer, x0: number, y0: number, x1: number, y1: number): number {
  const p = PNG.sync.read(png);
  let hair = 0, total = 0;
  for (let y = y0; y < y1; y++) for (let x = x0; x < x1; x++) {
    const i = (y * p.width + x) * 4;
    const r = p.data[i], g = p.data[i + 1], b = p.data[i + 2];
    total++;
    if (r >= b + 8 && r + g + b < 300) hair++;
  }
  return hair / total;
}

/** Centre x and y of the topmost row of skin-coloured pixels, left of the panel (whose sliders are orange). */
function crownOf(png: Buffer): [number, number] {
  const p = PNG.sync.read(png);
  for (let y = 0; y < p.height; y++) {
    let sum = 0, n = 0;
    for (let x = 0; x < p.width * 0.65; x++) {
      const i = (y * p.width + x) * 4;
      if (p.data[i] > 150 && p.data[i] > p.data[i + 2] + 20) { sum += x; n++; }
    }
    if (n > 10) return [Math.round(sum / n), y];
  }
  throw new Error('no skin in the bald image');
}

describe('the viewer', () => {
  let app: AppHarness;
  let page: Page;
  beforeAll(async () => {
    mkdirSync(OUT, { recursive: true });
    app = await startApp();
    page = await app.open();
    await waitForHair(page);
  });
  afterAll(async () => { await app?.close(); });

  it('draws the mannequin with about 80,000 strands of hair', async () => {
    const s = await state(page);
    expect(s.head).toBe('mannequin');
    expect(s.strands).toBeGreaterThan(70_000);
    expect(s.strands).toBeLessThan(90_000);
    const status = await page.textContent('#status');
    expect(status).toContain(s.strands.toLocaleString('en'));
    expect(status).toMatch(/grow \d+ ms/);
  });

  it('draws hair pixels that the bald head does not have', async () => {
    const withHair = await page.locator('#viewport canvas').screenshot({ path: `${OUT}/viewer.png` });
    await page.evaluate(() => window.coif.setHairVisible(false));
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const bald = await page.locator('#viewport canvas').screenshot({ path: `${OUT}/viewer-bald.png` });
    await page.evaluate(() => window.coif.setHairVisible(true));
    const png = PNG.sync.read(withHair);
    expect(countDifferent(withHair, bald)).toBeGreaterThan(png.width * png.height * 0.05);
    // The crown, found as the topmost skin of the bald head, is covered with hair only when hair is shown.
    const [cx, top] = crownOf(bald);
    expect(hairShare(withHair, cx - 30, top + 10, cx + 30, top + 40)).toBeGreaterThan(0.6);
    expect(hairShare(bald, cx - 30, top + 10, cx + 30, top + 40)).toBeLessThan(0.05);
  });

  it('regrows the hair when a slider moves', async () => {
    const before = await state(page);
    // A click at the left end of the density slider takes it to its lowest value.
    await page.locator('#param-density').scrollIntoViewIfNeeded();
    const box = (await page.locator('#param-density').boundingBox())!;
    await page.mouse.click(box.x + 2, box.y + box.height / 2);
    await page.waitForFunction((n) => {
      const s = window.coif.state();
      return !s.busy && s.strands !== n;
    }, before.strands, { timeout: 60_000 });
    const after = await state(page);
    expect(after.strands).toBeLessThan(before.strands * 0.2);
    expect(after.params.density).toBe(10);
    // Past the checks of the default hair the app opened with, the tests work on less of it.
    await setDensity(page);
    expect((await state(page)).strands).toBeGreaterThan(before.strands * 0.2);
  });

  it('gives the style its own colour from the Colour panel, drawn and kept in the document', async () => {
    const hasColour = () => page.evaluate(() => (window.coif.document() ?? '').includes('"colour"'));
    expect(await hasColour()).toBe(false);
    const before = await page.locator('#viewport canvas').screenshot();
    await page.locator('#colour-style').scrollIntoViewIfNeeded();
    await page.locator('#colour-style').click();
    await page.waitForFunction(() => (window.coif.document() ?? '').includes('"colour"'), undefined, { timeout: 60_000 });
    await waitForHair(page);
    expect(JSON.parse((await page.evaluate(() => window.coif.document()))!).colour).toMatchObject({ melanin: 0.5, redness: 0.3, variation: 0.1 });
    // The lightest melanin: the hair turns pale.
    const box = (await page.locator('#colour-melanin').boundingBox())!;
    await page.mouse.click(box.x + 2, box.y + box.height / 2);
    await page.waitForFunction(() => JSON.parse(window.coif.document() ?? '{}').colour?.melanin === 0, undefined, { timeout: 60_000 });
    await waitForHair(page);
    const pale = await page.locator('#viewport canvas').screenshot({ path: `${OUT}/viewer-colour.png` });
    expect(countDifferent(before, pale)).toBeGreaterThan(10_000);
    await page.locator('#colour-style').click();
    await page.waitForFunction(() => !(window.coif.document() ?? '').includes('"colour"'), undefined, { timeout: 60_000 });
    await waitForHair(page);
  }, 240_000);

  it('shows the hair of a style document, and refuses a broken one naming the field', async () => {
    const loadStyle = (name: string, text: string) => page.evaluate(([n, t]) => window.coif.loadStyle(n, t), [name, text]);
    const plain = await page.locator('#viewport canvas').screenshot();
    // The example at the tests' density: the document's own params are what it grows with.
    const doc = JSON.parse(readFileSync('examples/braid.coif.json', 'utf8'));
    doc.params.density = LIGHT_DENSITY;
    const text = JSON.stringify(doc);
    await loadStyle('braid.coif.json', text);
    await waitForHair(page);
    const s = await state(page);
    expect(s.error).toBe('');
    expect(s.params).toMatchObject(doc.params);
    expect(s.strands).toBeGreaterThan(15_000);
    // 42 segments a strand, fewer where the scissors cut.
    expect(s.nodes).toBeLessThan(s.strands * (doc.params.segments + 1) * 0.95);
    const styled = await page.locator('#viewport canvas').screenshot({ path: `${OUT}/viewer-style.png` });
    expect(countDifferent(plain, styled)).toBeGreaterThan(10_000);
    doc.operations[1].params.strength = 7;
    await loadStyle('bad.coif.json', JSON.stringify(doc));
    await page.waitForFunction(() => document.getElementById('message')!.textContent !== '', undefined, { timeout: 30_000 });
    expect(await page.textContent('#message')).toBe('operations[1].params.strength: must be between 0 and 1 (got 7) (in bad.coif.json)');
    expect((await state(page)).nodes).toBe(s.nodes);
    await page.evaluate(() => window.coif.setParams({}));
    await waitForHair(page);
  });

  it('renders a final image of the view with progress, shows it and offers it to save', async () => {
    await page.click('#render-open');
    await page.click('#render-size');
    await page.click('#render-size sl-option[value="256"]');
    await page.click('#render-filter');
    await page.click('#render-filter sl-option[value="2"]');
    await page.click('#render');
    await page.waitForFunction(() => !(document.querySelector('#render-dialog img') as HTMLImageElement).hidden, undefined, { timeout: 120_000 });
    const shown = await page.evaluate(() => {
      const img = document.querySelector('#render-dialog img') as HTMLImageElement;
      return { w: img.naturalWidth, h: img.naturalHeight, href: (document.querySelector('#render-dialog a') as HTMLAnchorElement).href, state: document.querySelector('#render-dialog .render-state')!.textContent };
    });
    expect([shown.w, shown.h]).toEqual([256, 256]);
    expect(shown.href).toMatch(/^data:image\/png;base64,/);
    expect(shown.state).toMatch(/^256×256, 2×2 filter, \d+\.\d s$/);
    const png = PNG.sync.read(Buffer.from(shown.href.split(',')[1], 'base64'));
    writeFileSync(`${OUT}/viewer-render.png`, PNG.sync.write(png));
    // Hair-coloured pixels where the view shows hair.
    expect(hairShare(PNG.sync.write(png), 64, 40, 192, 120)).toBeGreaterThan(0.2);
    await page.locator('#render-dialog [part="panel"]').screenshot({ path: `${OUT}/viewer-render-dialog.png` });
    await page.click('#render-dialog .close');
  });

  it('refuses a broken head file with a message naming it, and keeps the head it had', async () => {
    const before = await state(page);
    await page.setInputFiles('#head-file', { name: 'broken.glb', mimeType: 'model/gltf-binary', buffer: Buffer.from('glTF this is not a real file') });
    await page.waitForFunction(() => document.getElementById('message')!.textContent !== '', undefined, { timeout: 30_000 });
    expect(await page.textContent('#message')).toMatch(/^broken\.glb: /);
    const s = await state(page);
    expect(s.head).toBe('mannequin');
    expect(s.strands).toBe(before.strands);
    expect(s.strands).toBeGreaterThan(0);
    await page.setInputFiles('#head-file', { name: 'empty.obj', mimeType: 'text/plain', buffer: Buffer.alloc(0) });
    await page.waitForFunction(() => /empty\.obj/.test(document.getElementById('message')!.textContent ?? ''), undefined, { timeout: 30_000 });
    expect(await page.textContent('#message')).toContain('empty.obj: the file is empty');
  });

  it.skipIf(!hasShared)('loads the lee-perry-smith head and grows hair on it', async () => {
    await page.setInputFiles('#head-file', { name: 'LeePerrySmith.glb', mimeType: 'model/gltf-binary', buffer: readFileSync(LEE_PERRY_SMITH) });
    await page.waitForFunction(() => window.coif.state().head === 'LeePerrySmith.glb', undefined, { timeout: 60_000 });
    await waitForHair(page);
    const s = await state(page);
    expect(s.strands).toBeGreaterThan(10_000);
    expect(await page.textContent('#message')).toBe('');
    await page.locator('#viewport canvas').screenshot({ path: `${OUT}/viewer-lee-perry-smith.png` });
    // The head file is kept with the work: a reload restores the hair on it.
    await reloadSaved(page);
    await page.waitForFunction(() => window.coif.state().head === 'LeePerrySmith.glb', undefined, { timeout: 60_000 });
    await waitForHair(page);
    expect((await state(page)).strands).toBe(s.strands);
  });
});
