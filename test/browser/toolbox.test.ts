/**
 * The grooming toolbox in the real app, driven with the pointer and the
 * keys as an artist would: grab, grow, puff, smooth and clump strokes on the
 * hair, a parting line drawn on the scalp, hair deleted and added by dabs,
 * each undoable; and the Modifiers panel: a modifier added from its menu
 * changes the hair shown, a dragged slider re-evaluates it live as one
 * undoable step, turning it off shows the tools' hair again, and Ctrl+Z takes
 * each change back. One page; each test starts from the grown hair.
 */
import { mkdirSync } from 'node:fs';
import { afterAll, beforeAll, beforeEach, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { startApp, type AppHarness } from './app-harness.ts';
import { drag, screenOf, settle, startOver, state, stats, type Stats } from './page-steps.ts';

const OUT = 'test-output';
const shot = (page: Page, name: string) => page.screenshot({ path: `${OUT}/toolbox-${name}.png` });

/** Strands whose tip moved more than `cm`. */
function moved(a: Stats, b: Stats, cm: number): number {
  let n = 0;
  for (let i = 0; i < Math.min(a.tips.length, b.tips.length); i += 3) {
    if (Math.hypot(a.tips[i] - b.tips[i], a.tips[i + 1] - b.tips[i + 1], a.tips[i + 2] - b.tips[i + 2]) > cm) n++;
  }
  return n;
}
const total = (s: Stats) => s.lengths.reduce((x, y) => x + y, 0);
const doc = async (page: Page) => JSON.parse((await page.evaluate(() => window.coif.document()))!);

/** Presses and releases at a point of the page (a click), and waits for the editor. */
async function click(page: Page, [x, y]: [number, number]): Promise<void> {
  await page.mouse.click(x, y);
  await settle(page);
}

describe('the grooming toolbox', () => {
  let app: AppHarness;
  let page: Page;
  let grownStyle: string;
  beforeAll(async () => {
    mkdirSync(OUT, { recursive: true });
    app = await startApp();
    // A lighter head of hair (about 18,000 strands): each step regrows and redraws less on the CPU.
    page = await app.open('?density=30');
    await settle(page);
    grownStyle = (await page.evaluate(() => window.coif.document()))!;
  });
  afterAll(async () => { await app?.close(); });
  beforeEach(() => startOver(page, grownStyle));

  it('grabs, grows, puffs, smooths and clumps the hair under the pointer, each one undoable step', async () => {
    const grown = await stats(page);
    // Grab a lock at the side and pull it out and up: its tips follow, lengths kept.
    await page.keyboard.press('g');
    expect((await state(page)).tool).toBe('grab');
    await drag(page, [-14, -9, 3], [-20, -2, 6], 10);
    const grabbed = await stats(page);
    expect(moved(grown, grabbed, 1)).toBeGreaterThan(30);
    for (let i = 0; i < grabbed.lengths.length; i += 89) expect(grabbed.lengths[i]).toBeCloseTo(grown.lengths[i], 1);
    await shot(page, '1-grab');
    // Grow the hair at the other side: longer, nothing cut.
    await page.keyboard.press('l');
    await drag(page, [12, -2, 2], [12, -10, -2], 8);
    const longer = await stats(page);
    expect(total(longer)).toBeGreaterThan(total(grabbed) + 20);
    expect(longer.lengths.length).toBe(grabbed.lengths.length);
    // Puff, smooth and clump, each a stroke over the top and back.
    for (const key of ['u', 's', 'c']) {
      await page.keyboard.press(key);
      await drag(page, [-4, 12, 6], [4, 10, -6], 8);
    }
    const s = await state(page);
    expect(s.history.done).toEqual(['Grab', 'Grow', 'Puff', 'Smooth', 'Clump (to the key hair)']);
    expect(moved(longer, await stats(page), 0.3)).toBeGreaterThan(30);
    await shot(page, '2-toolbox');
    for (let k = 0; k < 5; k++) await page.keyboard.press('Control+z');
    await settle(page);
    expect(moved(grown, await stats(page), 1e-4)).toBe(0);
    expect((page as Page & { errors: string[] }).errors).toEqual([]);
  });

  it('draws a parting line on the scalp: the hair regrows parted, and Ctrl+Z takes it back', async () => {
    const grown = await stats(page);
    await page.keyboard.press('t');
    expect((await state(page)).tool).toBe('part');
    await drag(page, [2.5, 12, 6], [2.5, 11, -4], 12);
    const parts = (await doc(page)).scalp?.growth?.parts;
    expect(parts).toHaveLength(1);
    expect(parts[0].points.length).toBeGreaterThan(4);
    expect(parts[0].reach).toBe(4);
    await shot(page, '3-part');
    // Hair rooted beside the line leaves it: fewer tips over the part than before.
    expect(moved(grown, await stats(page), 0.5)).toBeGreaterThan(100);
    await page.keyboard.press('Control+z');
    await settle(page);
    expect((await doc(page)).scalp).toBeUndefined();
    expect(moved(grown, await stats(page), 1e-4)).toBe(0);
  });

  it('deletes hair with a dab and adds it back with another', async () => {
    const grown = await stats(page);
    await page.keyboard.press('d');
    expect((await state(page)).tool).toBe('delete');
    // The same spot of the scalp for both dabs: the crown, seen through the hair.
    const crown = await screenOf(page, [0, 12, 2]);
    await click(page, crown);
    const fewer = (await stats(page)).lengths.length;
    expect(fewer).toBeLessThan(grown.lengths.length - 30);
    await shot(page, '4-deleted');
    await page.keyboard.press('a');
    await click(page, crown);
    expect((await stats(page)).lengths.length).toBeGreaterThan(fewer + 30);
    // Two steps back: the grown hair.
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    await settle(page);
    expect((await stats(page)).lengths.length).toBe(grown.lengths.length);
  });

  it('adds frizz from the Modifiers panel, edits it live as one step, turns it off, and Ctrl+Z takes each change back', async () => {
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
