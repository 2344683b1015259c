/**
 * The body's field: its slope bounds how fast the sampled distance changes,
 * which the simulation trusts to skip a node that has not moved far enough
 * since it was last clear of the body.
 */
import { describe, expect, it } from 'vitest';
import { createRandom } from '../../src/core/random.ts';
import { buildBodySdf, sampleSdf } from '../../src/physics/body-sdf.ts';
import { mannequinPrepared } from '../tools/fixtures.ts';

describe('body field', () => {
  it('changes no faster than its slope between nearby points around the skin, and the slope is that of a distance', () => {
    const head = mannequinPrepared().head, sdf = buildBodySdf(head), random = createRandom(16), g = new Float64Array(3);
    expect(sdf.slope).toBeGreaterThanOrEqual(1);
    expect(sdf.slope).toBeLessThan(1.8);
    const pos = head.positions;
    let steepest = 0;
    for (let s = 0; s < 20000; s++) {
      // A point within a centimetre of a vertex, and one up to 3 mm from it.
      const v = Math.floor(random() * pos.length / 3) * 3;
      const p = [0, 1, 2].map((k) => pos[v + k] + (random() - 0.5) * 2);
      const q = p.map((c) => c + (random() - 0.5) * 0.6);
      const d = Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
      if (d < 1e-6) continue;
      const change = Math.abs(sampleSdf(sdf, p[0], p[1], p[2], g) - sampleSdf(sdf, q[0], q[1], q[2], g));
      steepest = Math.max(steepest, change / d);
    }
    expect(steepest).toBeLessThanOrEqual(sdf.slope);
    // The points cross the skin, where the field is steep.
    expect(steepest).toBeGreaterThan(0.9);
  });
});
