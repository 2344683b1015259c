/**
 * Picking in the real app: hair hidden by isolating a region is not hit by
 * the pointer. A press where only hidden hair lies (off the head's silhouette)
 * starts no stroke, so a drag from there into the isolated region moves nothing.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { startApp, type AppHarness } from './app-harness.ts';
import { STRAND_HIDDEN } from '../../src/core/strand-flags.ts';
import { LIGHT_DENSITY, quiet, screenOf, settle, state, stats, type Stats } from './page-steps.ts';

/** Strands whose tip moved at all. */
function moved(a: Stats, b: Stats): number {
  let n = 0;
  for (let i = 0; i < a.tips.length; i += 3) if (a.tips[i] !== b.tips[i] || a.tips[i + 1] !== b.tips[i + 1] || a.tips[i + 2] !== b.tips[i + 2]) n++;
  return n;
}

/** Presses at client pixel `a`, drags to `b` in small steps, releases, waits. */
async function dragPixels(page: Page, a: [number, number], b: [number, number], wait = settle): Promise<void> {
  await page.mouse.move(a[0], a[1]);
  await page.mouse.down();
  for (let k = 1; k <= 12; k++) await page.mouse.move(a[0] + ((b[0] - a[0]) * k) / 12, a[1] + ((b[1] - a[1]) * k) / 12);
  await page.mouse.up();
  await wait(page);
}

describe('picking', () => {
  let app: AppHarness;
  let page: Page;
  beforeAll(async () => {
    app = await startApp();
    // A quarter of the default density: the hair still hangs past the jaw, and each frame draws a quarter of it.
    page = await app.open(`?density=${LIGHT_DENSITY}`);
    await settle(page);
  });
  afterAll(async () => { await app?.close(); });

  it('does not hit hair hidden by isolating a region', async () => {
    const setHairVisible = (v: boolean) => page.evaluate((v) => window.coif.setHairVisible(v), v);
    // From the front, the right side's hair (-X) hangs past the neck's silhouette on the screen's left.
    await page.evaluate(() => window.coif.setCamera(0, -3, 80));
    await page.keyboard.press('2');
    await settle(page);
    // Just inside the outermost strand beside the jaw, where the draped hair hangs in front of nothing but the background.
    const from = await page.evaluate(() => {
      const n = window.coif.nearestNode(-12, -8, 0);
      return window.coif.project(n[0] + 1, n[1], n[2]);
    });
    const to = await screenOf(page, [16, 6, 6]);
    const before = await stats(page);
    const done = (await state(page)).history.done.length;
    // Only hair lies under the press: with the hair hidden the drag does nothing, with every strand shown it combs.
    await setHairVisible(false);
    await quiet(page);
    await dragPixels(page, from, to, quiet);
    expect((await state(page)).history.done.length).toBe(done);
    await setHairVisible(true);
    await settle(page);
    await dragPixels(page, from, to);
    expect((await state(page)).history.done.length).toBe(done + 1);
    expect(moved(before, await stats(page))).toBeGreaterThan(50);
    await page.keyboard.press('Control+z');
    await settle(page);
    expect(moved(before, await stats(page))).toBe(0);

    // Only the left side shown: the hair under the press is hidden, so the drag from there starts no stroke.
    await page.locator('#isolate').scrollIntoViewIfNeeded();
    await page.click('#isolate');
    await page.click('#isolate sl-option[value="side-left"]');
    await page.waitForFunction((hidden) => window.coif.viewportFlags().some((f) => f & hidden), STRAND_HIDDEN);
    await settle(page);
    await dragPixels(page, from, to);
    expect((await state(page)).history.done.length).toBe(done);
    expect(moved(before, await stats(page))).toBe(0);
    expect((page as Page & { errors: string[] }).errors).toEqual([]);
  });
});
