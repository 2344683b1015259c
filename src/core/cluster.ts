/**
 * Clusters (the paper §3.3): a group of wisps whose key hairs follow one cluster
 * key hair, such as one of the three bundles of a braid.
 */
import type { ClumpParams } from './wisp.ts';
import { followKey } from './wisp.ts';
import type { Strands } from './strands.ts';

export interface Cluster {
  /** Wisp indices (= key hair indices) in the cluster. */
  wisps: Uint32Array;
  /** The wisp whose key hair leads; one of `wisps`. */
  keyWisp: number;
}

/** The member wisp nearest the members' root centroid: the paper's "usually the central wisp". */
export function centralWisp(keys: Strands, wisps: Uint32Array): number {
  const p = keys.positions(), off = keys.offsets();
  let cx = 0, cy = 0, cz = 0;
  for (const w of wisps) { cx += p[off[w] * 3]; cy += p[off[w] * 3 + 1]; cz += p[off[w] * 3 + 2]; }
  cx /= wisps.length; cy /= wisps.length; cz /= wisps.length;
  let best = wisps[0], bestD = Infinity;
  for (const w of wisps) {
    const d = (p[off[w] * 3] - cx) ** 2 + (p[off[w] * 3 + 1] - cy) ** 2 + (p[off[w] * 3 + 2] - cz) ** 2;
    if (d < bestD) { bestD = d; best = w; }
  }
  return best;
}

/**
 * Reshapes the key hair of every wisp in the cluster to follow the cluster key
 * hair, keeping its own root and clumping toward the leader as a wisp's strands do.
 * Key hairs must have the same node count as the leader.
 */
export function followCluster(keys: Strands, cluster: Cluster, clump: ClumpParams): void {
  const off = keys.offsets();
  const lead = cluster.keyWisp;
  const count = off[lead + 1] - off[lead];
  const p = keys.positionsForWrite();
  const l0 = off[lead] * 3;
  for (const w of cluster.wisps) {
    if (w === lead) continue;
    if (off[w + 1] - off[w] !== count) throw new Error(`followCluster: key hair ${w} has ${off[w + 1] - off[w]} nodes, the leader ${count}`);
    const r = off[w] * 3;
    followKey(p, off[w], p, off[lead], count, p[r] - p[l0], p[r + 1] - p[l0 + 1], p[r + 2] - p[l0 + 2], 1, clump);
  }
}
