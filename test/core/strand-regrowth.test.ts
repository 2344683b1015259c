import { describe, expect, it } from 'vitest';
import { regrowWispsHere, relayoutStrands, type RegrowthModel, type RegrowthParams } from '../../src/core/strand-regrowth.ts';
import { firstNodeFollowing, followKey, wispClump } from '../../src/core/wisp.ts';
import { followTheLeader } from '../../src/core/follow-the-leader.ts';
import type { ContourBuffers } from '../../src/core/contour-buffers.ts';
import type { HairModel } from '../../src/core/hair-model.ts';
import { createRandom } from '../../src/core/random.ts';
import { Strands } from '../../src/core/strands.ts';
import { firstDifference, headGroom } from '../tools/fixtures.ts';

/**
 * Regrowth as followKey then followTheLeader (with collision) write it, strand
 * by strand, cut strands through a whole strand in a scratch array: what
 * regrowWispsHere's own loop must reproduce bit for bit.
 */
function regrowByParts(model: RegrowthModel, wisps: ArrayLike<number>, params: RegrowthParams, buffers: ContourBuffers | undefined, grown?: Float32Array): void {
  const nodes = params.segments + 1, tmp = new Float32Array(nodes * 3);
  const kp = model.keys.positions(), ko = model.keys.offsets(), gp = model.growth.positions;
  const sp = model.strands.positionsForWrite(), so = model.strands.offsets();
  const { length, cut, pore, wispOffsets } = model;
  for (let k = 0; k < wisps.length; k++) {
    const w = wisps[k], c = pore[wispOffsets[w]] * 3;
    let changed = 0;
    if (grown) {
      const a = ko[w] * 3, n = nodes * 3;
      while (changed < n && grown[a + changed] === kp[a + changed]) changed++;
      changed = Math.floor(changed / 3);
      if (changed === nodes) continue;
      grown.set(kp.subarray(a, a + n), a);
    }
    const clump = wispClump(params, model.clump[w]), sized = model.lengthScale[w];
    for (let i = wispOffsets[w]; i < wispOffsets[w + 1]; i++) {
      const r = pore[i] * 3, scale = length[i] / params.length, o = so[i] * 3, isCut = cut[i] < length[i];
      const grownSegment = length[i] / params.segments, segment = grownSegment * sized;
      const full = isCut ? Math.min(Math.floor(cut[i] / grownSegment), params.segments - 1) : params.segments;
      const from = changed > 0 ? firstNodeFollowing(changed, nodes, scale) : 0;
      if (from > full + (isCut ? 1 : 0)) continue;
      const ox = gp[r] - gp[c], oy = gp[r + 1] - gp[c + 1], oz = gp[r + 2] - gp[c + 2];
      if (!isCut) {
        followKey(sp, so[i], kp, ko[w], nodes, ox, oy, oz, scale, clump, from);
        followTheLeader(sp, so[i], nodes, segment, buffers, Math.max(1, from));
        continue;
      }
      if (from > 0) tmp.set(sp.subarray(o, o + from * 3));
      followKey(tmp, 0, kp, ko[w], nodes, ox, oy, oz, scale, clump, from);
      followTheLeader(tmp, 0, nodes, segment, buffers, Math.max(1, from));
      sp.set(tmp.subarray(from * 3, (full + 1) * 3), o + from * 3);
      if (so[i + 1] - so[i] === full + 2) {
        const t = (cut[i] - full * grownSegment) / grownSegment, a = full * 3, e = o + (full + 1) * 3;
        for (let d = 0; d < 3; d++) sp[e + d] = tmp[a + d] + (tmp[a + 3 + d] - tmp[a + d]) * t;
      }
    }
  }
}

/** The model with its own copies of what regrowth writes (strands) and what the test changes (keys). */
function copyModel(m: HairModel): HairModel {
  const copy = (s: Strands) => new Strands(s.positions().slice(), s.offsets());
  return { ...m, strands: copy(m.strands), keys: copy(m.keys) };
}

const bits = (a: Float32Array) => new Uint32Array(a.buffer, a.byteOffset, a.length);

describe('regrowWispsHere', () => {
  it('writes the bits of followKey then followTheLeader: whole, cut, clumped, scaled and partly changed strands, many pushed out of the body', () => {
    const g = headGroom(), params = g.params, buffers = g.prepared.buffers;
    const model = g.model, rng = createRandom(7), nodes = params.segments + 1;
    const wisps = model.wispOffsets.length - 1, all = Uint32Array.from({ length: wisps }, (_, w) => w);
    // Cut strands, some exactly at a node (one point fewer), clumped and shortened wisps.
    const segment = (i: number) => model.length[i] / params.segments;
    const recut: number[] = [];
    for (let i = 0; i < model.cut.length; i += 3) { model.cut[i] = i % 9 === 0 ? segment(i) * (1 + (i % 20)) : model.length[i] * rng(); recut.push(i); }
    relayoutStrands(model, params.segments, recut);
    for (let w = 0; w < wisps; w += 5) { model.clump[w] = rng() * 2 - 1; model.lengthScale[w] = 0.5 + rng() / 2; }
    // Key hairs bent into the head: followTheLeader has nodes to push out.
    const kp = model.keys.positionsForWrite(), ko = model.keys.offsets();
    for (let w = 0; w < wisps; w += 2) for (let j = 1; j < nodes; j++) for (let d = 0; d < 3; d++) kp[(ko[w] + j) * 3 + d] *= 0.6 + 0.3 * rng();
    const a = copyModel(model), b = copyModel(model);
    regrowWispsHere(a, all, params, buffers);
    regrowByParts(b, all, params, buffers);
    expect(firstDifference(bits(a.strands.positions()), bits(b.strands.positions()))).toBe(-1);
    // The body did push many nodes: without collision they come out elsewhere.
    const free = copyModel(model);
    regrowByParts(free, all, params, undefined);
    const pa = a.strands.positions(), pf = free.strands.positions();
    let pushed = 0;
    for (let k = 0; k < pa.length; k++) if (pa[k] !== pf[k]) pushed++;
    expect(pushed).toBeGreaterThan(pa.length / 20);

    // Keys changed from a node on (as tools change them): only later nodes are regrown, the same way.
    const grownA = a.keys.positions().slice(), grownB = grownA.slice();
    for (const m of [a, b]) {
      const k = m.keys.positionsForWrite();
      for (let w = 0; w < wisps; w += 3) for (let j = 1 + (w % (nodes - 1)); j < nodes; j++) k[(ko[w] + j) * 3] += 0.7;
    }
    regrowWispsHere(a, all, params, buffers, grownA);
    regrowByParts(b, all, params, buffers, grownB);
    expect(firstDifference(bits(a.strands.positions()), bits(b.strands.positions()))).toBe(-1);
    expect(firstDifference(grownA, grownB)).toBe(-1);
  });
});
