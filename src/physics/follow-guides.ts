/**
 * Strands following moving key hairs, fast: each strand is its wisp's key hair
 * offset by its root and clumped (followKey), without the follow-the-leader
 * pass and collision that the exact regrowth adds. Lengths stretch by the key
 * hair's, a little, and a strand may dip into the skin where its key hair
 * grazes it; the exact regrowth (regrowWisps) replaces it when motion stops.
 */
import type { HairModel } from '../core/hair-model.ts';
import type { RegrowthParams } from '../core/strand-regrowth.ts';
import { followKey, wispClump } from '../core/wisp.ts';

let scratch = new Float32Array(0);

/**
 * Writes strands `which` (indices, or every strand when null) of `model`, in
 * its strand layout, into `out` (the layout's size), following the key hairs
 * `keys` (the model's key layout, head frame cm).
 */
export function followGuides(model: HairModel, keys: Float32Array, params: RegrowthParams, which: ArrayLike<number> | null, out: Float32Array): void {
  const nodes = params.segments + 1;
  if (scratch.length < nodes * 3) scratch = new Float32Array(nodes * 3);
  const tmp = scratch;
  const ko = model.keys.offsets(), so = model.strands.offsets(), gp = model.growth.positions;
  const { length, cut, pore, wisp, wispOffsets } = model;
  const n = which ? which.length : model.strands.strandCount;
  for (let k = 0; k < n; k++) {
    const i = which ? which[k] : k, w = wisp[i];
    const c = pore[wispOffsets[w]] * 3, r = pore[i] * 3, o = so[i] * 3;
    const ox = gp[r] - gp[c], oy = gp[r + 1] - gp[c + 1], oz = gp[r + 2] - gp[c + 2];
    const scale = length[i] / params.length, count = so[i + 1] - so[i];
    if (count === nodes) {
      followKey(out, so[i], keys, ko[w], nodes, ox, oy, oz, scale, wispClump(params, model.clump[w]));
      continue;
    }
    // A cut strand: its full segments, then (as regrowWisps) a last node at the kept length along the next one.
    followKey(tmp, 0, keys, ko[w], nodes, ox, oy, oz, scale, wispClump(params, model.clump[w]));
    const segment = length[i] / params.segments;
    const full = Math.min(Math.floor(cut[i] / segment), params.segments - 1);
    out.set(tmp.subarray(0, (full + 1) * 3), o);
    if (count === full + 2) {
      const t = (cut[i] - full * segment) / segment, a = full * 3, e = o + (full + 1) * 3;
      out[e] = tmp[a] + (tmp[a + 3] - tmp[a]) * t;
      out[e + 1] = tmp[a + 1] + (tmp[a + 4] - tmp[a + 1]) * t;
      out[e + 2] = tmp[a + 2] + (tmp[a + 5] - tmp[a + 2]) * t;
    }
  }
}
