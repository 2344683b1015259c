/**
 * A linear undo history of operations and the records of what they changed
 * (tldraw's HistoryManager, with data diffs instead of replays). Undo swaps a
 * record back into the hair and moves it to the redo stack; a new operation
 * clears the redo stack. The oldest steps are dropped beyond `limit`.
 */
import type { EditRecord } from '../tools/edit-record.ts';
import type { Operation } from './operation.ts';

export interface HistoryStep {
  operation: Operation;
  record: EditRecord;
}

export const DEFAULT_HISTORY_LIMIT = 1000;
/** Bytes of strand copies the history keeps; beyond it the oldest steps drop theirs and undo regrows them. */
export const DEFAULT_STRAND_BUDGET = 256 * 2 ** 20;

export class History {
  private readonly undoStack: HistoryStep[] = [];
  private readonly redoStack: HistoryStep[] = [];

  constructor(readonly limit = DEFAULT_HISTORY_LIMIT, readonly strandBudget = DEFAULT_STRAND_BUDGET) {
    if (!(limit >= 1)) throw new Error('History: the limit must be at least 1');
  }

  push(step: HistoryStep): void {
    this.undoStack.push(step);
    if (this.undoStack.length > this.limit) this.undoStack.shift();
    this.redoStack.length = 0;
    let kept = 0;
    for (const s of this.undoStack) kept += s.record.strandBytes;
    for (let k = 0; kept > this.strandBudget && k < this.undoStack.length; k++) {
      kept -= this.undoStack[k].record.strandBytes;
      this.undoStack[k].record.dropStrands();
    }
  }

  /** The step to undo, moved to the redo stack; undefined when there is none. */
  takeUndo(): HistoryStep | undefined {
    const s = this.undoStack.pop();
    if (s) this.redoStack.push(s);
    return s;
  }

  takeRedo(): HistoryStep | undefined {
    const s = this.redoStack.pop();
    if (s) this.undoStack.push(s);
    return s;
  }

  /** The operations redo would bring back, the next one first. */
  redoOperations(): Operation[] {
    return this.redoStack.map((s) => s.operation).reverse();
  }

  get undoCount(): number { return this.undoStack.length; }
  get redoCount(): number { return this.redoStack.length; }

  /** Bytes the records hold. */
  get bytes(): number {
    let b = 0;
    for (const s of this.undoStack) b += s.record.bytes;
    for (const s of this.redoStack) b += s.record.bytes;
    return b;
  }

  clear(): void {
    this.undoStack.length = 0;
    this.redoStack.length = 0;
  }
}
