/** Statistics of grown or styled hair that `coif model` and `coif apply` print. */
import { faceCoverage, faceRaster, spikeShare } from '../core/drape-metrics.ts';
import type { HairModel } from '../core/hair-model.ts';
import { headBvh } from '../core/head-bvh.ts';
import type { HeadMesh } from '../core/head-mesh.ts';
import { InsideTest } from '../core/inside-test.ts';

export function hairStats(head: HeadMesh, model: HairModel) {
  const s = model.strands;
  let cut = 0, total = 0, longest = 0;
  for (let i = 0; i < s.strandCount; i++) {
    if (model.cut[i] < model.length[i]) cut++;
    const len = s.strandLength(i);
    total += len;
    longest = Math.max(longest, len);
  }
  // Roots lie on the skin itself, where inside and outside are undecidable; every other node is tested.
  const inside = new InsideTest(head).countInside(s.positions(), s.offsets());
  const bvh = headBvh(head);
  return {
    strands: s.strandCount,
    keyHairs: model.keys.strandCount,
    nodes: s.pointCount,
    nodesInside: inside,
    nodesChecked: s.pointCount - s.strandCount,
    cutStrands: cut,
    meanLengthCm: round(total / Math.max(1, s.strandCount), 3),
    maxLengthCm: round(longest, 3),
    clusters: model.clusters.length,
    // How the hair drapes (drape-metrics.ts): shares of the long strands ending in a spike and of the face hidden from the front.
    spikeShare: round(spikeShare(head, s, bvh), 4),
    faceCovered: round(faceCoverage(head, s, faceRaster(head, bvh)), 4),
  };
}

export function round(x: number, digits: number): number {
  const f = 10 ** digits;
  return Math.round(x * f) / f;
}
