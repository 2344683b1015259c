/**
 * Clump variation: each strand drawn toward its wisp's key hair (at the same
 * length along it) or pushed away from it, by a share of its own.
 */
import { length3 } from '../../core/vec3.ts';
import type { HairModel } from '../../core/hair-model.ts';
import type { ModifierParams } from './modifier-params.ts';
import { fadeIn, signed, type StrandPass } from './strand-pass.ts';

export function clumpVariation(s: StrandPass, q: ModifierParams<'clump'>, model: HairModel): void {
  const share = Math.max(-1, Math.min(1, q.bias + q.amount * signed(s.seed, 0, 0)));
  if (share === 0) return;
  const kp = model.keys.positions(), ko = model.keys.offsets();
  const k0 = ko[s.wisp], kn = ko[s.wisp + 1] - k0;
  const d = s.d, p = s.p;
  // Walk the key hair alongside the strand: segment k of it, and the key length before that segment.
  let k = 0, before = 0;
  let seg = kn > 1 ? length3(kp[(k0 + 1) * 3] - kp[k0 * 3], kp[(k0 + 1) * 3 + 1] - kp[k0 * 3 + 1], kp[(k0 + 1) * 3 + 2] - kp[k0 * 3 + 2]) : 0;
  for (let j = 1; j < s.count; j++) {
    const at = s.arc[j];
    while (k + 2 < kn && before + seg < at) {
      before += seg;
      k++;
      const a = (k0 + k) * 3;
      seg = length3(kp[a + 3] - kp[a], kp[a + 4] - kp[a + 1], kp[a + 5] - kp[a + 2]);
    }
    const w = share * fadeIn(at / s.length, q.start);
    if (w === 0) continue;
    const f = kn > 1 && seg > 0 ? Math.min(1, (at - before) / seg) : 0;
    const a = (k0 + k) * 3, b = kn > 1 ? a + 3 : a, o = (s.first + j) * 3;
    for (let c = 0; c < 3; c++) d[j * 3 + c] = w * (kp[a + c] + (kp[b + c] - kp[a + c]) * f - p[o + c]);
  }
}
