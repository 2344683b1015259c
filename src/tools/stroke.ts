/**
 * A stroke: one tool dragged along a path, applied once per sample (Blender's
 * brush steps). It holds what lasts the whole stroke: the wisps its selection
 * allows (fixed at the start), the mirror passes, and the once-per-wisp marks.
 * Each sample changes key hairs (or cut lengths, length scales, clumps) and
 * regrows the strands it touched. The fields of a stroke and its mirror image
 * are added up at the same node positions, and their per-wisp amounts (length,
 * clump) per wisp, so a symmetric stroke gives a symmetric result whatever the order.
 */
import type { Groom } from './groom.ts';
import { finishStep } from './groom.ts';
import type { SelectionSpec } from './selection.ts';
import { mirrorSelection, selectedWisps } from './selection.ts';
import type { ToolSample } from './tool-sample.ts';
import { mirrorSample } from './tool-sample.ts';
import type { StrokeStep, WispAmount } from './stroke-context.ts';
import type { ScalpTool, ToolName, ToolParams } from './tool-params.ts';
import type { KeyField } from './key-field.ts';
import { applyKeyField } from './key-field.ts';
import { combField } from './comb.ts';
import { scissorsStep } from './scissors.ts';
import { curlerStep } from './curler.ts';
import { dryerStepField } from './dryer.ts';
import { circularBrushField } from './circular-brush.ts';
import { fluffField } from './fluffing.ts';
import { grabField } from './grab.ts';
import { applyLength, lengthAmount } from './length.ts';
import { puffField } from './puff.ts';
import { smoothField } from './smooth.ts';
import { applyClump, clumpAmount, clumpCentreField } from './clump.ts';

/** Tools applied along a dragged path (braid and settle act on parts of the hair at once, the scalp tools on the scalp). */
export type StrokeTool = Exclude<ToolName, 'braid' | 'settle' | ScalpTool>;

/** A stroke tool with its parameters, the selection it may touch, and whether its mirror image (across x = 0) applies too. */
export type StrokeSettings = {
  [T in StrokeTool]: { tool: T; params: ToolParams<T>; selection?: SelectionSpec; symmetry: boolean }
}[StrokeTool];

interface Pass { wisps: Uint32Array; mask: Uint8Array; mirrored: boolean; grip: Float64Array }

export class Stroke {
  readonly samples: ToolSample[] = [];
  private readonly passes: Pass[];
  private readonly once: Uint8Array;

  /** Wisps of any pass, ascending. */
  private readonly reach: Uint32Array;

  /**
   * `deferRegrowth`: regrow the strands once, when the caller ends the stroke
   * (finishStep), not after every sample: the same strands, bit for bit, since a
   * strand is a function of its key hair as it ends up (see regrowWisps), and
   * only the scissors read strands during a stroke. For replays, which show no step.
   */
  constructor(private readonly groom: Groom, readonly settings: StrokeSettings, private readonly deferRegrowth = false) {
    const wisps = groom.model.wispOffsets.length - 1;
    const pass = (spec: SelectionSpec | undefined, mirrored: boolean): Pass => {
      const list = selectedWisps(groom, spec), mask = new Uint8Array(wisps);
      for (const w of list) mask[w] = 1;
      return { wisps: list, mask, mirrored, grip: new Float64Array(settings.tool === 'grab' ? wisps : 0) };
    };
    this.passes = [pass(settings.selection, false)];
    if (settings.symmetry) this.passes.push(pass(mirrorSelection(groom, settings.selection), true));
    const union = new Uint8Array(wisps);
    for (const p of this.passes) for (const w of p.wisps) union[w] = 1;
    const reach: number[] = [];
    union.forEach((on, w) => { if (on) reach.push(w); });
    this.reach = Uint32Array.from(reach);
    this.once = new Uint8Array(wisps);
  }

  /** Applies the tool at the next sample; returns how many key hairs (strands, for scissors) it changed. */
  add(sample: ToolSample): number {
    const k = this.samples.length;
    const previous = k > 0 ? this.samples[k - 1] : null;
    const steps = this.passes.map((pass): StrokeStep => ({
      groom: this.groom, wisps: pass.wisps, step: k, once: this.once,
      sample: pass.mirrored ? mirrorSample(sample) : sample,
      previous: previous && (pass.mirrored ? mirrorSample(previous) : previous),
      handedness: pass.mirrored ? -1 : 1, grip: pass.grip,
    }));
    let changed = 0;
    const p = this.settings.params;
    switch (this.settings.tool) {
      case 'scissors': for (const s of steps) changed += scissorsStep(s, p as ToolParams<'scissors'>); break;
      case 'curler': for (const s of steps) changed += curlerStep(s, p as ToolParams<'curler'>); break;
      case 'comb': {
        // A comb drags only the hair it passes: a long move is combed in pieces of at most COMB_PIECE cm.
        const d = previous ? Math.hypot(...sample.position.map((v, i) => v - previous.position[i])) : 0;
        const pieces = Math.max(1, Math.ceil(d / COMB_PIECE - 1e-9));
        for (let k = 1; k <= pieces; k++) {
          changed += this.applyFields(steps.map((s) => fieldOf(pieces === 1 ? s : piece(s, (k - 1) / pieces, k / pieces), this.settings)));
        }
        break;
      }
      case 'length': {
        const params = p as ToolParams<'length'>;
        changed = this.applyAmounts(steps.map((s) => lengthAmount(s, params)), (wisps, amount) => applyLength(this.groom, wisps, amount, params.shrink));
        break;
      }
      case 'clump':
        if ((p as ToolParams<'clump'>).mode === 'key') {
          changed = this.applyAmounts(steps.map((s) => clumpAmount(s, p as ToolParams<'clump'>)), (wisps, amount) => applyClump(this.groom, wisps, amount));
          break;
        }
        changed = this.applyFields(steps.map((s) => fieldOf(s, this.settings)));
        break;
      default: changed = this.applyFields(steps.map((s) => fieldOf(s, this.settings)));
    }
    if (!this.deferRegrowth || this.settings.tool === 'scissors') finishStep(this.groom);
    // Only samples that were applied are part of the stroke.
    this.samples.push(sample);
    return changed;
  }

  /** Applies the passes' per-wisp amounts, added up where passes share a wisp. */
  private applyAmounts(amounts: WispAmount[], apply: (wisps: Uint32Array, amount: WispAmount) => number): number {
    if (amounts.length === 1) return apply(this.passes[0].wisps, amounts[0]);
    const masks = this.passes.map((p) => p.mask);
    return apply(this.reach, (w) => {
      let sum = 0;
      for (let k = 0; k < amounts.length; k++) if (masks[k][w]) sum += amounts[k](w);
      return sum;
    });
  }

  private applyFields(fields: (KeyField | null)[]): number {
    if (fields.length === 1) return fields[0] ? applyKeyField(this.groom, this.passes[0].wisps, fields[0]) : 0;
    const masks = this.passes.map((p) => p.mask);
    const sum = new Float64Array(3);
    return applyKeyField(this.groom, this.reach, (x, y, z, w, j, out) => {
      let any = false;
      out[0] = 0; out[1] = 0; out[2] = 0;
      for (let k = 0; k < fields.length; k++) {
        const f = fields[k];
        if (!f || !masks[k][w] || !f(x, y, z, w, j, sum)) continue;
        out[0] += sum[0]; out[1] += sum[1]; out[2] += sum[2];
        any = true;
      }
      return any;
    });
  }
}

/** Longest piece of a comb's move applied at once, cm. */
export const COMB_PIECE = 1;

/** The part of a step's move from fraction a to b of the way. */
function piece(s: StrokeStep, a: number, b: number): StrokeStep {
  const from = s.previous!, to = s.sample;
  const at = (t: number): ToolSample => ({ position: from.position.map((v, i) => v + (to.position[i] - v) * t) as ToolSample['position'], direction: to.direction });
  return { ...s, previous: at(a), sample: at(b) };
}

function fieldOf(s: StrokeStep, settings: StrokeSettings): KeyField | null {
  const p = settings.params;
  switch (settings.tool) {
    case 'comb': return combField(s, p as ToolParams<'comb'>);
    case 'dryer': return dryerStepField(s, p as ToolParams<'dryer'>);
    case 'brush': return circularBrushField(s, p as ToolParams<'brush'>);
    case 'fluff': return fluffField(s, p as ToolParams<'fluff'>);
    case 'grab': return grabField(s, p as ToolParams<'grab'>);
    case 'puff': return puffField(s, p as ToolParams<'puff'>);
    case 'smooth': return smoothField(s, p as ToolParams<'smooth'>);
    case 'clump': return clumpCentreField(s, p as ToolParams<'clump'>);
    case 'scissors': case 'curler': case 'length': throw new Error(`${settings.tool} is not a field tool`);
  }
}
