import { describe, expect, it } from 'vitest';
import { subdivideCardinal, subdivideStrands } from '../../src/core/cardinal-spline.ts';

// Three strands of 4, 1 and 3 points.
const offsets = Uint32Array.of(0, 4, 5, 8);
const pts = new Float32Array([0, 0, 0, 1, 2, 0, 3, 1, 1, 4, -1, 2, 7, 7, 7, 5, 0, 0, 6, 1, 0, 8, 3, 1]);

describe('cardinal splines of some strands', () => {
  it('write a strand in place as subdividing them all does, and nothing beside it', () => {
    const all = subdivideCardinal(pts, offsets, 3);
    // Strand 2 moved: resampled again into the whole hair's output, at its own place.
    const moved = pts.slice();
    for (let i = 15; i < 24; i++) moved[i] += 0.5;
    const out = all.points.slice();
    const end = subdivideStrands(out, all.offsets[2], moved, offsets, 2, 3, 3);
    expect(end).toBe(all.offsets[3]);
    expect([...out]).toEqual([...subdivideCardinal(moved, offsets, 3).points]);
    // Strands 0 and 1 as they were.
    expect([...out.subarray(0, all.offsets[2] * 3)]).toEqual([...all.points.subarray(0, all.offsets[2] * 3)]);
  });

  it('write a range of strands one after another from the point given', () => {
    const all = subdivideCardinal(pts, offsets, 2);
    const out = new Float32Array((all.offsets[3] - all.offsets[1]) * 3);
    expect(subdivideStrands(out, 0, pts, offsets, 1, 3, 2)).toBe(all.offsets[3] - all.offsets[1]);
    expect([...out]).toEqual([...all.points.subarray(all.offsets[1] * 3)]);
  });
});
