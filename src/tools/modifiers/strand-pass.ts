/**
 * What every modifier shares: one strand at a time as the modifier sees it
 * (its nodes, their arc lengths, a displacement per node to write, and a seed
 * of its own), and the step that turns the displacements into new nodes that
 * keep the strand's segment lengths.
 */
import { length3 } from '../../core/vec3.ts';
import { pushOut, SKIN_MARGIN, type ContourBuffers } from '../../core/contour-buffers.ts';
import { collisionWith, settleNode } from '../../core/follow-the-leader.ts';
import { deriveSeed, hashUniform } from '../../core/random.ts';

export interface StrandPass {
  /** The points being modified; this strand's nodes are first .. first + count - 1. */
  p: Float32Array;
  first: number;
  count: number;
  /** The wisp the strand belongs to. */
  wisp: number;
  /** Arc length at each node, cm (scratch, `count` long), and the whole length. */
  arc: Float64Array;
  length: number;
  /** The displacement of each node, xyz, cm: zero when a modifier begins; it writes what it wants. */
  d: Float64Array;
  /** This strand's random seed: the modifier's seed and the strand's root position, so other hair changing never changes it. */
  seed: number;
  /** The body the nodes are kept out of, as the tools keep them. */
  buffers: ContourBuffers;
}

const bits = new Float32Array(3), words = new Uint32Array(bits.buffer);

/** The seed of the strand rooted at (x, y, z) under modifier `seed` of kind number `kind`. */
export function strandSeed(seed: number, kind: number, x: number, y: number, z: number): number {
  bits[0] = x; bits[1] = y; bits[2] = z;
  return Math.floor(hashUniform(deriveSeed(seed, kind), words[0], words[1], words[2]) * 4294967296);
}

/** A uniform number in [-1, 1) for draw (a, b) of a strand's seed. */
export function signed(seed: number, a: number, b: number): number {
  return hashUniform(seed, a, b, 0) * 2 - 1;
}

/** Three numbers in [-1, 1] for draw a of a strand's seed into out[0..2], from one hash (10 bits each: plenty for a jitter, a third of the cost). */
export function signed3(seed: number, a: number, out: Float64Array): void {
  const h = hashUniform(seed, a, 0, 2) * 4294967296;
  out[0] = (h & 1023) / 511.5 - 1; out[1] = ((h >>> 10) & 1023) / 511.5 - 1; out[2] = ((h >>> 20) & 1023) / 511.5 - 1;
}

/** How much of an effect shows at fraction t of the length: 0 up to `start`, then rising smoothly to 1 at the tip. */
export function fadeIn(t: number, start: number): number {
  const u = (t - start) / (1 - start);
  return u <= 0 ? 0 : u >= 1 ? 1 : u * u * (3 - 2 * u);
}

/** The unit tangent at node j (the mean of the neighbouring segments) into out[0..2]. */
export function tangent(s: StrandPass, j: number, out: Float64Array): void {
  const p = s.p, a = (s.first + Math.max(0, j - 1)) * 3, b = (s.first + Math.min(s.count - 1, j + 1)) * 3;
  const x = p[b] - p[a], y = p[b + 1] - p[a + 1], z = p[b + 2] - p[a + 2];
  const l = length3(x, y, z) || 1;
  out[0] = x / l; out[1] = y / l; out[2] = z / l;
}

/** Fills the pass's arc lengths from its nodes. */
export function measure(s: StrandPass): void {
  const p = s.p, arc = s.arc;
  arc[0] = 0;
  for (let j = 1; j < s.count; j++) {
    const o = (s.first + j) * 3;
    arc[j] = arc[j - 1] + length3(p[o] - p[o - 3], p[o + 1] - p[o - 2], p[o + 2] - p[o - 1]);
  }
  s.length = arc[s.count - 1];
}

/**
 * Moves each node toward its displaced place, keeping the length of the
 * segment before it (follow the leader, from the root, which stays) and out
 * of the body: the strand takes the displaced shape and its length, segment by segment.
 */
export function displace(s: StrandPass): void {
  const p = s.p, d = s.d;
  // Nodes before the first displaced one stay exactly where they are.
  let j = 1;
  while (j < s.count && d[j * 3] === 0 && d[j * 3 + 1] === 0 && d[j * 3 + 2] === 0) j++;
  if (j === s.count) return;
  let o = (s.first + j - 1) * 3;
  // The node as it was before this pass, and the one before it as it is now.
  let px = p[o], py = p[o + 1], pz = p[o + 2], qx = px, qy = py, qz = pz;
  for (; j < s.count; j++) {
    o += 3;
    const x = p[o], y = p[o + 1], z = p[o + 2];
    const seg = length3(x - px, y - py, z - pz);
    const tx = x + d[j * 3] - qx, ty = y + d[j * 3 + 1] - qy, tz = z + d[j * 3 + 2] - qz;
    const tl = length3(tx, ty, tz);
    const ux = tl > 0 ? tx * seg / tl : x - px, uy = tl > 0 ? ty * seg / tl : y - py, uz = tl > 0 ? tz * seg / tl : z - pz;
    p[o] = qx + ux; p[o + 1] = qy + uy; p[o + 2] = qz + uz;
    if (pushOut(s.buffers, p, s.first + j, SKIN_MARGIN)) settleNode(p, s.first + j, seg, collisionWith(s.buffers), ux, uy, uz);
    qx = p[o]; qy = p[o + 1]; qz = p[o + 2];
    px = x; py = y; pz = z;
  }
}
