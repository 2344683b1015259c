/** Frizz: a sideways jitter of every node, its own at each node, growing toward the tip. */
import type { ModifierParams } from './modifier-params.ts';
import { fadeIn, signed3, tangent, type StrandPass } from './strand-pass.ts';

const t = new Float64Array(3), r = new Float64Array(3);

export function frizz(s: StrandPass, q: ModifierParams<'frizz'>): void {
  const d = s.d;
  for (let j = 1; j < s.count; j++) {
    const a = q.amount * fadeIn(s.arc[j] / s.length, q.start);
    if (a === 0) continue;
    tangent(s, j, t);
    signed3(s.seed, j, r);
    const x = r[0], y = r[1], z = r[2];
    // Across the hair only: along it the jitter would only bunch the nodes.
    const along = x * t[0] + y * t[1] + z * t[2];
    d[j * 3] = a * (x - along * t[0]); d[j * 3 + 1] = a * (y - along * t[1]); d[j * 3 + 2] = a * (z - along * t[2]);
  }
}
