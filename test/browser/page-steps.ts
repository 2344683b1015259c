/** Steps a test takes in the real app's page: its state, waiting for it, and strokes with the pointer. */
import type { Page } from 'playwright-core';
import { waitForHair } from './app-harness.ts';

export type Vec = [number, number, number];
export type { CoifHooks as Coif, CoifState as State, StrandStats as Stats } from '../../src/app/coif-hooks.ts';

export const state = (page: Page) => page.evaluate(() => window.coif.state());
export const stats = (page: Page) => page.evaluate(() => window.coif.strandStats());
export const headPose = (page: Page) => page.evaluate(() => window.coif.headPose());

/** Reloads the page once everything autosaved is stored (as a user's reload after the save has landed). */
export async function reloadSaved(page: Page): Promise<void> {
  await page.waitForFunction(() => window.coif.state().autosave.writing === 0, undefined, { timeout: 30_000, polling: 50 });
  await page.reload();
}

/** Waits until the editor has answered everything and drawn the hair. */
export async function settle(page: Page): Promise<void> {
  await page.waitForFunction(() => !window.coif.state().busy, undefined, { timeout: 120_000, polling: 100 });
  await waitForHair(page);
}

/** Waits until the editor has answered everything, with the hair hidden (the scalp tool). */
export async function quiet(page: Page): Promise<void> {
  await page.waitForFunction(() => !window.coif.state().busy, undefined, { timeout: 120_000, polling: 100 });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

/** Where on the page the outermost hair nearest a head-frame point shows. */
export function screenOf(page: Page, p: Vec): Promise<[number, number]> {
  return page.evaluate(([x, y, z]) => {
    const c = window.coif;
    const n = c.nearestNode(x, y, z);
    return c.project(n[0], n[1], n[2]);
  }, p);
}

/** Presses on the hair near `from`, drags to the hair near `to` in `steps` moves, releases. */
export async function drag(page: Page, from: Vec, to: Vec, steps = 8): Promise<void> {
  const a = await screenOf(page, from), b = await screenOf(page, to);
  await page.mouse.move(a[0], a[1]);
  await page.mouse.down();
  for (let k = 1; k <= steps; k++) await page.mouse.move(a[0] + ((b[0] - a[0]) * k) / steps, a[1] + ((b[1] - a[1]) * k) / steps);
  await page.mouse.up();
  await settle(page);
}
