import { describe, expect, it } from 'vitest';
import { extractIsosurface } from '../../src/core/isosurface.ts';
import { expectClosedAndConsistent, signedVolume } from './mesh-checks.ts';

describe('extractIsosurface', () => {
  const sphere = (x: number, y: number, z: number) => Math.hypot(x - 0.1, y + 0.2, z) - 3;

  it('gives a closed, outward-wound sphere of the right volume and radius', () => {
    const { positions, indices } = extractIsosurface(sphere, [-4, -4, -4, 4, 4, 4], 0.25);
    expectClosedAndConsistent(indices);
    expect(signedVolume(positions, indices) / ((4 / 3) * Math.PI * 27)).toBeCloseTo(1, 2);
    for (let v = 0; v < positions.length; v += 3) {
      expect(Math.abs(sphere(positions[v], positions[v + 1], positions[v + 2]))).toBeLessThan(0.02);
    }
  });

  it('samples less under a distance bound without changing the mesh', () => {
    let full = 0, bounded = 0;
    const a = extractIsosurface((x, y, z) => (full++, sphere(x, y, z)), [-6, -6, -6, 6, 6, 6], 0.3);
    const b = extractIsosurface((x, y, z) => (bounded++, sphere(x, y, z)), [-6, -6, -6, 6, 6, 6], 0.3, { lipschitz: 1 });
    expect(b.positions).toEqual(a.positions);
    expect(b.indices).toEqual(a.indices);
    expect(bounded).toBeLessThan(full / 3);
  });

  it('stays manifold on a field full of saddles (ambiguous faces)', () => {
    const gyroid = (x: number, y: number, z: number) =>
      Math.max(Math.sin(x) * Math.cos(y) + Math.sin(y) * Math.cos(z) + Math.sin(z) * Math.cos(x), Math.hypot(x, y, z) - 9);
    const { positions, indices } = extractIsosurface(gyroid, [-10, -10, -10, 10, 10, 10], 0.7);
    expect(indices.length).toBeGreaterThan(3000);
    expectClosedAndConsistent(indices);
    expect(signedVolume(positions, indices)).toBeGreaterThan(0);
  });

  it('refuses a surface that reaches the bounds', () => {
    expect(() => extractIsosurface(sphere, [-2, -2, -2, 2, 2, 2], 0.5)).toThrow(/bounds/);
  });
});
