import { describe, expect, it } from 'vitest';
import { Group, Vector3 } from 'three';
import { HairDrawables, hiddenWisps } from '../../../src/app/viewport/hair-drawables.ts';
import { nearestKeyHair } from '../../../src/app/viewport/picker.ts';
import { STRAND_HIDDEN, STRAND_SELECTED } from '../../../src/core/strand-flags.ts';
import type { HairMessage } from '../../../src/editor/editor-protocol.ts';

const H = STRAND_HIDDEN;

describe('hiddenWisps', () => {
  it('marks the wisps whose strands are hidden, and never an empty wisp', () => {
    // Wisps: strands 0-1, none, 2-4.
    expect(Array.from(hiddenWisps(Uint8Array.of(H, H, H, H, H), Uint32Array.of(0, 2, 2, 5)))).toEqual([1, 0, 1]);
    expect(Array.from(hiddenWisps(Uint8Array.of(STRAND_SELECTED, 0, H, H, H), Uint32Array.of(0, 2, 2, 5)))).toEqual([0, 0, 1]);
  });
});

describe('nearestKeyHair', () => {
  // Two key hairs of one node each on the ray (+Z from the origin), at 5 and 10 cm.
  const hair = (hidden: number[]) => ({ keyPoints: Float32Array.of(0, 0, 5, 0.5, 0, 10), keyOffsets: Uint32Array.of(0, 1, 2), hiddenWisps: Uint8Array.from(hidden) });
  const origin = new Vector3(0, 0, 0), ray = new Vector3(0, 0, 1);

  it('hits the nearest shown key hair within the pick width, before `before`', () => {
    expect(nearestKeyHair(origin, ray, Infinity, hair([0, 0]))).toBe(5);
    expect(nearestKeyHair(origin, ray, Infinity, hair([1, 0]))).toBe(10);
    expect(nearestKeyHair(origin, ray, Infinity, hair([1, 1]))).toBe(Infinity);
    expect(nearestKeyHair(origin, ray, 4, hair([0, 0]))).toBe(Infinity);
    expect(nearestKeyHair(new Vector3(2, 0, 0), ray, Infinity, hair([0, 0]))).toBe(Infinity);
  });

  it('skips the key hairs of wisps a hair message hides', () => {
    const drawables = new HairDrawables(new Group());
    // Two wisps of two strands of two points; the first wisp hidden.
    const msg = {
      points: new Float32Array(24), offsets: Uint32Array.of(0, 2, 4, 6, 8), wispOffsets: Uint32Array.of(0, 2, 4), flags: Uint8Array.of(H, H, 0, 0),
      keyPoints: Float32Array.of(0, 0, 5, 0, 1, 5, 0.5, 0, 10, 0.5, 1, 10), keyOffsets: Uint32Array.of(0, 2, 4),
    } as HairMessage;
    drawables.set(msg);
    expect(nearestKeyHair(origin, ray, Infinity, drawables)).toBe(10);
    drawables.setFlags(new Uint8Array(4));
    expect(nearestKeyHair(origin, ray, Infinity, drawables)).toBe(5);
  });
});
