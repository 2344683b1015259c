/**
 * Curl variation: a helix about each strand's own path, its radius, period
 * and phase drawn per strand, in a frame carried along the strand with as
 * little turn as possible.
 */
import { length3 } from '../../core/vec3.ts';
import type { ModifierParams } from './modifier-params.ts';
import { fadeIn, signed, tangent, type StrandPass } from './strand-pass.ts';

const t = new Float64Array(3);

export function curlVariation(s: StrandPass, q: ModifierParams<'curl'>): void {
  const radius = q.radius * (1 + q.radiusVariation * signed(s.seed, 0, 0));
  const period = q.period * (1 + q.periodVariation * signed(s.seed, 0, 1));
  const phase = Math.PI * signed(s.seed, 0, 2);
  if (!(radius > 0)) return;
  const d = s.d;
  tangent(s, 0, t);
  // e1 starts across the root's tangent, from whichever axis lies least along it.
  let ex = Math.abs(t[0]) < 0.9 ? 1 : 0, ey = ex ? 0 : 1, ez = 0;
  for (let j = 1; j < s.count; j++) {
    tangent(s, j, t);
    const along = ex * t[0] + ey * t[1] + ez * t[2];
    ex -= along * t[0]; ey -= along * t[1]; ez -= along * t[2];
    const l = length3(ex, ey, ez);
    if (l < 1e-9) continue;
    ex /= l; ey /= l; ez /= l;
    const r = radius * fadeIn(s.arc[j] / s.length, q.start);
    if (r === 0) continue;
    const fx = t[1] * ez - t[2] * ey, fy = t[2] * ex - t[0] * ez, fz = t[0] * ey - t[1] * ex;
    const a = phase + 2 * Math.PI * s.arc[j] / period, c = r * Math.cos(a), sn = r * Math.sin(a);
    d[j * 3] = c * ex + sn * fx; d[j * 3 + 1] = c * ey + sn * fy; d[j * 3 + 2] = c * ez + sn * fz;
  }
}
