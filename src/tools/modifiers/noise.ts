/**
 * Noise: a smooth displacement along each strand (value noise: a random
 * vector every `scale` cm of its length, eased from one to the next).
 */
import type { ModifierParams } from './modifier-params.ts';
import { fadeIn, signed, type StrandPass } from './strand-pass.ts';

const lattice = new Float64Array(6);

export function noise(s: StrandPass, q: ModifierParams<'noise'>): void {
  const d = s.d;
  let cell = -1;
  for (let j = 1; j < s.count; j++) {
    const a = q.amount * fadeIn(s.arc[j] / s.length, q.start);
    if (a === 0) continue;
    const u = s.arc[j] / q.scale, k = Math.floor(u);
    if (k !== cell) {
      cell = k;
      for (let c = 0; c < 3; c++) { lattice[c] = signed(s.seed, k, c); lattice[3 + c] = signed(s.seed, k + 1, c); }
    }
    let f = u - k;
    f = f * f * (3 - 2 * f);
    for (let c = 0; c < 3; c++) d[j * 3 + c] = a * (lattice[c] + (lattice[3 + c] - lattice[c]) * f);
  }
}
