/** How a tool's influence fades from the centre of its reach (t = 0) to its edge (t = 1). */
export const FALLOFFS = ['smooth', 'linear', 'constant'] as const;
export type Falloff = typeof FALLOFFS[number];

/** Weight in [0, 1] at normalised distance t (0 at the centre, 1 at the edge and beyond). */
export function falloffWeight(kind: Falloff, t: number): number {
  if (!(t < 1)) return 0;
  if (t <= 0) return 1;
  switch (kind) {
    case 'smooth': return 1 - t * t * (3 - 2 * t);
    case 'linear': return 1 - t;
    case 'constant': return 1;
  }
}
