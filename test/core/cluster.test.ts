import { describe, expect, it } from 'vitest';
import { centralWisp, followCluster } from '../../src/core/cluster.ts';
import { Strands } from '../../src/core/strands.ts';

/** Five straight key hairs of 6 nodes, roots on a line, each pointing its own way. */
function keys(): Strands {
  const s = Strands.uniform(5, 6);
  const p = s.positionsForWrite();
  for (let w = 0; w < 5; w++) for (let i = 0; i < 6; i++) {
    const o = (w * 6 + i) * 3;
    p[o] = w + i * 0.2 * (w - 2); p[o + 1] = -i; p[o + 2] = i * 0.1 * w;
  }
  return s;
}

describe('clusters', () => {
  it('picks the central wisp as the cluster key hair', () => {
    expect(centralWisp(keys(), new Uint32Array([0, 1, 2, 3, 4]))).toBe(2);
    expect(centralWisp(keys(), new Uint32Array([3, 4]))).toBe(3);
  });

  it('makes member key hairs follow the leader, keeping their roots', () => {
    const s = keys();
    const before = s.positions().slice();
    followCluster(s, { wisps: new Uint32Array([1, 2, 3]), keyWisp: 2 }, { clumpDegree: 0, clumpRate: 0 });
    const p = s.positions();
    for (const w of [1, 3]) {
      for (let i = 0; i < 6; i++) for (let k = 0; k < 3; k++) {
        // Parallel to the leader, offset by the root difference.
        expect(p[(w * 6 + i) * 3 + k] - p[(2 * 6 + i) * 3 + k]).toBeCloseTo(before[w * 18 + k] - before[2 * 18 + k], 5);
      }
    }
    // Wisps outside the cluster and the leader are unchanged.
    for (const w of [0, 2, 4]) expect([...p.subarray(w * 18, w * 18 + 18)]).toEqual([...before.subarray(w * 18, w * 18 + 18)]);
  });

  it('clumps members onto the leader at the tip with clump-degree 1', () => {
    const s = keys();
    followCluster(s, { wisps: new Uint32Array([0, 2, 4]), keyWisp: 2 }, { clumpDegree: 1, clumpRate: 0.2 });
    const p = s.positions();
    for (const w of [0, 4]) for (let k = 0; k < 3; k++) expect(p[(w * 6 + 5) * 3 + k]).toBeCloseTo(p[(2 * 6 + 5) * 3 + k], 5);
  });
});
