/**
 * Strand colours through HairRenderer's patches in real Chromium (WebGL2 on
 * SwiftShader): whether patched strands bring new pigments or keep theirs, or
 * the whole hair comes again with new pigments or none, the renderer draws
 * bit for bit what a fresh renderer given the result draws; pigments that do
 * not fit are refused whole. The app's rendered shading gives its renderer the
 * style's colour so.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { openVitePage } from './vite-page.ts';
import type { ColourPatchResult } from './strand-colour-page.ts';

const STRANDS = 6_000;
/** Runs that start and end off the drawn stride (every 3rd strand), a single strand and the last one. */
const RUNS = [301, 700, 2_000, 1, 4_001, 1_500, STRANDS - 1, 1];

describe('strand colours through the renderer\'s patches', () => {
  let page: Page;
  let close: (() => Promise<void>) | undefined;
  beforeAll(async () => {
    ({ page, close } = await openVitePage('test/render/strand-colour-page.html', 'coifColourPatchReady'));
  }, 180_000);
  afterAll(async () => { await close?.(); });

  const run = (what: string) => page.evaluate(([w, n, runs]) => (window as unknown as { coifColourPatch: { run(w: string, n: number, runs: number[]): ColourPatchResult } }).coifColourPatch.run(w, n, runs), [what, STRANDS, RUNS] as const);
  const PIXELS = 120 * 120;

  it.each(['patch', 'keep', 'recolour', 'uncolour'])('%s: draws what a fresh renderer draws, and refuses pigments that do not fit', async (what) => {
    const r = await run(what);
    // The change shows, and the renderer drew it exactly.
    expect(r.startVsFresh).toBeGreaterThan(PIXELS * 0.01);
    expect(r.changedVsFresh).toBe(0);
    expect(r.refusals).toHaveLength(3);
    // Hair with no pigments left takes none in a patch.
    const none = /hair patch: pigments for hair drawn in the settings' one colour/;
    expect(r.refusals[0]).toMatch(what === 'uncolour' ? none : /strand pigments: melanin has 701 values for 700 strands/);
    expect(r.refusals[1]).toMatch(what === 'uncolour' ? none : /strand pigments: redness of strand 0 is 2, not 0\.\.1/);
    expect(r.refusals[2]).toMatch(/strand pigments: melanin has 5999 values for 6000 strands/);
  }, 60_000);

  it('the app\'s rendered shading draws the style\'s colour through a stroke\'s patches and a colour change', async () => {
    const r = await page.evaluate(([n, runs]) => (window as unknown as { coifColourPatch: { shading(n: number, runs: number[]): Record<string, number> } }).coifColourPatch.shading(n, runs), [STRANDS, RUNS] as const);
    expect(r.paintedVsBrown).toBeGreaterThan(PIXELS * 0.01);
    expect(r.paintedVsFresh).toBe(0);
    expect(r.recolouredVsFresh).toBe(0);
  }, 60_000);

  it('refuses a patch with pigments for hair drawn in the settings\' colour', async () => {
    const message = await page.evaluate((n) => (window as unknown as { coifColourPatch: { refusedWithout(n: number): string } }).coifColourPatch.refusedWithout(n), STRANDS);
    expect(message).toMatch(/hair patch: pigments for hair drawn in the settings' one colour/);
  });
});
