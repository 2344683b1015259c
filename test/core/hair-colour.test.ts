import { describe, expect, it } from 'vitest';
import { melaninColour, paintDab, paintedPigments, pointColours, strandColours, strandPigments, type HairColour } from '../../src/core/hair-colour.ts';
import { absorptionFromMelanin, colorFromAbsorption, melaninConcentrations } from '../../src/core/melanin.ts';
import { strandVaried } from '../../src/core/strand-variation.ts';

/** `n` strands of `k` points on a line of roots 1 cm apart along x, hanging down. */
function strands(n: number, k: number): { points: Float32Array; offsets: Uint32Array } {
  const points = new Float32Array(n * k * 3), offsets = new Uint32Array(n + 1);
  for (let s = 0; s < n; s++) {
    offsets[s + 1] = (s + 1) * k;
    for (let i = 0; i < k; i++) points.set([s, 10 - i, 0], (s * k + i) * 3);
  }
  return { points, offsets };
}

const brown: HairColour = { melanin: 0.6, redness: 0.3, variation: 0.2, seed: 7 };

describe('hair colour', () => {
  it('is the same bits for the same description, and another pattern for another seed', () => {
    const { points, offsets } = strands(200, 5);
    const a = strandColours(brown, points, offsets), b = strandColours({ ...brown }, points.slice(), offsets.slice());
    expect(Buffer.from(a.buffer).equals(Buffer.from(b.buffer))).toBe(true);
    const other = strandPigments({ ...brown, seed: 8 }, points, offsets).melanin, mine = strandPigments(brown, points, offsets).melanin;
    expect(other.filter((m, i) => m !== mine[i]).length).toBeGreaterThan(190);
  });

  it('varies each strand\'s melanin within 1 ± variation, spread over that range', () => {
    const { points, offsets } = strands(2000, 2);
    const m = strandPigments(brown, points, offsets).melanin;
    const lo = Math.min(...m), hi = Math.max(...m);
    expect(lo).toBeGreaterThanOrEqual(0.6 * 0.8 - 1e-6);
    expect(hi).toBeLessThanOrEqual(0.6 * 1.2 + 1e-6);
    // Uniform factors: 2000 of them come within 1% of both ends of the range.
    expect(lo).toBeLessThan(0.6 * 0.81);
    expect(hi).toBeGreaterThan(0.6 * 1.19);
    const mean = m.reduce((a, b) => a + b, 0) / m.length;
    expect(mean).toBeCloseTo(0.6, 2);
    expect(new Set(strandPigments({ ...brown, variation: 0 }, points, offsets).melanin).size).toBe(1);
  });

  it('with seed 0 varies a strand as the renderer varies strand i', () => {
    const { points, offsets } = strands(50, 2);
    const m = strandPigments({ ...brown, seed: 0 }, points, offsets).melanin;
    m.forEach((v, i) => expect(v).toBe(Math.fround(strandVaried(Math.fround(0.6), 0.2, i, 'melanin'))));
  });

  it('takes melanin to RGB by Cycles\' absorption and Chiang\'s colour, darker with more melanin, redder with more redness', () => {
    const c = melaninConcentrations(0.6, 0.3);
    const want = colorFromAbsorption(absorptionFromMelanin(c.eumelanin, c.pheomelanin), 0.3);
    melaninColour(0.6, 0.3).forEach((v, k) => expect(v).toBeCloseTo(want[k], 12));
    expect(melaninColour(0.9, 0.3)[1]).toBeLessThan(melaninColour(0.3, 0.3)[1]);
    const red = melaninColour(0.5, 1), ash = melaninColour(0.5, 0);
    expect(red[0] / red[2]).toBeGreaterThan(ash[0] / ash[2]);
    expect(melaninColour(0, 0)).toEqual([1, 1, 1]);
  });

  it('blends from the root\'s pigment to the tip\'s along each strand', () => {
    const { points, offsets } = strands(3, 5);
    const rgb = strandColours({ melanin: 0.9, redness: 0.2, tipMelanin: 0.3, tipRedness: 0.8, variation: 0, seed: 0 }, points, offsets);
    const root = melaninColour(0.9, 0.2), tip = melaninColour(0.3, 0.8), mid = melaninColour(0.6, 0.5);
    for (let s = 0; s < 3; s++) {
      for (let k = 0; k < 3; k++) {
        expect(rgb[(s * 5) * 3 + k]).toBeCloseTo(root[k], 6);
        expect(rgb[(s * 5 + 2) * 3 + k]).toBeCloseTo(mid[k], 6);
        expect(rgb[(s * 5 + 4) * 3 + k]).toBeCloseTo(tip[k], 6);
      }
    }
  });

  it('colours a strand of one pigment root to tip in that pigment\'s colour at every point', () => {
    const { points, offsets } = strands(4, 6);
    const rgb = strandColours({ ...brown, variation: 0 }, points, offsets), want = melaninColour(Math.fround(0.6), Math.fround(0.3));
    for (let i = 0; i < 24; i++) for (let k = 0; k < 3; k++) expect(rgb[i * 3 + k]).toBe(Math.fround(want[k]));
  });

  it('paints the strands rooted under a dab, fully at its centre, fading to its rim, and no others', () => {
    const { points, offsets } = strands(11, 3);
    const dab = { centre: [5, 10, 0] as [number, number, number], radius: 3, melanin: 0.1, redness: 0.9, strength: 1 };
    const p = paintedPigments({ ...brown, paint: [dab] }, points, offsets);
    expect(p.melanin[5]).toBeCloseTo(0.1, 6);
    expect(p.tipRedness[5]).toBeCloseTo(0.9, 6);
    // 1 cm off: weight (1 - 1/9)^2.
    expect(p.melanin[4]).toBeCloseTo(0.6 + (0.1 - 0.6) * (8 / 9) ** 2, 6);
    expect(p.melanin[6]).toBeCloseTo(p.melanin[4], 6);
    for (const s of [0, 1, 2, 8, 9, 10]) expect(p.melanin[s]).toBe(Math.fround(0.6));
    // A dab added later is the same as one painted with the rest.
    const q = paintedPigments(brown, points, offsets);
    // It tells which strands it painted: those rooted within 3 cm of x = 5.
    expect(paintDab(q, points, offsets, dab)).toEqual([3, 4, 5, 6, 7]);
    expect(q).toEqual(p);
    // Half strength: half way there.
    expect(paintedPigments({ ...brown, paint: [{ ...dab, strength: 0.5 }] }, points, offsets).melanin[5]).toBeCloseTo(0.35, 6);
    expect(pointColours(p, offsets).length).toBe(33 * 3);
  });
});
