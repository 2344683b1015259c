import { describe, expect, it } from 'vitest';
import { COLOR_SOURCE_SHIFT, colorSources, packStrands } from '../../../src/render/webgpu/strand-buffers.ts';

/** Three strands of 3, 1 and 2 points along x (the middle one a lone point). */
const points = new Float32Array([0, 0, 0, 1, 0, 0, 2, 0, 0, 5, 5, 5, 0, 1, 0, 1, 1, 0]);
const offsets = new Uint32Array([0, 3, 4, 6]);
const entry = (control: number, share: number) => (control << COLOR_SOURCE_SHIFT) | Math.round(share * 256);

describe('colorSources', () => {
  it('points each subdivided point at its control point and its share of the way to the next', () => {
    expect([...colorSources(offsets, 2, 1)]).toEqual([
      entry(0, 0), entry(0, 0.5), entry(1, 0), entry(1, 0.5), entry(2, 0),
      entry(3, 0),
      entry(4, 0), entry(4, 0.5), entry(5, 0),
    ]);
  });

  it('lines up with the subdivided and control points packStrands gives, strands skipped by the stride included', () => {
    for (const [subdivisions, stride] of [[1, 1], [3, 1], [4, 2]]) {
      const drawn = packStrands(points, offsets, subdivisions, stride);
      const control = packStrands(points, offsets, 1, stride);
      const sources = colorSources(offsets, subdivisions, stride);
      expect(sources.length).toBe(drawn.pointCount);
      for (let i = 0; i < sources.length; i++) {
        const j = sources[i] >>> COLOR_SOURCE_SHIFT, share = (sources[i] & 255) / 256;
        // Same strand, and as far along it as its share between the two control points says (256ths: within 0.005).
        expect(control.strandOf[j]).toBe(drawn.strandOf[i]);
        if (share === 0) expect(drawn.points.subarray(i * 4, i * 4 + 4)).toEqual(control.points.subarray(j * 4, j * 4 + 4));
        else expect(drawn.points[i * 4 + 3]).toBeCloseTo(control.points[j * 4 + 3] * (1 - share) + control.points[(j + 1) * 4 + 3] * share, 2);
      }
    }
  });
});

describe('packStrands', () => {
  it('gives the first point of each strand it packs, and the point count last, the splat\'s strand walks', () => {
    for (const [subdivisions, stride] of [[1, 1], [3, 1], [4, 2]]) {
      const packed = packStrands(points, offsets, subdivisions, stride);
      expect(packed.firsts.length).toBe(packed.strandCount + 1);
      expect(packed.firsts[packed.strandCount]).toBe(packed.pointCount);
      for (let k = 0; k < packed.strandCount; k++) {
        const [first, end] = [packed.firsts[k], packed.firsts[k + 1]];
        // One strand from first to end, another after it.
        for (let i = first; i < end; i++) expect(packed.strandOf[i]).toBe(packed.strandOf[first]);
        if (end < packed.pointCount) expect(packed.strandOf[end]).not.toBe(packed.strandOf[first]);
      }
    }
    expect([...packStrands(points, offsets, 2, 1).firsts]).toEqual([0, 5, 6, 9]);
  });
});
