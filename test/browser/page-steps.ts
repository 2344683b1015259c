/** Steps a test takes in the real app's page: its state, waiting for it, and strokes with the pointer. */
import type { Page } from 'playwright-core';
import { STRAND_HIDDEN, STRAND_SELECTED } from '../../src/core/strand-flags.ts';
import { DEFAULT_PARAMS } from '../../src/core/params.ts';
import { waitForHair } from './app-harness.ts';

export type Vec = [number, number, number];
export type { CoifHooks as Coif, CoifState as State, StrandStats as Stats } from '../../src/app/coif-hooks.ts';

export const state = (page: Page) => page.evaluate(() => window.coif.state());
export const stats = (page: Page) => page.evaluate(() => window.coif.strandStats());
export const headPose = (page: Page) => page.evaluate(() => window.coif.headPose());

/** Waits until everything autosaved so far is stored. */
export async function autosaved(page: Page): Promise<void> {
  await page.waitForFunction(() => window.coif.state().autosave.writing === 0, undefined, { timeout: 30_000, polling: 50 });
}

/** Reloads the page once everything autosaved is stored (as a user's reload after the save has landed). */
export async function reloadSaved(page: Page): Promise<void> {
  await autosaved(page);
  await page.reload();
}

/** Waits until the editor has answered everything and drawn the hair. */
export async function settle(page: Page): Promise<void> {
  await page.waitForFunction(() => !window.coif.state().busy, undefined, { timeout: 120_000, polling: 100 });
  await waitForHair(page);
}

/** A quarter of the default density (about 20,000 strands instead of 80,000), for tests that need hair but not the default's: each regrowth and frame on a software GPU costs in proportion. */
export const LIGHT_DENSITY = DEFAULT_PARAMS.density / 4;

/** Regrows the hair at `density` pores/cm² and waits until it is drawn (the request keeps the app busy until the new hair comes, which restarts hairFrames). */
export async function setDensity(page: Page, density = LIGHT_DENSITY): Promise<void> {
  await page.evaluate((d) => window.coif.setParams({ density: d }), density);
  await settle(page);
}

/**
 * Waits until the editor has answered everything, not for a frame of all the
 * hair: with the hair hidden (the scalp tool), or after a step whose frame no
 * one looks at (on a software GPU a full frame costs seconds).
 */
export async function quiet(page: Page): Promise<void> {
  await page.waitForFunction(() => !window.coif.state().busy, undefined, { timeout: 120_000, polling: 100 });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

/** Where on the page the hair node nearest a head-frame point shows, or lies hidden behind the head. */
export function screenOf(page: Page, p: Vec): Promise<[number, number]> {
  return page.evaluate(([x, y, z]) => {
    const c = window.coif;
    const n = c.nearestNode(x, y, z);
    return c.project(n[0], n[1], n[2]);
  }, p);
}

/** Presses on the hair near `from`, drags to the hair near `to` in `steps` moves, releases, and waits with `done`. */
export async function drag(page: Page, from: Vec, to: Vec, steps = 8, done = settle): Promise<void> {
  const a = await screenOf(page, from), b = await screenOf(page, to);
  await page.mouse.move(a[0], a[1]);
  await page.mouse.down();
  for (let k = 1; k <= steps; k++) await page.mouse.move(a[0] + ((b[0] - a[0]) * k) / steps, a[1] + ((b[1] - a[1]) * k) / steps);
  await page.mouse.up();
  await done(page);
}

/**
 * Back to the hair of `style` (a style document's text; the grown hair's, for
 * a fresh start) in the same page, as cheaply as it goes, as each change costs
 * a frame of the whole hair: a question left open is answered Cancel and the
 * notices are closed; the style is opened again only where the work differs
 * from it (through the Open hook, which asks nothing, and leaves the work saved
 * to a file); then the comb, nothing selected or isolated, symmetry off, quick
 * shading and the home view, each only where it is not so already. Waits with
 * `done` (quiet: the test's next step draws a frame of its own before a screenshot).
 */
export async function startOver(page: Page, style: string, done = settle): Promise<void> {
  if (await page.locator('#unsaved-dialog[open]').count()) {
    await page.click('#unsaved-cancel');
    await page.waitForFunction(() => !document.querySelector('#unsaved-dialog[open]'));
  }
  await page.evaluate(() => Promise.all([...document.querySelectorAll('sl-alert')].map((a) => (a as HTMLElement & { hide(): Promise<void> }).hide())));
  const s = await state(page);
  // The same document, however its JSON is laid out.
  const isStyle = async () => { const d = await page.evaluate(() => window.coif.document()); return !!d && JSON.stringify(JSON.parse(d)) === JSON.stringify(JSON.parse(style)); };
  if (s.unsaved || s.error || s.history.undone.length || !await isStyle()) {
    await page.evaluate((text) => window.coif.loadStyle('style.coif.json', text), style);
    await done(page);
    if (!await isStyle() || (await state(page)).unsaved) throw new Error(`startOver: the style did not open (${(await state(page)).error || 'another document'})`);
  }
  // The keys go to the app, not to a panel's control that has the focus.
  const blur = () => page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await blur();
  if (s.tool !== 'comb') await page.keyboard.press('2');
  const flags = await page.evaluate(() => window.coif.viewportFlags());
  if (flags.some((f) => f & STRAND_HIDDEN)) {
    await page.click('#isolate [part~="clear-button"]');
    await page.waitForFunction((hidden) => !window.coif.viewportFlags().some((f) => f & hidden), STRAND_HIDDEN);
  }
  if (flags.some((f) => f & STRAND_SELECTED)) await page.click('#select-clear');
  await blur();
  if (s.symmetry) await page.keyboard.press('x');
  if (s.shading === 'rendered') await page.keyboard.press('z');
  // Draws nothing where the view is home already.
  await page.keyboard.press('Home');
  await done(page);
}
