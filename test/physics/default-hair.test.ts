/**
 * The default hair on the mannequin and on a loaded scan (Lee Perry-Smith):
 * parted around the face and draped, no spikes stand off the head and the
 * eyes, nose and mouth are clear; the paper's hair, neither parted nor draped, had spikes.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { createMannequin } from '../../src/core/mannequin.ts';
import { measureLandmarks } from '../../src/core/head-frame.ts';
import { prepareHead } from '../../src/core/hair-model.ts';
import type { HeadMesh } from '../../src/core/head-mesh.ts';
import { DEFAULT_PARAMS, resolveParams } from '../../src/core/params.ts';
import { faceCoverage, spikeShare } from '../../src/core/drape-metrics.ts';
import { headBvh } from '../../src/core/head-bvh.ts';
import { growDrapedHair } from '../../src/physics/grown-hair.ts';
import { parseHeadFile } from '../../src/io/head-file.ts';
import { hasShared, LEE_PERRY_SMITH } from '../shared-assets.ts';

/** The default hair at a third of its density (the drape and the parting do not depend on it), on `head`. */
function measure(head: HeadMesh, changes: Partial<typeof DEFAULT_PARAMS> = {}) {
  const params = resolveParams({ density: DEFAULT_PARAMS.density / 3, collisionResolution: 128, ...changes });
  const { model } = growDrapedHair(prepareHead(head, params.collisionResolution), params);
  const bvh = headBvh(head);
  return { spikes: spikeShare(head, model.strands, bvh), face: faceCoverage(head, model.strands) };
}

const mannequin = createMannequin();
const heads: [string, () => Promise<HeadMesh>][] = [['the mannequin', async () => mannequin]];
if (hasShared) heads.push(['the Lee Perry-Smith scan', async () => parseHeadFile('LeePerrySmith.glb', readFileSync(LEE_PERRY_SMITH), measureLandmarks(mannequin.positions))]);

describe('the default hair', () => {
  it.each(heads)('on %s: no spikes, the face clear; the paper\'s hair had spikes', async (_, load) => {
    const head = await load();
    const now = measure(head);
    expect(now.spikes).toBeLessThanOrEqual(0.005);
    expect(now.face).toBeLessThanOrEqual(0.02);
    const paper = measure(head, { settleSteps: 0, faceClear: 0 });
    expect(paper.spikes).toBeGreaterThan(0.01);
  });
});
