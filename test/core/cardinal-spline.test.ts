import { describe, expect, it } from 'vitest';
import { cardinalPoint, subdivideCardinal } from '../../src/core/cardinal-spline.ts';

const pts = new Float32Array([0, 0, 0, 1, 2, 0, 3, 1, 1, 4, -1, 2, 6, 0, 0]);

describe('cardinal splines', () => {
  it('pass through their control points for any tension', () => {
    for (const c of [0, 0.5, 1]) {
      const out = new Float32Array(3);
      cardinalPoint(out, 0, pts, 0, 1, 2, 3, 0, c);
      expect([...out]).toEqual([1, 2, 0]);
      cardinalPoint(out, 0, pts, 0, 1, 2, 3, 1, c);
      for (let k = 0; k < 3; k++) expect(out[k]).toBeCloseTo(pts[6 + k], 6);
    }
  });

  it('subdivided strands keep every original point and are smooth between', () => {
    const { points, offsets } = subdivideCardinal(pts, new Uint32Array([0, 5]), 4);
    expect(offsets[1]).toBe(17);
    for (let i = 0; i < 5; i++) for (let k = 0; k < 3; k++) expect(points[i * 4 * 3 + k]).toBeCloseTo(pts[i * 3 + k], 6);
    // Catmull-Rom midpoint of the span 1..2: (-P0 + 9 P1 + 9 P2 - P3) / 16.
    for (let k = 0; k < 3; k++) expect(points[6 * 3 + k]).toBeCloseTo((-pts[k] + 9 * pts[3 + k] + 9 * pts[6 + k] - pts[9 + k]) / 16, 5);
  });

  it('higher tension pulls the curve toward the chord', () => {
    const mid = (c: number) => { const o = new Float32Array(3); cardinalPoint(o, 0, pts, 0, 1, 2, 3, 0.5, c); return o; };
    const chord = [(pts[3] + pts[6]) / 2, (pts[4] + pts[7]) / 2, (pts[5] + pts[8]) / 2];
    const dist = (o: Float32Array) => Math.hypot(o[0] - chord[0], o[1] - chord[1], o[2] - chord[2]);
    expect(dist(mid(1))).toBeLessThan(1e-6);
    expect(dist(mid(0.5))).toBeLessThan(dist(mid(0)));
  });
});
