/**
 * Flyaways: a seeded share of the strands whose tip part strays from the
 * groom, lifted away from the head (from the cranium's centre) and to a side of its own.
 */
import { length3 } from '../../core/vec3.ts';
import { CRANIUM_CENTRE } from '../../core/hair-area.ts';
import { hashUniform } from '../../core/random.ts';
import type { ModifierParams } from './modifier-params.ts';
import { signed, type StrandPass } from './strand-pass.ts';

/** How far a flyaway turns aside from straight out, relative to straight out. */
const SIDEWAYS = 0.7;

export function flyaways(s: StrandPass, q: ModifierParams<'flyaways'>): void {
  if (hashUniform(s.seed, 0, 0, 1) >= q.fraction) return;
  const rx = SIDEWAYS * signed(s.seed, 1, 0), ry = SIDEWAYS * signed(s.seed, 1, 1), rz = SIDEWAYS * signed(s.seed, 1, 2);
  const from = 1 - q.length, d = s.d, p = s.p;
  for (let j = 1; j < s.count; j++) {
    const u = (s.arc[j] / s.length - from) / q.length;
    if (u <= 0) continue;
    const o = (s.first + j) * 3;
    let x = p[o] - CRANIUM_CENTRE[0], y = p[o + 1] - CRANIUM_CENTRE[1], z = p[o + 2] - CRANIUM_CENTRE[2];
    const l = length3(x, y, z) || 1;
    x = x / l + rx; y = y / l + ry; z = z / l + rz;
    const a = q.lift * u * u / (length3(x, y, z) || 1);
    d[j * 3] = a * x; d[j * 3 + 1] = a * y; d[j * 3 + 2] = a * z;
  }
}
