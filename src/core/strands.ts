/**
 * Curves stored as two domains, points and strands (as Blender's CurvesGeometry):
 * the points of strand i are offsets[i] .. offsets[i + 1] - 1 in one flat xyz array.
 * Coordinates are in the head frame (cm).
 */
import { length3 } from './vec3.ts';

/**
 * A zeroed Float32Array on a SharedArrayBuffer where there is one (Node, a
 * cross-origin-isolated page), so that regrowth threads can write it in place
 * (core/regrowth-pool.ts); a plain one elsewhere.
 */
export function shareableFloat32(length: number): Float32Array {
  return typeof SharedArrayBuffer === 'function' ? new Float32Array(new SharedArrayBuffer(length * 4)) : new Float32Array(length);
}

/** A copy of `a` as shareableFloat32 makes it. */
export function shareableCopy(a: Float32Array): Float32Array {
  const out = shareableFloat32(a.length);
  out.set(a);
  return out;
}

export class Strands {
  private points: Float32Array;
  private strandOffsets: Uint32Array;
  constructor(points: Float32Array, offsets: Uint32Array) {
    if (offsets.length < 1 || offsets[offsets.length - 1] * 3 !== points.length) {
      throw new Error(`Strands: offsets end at ${offsets[offsets.length - 1]} points but ${points.length / 3} were given`);
    }
    this.points = points;
    this.strandOffsets = offsets;
  }

  /** Uniform strands of `pointsPerStrand` points each, all at the origin. */
  static uniform(strandCount: number, pointsPerStrand: number): Strands {
    const offsets = new Uint32Array(strandCount + 1);
    for (let i = 0; i <= strandCount; i++) offsets[i] = i * pointsPerStrand;
    return new Strands(shareableFloat32(strandCount * pointsPerStrand * 3), offsets);
  }

  get strandCount(): number {
    return this.strandOffsets.length - 1;
  }

  get pointCount(): number {
    return this.points.length / 3;
  }

  /** Read access; do not write through it (use positionsForWrite). */
  positions(): Float32Array {
    return this.points;
  }

  positionsForWrite(): Float32Array {
    return this.points;
  }

  offsets(): Uint32Array {
    return this.strandOffsets;
  }

  /** Replaces both domains at once (tools that add or remove points). */
  replace(points: Float32Array, offsets: Uint32Array): void {
    if (offsets[offsets.length - 1] * 3 !== points.length) throw new Error('Strands.replace: offsets and points disagree');
    this.points = points;
    this.strandOffsets = offsets;
  }

  /** Length of strand i along its polyline, cm. */
  strandLength(i: number): number {
    const p = this.points;
    let len = 0;
    for (let j = this.strandOffsets[i] + 1; j < this.strandOffsets[i + 1]; j++) {
      len += length3(p[j * 3] - p[j * 3 - 3], p[j * 3 + 1] - p[j * 3 - 2], p[j * 3 + 2] - p[j * 3 - 1]);
    }
    return len;
  }
}
