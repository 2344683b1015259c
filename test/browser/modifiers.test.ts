/**
 * The Modifiers panel in the real app: a modifier added from its menu changes
 * the hair shown, a dragged slider re-evaluates it live as one undoable step,
 * turning it off shows the tools' hair again, and Ctrl+Z takes each change back.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { startApp, type AppHarness } from './app-harness.ts';
import { settle, state, stats, type Stats } from './page-steps.ts';

/** Strands whose tip moved more than `cm`. */
function moved(a: Stats, b: Stats, cm: number): number {
  let n = 0;
  for (let i = 0; i < Math.min(a.tips.length, b.tips.length); i += 3) {
    if (Math.hypot(a.tips[i] - b.tips[i], a.tips[i + 1] - b.tips[i + 1], a.tips[i + 2] - b.tips[i + 2]) > cm) n++;
  }
  return n;
}
const doc = async (page: Page) => JSON.parse((await page.evaluate(() => window.coif.document()))!);

describe('the Modifiers panel', () => {
  let app: AppHarness;
  let page: Page;
  beforeAll(async () => {
    app = await startApp();
    page = await app.open();
    await settle(page);
  });
  afterAll(async () => { await app?.close(); });

  it('adds frizz, edits it live as one step, turns it off, and Ctrl+Z takes each change back', { timeout: 300_000 }, async () => {
    const grown = await stats(page);
    await page.evaluate(() => {
      const add = document.querySelector('#modifier-add') as HTMLElement & { value: string };
      add.value = 'frizz';
      add.dispatchEvent(new CustomEvent('sl-change'));
    });
    await settle(page);
    expect((await doc(page)).modifiers).toMatchObject([{ kind: 'frizz', enabled: true }]);
    const frizzed = await stats(page);
    expect(moved(grown, frizzed, 0.01)).toBeGreaterThan(grown.tips.length / 3 * 0.9);

    // A drag of the amount slider: each value live, all of them one step.
    await page.locator('#modifier-0-amount').scrollIntoViewIfNeeded();
    for (const v of [0.3, 0.5, 0.8]) {
      await page.evaluate((value) => {
        const r = document.querySelector('#modifier-0-amount') as HTMLElement & { value: number };
        r.value = value;
        r.dispatchEvent(new CustomEvent('sl-input'));
      }, v);
    }
    await page.waitForFunction(() => JSON.parse(window.coif.document() ?? '{}').modifiers?.[0]?.params.amount > 0.79, undefined, { timeout: 60_000, polling: 100 });
    await settle(page);
    expect((await state(page)).history.done).toEqual(['Add frizz', 'Frizz · amount']);
    const wilder = await stats(page);
    expect(moved(frizzed, wilder, 0.01)).toBeGreaterThan(grown.tips.length / 3 * 0.5);

    await page.click('#modifier-0-on [part~="control"]');
    await settle(page);
    expect((await doc(page)).modifiers[0].enabled).toBe(false);
    expect(moved(grown, await stats(page), 1e-6)).toBe(0);

    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    for (let k = 0; k < 3; k++) { await page.keyboard.press('Control+z'); await settle(page); }
    expect((await doc(page)).modifiers).toBeUndefined();
    expect(await page.locator('#modifier-list > *').count()).toBe(0);
    expect(moved(grown, await stats(page), 1e-6)).toBe(0);
    expect((page as Page & { errors: string[] }).errors).toEqual([]);
  });
});
