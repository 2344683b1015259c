/**
 * HairRenderer.patchHair in real Chromium (WebGL2 on SwiftShader): a renderer
 * given some strands by patches draws exactly what a fresh renderer given the
 * patched hair whole draws, light maps included, whatever the subdivision and
 * the strides of the drawn hair and of the light maps' hair.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { openVitePage } from './vite-page.ts';
import type { PatchCase, PatchResult, ShadingCase } from './patch-page.ts';

/** Over 60,000 strands the light maps draw every second strand (MAP_STRANDS in hair-renderer.ts). */
const STRANDS = 64_000;
/** Moved strands: runs that start and end off every stride, a single strand, and the last one; their neighbours stay. */
const RUNS = [301, 700, 9_000, 1, 20_003, 2_500, STRANDS - 1, 1];

describe('the renderer, patched', () => {
  let page: Page;
  let close: (() => Promise<void>) | undefined;
  beforeAll(async () => {
    ({ page, close } = await openVitePage('test/render/patch-page.html', 'coifPatchReady'));
  }, 180_000);
  afterAll(async () => { await close?.(); });

  const run = (c: PatchCase) => page.evaluate((q) => (window as unknown as { coifPatch: { run(c: PatchCase): PatchResult } }).coifPatch.run(q), c);

  // Bit for bit: the patched strands are resampled by the same code into the same places, and the rest is untouched.
  it('draws what a fresh renderer draws, at 2 subdivisions and every 3rd strand drawn', async () => {
    const r = await run({ strands: STRANDS, subdivisions: 2, detail: 1 / 3, runs: RUNS });
    // The patch shows: the hair before it differs from the patched hair.
    expect(r.unpatchedVsFresh).toBeGreaterThan(r.pixels * 0.02);
    expect(r.patchedVsFresh).toBe(0);
  });

  it('draws what a fresh renderer draws with every strand drawn as it is (the drawn hair is its own copy of the points)', async () => {
    const r = await run({ strands: STRANDS, subdivisions: 1, detail: 1, runs: RUNS });
    expect(r.unpatchedVsFresh).toBeGreaterThan(r.pixels * 0.02);
    expect(r.patchedVsFresh).toBe(0);
  });

  it('takes the whole hair again in the same layout as the strands that differ', async () => {
    const r = await page.evaluate((q) => (window as unknown as { coifPatch: { replaced(c: PatchCase): { patchedVsFresh: number; unpatchedVsFresh: number; givenVsOriginal: number } } }).coifPatch.replaced(q),
      { strands: STRANDS, subdivisions: 2, detail: 1 / 3, runs: RUNS });
    expect(r.givenVsOriginal).toBe(0);
    expect(r.unpatchedVsFresh).toBeGreaterThan(160 * 160 * 0.02);
    expect(r.patchedVsFresh).toBe(0);
  });

  // A patch of one of these runs each, 800 strands on average: 3 are given as they are; of 30, those kept would
  // hold more than the hair's 20,000 strands after 25, and the whole hair is given instead.
  const STROKE = [301, 700, 9_000, 1, 15_003, 2_500, 19_999, 1];
  const stroke = (c: ShadingCase) => page.evaluate((q) => (window as unknown as { coifPatch: { shading(c: ShadingCase): { patchedVsFresh: number; unpatchedVsFresh: number } } }).coifPatch.shading(q), c);
  for (const samples of [3, 30]) {
    it(`the rendered shading gives its renderer a stroke of ${samples} patches at its sync`, async () => {
      const r = await stroke({ strands: 20_000, runs: STROKE, samples });
      expect(r.unpatchedVsFresh).toBeGreaterThan(160 * 160 * 0.02);
      expect(r.patchedVsFresh).toBe(0);
    });
  }

  it('refuses a patch that does not fit the hair, naming why, and keeps the hair as it was', async () => {
    const r = await run({ strands: 2_000, subdivisions: 2, detail: 1 / 3, runs: [10, 30] });
    expect(r.refusals).toEqual([
      "hair patch: strands run 1 (1999, 2) goes past the hair's 2000 strands",
      'hair patch: points has 19 points, the strands patched have 20',
      'hair patch: strands has 3 numbers, not (first, count) pairs',
    ]);
    expect(r.refusedVsFresh).toBe(0);
  });
});
