/**
 * The styling engine: hair grown from parameters, the operations applied to it
 * in order, and their undo history. The UI, the CLI and the tests all drive it
 * through this API. Every operation is all or nothing: one that fails is rolled
 * back before the error is passed on.
 */
import type { HairModel, PreparedHead } from '../core/hair-model.ts';
import { growDrapedHair } from '../physics/grown-hair.ts';
import type { ModelParams } from '../core/params.ts';
import type { Groom } from '../tools/groom.ts';
import { beginRecord, createGroom, endRecord, swapRecord } from '../tools/groom.ts';
import { Stroke, type StrokeSettings } from '../tools/stroke.ts';
import type { ToolSample } from '../tools/tool-sample.ts';
import type { Operation } from './operation.ts';
import { applyOperation } from './operation.ts';
import { History } from './history.ts';
import type { HeadReference, ScalpEdit, StyleDocument } from './style-document.ts';
import type { HairColour } from '../core/hair-colour.ts';
import { prepareHead } from '../core/hair-model.ts';
import { validateHairArea } from '../core/hair-area.ts';
import { checkHairColour, checkModifiers, checkOperation, checkSample, StyleError } from './read-style.ts';
import type { Modifier } from '../tools/modifiers/modifier-params.ts';
import { firstChange, modifierChangeLabel } from '../tools/modifiers/modifier-label.ts';
import { activeModifiers, evaluateModifiers, modifiedModel, wispStrandRuns } from '../tools/modifier-stack.ts';
import type { EditRecord } from '../tools/edit-record.ts';
import { importedModel, importParams, type ImportedStrands } from '../core/strand-import.ts';
import type { ImportedHairReference } from './style-document.ts';

/** Hair from another tool's file: the document's reference to it, and its strands in the head frame. */
export interface ImportedHair {
  ref: ImportedHairReference;
  strands: ImportedStrands;
}

/** A step the session has done, as the history panel lists it: an operation, or a change of the modifier list. */
export type SessionStep = Operation | { tool: 'modifiers' | 'colour'; label: string };

/** How many steps the history keeps, and how many bytes of strand copies (see History). */
export interface HistoryOptions {
  limit?: number;
  strandBudget?: number;
}

export class StyleSession {
  readonly history: History;
  private readonly ops: Operation[] = [];
  private readonly steps: SessionStep[] = [];
  private mods: Modifier[] = [];
  /** The strands with the modifiers applied, kept for patches during a stroke. */
  private shown: Float32Array | null = null;
  /** Counts the changes of the tools' result, which the cached prefix below must have been made from. */
  private baseVersion = 0;
  /** Where the last change of the list began: the modifiers before it are as they were. */
  private editedAt = 0;
  /** The strands with the first modifiers applied (`key`: those modifiers), so that a later one's edit (a slider dragged) runs the rest alone. */
  private prefix: { key: string; base: number; points: Float32Array } | null = null;
  /** What `shown` was last evaluated for in whole: the modifiers and the strands' layout. */
  private shownOf: { key: string; offsets: Uint32Array } | null = null;
  /** The wisps whose strands the tools changed since then (null: not known), which alone are evaluated again. */
  private stale: number[] | null = null;
  private live: LiveStroke | null = null;
  private hairColour: HairColour | undefined;

  private constructor(readonly prepared: PreparedHead, readonly head: HeadReference, readonly groom: Groom, history: HistoryOptions, readonly scalp?: ScalpEdit, readonly imported?: ImportedHair) {
    this.history = new History(history.limit, history.strandBudget);
  }

  /**
   * Grows fresh hair with `params` on the prepared head, or on its scalp as
   * edited by `scalp` (the head is then prepared again with it).
   */
  static grow(prepared: PreparedHead, params: ModelParams, head: HeadReference, history: HistoryOptions = {}, scalp?: ScalpEdit, imported?: ImportedHair): StyleSession {
    if (prepared.bufferResolution !== params.collisionResolution) {
      throw new Error(`StyleSession: the head was prepared at collision resolution ${prepared.bufferResolution}, the parameters ask for ${params.collisionResolution}`);
    }
    const edited = scalp?.area || scalp?.growth ? scalp : undefined;
    const base = edited ? prepareScalp(prepared, edited) : prepared;
    // Imported hair is modelled, not grown: its roots go onto this scalp, its wisps and key hairs come from its strands.
    const model = imported ? importedModel(base, imported.strands, params) : growDrapedHair(base, params).model;
    return new StyleSession(base, head, createGroom(base, params, model), history, edited, imported);
  }

  /**
   * Hair from another tool's file (its strands in the head frame) as the
   * start of a style: modelled with its own length and detail (importParams),
   * wisps of `params.wispSize` strands.
   */
  static importHair(prepared: PreparedHead, params: ModelParams, head: HeadReference, imported: ImportedHair, history: HistoryOptions = {}): StyleSession {
    return StyleSession.grow(prepared, importParams(imported.strands, params, prepared), head, history, undefined, imported);
  }

  /** Grows the document's hair and applies its operations; the head must be the one it names. */
  static replay(prepared: PreparedHead, doc: StyleDocument, history: HistoryOptions = {}, imported?: ImportedHair): StyleSession {
    const h = prepared.head, vertices = h.positions.length / 3, triangles = h.indices.length / 3;
    if (doc.head.vertices !== vertices || doc.head.triangles !== triangles) {
      throw new StyleError('head', `the style was made on head "${doc.head.name}" (${doc.head.vertices} vertices, ${doc.head.triangles} triangles); this head "${h.name}" has ${vertices} vertices and ${triangles} triangles`);
    }
    if (doc.hair && !imported) throw new StyleError('hair', `the style starts from the hair in "${doc.hair.file}", which was not given`);
    if (doc.hair && imported) {
      const n = imported.strands.offsets.length - 1, points = imported.strands.points.length / 3;
      if (n !== doc.hair.strands || points !== doc.hair.points) {
        throw new StyleError('hair', `the style was made on ${doc.hair.strands} strands and ${doc.hair.points} points from "${doc.hair.file}"; that file now has ${n} strands and ${points} points`);
      }
    }
    const session = StyleSession.grow(prepared, doc.params, doc.head, history, doc.scalp, doc.hair ? imported : undefined);
    if (doc.colour) session.setColour(doc.colour);
    doc.operations.forEach((op, i) => {
      try {
        session.apply(op);
      } catch (e) {
        throw new StyleError(`operations[${i}]`, (e as Error).message);
      }
    });
    session.mods = checkModifiers(doc.modifiers ?? []);
    return session;
  }

  get params(): ModelParams { return this.groom.params; }
  get model() { return this.groom.model; }
  get operations(): readonly Operation[] { return this.ops; }
  /** The hair's colour as the document keeps it (src/core/hair-colour.ts); undefined: none chosen. */
  get colour(): HairColour | undefined { return this.hairColour; }

  /**
   * Sets the hair's colour (checked as a document's is, and copied); undefined:
   * none. It is kept beside the operations, not among them (it changes no
   * strand), and kept when the hair regrows (withParams, withScalp). `undoable`:
   * a step of the history, as a change of the modifier list is (the user's
   * edit; a document's colour is not one). Returns whether anything changed.
   */
  setColour(colour: HairColour | undefined, undoable = false): boolean {
    this.assertIdle();
    const next = colour && checkHairColour(colour);
    if (JSON.stringify(next) === JSON.stringify(this.hairColour)) return false;
    if (undoable) {
      const label = colourChangeLabel(this.hairColour, next);
      this.history.push({ colour: this.hairColour ?? null, label });
      this.steps.push({ tool: 'colour', label });
    }
    this.hairColour = next;
    return true;
  }
  /** The steps done, in order: the operations and the changes of the modifier list. */
  get done(): readonly SessionStep[] { return this.steps; }
  get modifiers(): readonly Modifier[] { return this.mods; }

  /** A copy: changing it changes nothing here. */
  document(): StyleDocument {
    return structuredClone({
      head: this.head, params: this.params, ...(this.imported ? { hair: this.imported.ref } : {}), ...(this.scalp ? { scalp: this.scalp } : {}), ...(this.hairColour ? { colour: this.hairColour } : {}), operations: this.ops,
      ...(this.mods.length ? { modifiers: this.mods } : {}),
    });
  }

  /**
   * Replaces the modifier list, as one undoable step (a change of the list: no
   * operation is replayed). `merge`: a change of the same kind right after the
   * last one (a slider being dragged) joins that step. Returns whether anything changed.
   */
  setModifiers(list: readonly Modifier[], merge = false): boolean {
    this.assertIdle();
    const next = checkModifiers(list);
    if (JSON.stringify(next) === JSON.stringify(this.mods)) return false;
    const label = modifierChangeLabel(this.mods, next);
    this.editedAt = firstChange(this.mods, next);
    const last = this.history.lastStep();
    if (!(merge && last && 'label' in last && last.label === label)) {
      this.history.push({ modifiers: this.mods, label });
      this.steps.push({ tool: 'modifiers', label });
    }
    this.mods = next;
    return true;
  }

  /** The hair as shown, exported and rendered: the operations' result with the modifiers applied (the model itself without any). */
  shownModel(): HairModel {
    return modifiedModel(this.groom, this.mods);
  }

  /**
   * The points of shownModel's strands, evaluated again only for the strands in
   * the (first, count) runs of `runs` where given (the rest as last evaluated):
   * the session's own array, changed by the next call; copy what you keep.
   */
  shownPoints(runs?: Uint32Array): Float32Array {
    const base = this.model.strands.positions();
    if (activeModifiers(this.mods).length === 0) return base;
    if (this.shown?.length !== base.length) { this.shown = new Float32Array(base.length); runs = undefined; this.shownOf = null; }
    if (runs) { evaluateModifiers(this.groom, this.mods, this.shown, runs); return this.shown; }
    const whole = JSON.stringify(this.mods), offsets = this.model.strands.offsets();
    // After a tool's step with the same modifiers, only the wisps it changed (a stroke changes them sample by sample: not meanwhile).
    if (!this.live && this.stale && this.shownOf?.key === whole && this.shownOf.offsets === offsets) {
      if (this.stale.length) evaluateModifiers(this.groom, this.mods, this.shown, wispStrandRuns(this.model, this.stale));
      this.stale = [];
      return this.shown;
    }
    this.shownOf = { key: whole, offsets };
    this.stale = [];
    const k = this.live ? 0 : Math.min(this.editedAt, this.mods.length);
    if (k === 0) { evaluateModifiers(this.groom, this.mods, this.shown); return this.shown; }
    const key = JSON.stringify(this.mods.slice(0, k));
    let p = this.prefix;
    if (!p || p.key !== key || p.base !== this.baseVersion || p.points.length !== base.length) {
      const points = p?.points.length === base.length ? p.points : new Float32Array(base.length);
      evaluateModifiers(this.groom, this.mods.slice(0, k), points);
      p = this.prefix = { key, base: this.baseVersion, points };
    }
    // The stack runs modifier after modifier on each strand, so continuing it from the prefix gives the same strands bit for bit.
    evaluateModifiers(this.groom, this.mods.slice(k), this.shown, undefined, p.points);
    return this.shown;
  }

  /** Applies one operation, all or nothing, as one undoable step. */
  apply(operation: Operation): void {
    this.assertIdle();
    // Checked as a document's would be, and copied, so the caller cannot change what was recorded.
    const op = checkOperation(operation);
    const record = beginRecord(this.groom, this.history.strandBudget > 0);
    try {
      applyOperation(this.groom, op);
    } catch (e) {
      endRecord(this.groom);
      swapRecord(this.groom, record);
      this.baseChanged(null);
      throw e;
    }
    endRecord(this.groom);
    this.baseChanged(record);
    this.ops.push(op);
    this.steps.push(op);
    this.history.push({ operation: op, record });
  }

  /** Starts a stroke that is applied sample by sample as the user drags the tool. */
  beginStroke(strokeSettings: StrokeSettings): LiveStroke {
    this.assertIdle();
    const checked = checkOperation({ ...strokeSettings, path: [{ position: [0, 0, 0], direction: [0, 0, 1] }] } as Operation) as StrokeSettings & { path?: unknown };
    delete checked.path;
    const settings = checked as StrokeSettings;
    const stroke = new Stroke(this.groom, settings);
    beginRecord(this.groom, this.history.strandBudget > 0);
    this.baseVersion++;
    this.live = new LiveStroke(stroke, (commit) => {
      this.live = null;
      const record = endRecord(this.groom);
      this.baseChanged(record);
      if (!commit || stroke.samples.length === 0) { swapRecord(this.groom, record); return; }
      const op = { tool: settings.tool, params: settings.params, path: [...stroke.samples], selection: settings.selection, symmetry: settings.symmetry } as Operation;
      this.ops.push(op);
      this.steps.push(op);
      this.history.push({ operation: op, record });
    });
    return this.live;
  }

  undo(): boolean {
    this.assertIdle();
    const step = this.history.takeUndo();
    if (!step) return false;
    this.steps.pop();
    if ('colour' in step) { this.swapColour(step); return true; }
    if ('modifiers' in step) { this.swapModifiers(step); return true; }
    swapRecord(this.groom, step.record);
    this.baseChanged(step.record);
    this.ops.pop();
    return true;
  }

  redo(): boolean {
    this.assertIdle();
    const step = this.history.takeRedo();
    if (!step) return false;
    if ('colour' in step) {
      this.swapColour(step);
      this.steps.push({ tool: 'colour', label: step.label });
      return true;
    }
    if ('modifiers' in step) {
      this.swapModifiers(step);
      this.steps.push({ tool: 'modifiers', label: step.label });
      return true;
    }
    swapRecord(this.groom, step.record);
    this.baseChanged(step.record);
    this.ops.push(step.operation);
    this.steps.push(step.operation);
    return true;
  }

  /**
   * The same groom on hair grown with other parameters (density, wisp size,
   * length...): the operations are replayed, anchored to the scalp. The new
   * session starts a fresh history.
   */
  withParams(params: ModelParams): StyleSession {
    this.assertIdle();
    return StyleSession.replay(this.prepared, { ...this.document(), params }, {}, this.imported);
  }

  /** The same groom on hair grown from an edited scalp (the hair area, its regions, growth directions); a fresh history. */
  withScalp(scalp: ScalpEdit): StyleSession {
    this.assertIdle();
    return StyleSession.replay(this.prepared, { ...this.document(), scalp }, {}, this.imported);
  }

  /**
   * The tools' result changed, as `record` says (null: in ways not known): a
   * change of cut lengths, selection sets or braid clusters can reach any strand
   * shown, other changes only the strands of the wisps they touched.
   */
  private baseChanged(record: EditRecord | null): void {
    this.baseVersion++;
    if (!record || !this.stale || record.cutStrands.length || record.sets.size || record.clusters !== null) { this.stale = null; return; }
    for (const list of [record.wisps, record.scaleWisps, record.clumpWisps]) for (const w of list) this.stale.push(w);
  }

  private swapModifiers(step: { modifiers: Modifier[] }): void {
    this.editedAt = firstChange(this.mods, step.modifiers);
    [step.modifiers, this.mods] = [this.mods, step.modifiers];
  }

  private swapColour(step: { colour: HairColour | null }): void {
    [step.colour, this.hairColour] = [this.hairColour ?? null, step.colour ?? undefined];
  }

  private assertIdle(): void {
    if (this.live) throw new Error('StyleSession: a stroke is in progress; end or cancel it first');
  }
}

/** The history's name for a change of colour: a painted dab, the colour taken away, or its values changed. */
function colourChangeLabel(before: HairColour | undefined, after: HairColour | undefined): string {
  if (!after) return 'No style colour';
  if (!before) return 'Style colour';
  if ((after.paint?.length ?? 0) !== (before.paint?.length ?? 0)) return (after.paint?.length ?? 0) > (before.paint?.length ?? 0) ? 'Paint colour' : 'Clear painted colour';
  return 'Colour';
}

/**
 * A stroke in progress: each sample is applied at once; end() makes it one
 * undoable step, cancel() rolls it back. A sample that fails leaves the stroke
 * able only to be cancelled (end() then rolls it back too).
 */
export class LiveStroke {
  private done = false;
  private failed = false;

  constructor(private readonly stroke: Stroke, private readonly finish: (commit: boolean) => void) {}

  /** Applies the tool at the next sample; returns how many key hairs (strands, for scissors) changed. */
  add(sample: ToolSample): number {
    if (this.done) throw new Error('LiveStroke: the stroke has ended');
    if (this.failed) throw new Error('LiveStroke: a sample failed; cancel the stroke');
    const checked = checkSample(sample);
    try {
      return this.stroke.add(checked);
    } catch (e) {
      this.failed = true;
      throw e;
    }
  }

  /** Ends the stroke as one step; a stroke with no samples leaves none. */
  end(): void {
    if (!this.done) { this.done = true; this.finish(!this.failed); }
  }

  cancel(): void {
    if (!this.done) { this.done = true; this.finish(false); }
  }
}

/** The head prepared again with an edited scalp; what the edit leaves out stays as `prepared` has it. */
function prepareScalp(prepared: PreparedHead, scalp: ScalpEdit): PreparedHead {
  const area = scalp.area ? { triangles: Uint32Array.from(scalp.area.triangles), regions: Uint8Array.from(scalp.area.regions) } : prepared.hairArea;
  try {
    validateHairArea(prepared.head, area);
  } catch (e) {
    throw new StyleError('scalp.area', (e as Error).message.replace(/^hair area: /, ''));
  }
  return prepareHead(prepared.head, prepared.bufferResolution, area, scalp.growth ?? prepared.directions);
}
