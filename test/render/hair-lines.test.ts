/** The quick lines' geometry patched in place: the same buffers as one built for the patched hair, only the patched ranges uploaded. */
import { describe, expect, it } from 'vitest';
import type { BufferAttribute } from 'three';
import { buildHairGeometry, patchHairGeometry, sameLayout } from '../../src/render/hair-lines.ts';

// Four strands of 3, 4, 2 and 3 points.
const offsets = Uint32Array.of(0, 3, 7, 9, 12);
const hair = () => Float32Array.from({ length: 36 }, (_, i) => Math.sin(i * 1.7) * 5);

describe('hair geometry patches', () => {
  it('write the strands of the runs, with their tangents, as a geometry built for the patched hair', () => {
    const all = hair(), g = buildHairGeometry(all.slice(), offsets);
    g.computeBoundingBox();
    // Strands 1 and 3 moved: their points one after another.
    const moved = hair();
    for (let i = 9; i < 21; i++) moved[i] += 2;
    for (let i = 27; i < 36; i++) moved[i] -= 3;
    const points = Float32Array.of(...moved.subarray(9, 21), ...moved.subarray(27, 36));
    patchHairGeometry(g, offsets, all, Uint32Array.of(1, 1, 3, 1), points);
    const want = buildHairGeometry(moved.slice(), offsets);
    expect([...all]).toEqual([...moved]);
    for (const name of ['position', 'tangent']) {
      const attr = g.getAttribute(name) as BufferAttribute;
      expect([...attr.array]).toEqual([...want.getAttribute(name).array]);
      // Floats 9..20 and 27..35: strands 1 and 3 alone.
      expect(attr.updateRanges).toEqual([{ start: 9, count: 12 }, { start: 27, count: 9 }]);
    }
    // The bounds are of the hair before: made again where needed.
    expect(g.boundingBox).toBeNull();
  });

  it('tell layouts apart', () => {
    expect(sameLayout(offsets, offsets.slice())).toBe(true);
    expect(sameLayout(offsets, Uint32Array.of(0, 3, 7, 8, 12))).toBe(false);
    expect(sameLayout(offsets, offsets.subarray(0, 4))).toBe(false);
  });
});
