/**
 * What one operation changed, as the values before it (tldraw's reversible
 * diffs): the key hairs of the wisps it touched, cut lengths, the wisps' length
 * scales and clumps, locks, named selection sets and braid clusters. Strands are
 * derived from key hairs, cut lengths, length scales and clumps, so regrowing them gives them back bit for bit; a record also keeps a
 * copy of the touched wisps' strands, while the history's memory allows, so that
 * undo is a copy instead of a regrowth. Swapping a record with the model undoes
 * it and turns it into the record that redoes it.
 */
import type { Cluster } from '../core/cluster.ts';
import type { SelectionSpec } from './selection.ts';

export class EditRecord {
  /** Touched wisps, in the order first touched; their key nodes are in `keyNodes`. */
  readonly wisps: number[] = [];
  keyNodes: Float32Array = new Float32Array(64);
  /**
   * The points of the touched wisps' strands, in the same order; null once
   * dropped (to save memory) or when cut lengths changed the strand layout.
   */
  strandPoints: Float32Array | null = new Float32Array(0);
  strandLength = 0;
  /** Strands whose cut length changed, and those lengths. */
  readonly cutStrands: number[] = [];
  readonly cutValues: number[] = [];
  /** Wisps whose length scale changed, and those scales (HairModel.lengthScale). */
  readonly scaleWisps: number[] = [];
  readonly scaleValues: number[] = [];
  /** Wisps whose clump changed, and those clumps (HairModel.clump). */
  readonly clumpWisps: number[] = [];
  readonly clumpValues: number[] = [];
  /** Wisps whose lock changed, and those locks. */
  readonly lockWisps: number[] = [];
  readonly lockValues: number[] = [];
  /** Named selection sets before (undefined: did not exist). */
  readonly sets = new Map<string, SelectionSpec | undefined>();
  /** The braid clusters before, when the operation changed them. */
  clusters: Cluster[] | null = null;

  /** Bytes this record holds, for the history's report. */
  get bytes(): number {
    return this.wisps.length * 4 + this.keyNodes.byteLength + this.strandBytes + this.cutStrands.length * 16 + (this.scaleWisps.length + this.clumpWisps.length + this.lockWisps.length) * 16;
  }

  get strandBytes(): number {
    return this.strandPoints ? this.strandPoints.byteLength : 0;
  }

  /** Appends points to the strand copy. */
  keepStrands(points: Float32Array): void {
    const kept = this.strandPoints;
    if (!kept) return;
    const end = this.strandLength + points.length;
    if (kept.length < end) {
      const grown = new Float32Array(Math.max(end, kept.length * 2));
      grown.set(kept.subarray(0, this.strandLength));
      this.strandPoints = grown;
    }
    this.strandPoints!.set(points, this.strandLength);
    this.strandLength = end;
  }

  /** Forgets the strand copy: undo then regrows. */
  dropStrands(): void {
    this.strandPoints = null;
    this.strandLength = 0;
  }

  /** Trims the strand copy's spare capacity once the record is complete. */
  seal(): void {
    if (this.strandPoints && this.strandPoints.length > this.strandLength) this.strandPoints = this.strandPoints.slice(0, this.strandLength);
  }

  get empty(): boolean {
    return this.wisps.length === 0 && this.cutStrands.length === 0 && this.scaleWisps.length === 0 && this.clumpWisps.length === 0 && this.lockWisps.length === 0 && this.sets.size === 0 && this.clusters === null;
  }
}
