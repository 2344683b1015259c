import { describe, expect, it } from 'vitest';
import { walkCurve, walkPolyline } from '../../src/core/walk-curve.ts';
import { FramedPolyline } from '../../src/core/framed-polyline.ts';

describe('walking a polyline', () => {
  // An L with a zero-length segment in it, 4 cm along +x and 3 cm down.
  const pts = Float64Array.from([0, 0, 0, 2, 0, 0, 2, 0, 0, 4, 0, 0, 4, -1.5, 0, 4, -3, 0]);
  const n = 6, count = 14, segment = 0.7;

  it('puts each node at the segment length from the one before, on the polyline, then straight on past its end', () => {
    const out = walkPolyline(new Float32Array(count * 3), 0, count, segment, pts, n);
    for (let j = 1; j < count; j++) {
      const d = Math.hypot(out[j * 3] - out[j * 3 - 3], out[j * 3 + 1] - out[j * 3 - 2], out[j * 3 + 2] - out[j * 3 - 1]);
      expect(d).toBeCloseTo(segment, 5);
      const [x, y] = [out[j * 3], out[j * 3 + 1]];
      // On the x leg (y = 0, x <= 4) or on the line x = 4 going down, however far.
      expect(Math.min(Math.abs(y) + Math.max(0, x - 4), Math.abs(x - 4) + Math.max(0, y))).toBeLessThan(1e-5);
    }
    // 14 nodes of 0.7 cm reach past the 7 cm polyline's end, straight down.
    expect(out[(count - 1) * 3 + 1]).toBeLessThan(-3.5);
  });

  it('agrees with the general curve walk', () => {
    const src = Float32Array.from(pts);
    const path = new FramedPolyline(src, 0, n, [0, 0, 1]);
    const e1 = new Float64Array(3), e2 = new Float64Array(3);
    const general = walkCurve(new Float32Array(count * 3), 0, count, segment, (u, o) => path.at(u, o, e1, e2), segment / 8);
    const exact = walkPolyline(new Float32Array(count * 3), 0, count, segment, pts, n);
    for (let k = 0; k < count * 3; k++) expect(exact[k]).toBeCloseTo(general[k], 5);
  });
});
