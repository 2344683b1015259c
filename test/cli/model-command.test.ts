import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { coif, coifHere, failsHere, failureLine } from './run-coif.ts';
import { writeObjHair } from './fixture-hair.ts';
import { writeScalpedStyle } from './fixture-style.ts';
import { hasShared, LEE_PERRY_SMITH } from '../shared-assets.ts';
import { DEFAULT_PARAMS } from '../../src/core/params.ts';

describe('coif model', () => {
  it('grows hair on the mannequin and prints its statistics as JSON', async () => {
    const { stdout } = await coif('model', '--hairs', '5000', '--seed', '7', '--json');
    const stats = JSON.parse(stdout);
    expect(stats.head).toBe('mannequin');
    expect(Math.abs(stats.strands - 5000)).toBeLessThanOrEqual(1);
    expect(stats.nodes).toBe(stats.strands * (DEFAULT_PARAMS.segments + 1));
    expect(stats.keyHairs).toBeGreaterThan(100);
    expect(stats.nodesInside / stats.nodesChecked).toBeLessThan(0.001);
    for (const stage of ['head', 'contourBuffers', 'growthMap', 'keyHairs', 'strands', 'model']) expect(stats.ms[stage]).toBeGreaterThan(0);
    const again = JSON.parse((await coif('model', '--hairs', '5000', '--seed', '7', '--json')).stdout);
    expect(again.nodesInside).toBe(stats.nodesInside);
  });

  it('prints a readable table without --json', async () => {
    const { stdout } = await coif('model', '--hairs', '2000');
    expect(stdout).toMatch(/strands\s+2000/);
    expect(stdout).toMatch(/nodes inside\s+\d+/);
    expect(stdout).toMatch(/growthMap\s+\d+\.\d/);
  });

  it.skipIf(!hasShared)('grows on a given head', async () => {
    const stats = JSON.parse((await coif('model', '--head', LEE_PERRY_SMITH, '--hairs', '3000', '--json')).stdout);
    expect(stats.head).toBe('LeePerrySmith.glb');
    expect(stats.nodesInside / stats.nodesChecked).toBeLessThan(0.001);
  });

  it('names the file and the reason when a head cannot be read', async () => {
    const r = await failsHere('model', '--head', 'no/such/head.glb');
    expect(r.code).toBe(1);
    expect(r.stderr).toContain('no/such/head.glb: file not found');
    const e = await failsHere('model', '--head', 'package.json');
    expect(e.stderr).toContain('package.json: unsupported format ".json"');
  });

  it('refuses bad options with the range', async () => {
    expect(failureLine((await failsHere('model', '--hairs', 'many')).stderr)).toBe('coif: --hairs must be a whole number of strands (got "many")');
    expect(failureLine((await failsHere('model', '--seed=-3')).stderr)).toBe('coif: --seed must be an integer between 0 and 4294967295 (got "-3")');
    expect((await failsHere('model', '--bogus')).code).toBe(2);
  });

  it('names --hairs and its range in strands on this head, not the density behind it', async () => {
    const few = await failsHere('model', '--hairs', '300');
    expect(few.code).toBe(2);
    expect(failureLine(few.stderr)).toMatch(/^coif: --hairs must be between [\d,]+ and [\d,]+ strands on this head \([\d.]+ cm² of hair area at 1 to 1000 pores\/cm²\) \(got 300\)$/);
    expect(failureLine((await failsHere('model', '--hairs', '1000000')).stderr)).toMatch(/--hairs must be between .* \(got 1,000,000\)$/);
  });

  it('refuses --hairs for a style on imported strands, which are not regrown, rather than ignore it', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'coif-model-'));
    const style = join(dir, 'imported.coif.json');
    await coifHere('import', writeObjHair(join(dir, 'hair.obj')), '-o', style);
    const r = await failsHere('model', '--style', style, '--hairs', '5000');
    expect(r.code).toBe(2);
    expect(failureLine(r.stderr)).toMatch(/^coif: --hairs: the style starts from the 8 strands imported from hair\.obj, which are not regrown$/);
  });

  it('measures --hairs on a style\'s edited scalp, the area its hair grows on', async () => {
    const { file, areaCm2 } = writeScalpedStyle(join(mkdtempSync(join(tmpdir(), 'coif-model-')), 'half.coif.json'));
    const few = await failsHere('model', '--style', file, '--hairs', '200');
    expect(failureLine(few.stderr)).toMatch(new RegExp(`strands on this head \\(${areaCm2.toFixed(1)} cm² of hair area`));
    const stats = JSON.parse((await coif('model', '--style', file, '--hairs', '3000', '--json')).stdout);
    expect(Math.abs(stats.strands - 3000)).toBeLessThanOrEqual(1);
    expect(stats.hairAreaCm2).toBeCloseTo(areaCm2, 1);
  });
});
