/**
 * A linear undo history of operations and the records of what they changed
 * (tldraw's HistoryManager, with data diffs instead of replays), and of changes
 * to the modifier list and the hair's colour. Undo swaps a record (or a list) back in and moves it to
 * the redo stack; a new step clears the redo stack. The oldest steps are dropped beyond `limit`.
 */
import type { EditRecord } from '../tools/edit-record.ts';
import type { Modifier } from '../tools/modifiers/modifier-params.ts';
import type { Operation } from './operation.ts';
import type { HairColour } from '../core/hair-colour.ts';

export interface OperationStep {
  operation: Operation;
  record: EditRecord;
}

/** A change of the modifier list: the list on its other side (undo and redo swap it with the current one), and what changed. */
export interface ModifierStep {
  modifiers: Modifier[];
  label: string;
}

/** A change of the hair's colour: the colour on its other side (null: none), swapped as a modifier list is. */
export interface ColourStep {
  colour: HairColour | null;
  label: string;
}

export type HistoryStep = OperationStep | ModifierStep | ColourStep;

const strandBytes = (s: HistoryStep) => ('record' in s ? s.record.strandBytes : 0);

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
    for (const s of this.undoStack) kept += strandBytes(s);
    for (let k = 0; kept > this.strandBudget && k < this.undoStack.length; k++) {
      const s = this.undoStack[k];
      kept -= strandBytes(s);
      if ('record' in s) s.record.dropStrands();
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

  /** The steps redo would bring back, the next one first. */
  redoSteps(): HistoryStep[] {
    return [...this.redoStack].reverse();
  }

  /** The step undo would take back, while there is nothing to redo (a step that may still grow). */
  lastStep(): HistoryStep | undefined {
    return this.redoStack.length === 0 ? this.undoStack[this.undoStack.length - 1] : undefined;
  }

  get undoCount(): number { return this.undoStack.length; }
  get redoCount(): number { return this.redoStack.length; }

  /** Bytes the records hold. */
  get bytes(): number {
    let b = 0;
    for (const s of [...this.undoStack, ...this.redoStack]) if ('record' in s) b += s.record.bytes;
    return b;
  }

  clear(): void {
    this.undoStack.length = 0;
    this.redoStack.length = 0;
  }
}
