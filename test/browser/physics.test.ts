/**
 * Live physics and Settle in the real app, in Chromium: with Physics off the
 * hair turns with the head like a helmet (in the head frame it stays as it
 * is); with it on, turning the head (E) swings it, frame after frame, and once
 * the head stops it comes back to the style's own strands, exactly; Settle
 * drapes the hair as an operation in the history; Record motion while E
 * turns the head downloads a valid head motion, and File → Export bakes the
 * guides through it into an animated Alembic archive with a sample a frame (a
 * motion file that is not one is refused, naming it). One app for all: the
 * suite's time is tight.
 */
import { mkdirSync, readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { startApp, type AppHarness } from './app-harness.ts';
import { headPose, LIGHT_DENSITY, settle, state, stats } from './page-steps.ts';
import { parseHeadMotion } from '../../src/physics/head-motion.ts';
import { openAlembicCurves } from '../../src/io/alembic-curves.ts';

const OUT = 'test-output';
const wait = (ms: number) => new Promise((r) => setTimeout(r, ms));
/** Strands drawn at every level of detail (LOD_STRIDES' coarsest is 16), spread over the head's (about 20,000 at LIGHT_DENSITY). */
const SAMPLED = [0, 16 * 125, 16 * 375, 16 * 625, 16 * 875, 16 * 1125];
const shown = (page: Page) => page.evaluate((ids) => ids.map((i) => window.coif.shownStrand(i)), SAMPLED);
const styled = (page: Page) => page.evaluate((ids) => ids.map((i) => window.coif.strand(i)), SAMPLED);
const physics = (page: Page) => page.evaluate(() => window.coif.physics());

/** The largest distance between corresponding nodes of two samples of the same strands, cm. */
function farthest(a: number[][][], b: number[][][]): number {
  let d = 0;
  a.forEach((s, i) => {
    expect(s.length).toBe(b[i].length);
    s.forEach((p, k) => { d = Math.max(d, Math.hypot(p[0] - b[i][k][0], p[1] - b[i][k][1], p[2] - b[i][k][2])); });
  });
  return d;
}

/** Holds E (the head turns at 90°/s) for `ms`, taking what the view shows every 150 ms meanwhile. */
async function turning(page: Page, ms: number): Promise<number[][][][]> {
  const samples: number[][][][] = [];
  await page.keyboard.down('KeyE');
  const end = Date.now() + ms;
  while (Date.now() < end) {
    await wait(150);
    samples.push(await shown(page));
  }
  await page.keyboard.up('KeyE');
  return samples;
}

/**
 * Holds E until the view has shown `count` new frames of the hair in motion
 * (a software GPU draws a few a second), taking what it shows at each; the
 * second is photographed as `shot`.
 */
async function swinging(page: Page, count: number, shot: string): Promise<number[][][][]> {
  const samples: number[][][][] = [];
  await page.keyboard.down('KeyE');
  let frames = (await physics(page)).frames;
  while (samples.length < count) {
    await page.waitForFunction((n) => window.coif.physics().frames > n && window.coif.physics().moving, frames, { timeout: 30_000, polling: 20 });
    frames = (await physics(page)).frames;
    samples.push(await shown(page));
    if (samples.length === 2) await page.screenshot({ path: `${OUT}/${shot}` });
  }
  await page.keyboard.up('KeyE');
  return samples;
}

/** The turn about +Y of a head orientation [x, y, z, w], degrees. */
const yaw = (q: readonly number[]) => (2 * Math.atan2(q[1], q[3]) * 180) / Math.PI;

async function choose(page: Page, select: string, value: string): Promise<void> {
  await page.locator(select).click();
  await page.locator(`${select} sl-option[value="${value}"]`).click();
}

describe('live physics, settle and the hair in motion in the app', () => {
  let app: AppHarness;
  let page: Page;
  beforeAll(async () => {
    mkdirSync(OUT, { recursive: true });
    app = await startApp();
    page = await app.open(`?density=${LIGHT_DENSITY}`);
    await settle(page);
    expect((await state(page)).strands).toBeGreaterThan(SAMPLED.at(-1)!);
  }, 240_000);
  afterAll(async () => { await app?.close(); });

  it('turns the hair with the head like a helmet with Physics off, swings it with Physics on, and shows the style again once the head stops', async () => {
    const style = await styled(page);
    expect(await physics(page)).toMatchObject({ on: false, moving: false });
    const rigid = await turning(page, 800);
    expect((await headPose(page)).yaw).toBeGreaterThan(20);
    for (const s of rigid) expect(farthest(s, style)).toBe(0);
    expect(await physics(page)).toMatchObject({ moving: false, frames: 0 });

    await page.keyboard.press('p');
    await page.waitForFunction(() => window.coif.physics().on && (document.querySelector('#physics') as HTMLInputElement).checked);
    const moved = await swinging(page, 3, 'physics-turning.png');
    // The hair lags behind the head: off the style in the head frame, and changing between frames.
    expect(Math.max(...moved.map((s) => farthest(s, style)))).toBeGreaterThan(0.3);
    expect(Math.max(...moved.slice(1).map((s, k) => farthest(s, moved[k])))).toBeGreaterThan(0.05);

    // The head stopped: the hair settles, and the view shows the style's own strands again.
    await page.waitForFunction(() => !window.coif.physics().moving, undefined, { timeout: 60_000, polling: 100 });
    expect(farthest(await shown(page), style)).toBe(0);
    expect(farthest(await styled(page), style)).toBe(0);
    expect((await state(page)).history.done).toEqual([]);
  });

  it('settles the hair with the Settle button: a step in the history, and hair that hangs differently', async () => {
    const before = await stats(page);
    await page.locator('#devices-panel').screenshot({ path: `${OUT}/physics-panel.png` });
    await page.click('#settle-apply');
    await settle(page);
    const s = await state(page);
    expect(s.history.done.at(-1)).toBe('Settle · 60 steps');
    const after = await stats(page);
    let d = 0;
    for (let i = 0; i < before.tips.length; i++) d = Math.max(d, Math.abs(after.tips[i] - before.tips[i]));
    expect(d).toBeGreaterThan(0.1);
    // Undoable, as any operation.
    await page.keyboard.press('Control+z');
    await settle(page);
    expect((await state(page)).history.done).toEqual([]);
    expect((await stats(page)).tips).toEqual(before.tips);
    // Physics off: nothing more is sent, and the style shows.
    await page.keyboard.press('p');
    expect(await physics(page)).toMatchObject({ on: false, moving: false });
  });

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
