/**
 * Recording the head's motion and exporting the hair in motion, in the real
 * app in Chromium: Record motion while E turns the head, Stop downloads a
 * valid head motion; File → Export bakes the guides through it into an
 * animated Alembic archive with a sample a frame; a motion file that is not
 * one is refused, naming it.
 */
import { mkdirSync, readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { startApp, type AppHarness } from './app-harness.ts';
import { settle, state } from './page-steps.ts';
import { parseHeadMotion } from '../../src/physics/head-motion.ts';
import { openAlembicCurves } from '../../src/io/alembic-curves.ts';

const OUT = 'test-output';
/** The turn about +Y of a head orientation [x, y, z, w], degrees. */
const yaw = (q: readonly number[]) => (2 * Math.atan2(q[1], q[3]) * 180) / Math.PI;

async function choose(page: Page, select: string, value: string): Promise<void> {
  await page.locator(select).click();
  await page.locator(`${select} sl-option[value="${value}"]`).click();
}

describe('recording head motion and exporting it animated', () => {
  let app: AppHarness;
  let page: Page;
  beforeAll(async () => {
    mkdirSync(OUT, { recursive: true });
    app = await startApp();
    page = await app.open();
    await settle(page);
  });
  afterAll(async () => { await app?.close(); });

  it('records the head turning into a head-motion file, and bakes the guides through it into an animated .abc', async () => {
    // Turning already as the recording starts, so that its first frames differ.
    await page.keyboard.down('KeyE');
    await page.click('#record-motion');
    await expect.poll(() => page.locator('#record-motion').textContent()).toBe('Stop');
    // A few frames (a software GPU draws a few a second), and a turn of well over 20° (E turns 90°/s).
    const frames = (await state(page)).frames;
    await Promise.all([page.waitForTimeout(700), page.waitForFunction((n) => window.coif.state().frames >= n + 6, frames, { timeout: 30_000 })]);
    await page.keyboard.up('KeyE');
    const download = page.waitForEvent('download');
    await page.click('#record-motion');
    const file = await download;
    expect(file.suggestedFilename()).toBe('head-motion.json');
    const samples = parseHeadMotion(readFileSync(await file.path(), 'utf8'), 'head-motion.json');
    expect(samples.length).toBeGreaterThanOrEqual(5);
    expect(samples[0].t).toBe(0);
    for (let i = 1; i < samples.length; i++) expect(samples[i].t).toBeGreaterThan(samples[i - 1].t);
    expect(Math.abs(yaw(samples.at(-1)!.q) - yaw(samples[0].q))).toBeGreaterThan(20);
    expect(samples.every((s) => s.p.every((v) => v === 0))).toBe(true);
    expect(await page.locator('#recorded-motion').textContent()).toMatch(/^Recorded [\d.]+ s \(\d+ poses\) as head-motion\.json/);
    await page.locator('#devices-panel').screenshot({ path: `${OUT}/record-motion.png` });

    await page.locator('#file-menu').click();
    await page.locator('#file-menu sl-menu-item[value="export"]').click();
    await choose(page, '#export-kind', 'animated');
    await choose(page, '#export-motion', 'recorded');
    // A file that is not a head motion is refused, naming it, and the motion chosen stays.
    await page.locator('#export-dialog input[type="file"]').setInputFiles({ name: 'spin.json', mimeType: 'application/json', buffer: Buffer.from('{"format":"coif-head-motion","version":1,"samples":[]}') });
    await expect.poll(() => page.locator('.export-state').textContent()).toBe('spin.json: samples: no samples: a motion needs at least one. That file is not used.');
    expect(await page.locator('#export-motion').evaluate((s) => (s as HTMLSelectElement).value)).toBe('recorded');
    await page.locator('#export-seconds input').fill('0.25');
    await page.locator('#export-fps input').fill('12');
    expect(await page.locator('#export-bake-curves').evaluate((s) => (s as HTMLSelectElement).value)).toBe('guides');
    await page.locator('#export-dialog [part="panel"]').screenshot({ path: `${OUT}/export-animated.png` });
    const abcDownload = page.waitForEvent('download', { timeout: 60_000 });
    await page.click('#export');
    const abcFile = await abcDownload;
    expect(abcFile.suggestedFilename()).toBe('coif-groom-motion.abc');
    const abc = openAlembicCurves(new Uint8Array(readFileSync(await abcFile.path())), 'coif-groom-motion.abc');
    expect(abc.objects.map((o) => [o.name, o.guide])).toEqual([['Guides', true]]);
    expect(abc.motion[0]).toMatchObject({ samples: 3, timePerCycle: 1 / 12 });
    await expect.poll(() => page.locator('.export-state').textContent()).toMatch(/^Saved coif-groom-motion\.abc \(3 frames of [\d,]+ guides through head-motion\.json, [\d.]+ MB\)/);
    await page.locator('#export-dialog [part="panel"]').screenshot({ path: `${OUT}/export-animated-done.png` });
    expect((page as Page & { errors: string[] }).errors).toEqual([]);
  });
});
