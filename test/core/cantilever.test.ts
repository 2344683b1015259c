import { describe, expect, it } from 'vitest';
import { bendCantilever, type BeamParams } from '../../src/core/cantilever.ts';

const base: BeamParams = { length: 20, segments: 24, stiffness: 4000, gravity: 9.81 };

function segmentLengths(p: Float32Array): number[] {
  const out: number[] = [];
  for (let i = 3; i < p.length; i += 3) out.push(Math.hypot(p[i] - p[i - 3], p[i + 1] - p[i - 2], p[i + 2] - p[i - 1]));
  return out;
}

describe('cantilever beam', () => {
  it('is straight along the growth direction without gravity', () => {
    const d = [0.6, 0, 0.8];
    const p = bendCantilever(new Float32Array(25 * 3), 0, 1, 2, 3, d[0], d[1], d[2], { ...base, gravity: 0 });
    for (let i = 0; i <= 24; i++) {
      const s = (i / 24) * 20;
      expect(p[i * 3]).toBeCloseTo(1 + d[0] * s, 4);
      expect(p[i * 3 + 1]).toBeCloseTo(2, 4);
      expect(p[i * 3 + 2]).toBeCloseTo(3 + d[2] * s, 4);
    }
  });

  it('bends the tip down under gravity, most near the root', () => {
    const p = bendCantilever(new Float32Array(25 * 3), 0, 0, 0, 0, 1, 0, 0, base);
    expect(p[24 * 3 + 1]).toBeLessThan(-2);
    // Each segment points further down than the one before: the turn accumulates from the root.
    const slopes: number[] = [];
    for (let i = 1; i <= 24; i++) slopes.push((p[i * 3 + 1] - p[i * 3 - 2]) / Math.hypot(p[i * 3] - p[i * 3 - 3], p[i * 3 + 1] - p[i * 3 - 2]));
    for (let i = 1; i < slopes.length; i++) expect(slopes[i]).toBeLessThanOrEqual(slopes[i - 1] + 1e-6);
    // The first segments turn more than the last ones.
    expect(slopes[0] - slopes[1]).toBeGreaterThan(slopes[22] - slopes[23]);
  });

  it('bends more with more gravity and less with more stiffness', () => {
    const tipY = (params: BeamParams) => bendCantilever(new Float32Array(25 * 3), 0, 0, 0, 0, 1, 0, 0, params)[24 * 3 + 1];
    expect(tipY({ ...base, gravity: 20 })).toBeLessThan(tipY(base));
    expect(tipY({ ...base, stiffness: 40000 })).toBeGreaterThan(tipY(base));
  });

  it('keeps every segment length exact (1e-5 relative)', () => {
    for (const dir of [[1, 0, 0], [0, 1, 0], [0, -1, 0], [0.3, 0.5, -0.81]]) {
      const l = Math.hypot(dir[0], dir[1], dir[2]);
      const p = bendCantilever(new Float32Array(25 * 3), 0, 5, 10, -4, dir[0] / l, dir[1] / l, dir[2] / l, { ...base, gravity: 30 });
      for (const len of segmentLengths(p)) expect(Math.abs(len - 20 / 24) / (20 / 24)).toBeLessThan(1e-5);
    }
  });

  it('keeps lengths exact when a constraint moves nodes', () => {
    // A floor at y = -1: nodes below are pushed up onto it.
    const floor = (out: Float32Array, i: number) => {
      if (out[i * 3 + 1] >= -1) return false;
      out[i * 3 + 1] = -1;
      return true;
    };
    const p = bendCantilever(new Float32Array(25 * 3), 0, 0, 0, 0, 1, 0, 0, { ...base, gravity: 30 }, floor);
    for (const len of segmentLengths(p)) expect(Math.abs(len - 20 / 24) / (20 / 24)).toBeLessThan(1e-5);
    for (let i = 0; i <= 24; i++) expect(p[i * 3 + 1]).toBeGreaterThan(-1.01);
  });
});
