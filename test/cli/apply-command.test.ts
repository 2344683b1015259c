import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { coif, failsHere } from './run-coif.ts';
import { createMannequin } from '../../src/core/mannequin.ts';
import { resolveParams } from '../../src/core/params.ts';
import { headReference, writeStyleDocument } from '../../src/style/style-document.ts';
import { defaultToolParams } from '../../src/tools/tool-params.ts';
import { writeScalpedStyle } from './fixture-style.ts';

const dir = mkdtempSync(join(tmpdir(), 'coif-apply-'));
const file = (name: string, text: string) => { const p = join(dir, name); writeFileSync(p, text); return p; };
const doc = {
  head: headReference(createMannequin()),
  params: resolveParams({ density: 12, length: 30, segments: 30 }),
  operations: [
    { tool: 'scissors' as const, params: { radius: 30, blade: 'plane' as const }, path: [{ position: [0, -10, 0] as [number, number, number], direction: [0, 1, 0] as [number, number, number] }], symmetry: false },
    { tool: 'comb' as const, params: defaultToolParams('comb'), path: [{ position: [4, 8, -8] as [number, number, number], direction: [0, 0, 1] as [number, number, number] }, { position: [6, 2, -9] as [number, number, number], direction: [0, 0, 1] as [number, number, number] }], symmetry: true },
  ],
};

describe('coif apply', () => {
  it('reports the hair area of a style\'s edited scalp, the one its hair grows on', async () => {
    const { file: style, areaCm2 } = writeScalpedStyle(join(dir, 'half.coif.json'));
    expect(JSON.parse((await coif('apply', style, '--json')).stdout).hairAreaCm2).toBeCloseTo(areaCm2, 1);
  });

  it('replays a style document and prints statistics as JSON', async () => {
    const style = file('cut.coif.json', writeStyleDocument(doc));
    const stats = JSON.parse((await coif('apply', style, '--json')).stdout);
    expect(stats.operations).toBe(2);
    expect(stats.tools).toEqual({ scissors: 1, comb: 1 });
    expect(stats.cutStrands).toBeGreaterThan(stats.strands * 0.3);
    // Uncut, the mean would be about 30 cm less 6% length variation.
    expect(stats.meanLengthCm).toBeLessThan(25);
    expect(stats.nodesInside / stats.nodesChecked).toBeLessThan(0.001);
    // `coif model --style` grows the same hair; with more hairs the groom (the cut) stays.
    const same = JSON.parse((await coif('model', '--style', style, '--json')).stdout);
    expect(same.nodes).toBe(stats.nodes);
    const denser = JSON.parse((await coif('model', '--style', style, '--hairs', String(stats.strands * 2), '--json')).stdout);
    expect(denser.strands).toBeGreaterThan(stats.strands * 1.9);
    expect(denser.meanLengthCm).toBeCloseTo(stats.meanLengthCm, 0);
    expect(denser.cutStrands / denser.strands).toBeCloseTo(stats.cutStrands / stats.strands, 1);
  });

  it('prints a readable summary', async () => {
    const { stdout } = await coif('apply', file('plain.coif.json', writeStyleDocument(doc)));
    expect(stdout).toMatch(/2 operations \(1 scissors, 1 comb\)/);
    expect(stdout).toMatch(/strands\s+\d+ \(\d+ cut/);
  });

  it('names the file, the JSON path and the reason for a bad document', async () => {
    const bad = JSON.parse(writeStyleDocument(doc));
    bad.operations[1].params.radius = -1;
    const r = await failsHere('apply', file('bad.coif.json', JSON.stringify(bad)));
    expect(r.code).toBe(1);
    expect(r.stderr).toMatch(/operations\[1\]\.params\.radius: must be between 0.1 and 100 \(got -1\) \(in .*bad\.coif\.json\)/);
    const newer = JSON.parse(writeStyleDocument(doc));
    newer.version = 9;
    expect((await failsHere('apply', file('newer.coif.json', JSON.stringify(newer)))).stderr).toMatch(/version 9, newer than this Coif reads/);
    expect((await failsHere('apply', join(dir, 'missing.coif.json'))).stderr).toMatch(/missing\.coif\.json: file not found/);
    expect((await failsHere('apply')).code).toBe(2);
  });
});
