import { describe, expect, it } from 'vitest';
import { clumpFactor, followKey } from '../../src/core/wisp.ts';

// A bent key hair of 11 nodes from the origin.
const key = new Float32Array(33);
for (let i = 0; i <= 10; i++) { key[i * 3] = i; key[i * 3 + 1] = -0.05 * i * i; key[i * 3 + 2] = 0.3 * i; }
const offset = [0, 0.4, 0.7];

function strand(degree: number, rate: number): Float32Array {
  return followKey(new Float32Array(33), 0, key, 0, 11, offset[0], offset[1], offset[2], 1, { clumpDegree: degree, clumpRate: rate });
}
const tipOffset = (s: Float32Array) => [s[30] - key[30], s[31] - key[31], s[32] - key[32]];

describe('wisps', () => {
  it('starts every strand at its own root', () => {
    const s = strand(1, 0.2);
    expect([s[0], s[1], s[2]]).toEqual([offset[0], offset[1], offset[2]].map(Math.fround));
  });

  it('clump-degree 1 brings the tip onto the key hair tip', () => {
    for (const v of tipOffset(strand(1, 0.3))) expect(Math.abs(v)).toBeLessThan(1e-6);
  });

  it('clump-degree 0 keeps the root offset all along', () => {
    const s = strand(0, 0.3);
    for (let i = 0; i <= 10; i++) for (let k = 0; k < 3; k++) expect(s[i * 3 + k] - key[i * 3 + k]).toBeCloseTo(offset[k], 6);
  });

  it('clump-degree -1 doubles the offset at the tip', () => {
    const t = tipOffset(strand(-1, 0.3));
    for (let k = 0; k < 3; k++) expect(t[k]).toBeCloseTo(2 * offset[k], 6);
  });

  it('clumping starts at the clump-rate fraction of the length', () => {
    expect(clumpFactor(0.5, 1, 0.5)).toBe(1);
    expect(clumpFactor(0.75, 1, 0.5)).toBeCloseTo(0.5);
    expect(clumpFactor(1, 1, 0)).toBe(0);
    const s = strand(1, 0.5);
    // Before the clump point the strand is parallel to the key hair.
    for (let i = 0; i <= 5; i++) for (let k = 0; k < 3; k++) expect(s[i * 3 + k] - key[i * 3 + k]).toBeCloseTo(offset[k], 6);
  });

  it('a shorter strand samples the first part of the key hair', () => {
    const s = followKey(new Float32Array(33), 0, key, 0, 11, 0, 0, 0, 0.5, { clumpDegree: 0, clumpRate: 0 });
    expect(s[30]).toBeCloseTo(key[15], 5);
    expect(s[31]).toBeCloseTo(key[16], 5);
  });
});
