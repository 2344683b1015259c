import { describe, expect, it } from 'vitest';
import { createMannequin } from '../../src/core/mannequin.ts';
import { buildContourBuffers, isInside, resolveCollisions } from '../../src/core/contour-buffers.ts';
import { InsideTest } from '../../src/core/inside-test.ts';
import { createRandom } from '../../src/core/random.ts';

const head = createMannequin();

describe('contour buffers', () => {
  it('contain the body: every point the exact test calls inside, the buffers call inside', () => {
    const buffers = buildContourBuffers(head, 128);
    const exact = new InsideTest(head);
    const random = createRandom(3);
    let inside = 0;
    for (let i = 0; i < 20_000; i++) {
      const x = -22 + 44 * random(), y = -34 + 48 * random(), z = -13 + 27 * random();
      if (exact.isInside(x, y, z)) { inside++; expect(isInside(buffers, x, y, z)).toBe(true); }
    }
    expect(inside).toBeGreaterThan(2000);
  });

  it('move points from inside the head to just outside it, along the nearest way out', () => {
    const buffers = buildContourBuffers(head, 256);
    const exact = new InsideTest(head);
    const random = createRandom(5);
    const pts: number[] = [];
    while (pts.length < 3 * 2000) {
      const x = -8 + 16 * random(), y = -2 + 15 * random(), z = -10 + 20 * random();
      if (exact.isInside(x, y, z)) pts.push(x, y, z);
    }
    const points = Float32Array.from(pts);
    const before = points.slice();
    expect(resolveCollisions(buffers, points, 0, 2000, 0.05)).toBe(2000);
    let still = 0;
    for (let i = 0; i < 2000; i++) {
      if (exact.isInside(points[i * 3], points[i * 3 + 1], points[i * 3 + 2])) still++;
      // Moved along one axis only.
      const moved = [0, 1, 2].filter((k) => points[i * 3 + k] !== before[i * 3 + k]);
      expect(moved.length).toBe(1);
    }
    expect(still / 2000).toBeLessThan(0.001);
  });

  it('leave outside points where they are', () => {
    const buffers = buildContourBuffers(head, 256);
    const points = new Float32Array([0, 20, 0, 15, 5, 0, 0, 0, 20, 0, -40, 0]);
    expect(resolveCollisions(buffers, points)).toBe(0);
  });
});
