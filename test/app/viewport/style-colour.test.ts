import { describe, expect, it } from 'vitest';
import { Group } from 'three';
import { colourRenderSettings, withStyleColour } from '../../../src/render/colour-settings.ts';
import { resolveRenderSettings } from '../../../src/render/render-settings.ts';
import { hairShadingFromSettings } from '../../../src/render/hair-bsdf.ts';
import { lineColour } from '../../../src/render/hair-lines.ts';
import { melaninColour, strandColours, type HairColour } from '../../../src/core/hair-colour.ts';
import { HairDrawables } from '../../../src/app/viewport/hair-drawables.ts';
import type { HairMessage } from '../../../src/editor/editor-protocol.ts';

const colour: HairColour = { melanin: 0.7, redness: 0.4, tipMelanin: 0.2, tipRedness: 0.7, variation: 0.15, seed: 0 };

describe('the groom\'s colour for the renderers', () => {
  it('is melanin for the physically based shading and its colours for the RGB ones', () => {
    const s = resolveRenderSettings(colourRenderSettings(colour));
    expect([s.melanin, s.tipMelanin, s.redness, s.melaninVariation]).toEqual([0.7, 0.2, 0.4, 0.15]);
    expect(s.hairBase).toEqual(melaninColour(0.7, 0.4));
    expect(s.hairTip).toEqual(melaninColour(0.2, 0.7));
    const u = hairShadingFromSettings(s);
    expect([u.rootMelanin, u.tipMelanin]).toEqual([0.7, 0.2]);
  });

  it('is what coif render and the scene take where the options give no colour of their own', () => {
    expect(withStyleColour({ width: 64 }, colour)).toEqual({ ...colourRenderSettings(colour), width: 64 });
    expect(withStyleColour({ hairBase: [0.5, 0.4, 0.3] }, colour)).toEqual({ hairBase: [0.5, 0.4, 0.3] });
    expect(withStyleColour({ melanin: 0.1 }, colour)).toEqual({ melanin: 0.1 });
    expect(withStyleColour({ width: 64 }, undefined)).toEqual({ width: 64 });
  });

  it('draws each point of the quick lines in its colour, repainting only new dabs as a full repaint would', () => {
    const n = 30, k = 4, points = new Float32Array(n * k * 3), offsets = Uint32Array.from({ length: n + 1 }, (_, i) => i * k);
    for (let s = 0; s < n; s++) for (let i = 0; i < k; i++) points.set([s % 6, 10 - i, Math.floor(s / 6)], (s * k + i) * 3);
    const msg = {
      type: 'hair', points, offsets, keyPoints: points, keyOffsets: offsets, wispOffsets: Uint32Array.of(0, n), flags: new Uint8Array(n), colour,
    } as unknown as HairMessage;
    const d = new HairDrawables(new Group());
    d.set(msg);
    const attr = () => (d as unknown as { lines: { geometry: { getAttribute(n: string): { array: Float32Array } | undefined } } }).lines.geometry.getAttribute('strandColour');
    const want = strandColours(colour, points, offsets);
    attr()!.array.forEach((v, i) => expect(v).toBeCloseTo(lineColour(want[i]), 6));
    const dab = (x: number) => ({ centre: [x, 10, 1] as [number, number, number], radius: 1.5, melanin: 0.05, redness: 0.9, strength: 0.7 });
    d.setStyleColour({ ...colour, paint: [dab(1)] }, points, offsets);
    d.setStyleColour({ ...colour, paint: [dab(1), dab(3)] }, points, offsets);
    const painted = strandColours({ ...colour, paint: [dab(1), dab(3)] }, points, offsets);
    attr()!.array.forEach((v, i) => expect(v).toBeCloseTo(lineColour(painted[i]), 6));
    d.setStyleColour(undefined, points, offsets);
    expect(attr()).toBeUndefined();
  });
});
