/** Scalar helpers for xyz math on flat arrays. Math.hypot is exact but slow in V8's hot loops. */

/** Length of (x, y, z). */
export function length3(x: number, y: number, z: number): number {
  return Math.sqrt(x * x + y * y + z * z);
}
