/**
 * A styling session in the real app, in real Chromium, driven through the
 * pointer and the keyboard as a user would: comb, cut, undo, curl, lock,
 * braid, save, reload (autosave), open the saved file, a broken file, the
 * keyboard shortcuts, the rendered shading. Each test starts in the same page
 * from the freshly grown hair (or from the styled session, saved to a file) and
 * does the work it needs itself, so any one runs alone (`-t`) and a failure
 * stays in its test. Each step saves a screenshot in test-output/. The app
 * opens with the default hair; the session then styles a quarter of its
 * density (LIGHT_DENSITY), so the strand counts asked for below are a quarter
 * of the default's.
 */
import { mkdirSync, readFileSync } from 'node:fs';
import { afterAll, beforeAll, beforeEach, describe, expect, it } from 'vitest';
import { PNG } from 'pngjs';
import type { Page } from 'playwright-core';
import { startApp, type AppHarness } from './app-harness.ts';
import { STRAND_HIDDEN, STRAND_LOCKED } from '../../src/core/strand-flags.ts';
import { RADIUS_STEP } from '../../src/app/shortcuts.ts';
import { autosaved, drag, LIGHT_DENSITY, quiet, reloadSaved, screenOf, setDensity, settle, startOver, state, stats, type State, type Stats, type Vec } from './page-steps.ts';

const OUT = 'test-output';
const shot = (page: Page, name: string) => page.screenshot({ path: `${OUT}/editor-${name}.png` });

/** Strands whose tip moved more than `cm`. */
function moved(a: Stats, b: Stats, cm: number): number {
  let n = 0;
  for (let i = 0; i < a.tips.length; i += 3) {
    if (Math.hypot(a.tips[i] - b.tips[i], a.tips[i + 1] - b.tips[i + 1], a.tips[i + 2] - b.tips[i + 2]) > cm) n++;
  }
  return n;
}
const totalLength = (s: Stats) => s.lengths.reduce((x, y) => x + y, 0);

// The session's steps, as a user takes them; each waits until the editor has answered, with `done`: settle, until the
// hair is drawn too (for a screenshot), or quiet, as a full frame on a software GPU costs seconds.
type Wait = typeof settle;
const comb = async (page: Page, done: Wait = settle) => { await page.keyboard.press('2'); await drag(page, [-6, 16, 8], [8, 10, -6], 8, done); };
const cut = async (page: Page, done: Wait = settle) => { await page.keyboard.press('3'); await drag(page, [-16, -6, 8], [14, -6, 8], 12, done); };
/** Clicks the curler on the hair beside the left cheek: hair in front of it (at a quarter density the hair nearest a point further out, [-13, -2, 4], lies behind the cheek as the home view sees it, and the click lands on bare skin). */
async function curl(page: Page, done: Wait = settle): Promise<void> {
  await page.keyboard.press('4');
  const at = await screenOf(page, [-10, -2, 6]);
  await page.mouse.click(at[0], at[1]);
  await done(page);
}
/** Paints a selection on the right of the crown. */
const paint = async (page: Page, done: Wait = settle) => { await page.keyboard.press('1'); await drag(page, [6, 12, 10], [12, 4, 6], 6, done); };
const lock = async (page: Page, id: 'lock' | 'unlock', done: Wait = settle) => { await page.click(`#${id}`); await done(page); };
/** Combs over the painted selection with the selection cleared. */
async function combOver(page: Page, done: Wait = settle): Promise<void> {
  await page.click('#select-clear');
  await page.keyboard.press('2');
  await drag(page, [6, 12, 10], [12, 2, 14], 6, done);
}
const braid = async (page: Page, done: Wait = settle) => { await page.keyboard.press('8'); await page.click('#braid-apply'); await done(page); };

/** The whole session's operations in order (comb, cut, curl, lock, comb, unlock, braid), saved with Ctrl+S: its text and tips. */
async function styleAndSave(page: Page): Promise<{ text: string; tips: number[] }> {
  // No screenshot on the way: each step waits for the editor only.
  await comb(page, quiet);
  await cut(page, quiet);
  await curl(page, quiet);
  await paint(page, quiet);
  await lock(page, 'lock', quiet);
  await combOver(page, quiet);
  await lock(page, 'unlock', quiet);
  await braid(page, quiet);
  const tips = (await stats(page)).tips;
  const download = page.waitForEvent('download');
  await page.keyboard.press('Control+s');
  return { text: readFileSync(await (await download).path(), 'utf8'), tips };
}
/** The address of a page whose fresh hair is replaced at once: a few thousand strands, as each costs its growth and frames. */
const FEW_DENSITY = 5;
const FEW = `?density=${FEW_DENSITY}`;
/** Time for a test that styles the whole session itself (where it runs alone). */
const SESSION_MS = 300_000;

describe('a styling session', () => {
  let app: AppHarness;
  let page: Page;
  /** The app as it opened, with the default hair. */
  let opened: State;
  /** The grown hair's style document, at the session's density. */
  let grownStyle: string;
  let session: { text: string; tips: number[] } | undefined;
  /** The styled session: made once, by the test that saves it or else by the first that needs it. */
  async function savedSession(): Promise<{ text: string; tips: number[] }> {
    if (!session) {
      await startOver(page, grownStyle, quiet);
      session = await styleAndSave(page);
    }
    return session;
  }
  /** The styled session's document cut short after its first `n` operations (1: combed, 2: and cut, 3: and curled, 6: all but the braid). */
  async function sessionUpTo(n: number): Promise<string> {
    const doc = JSON.parse((await savedSession()).text);
    return JSON.stringify({ ...doc, operations: doc.operations.slice(0, n) });
  }
  beforeAll(async () => {
    mkdirSync(OUT, { recursive: true });
    app = await startApp();
    page = await app.open();
    // The default hair's strand count, not a frame of it: the first screenshot is of the session's hair.
    await quiet(page);
    opened = await state(page);
    await setDensity(page);
    grownStyle = (await page.evaluate(() => window.coif.document()))!;
  }, SESSION_MS);
  afterAll(async () => { await app?.close(); });

  describe('from the grown hair', () => {
    beforeEach(() => startOver(page, grownStyle));

    it('opens with the mannequin, the comb, an empty history and no errors', async () => {
      await shot(page, '0-open');
      expect(opened.strands).toBeGreaterThan(70_000);
      expect(opened.history.done).toEqual([]);
      const s = await state(page);
      expect(s.tool).toBe('comb');
      expect(s.history.done).toEqual([]);
      expect(s.params.density).toBe(LIGHT_DENSITY);
      expect(await page.locator('#history li').allTextContents()).toEqual(['Grown hair']);
      expect((page as Page & { errors: string[] }).errors).toEqual([]);
    });

    it('answers the keyboard: tools, brush size, symmetry, rendered shading', async () => {
      // The keys follow the pointer: over the view, the panel's controls let go of them.
      const box = (await page.locator('#viewport canvas').boundingBox())!;
      await page.mouse.move(box.x + 20, box.y + 20);
      await page.keyboard.press('2');
      const r = (await state(page)).radius;
      await page.keyboard.press(']');
      expect((await state(page)).radius).toBeCloseTo(r * RADIUS_STEP, 5);
      await page.keyboard.press('[');
      expect((await state(page)).radius).toBeCloseTo(r, 5);
      expect((await state(page)).symmetry).toBe(false);
      await page.keyboard.press('x');
      expect((await state(page)).symmetry).toBe(true);
      expect(await page.locator('#symmetry').evaluate((e) => (e as HTMLInputElement).checked)).toBe(true);
      await page.keyboard.press('x');
      const quick = await page.locator('#viewport canvas').screenshot();
      await page.keyboard.press('z');
      expect((await state(page)).shading).toBe('rendered');
      await page.waitForTimeout(500);
      await settle(page);
      const rendered = await page.locator('#viewport canvas').screenshot({ path: `${OUT}/editor-9-rendered.png` });
      // The renderer's shading, not a stray pixel: much of the hair looks different.
      const a = PNG.sync.read(quick), b = PNG.sync.read(rendered);
      let changed = 0;
      for (let i = 0; i < a.data.length; i += 4) {
        if (Math.max(Math.abs(a.data[i] - b.data[i]), Math.abs(a.data[i + 1] - b.data[i + 1]), Math.abs(a.data[i + 2] - b.data[i + 2])) > 24) changed++;
      }
      expect(changed / (a.width * a.height)).toBeGreaterThan(0.05);
      await page.keyboard.press('z');
      expect((await state(page)).shading).toBe('quick');
      expect((page as Page & { errors: string[] }).errors).toEqual([]);
    });

    it('combs across the hair: the strands under the comb move, their lengths kept', async () => {
      const grown = await stats(page);
      await comb(page);
      await shot(page, '1-comb');
      const after = await stats(page);
      expect(moved(grown, after, 0.5)).toBeGreaterThan(125);
      // Far from the stroke (the nape, under the head) nothing moved.
      expect(moved(grown, after, 0.5)).toBeLessThan(after.tips.length / 3 * 0.6);
      for (let i = 0; i < after.lengths.length; i += 97) expect(after.lengths[i]).toBeCloseTo(grown.lengths[i], 1);
      expect((await state(page)).history.done).toEqual(['Comb']);
    });



    it('isolates a region: only its hair is shown, and a stroke reaches only it', async () => {
      const flags = () => page.evaluate(() => window.coif.viewportFlags());
      await page.keyboard.press('2');
      await page.locator('#isolate').scrollIntoViewIfNeeded();
      await page.click('#isolate');
      await page.click('#isolate sl-option[value="side-left"]');
      await page.waitForFunction((hidden) => window.coif.viewportFlags().some((f) => f & hidden), STRAND_HIDDEN);
      await settle(page);
      await shot(page, '11b-isolated');
      const shown = (await flags()).filter((f) => !(f & STRAND_HIDDEN)).length;
      expect(shown).toBeGreaterThan(250);
      expect(shown).toBeLessThan((await flags()).length * 0.3);
      // A comb across the whole head changes the isolated region only; pressed on its hair, as hidden hair is not picked.
      const before = await stats(page);
      const start = await page.evaluate(([x, y, z, hidden]) => {
        const c = window.coif, f = c.viewportFlags();
        let best = Infinity, at = [x, y, z];
        for (let s = 0; s < f.length; s++) {
          if (f[s] & hidden) continue;
          for (const q of c.strand(s)) { const d = (q[0] - x) ** 2 + (q[1] - y) ** 2 + (q[2] - z) ** 2; if (d < best) { best = d; at = q; } }
        }
        return at as Vec;
      }, [16, 6, 6, STRAND_HIDDEN]);
      await drag(page, start, [-16, 6, 6], 10, quiet);
      const after = await stats(page);
      const f = await flags();
      let movedHidden = 0, movedShown = 0;
      for (let s = 0; s < f.length; s++) {
        const d = Math.hypot(after.tips[s * 3] - before.tips[s * 3], after.tips[s * 3 + 1] - before.tips[s * 3 + 1], after.tips[s * 3 + 2] - before.tips[s * 3 + 2]);
        if (d > 0) { if (f[s] & STRAND_HIDDEN) movedHidden++; else movedShown++; }
      }
      expect(movedShown).toBeGreaterThan(12);
      expect(movedHidden).toBe(0);
    });

    it('saves the style with Ctrl+S; a reload restores the same hair with a notice', async () => {
      session = await styleAndSave(page);
      const doc = JSON.parse(session.text);
      expect(doc.format).toBe('coif-style');
      expect(doc.operations.map((o: { tool: string }) => o.tool)).toEqual(['comb', 'scissors', 'curler', 'lock', 'comb', 'lock', 'braid']);
      await reloadSaved(page);
      await settle(page);
      await shot(page, '7-restored');
      await expect.poll(() => page.locator('sl-alert[variant="primary"]').first().textContent()).toContain('Your work is back');
      expect((await stats(page)).tips).toEqual(session.tips);
      expect((await state(page)).history.done).toHaveLength(7);
    }, SESSION_MS);
  });

  // Each starts where it did in the session: its first operations, opened as a file (waited for with quiet: each draws the hair before its screenshot).
  describe('from the start of the styled session', () => {
    it('cuts along a line drawn across the hair: strands get shorter, none longer', async () => {
      await startOver(page, await sessionUpTo(1), quiet);
      const before = await stats(page);
      await cut(page);
      expect((await state(page)).tool).toBe('scissors');
      await shot(page, '2-cut');
      const after = await stats(page);
      let shorter = 0;
      for (let i = 0; i < after.lengths.length; i++) {
        expect(after.lengths[i]).toBeLessThanOrEqual(before.lengths[i] + 1e-3);
        if (after.lengths[i] < before.lengths[i] - 1) shorter++;
      }
      expect(shorter).toBeGreaterThan(250);
      // About 2.3% of all the length at this density (3% at the default's); none cut is 0.
      expect(totalLength(after)).toBeLessThan(totalLength(before) * 0.985);
      expect((await state(page)).history.done).toEqual(['Comb', 'Cut']);
    }, SESSION_MS);

    it('undoes the cut with Ctrl+Z and redoes it with Ctrl+Shift+Z', async () => {
      await startOver(page, await sessionUpTo(2), quiet);
      const cutHair = await stats(page);
      await page.keyboard.press('Control+z');
      await settle(page);
      await shot(page, '3-undo');
      const undone = await stats(page);
      expect(totalLength(undone)).toBeGreaterThan(totalLength(cutHair));
      expect((await state(page)).history).toEqual({ done: ['Comb'], undone: ['Cut'], fixed: 0 });
      // Back to the cut hair, exactly.
      await page.keyboard.press('Control+Shift+z');
      await quiet(page);
      expect((await stats(page)).lengths).toEqual(cutHair.lengths);
      // The history panel steps back too: click "Comb".
      await page.locator('#history li', { hasText: 'Comb' }).click();
      await quiet(page);
      expect((await stats(page)).lengths).toEqual(undone.lengths);
    }, SESSION_MS);

    it('curls the hair it is clicked on, keeping every strand its length', async () => {
      await startOver(page, await sessionUpTo(2), quiet);
      const before = await stats(page);
      await curl(page);
      await shot(page, '4-curl');
      const after = await stats(page);
      expect(moved(before, after, 1)).toBeGreaterThan(50);
      for (let i = 0; i < after.lengths.length; i++) expect(Math.abs(after.lengths[i] - before.lengths[i])).toBeLessThan(0.02 * before.lengths[i] + 0.05);
      expect((await state(page)).history.done.at(-1)).toBe('Curl (helix)');
    }, SESSION_MS);

    it('paints a selection, locks it, and a comb over it leaves it alone', async () => {
      // Combed, cut and curled first, as in the session: the second comb then has hair to move beside the locked.
      await startOver(page, await sessionUpTo(3), quiet);
      await paint(page, quiet);
      expect((await state(page)).tool).toBe('select');
      const painted = await stats(page);
      expect(painted.selected).toBeGreaterThan(25);
      await lock(page, 'lock');
      const locked = await stats(page);
      expect(locked.locked).toBe(painted.selected);
      await shot(page, '5-locked');
      await combOver(page, quiet);
      const combed = await stats(page);
      // Locked strands kept their tips, bit for bit; others under the comb moved.
      const flags = await page.evaluate(() => window.coif.viewportFlags());
      let lockedMoved = 0, lockedCount = 0;
      for (let s = 0; s < flags.length; s++) {
        if (!(flags[s] & STRAND_LOCKED)) continue;
        lockedCount++;
        if ([0, 1, 2].some((k) => combed.tips[s * 3 + k] !== locked.tips[s * 3 + k])) lockedMoved++;
      }
      expect(lockedCount).toBe(locked.locked);
      expect(lockedMoved).toBe(0);
      expect(moved(locked, combed, 0.5)).toBeGreaterThan(25);
      // Unlock with nothing selected: all hair.
      await lock(page, 'unlock', quiet);
      expect((await stats(page)).locked).toBe(0);
    }, SESSION_MS);

    it('braids three parts picked in the braid panel', async () => {
      await startOver(page, await sessionUpTo(6), quiet);
      const before = await stats(page);
      await braid(page, quiet);
      await page.evaluate(() => window.coif.setCamera(-20, 10, -80));
      await settle(page);
      await shot(page, '6-braid');
      expect((await state(page)).history.done.at(-1)).toMatch(/^Braid/);
      expect(moved(before, await stats(page), 1)).toBeGreaterThan(250);
    }, SESSION_MS);
  });

  describe('from the styled session, saved to a file', () => {
    // Each draws the hair (settle) before a screenshot of the page.
    beforeEach(async () => { await startOver(page, (await savedSession()).text, quiet); }, SESSION_MS);

    it('opens the saved file in a fresh app and gets the same hair', async () => {
      const saved = await savedSession();
      // The fresh app's own hair is replaced by the file's (its parameters with it): as little of it as may be.
      const fresh = await app.open(FEW);
      await quiet(fresh);
      await fresh.setInputFiles('#open-file', { name: 'style.coif.json', mimeType: 'application/json', buffer: Buffer.from(saved.text) });
      await fresh.waitForFunction(() => window.coif.state().history.done.length === 7, undefined, { timeout: 120_000 });
      await quiet(fresh);
      expect((await stats(fresh)).tips).toEqual(saved.tips);
      await fresh.close();
    }, SESSION_MS);

    it('refuses a broken style file with the error shown, and keeps the work', async () => {
      const before = await stats(page);
      await page.setInputFiles('#open-file', { name: 'broken.coif.json', mimeType: 'application/json', buffer: Buffer.from('{"format": "coif-style", "version": 1, "operations": [') });
      await page.waitForFunction(() => document.getElementById('message')!.textContent !== '', undefined, { timeout: 30_000 });
      await settle(page);
      await shot(page, '8-broken-file');
      expect(await page.textContent('#message')).toMatch(/broken\.coif\.json/);
      await expect.poll(() => page.locator('sl-alert[variant="danger"]').first().textContent()).toContain('Your work is unchanged');
      expect((await stats(page)).tips).toEqual(before.tips);
      expect((await state(page)).history.done).toHaveLength(7);
    }, SESSION_MS);

    it('sets a growth direction and paints the scalp bare: the hair regrows from it, the groom kept', async () => {
      const before = await state(page);
      const beforeStats = await stats(page);
      await page.keyboard.press('0');
      expect((await state(page)).tool).toBe('scalp');
      // A growth drag on the left fringe, toward the head's left: that region's hair leans there.
      await page.click('#scalp-mode sl-radio-button[value="growth"]');
      const from = await page.evaluate(() => window.coif.project(3, 10, 7));
      await page.mouse.move(from[0], from[1]);
      await page.mouse.down();
      for (let k = 1; k <= 5; k++) await page.mouse.move(from[0] + 12 * k, from[1]);
      await page.mouse.up();
      await quiet(page);
      const leaned = await stats(page);
      // The same strands, the fringe's regrown along the new direction; the operations replayed on them, the edit a step after them.
      expect(leaned.tips.length).toBe(beforeStats.tips.length);
      expect(moved(beforeStats, leaned, 0.5)).toBeGreaterThan(leaned.tips.length / 3 * 0.01);
      const leanedDone = [...before.history.done, 'Growth direction'];
      expect((await state(page)).history.done).toEqual(leanedDone);
      // Paint a stripe over the top bare.
      await page.click('#scalp-mode sl-radio-button[value="remove"]');
      const a = await page.evaluate(() => window.coif.project(-3, 11, 4));
      const b = await page.evaluate(() => window.coif.project(3, 11, 4));
      await page.mouse.move(a[0], a[1]);
      await page.mouse.down();
      for (let k = 1; k <= 8; k++) await page.mouse.move(a[0] + ((b[0] - a[0]) * k) / 8, a[1] + ((b[1] - a[1]) * k) / 8);
      await page.mouse.up();
      await quiet(page);
      await shot(page, '10-scalp-bare');
      const bare = await state(page);
      expect(bare.strands).toBeLessThan(before.strands * 0.99);
      // The operations kept; the stripe's dabs steps after them.
      expect(bare.history.done.slice(0, leanedDone.length)).toEqual(leanedDone);
      const dabs = bare.history.done.slice(leanedDone.length);
      expect(dabs.length).toBeGreaterThan(0);
      expect(dabs.every((d) => d === 'Delete hair')).toBe(true);
      await page.keyboard.press('2');
      await settle(page);
      await shot(page, '11-scalp-regrown');
      // Saved with the style: the document carries the edited scalp.
      const download = page.waitForEvent('download');
      await page.keyboard.press('Control+s');
      const doc = JSON.parse(readFileSync(await (await download).path(), 'utf8'));
      expect(doc.scalp.area.triangles.length).toBeGreaterThan(100);
      expect(doc.scalp.growth.regions[0].dir[0]).toBeGreaterThan(0.5);
    }, SESSION_MS);
  });

  // Sets up all it relies on itself: the saved work, and the page reloaded onto it.
  it('offers saved work that cannot be restored as a file, and starts fresh', async () => {
    // A saved style this build cannot replay (an operation names a region that does not exist).
    const bad = JSON.parse((await savedSession()).text);
    bad.operations[0].selection = { regions: ['fringe middle'] };
    // No autosave still under way may write over it.
    await autosaved(page);
    await page.evaluate(([style, operations]) => new Promise<void>((resolve, reject) => {
      const open = indexedDB.open('coif');
      open.onsuccess = () => {
        const tx = open.result.transaction('autosave', 'readwrite');
        tx.objectStore('autosave').put({ style, savedAt: Date.now(), operations }, 'style');
        tx.oncomplete = () => resolve();
        tx.onerror = () => reject(tx.error);
      };
      open.onerror = () => reject(open.error);
    }), [JSON.stringify(bad), bad.operations.length] as const);
    // Opened again (as a reload does) at an address that grows little fresh hair: the saved style's is LIGHT_DENSITY.
    await page.goto(app.url + FEW);
    await settle(page);
    const notice = page.locator('sl-alert[variant="warning"]').first();
    await expect.poll(() => notice.textContent()).toContain('could not be restored');
    expect(await notice.textContent()).toContain('unknown region "fringe middle"');
    const href = await notice.locator('a[download]').getAttribute('href');
    expect(href).toMatch(/^blob:/);
    await shot(page, '12-unrestorable');
    // Fresh hair, grown with the address's parameters, not the saved style's.
    const s = await state(page);
    expect(s.history.done).toEqual([]);
    expect(s.params.density).toBe(FEW_DENSITY);
    expect(s.strands).toBeGreaterThan(1_000);
  }, SESSION_MS);
});
