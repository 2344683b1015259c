/**
 * The operations a style document lists, and applying one to the hair. Every
 * position is in the head frame (cm) and every selection is anchored to the
 * scalp, so an operation means the same on hair of another density or wisp size.
 */
import type { Groom } from '../tools/groom.ts';
import { finishStep, setLocked, setSelectionSet } from '../tools/groom.ts';
import type { SelectionSpec } from '../tools/selection.ts';
import { mirrorSelection, selectionMask } from '../tools/selection.ts';
import type { ToolSample } from '../tools/tool-sample.ts';
import type { ToolParams } from '../tools/tool-params.ts';
import { Stroke, type StrokeSettings } from '../tools/stroke.ts';
import { braid } from '../tools/braid.ts';
import { settle } from '../tools/settle.ts';

/** A stroke tool's settings and the path it was dragged along. */
export type StrokeOperation = StrokeSettings & { path: ToolSample[] };

export interface BraidOperation {
  tool: 'braid';
  params: ToolParams<'braid'>;
  /** A, B (the axis) and C. */
  clusters: [SelectionSpec, SelectionSpec, SelectionSpec];
  /** Also braid the mirror image (two braids, as pigtails). */
  symmetry: boolean;
}

/** Drapes the selected hair under its weight and keeps the shape it settles in. */
export interface SettleOperation {
  tool: 'settle';
  params: ToolParams<'settle'>;
  selection?: SelectionSpec;
  symmetry: boolean;
}

/** Locks (or unlocks) the selected hair: no tool changes locked hair. */
export interface LockOperation {
  tool: 'lock';
  selection?: SelectionSpec;
  locked: boolean;
  symmetry: boolean;
}

/** Saves a selection under a name (or removes the name, without a selection). */
export interface SetOperation {
  tool: 'set';
  name: string;
  selection?: SelectionSpec;
  remove?: boolean;
}

export type Operation = StrokeOperation | BraidOperation | SettleOperation | LockOperation | SetOperation;
export const OPERATION_TOOLS = ['comb', 'scissors', 'curler', 'dryer', 'brush', 'fluff', 'grab', 'length', 'puff', 'smooth', 'clump', 'braid', 'settle', 'lock', 'set'] as const;

/** Applies one operation to the hair (the caller records and rolls back). */
export function applyOperation(groom: Groom, op: Operation): void {
  switch (op.tool) {
    case 'braid': {
      braid(groom, op.clusters, op.params);
      if (op.symmetry) braid(groom, op.clusters.map((c) => mirrorSelection(groom, c) ?? {}), op.params, -1);
      finishStep(groom);
      return;
    }
    case 'settle': {
      settle(groom, op.selection, op.params, op.symmetry);
      return;
    }
    case 'lock': {
      const specs = op.symmetry ? [op.selection, mirrorSelection(groom, op.selection)] : [op.selection];
      for (const spec of specs) {
        const mask = selectionMask(groom, spec);
        for (let w = 0; w < mask.length; w++) if (mask[w]) setLocked(groom, w, op.locked);
      }
      return;
    }
    case 'set': {
      setSelectionSet(groom, op.name, op.remove ? undefined : op.selection ?? {});
      return;
    }
    default: {
      const stroke = new Stroke(groom, op, true);
      for (const sample of op.path) stroke.add(sample);
      finishStep(groom);
    }
  }
}
