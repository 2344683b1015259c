/**
 * The groom's colour through every format that carries it: written by
 * exportGroom, read back by readStrandFile as an import reads it.
 */
import { describe, expect, it } from 'vitest';
import { exportGroom, EXPORT_FORMATS, type ExportFormat } from '../../src/io/groom-export.ts';
import { readStrandFile } from '../../src/io/hair-import.ts';
import { readUsdCurves } from '../../src/io/usd-curves.ts';
import { readAlembicCurves } from '../../src/io/alembic-curves.ts';
import { createMannequin } from '../../src/core/mannequin.ts';
import { strandColours, strandPigments, type HairColour } from '../../src/core/hair-colour.ts';
import { straightGroom } from '../tools/fixtures.ts';

const groom = straightGroom([[-6, 30, 0], [0, 30, 0], [6, 30, 0], [0, 30, 6]], { perWisp: 5, segments: 6 });
const colour: HairColour = {
  melanin: 0.75, redness: 0.3, tipMelanin: 0.35, tipRedness: 0.6, variation: 0.2, seed: 3,
  paint: [{ centre: [6, 30, 0], radius: 1, melanin: 0.1, redness: 0.9, strength: 1 }],
};
const head = createMannequin();
const files = (format: ExportFormat, curves: 'strands' | 'all' = 'strands') =>
  exportGroom(groom.model, head, 'g', { format, units: 'cm', up: 'y', curves, head: 'none' }, colour);
const s = groom.model.strands;
const want = strandColours(colour, s.positions(), s.offsets());
const pig = strandPigments(colour, s.positions(), s.offsets());

describe('the colour in exported files', () => {
  it('is the colour computed for each strand, varied per strand and from root to tip', () => {
    const n = s.strandCount, o = s.offsets();
    expect(new Set(Array.from({ length: n }, (_, i) => want[o[i] * 3])).size).toBeGreaterThan(n / 2);
    // Lighter at the tip, but where the dab painted root and tip alike (wisp 2, strands 10..14).
    for (let i = 0; i < n; i++) if (i < 10 || i >= 15) expect(want[(o[i + 1] - 1) * 3]).toBeGreaterThan(want[o[i] * 3]);
    // The wisp under the dab is blond at the root.
    expect(pig.melanin[10]).toBeLessThan(0.13);
  });

  it.each([['ply', 0.5 / 255 + 1e-6], ['hair', 0], ['abc', 0], ['usd', 1e-6]] as const)('survives %s and its reading', (format, tolerance) => {
    const [file] = files(format);
    expect(file.name).toBe('g' + EXPORT_FORMATS[format]);
    const back = readStrandFile(file.name, file.bytes);
    expect(back.colors!.length).toBe(want.length);
    for (let i = 0; i < want.length; i++) expect(Math.abs(back.colors![i] - want[i])).toBeLessThanOrEqual(tolerance);
  });

  it('carries each strand\'s melanin in USD and Alembic, and USD says displayColor', () => {
    const text = new TextDecoder().decode(files('usd')[0].bytes);
    for (const pv of ['color3f[] primvars:displayColor', 'float[] primvars:melanin', 'float[] primvars:melaninRedness', 'float[] primvars:tipMelanin', 'float[] primvars:tipMelaninRedness']) expect(text).toContain(pv);
    const fromUsd = readUsdCurves(files('usd')[0].bytes, 'g.usda')[0].data.pigment!;
    const fromAbc = readAlembicCurves(files('abc')[0].bytes, 'g.abc')[0].data.pigment!;
    expect(new TextDecoder('latin1').decode(files('abc')[0].bytes)).toContain('groom_color');
    for (let i = 0; i < s.strandCount; i++) {
      const four = [pig.melanin[i], pig.redness[i], pig.tipMelanin[i], pig.tipRedness[i]];
      four.forEach((v, k) => { expect(fromAbc[i * 4 + k]).toBe(v); expect(fromUsd[i * 4 + k]).toBeCloseTo(v, 6); });
    }
  });

  it('colours the guides too, and leaves files without a colour as they were', () => {
    const usd = readUsdCurves(files('usd', 'all')[0].bytes, 'g.usda');
    expect(usd.map((c) => c.guide)).toEqual([false, true]);
    expect(usd[1].data.colors!.length).toBe(usd[1].data.points.length);
    const plain = exportGroom(groom.model, head, 'g', { format: 'usd', units: 'cm', up: 'y', curves: 'strands', head: 'none' });
    expect(new TextDecoder().decode(plain[0].bytes)).not.toContain('melanin');
    expect(readStrandFile('g.ply', exportGroom(groom.model, head, 'g', { format: 'ply', units: 'cm', up: 'y', curves: 'strands', head: 'none' })[0].bytes).colors).toBeUndefined();
  });
});
