/**
 * What one operation changed, as the values before it (tldraw's reversible
 * diffs): the key hairs of the wisps it touched, cut lengths, locks, named
 * selection sets and braid clusters. Strands are not stored: they are regrown
 * from key hairs and cut lengths, which gives them back bit for bit. Swapping a
 * record with the model undoes it and turns it into the record that redoes it.
 */
import type { Cluster } from '../core/cluster.ts';
import type { SelectionSpec } from './selection.ts';

export class EditRecord {
  /** Touched wisps, in the order first touched; their key nodes are in `keyNodes`. */
  readonly wisps: number[] = [];
  keyNodes: Float32Array = new Float32Array(64);
  /** Strands whose cut length changed, and those lengths. */
  readonly cutStrands: number[] = [];
  readonly cutValues: number[] = [];
  /** Wisps whose lock changed, and those locks. */
  readonly lockWisps: number[] = [];
  readonly lockValues: number[] = [];
  /** Named selection sets before (undefined: did not exist). */
  readonly sets = new Map<string, SelectionSpec | undefined>();
  /** The braid clusters before, when the operation changed them. */
  clusters: Cluster[] | null = null;

  /** Bytes this record holds, for the history's report. */
  get bytes(): number {
    return this.wisps.length * 4 + this.keyNodes.byteLength + this.cutStrands.length * 16 + this.lockWisps.length * 16;
  }

  get empty(): boolean {
    return this.wisps.length === 0 && this.cutStrands.length === 0 && this.lockWisps.length === 0 && this.sets.size === 0 && this.clusters === null;
  }
}
