/**
 * Interchange in the real app: File → Export with a preset, the files
 * downloaded and read back with the project's own readers; File → Import hair
 * with another tool's strands, styled, and back after a reload.
 */
import { mkdirSync, readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { startApp, type AppHarness } from './app-harness.ts';
import { drag, LIGHT_DENSITY, reloadSaved, settle, state, stats } from './page-steps.ts';
import { hasShared, PEER } from '../shared-assets.ts';
import { join } from 'node:path';
import { readUsdCurves } from '../../src/io/usd-curves.ts';
import { readCyHair } from '../../src/io/cyhair.ts';

const OUT = 'test-output';

describe('exporting from the app', () => {
  let app: AppHarness;
  let page: Page;
  beforeAll(async () => {
    mkdirSync(OUT, { recursive: true });
    app = await startApp();
    page = await app.open(`?density=${LIGHT_DENSITY}`);
    await settle(page);
  }, 240_000);
  afterAll(async () => { await app?.close(); });

  async function exportWith(preset: string, expected: number): Promise<Map<string, Buffer>> {
    await page.locator('#file-menu sl-button').click();
    await page.locator('#file-menu sl-menu-item[value="export"]').click();
    await page.locator('#export-preset').click();
    await page.locator(`#export-preset sl-option[value="${preset}"]`).click();
    const files = new Map<string, Buffer>();
    const downloads: Promise<void>[] = [];
    const got = new Promise<void>((resolve) => {
      page.on('download', (d) => {
        downloads.push(d.path().then((p) => { files.set(d.suggestedFilename(), readFileSync(p)); }));
        if (downloads.length === expected) resolve();
      });
    });
    await page.locator('#export').click();
    await got;
    await Promise.all(downloads);
    await page.waitForFunction(() => document.querySelector('.export-state')?.textContent?.startsWith('Saved'), undefined, { timeout: 60_000 });
    await page.screenshot({ path: `${OUT}/export-${preset}.png` });
    await page.locator('#export-dialog sl-button.close').click();
    page.removeAllListeners('download');
    return files;
  }

  it('exports for Blender: USD with the strands and guides, Z up in metres, and the head beside it', async () => {
    const strands = (await state(page)).strands;
    const files = await exportWith('blender', 2);
    expect([...files.keys()].sort()).toEqual(['coif-groom.head.obj', 'coif-groom.usda']);
    const usda = files.get('coif-groom.usda')!;
    expect(usda.toString('utf8', 0, 200)).toMatch(/metersPerUnit = 1\n\s*upAxis = "Z"/);
    const sets = readUsdCurves(new Uint8Array(usda), 'coif-groom.usda');
    expect(sets.map((s) => s.name)).toEqual(['Strands', 'Guides']);
    expect(sets[0].data.offsets.length - 1).toBe(strands);
    // Metres, z up: the crown of a 25 cm head is a few tenths of a metre up z.
    let top = -Infinity;
    const p = sets[0].data.points;
    for (let i = 2; i < p.length; i += 3) top = Math.max(top, p[i]);
    expect(top).toBeGreaterThan(0.05);
    expect(top).toBeLessThan(0.3);
  });

  it('exports for research as cyHair with the project\'s own reader agreeing on the counts', async () => {
    const strands = (await state(page)).strands;
    const files = await exportWith('research', 2);
    const hair = readCyHair(new Uint8Array(files.get('coif-groom.hair')!), 'coif-groom.hair');
    expect(hair.offsets.length - 1).toBe(strands);
    expect((page as Page & { errors: string[] }).errors).toEqual([]);
  });

  it.skipIf(!hasShared)('imports another tool\'s strands, styles them with the comb, and has them back after a reload', async () => {
    await page.locator('#hair-file').setInputFiles(join(PEER, 'Bangs_100.hair'));
    await page.locator('#import-dialog').getByText('Bangs_100.hair').waitFor();
    // Typed until it holds: a field still rendering for the first time can put its default back.
    const wispSize = () => page.locator('#import-wisp-size').evaluate((e) => (e as HTMLInputElement).value);
    await expect.poll(async () => { await page.locator('#import-wisp-size input').fill('4'); return wispSize(); }).toBe('4');
    // CT2Hair's scans lie with +X up and the face to -Y; fitted with the head they were made on, the strands land
    // on the mannequin's scalp where they grew on theirs.
    for (const [id, value] of [['import-up', '+x'], ['import-front', '-y']]) {
      await page.locator(`#${id}`).click();
      await page.locator(`#${id} sl-option[value="${value}"]`).click();
    }
    await page.locator('#import-made-on').setInputFiles(join(PEER, 'Bangs_head.ply'));
    await page.locator('#import').click();
    await page.waitForFunction(() => window.coif.state().strands === 100, undefined, { timeout: 60_000 });
    await settle(page);
    await page.screenshot({ path: `${OUT}/import-1-bangs.png` });
    expect((await state(page)).strands).toBe(100);
    expect((await state(page)).history.done).toEqual([]);
    const before = await stats(page);
    // Four strands a wisp: 25 key hairs.
    expect(await page.locator('#status-text').textContent()).toContain('100 strands · 25 key hairs');
    // Upright: rooted on the crown (7.6 cm up on average), hanging down from it (y up).
    const ends = await page.evaluate(() => Array.from({ length: 100 }, (_, i) => { const s = window.coif.strand(i); return [s[0], s[s.length - 1]]; }));
    const mean = (k: number, end: number) => ends.reduce((a, e) => a + e[end][k], 0) / ends.length;
    expect(mean(1, 0)).toBeGreaterThan(5);
    expect(mean(1, 1)).toBeLessThan(mean(1, 0) - 3);
    // Through the imported hair: from the hair nearest the front of the head, down and to the side.
    const front = await page.evaluate(() => window.coif.nearestNode(0, 8, 14));
    await drag(page, front as [number, number, number], [front[0] + 5, front[1] - 4, front[2]], 8);
    await page.screenshot({ path: `${OUT}/import-2-combed.png` });
    const after = await stats(page);
    let moved = 0;
    for (let i = 0; i < after.tips.length; i += 3) if (Math.hypot(after.tips[i] - before.tips[i], after.tips[i + 1] - before.tips[i + 1], after.tips[i + 2] - before.tips[i + 2]) > 0.3) moved++;
    expect(moved).toBeGreaterThan(3);
    expect((await state(page)).history.done).toEqual(['Comb']);
    // The autosave keeps the strand file: a reload brings back the combed imported hair.
    await reloadSaved(page);
    await settle(page);
    expect((await state(page)).strands).toBe(100);
    expect((await state(page)).history.done).toEqual(['Comb']);
    expect((await stats(page)).tips).toEqual(after.tips);
    expect((page as Page & { errors: string[] }).errors).toEqual([]);
  });

  it.skipIf(!hasShared)('refuses a broken strand file with a notice naming it, and keeps the work', async () => {
    const before = await state(page);
    const broken = Buffer.from(readFileSync(join(PEER, 'Bangs_100.hair')).subarray(0, 300));
    await page.locator('#hair-file').setInputFiles({ name: 'broken.hair', mimeType: 'application/octet-stream', buffer: broken });
    await page.locator('#import').click();
    await page.waitForFunction(() => /broken\.hair: byte \d+/.test(document.querySelector('#message')?.textContent ?? ''), undefined, { timeout: 30_000 });
    await settle(page);
    const after = await state(page);
    expect(after.strands).toBe(before.strands);
    expect(after.history).toEqual(before.history);
    expect(await page.locator('sl-alert').last().textContent()).toContain('The hair could not be imported');
  });
});
