/** xyz vectors: the tuple type, and scalar helpers for math on flat arrays (Math.hypot is exact but slow in V8's hot loops). */

export type Vec3 = [number, number, number];

/** Length of (x, y, z). */
export function length3(x: number, y: number, z: number): number {
  return Math.sqrt(x * x + y * y + z * z);
}
