/** strandPigmentMaterial: a strand of its own pigment has the absorption of that melanin and redness, not varied again; its roughness still is. */
import { describe, expect, it } from 'vitest';
import { hairShadingFromSettings, strandMaterial, strandPigmentMaterial } from '../../src/render/hair-bsdf.ts';
import { absorptionFromMelanin, melaninConcentrations } from '../../src/core/melanin.ts';
import { resolveRenderSettings } from '../../src/render/render-settings.ts';

const shading = hairShadingFromSettings(resolveRenderSettings({ melanin: 0.8, redness: 0.1, melaninVariation: 0.5, roughnessVariation: 0.4 }));
const sigma = (melanin: number, redness: number) => {
  const { eumelanin, pheomelanin } = melaninConcentrations(melanin, redness);
  return absorptionFromMelanin(eumelanin, pheomelanin);
};

describe('strandPigmentMaterial', () => {
  it('absorbs as its root and tip pigment, blended along the strand, whatever the shading\'s melanin and variation', () => {
    const pigment = [0.3, 1, 0.7, 0.2];
    for (const seed of [0, 5, 1234]) {
      sigma(0.3, 1).forEach((x, k) => expect(strandPigmentMaterial(shading, seed, 0, pigment).absorption[k]).toBeCloseTo(x, 10));
      sigma(0.7, 0.2).forEach((x, k) => expect(strandPigmentMaterial(shading, seed, 1, pigment).absorption[k]).toBeCloseTo(x, 10));
      sigma(0.5, 0.6).forEach((x, k) => expect(strandPigmentMaterial(shading, seed, 0.5, pigment).absorption[k]).toBeCloseTo(x, 10));
    }
  });

  it('varies the roughness by the strand, as strandMaterial does', () => {
    const a = strandPigmentMaterial(shading, 7, 0.4, [0.5, 0.5, 0.5, 0.5]), b = strandMaterial(shading, 7, 0.4);
    expect([a.roughness, a.radialRoughness, a.cuticleTilt, a.ior]).toEqual([b.roughness, b.radialRoughness, b.cuticleTilt, b.ior]);
    expect(new Set(Array.from({ length: 20 }, (_, s) => strandPigmentMaterial(shading, s, 0, [0.5, 0.5, 0.5, 0.5]).roughness)).size).toBeGreaterThan(10);
  });
});
