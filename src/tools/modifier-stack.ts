/**
 * The modifier stack: the style's ordered modifiers run over the tools'
 * result (model.strands, which stays as the tools left it) into a separate
 * array of the same layout, which is what the viewport, renders and exports
 * show. A strand's result depends only on its own nodes, its wisp's key hair,
 * its root and the modifiers, so editing a modifier re-runs the stack alone,
 * and any run of strands can be evaluated by itself (a stroke's patch).
 */
import type { HairModel } from '../core/hair-model.ts';
import { Strands } from '../core/strands.ts';
import type { Groom } from './groom.ts';
import { SelectionError, selectionMask } from './selection.ts';
import { MODIFIER_KINDS, type Modifier, type ModifierKind, type ModifierParams } from './modifiers/modifier-params.ts';
import { displace, measure, strandSeed, type StrandPass } from './modifiers/strand-pass.ts';
import { frizz } from './modifiers/frizz.ts';
import { noise } from './modifiers/noise.ts';
import { curlVariation } from './modifiers/curl-variation.ts';
import { clumpVariation } from './modifiers/clump-variation.ts';
import { flyaways } from './modifiers/flyaways.ts';

const APPLY: { [K in ModifierKind]: (s: StrandPass, q: ModifierParams<K>, model: HairModel) => void } = {
  frizz, noise, curl: curlVariation, clump: clumpVariation, flyaways,
};

/** The modifiers that change anything. */
export function activeModifiers(list: readonly Modifier[]): Modifier[] {
  return list.filter((m) => m.enabled);
}

/** 1 per wisp in the modifier's scope; a scope naming a set that is gone (undone) holds no hair. */
function scopeMask(groom: Groom, m: Modifier): Uint8Array {
  try {
    return selectionMask(groom, m.scope);
  } catch (e) {
    if (e instanceof SelectionError) return new Uint8Array(groom.model.wispOffsets.length - 1);
    throw e;
  }
}

/**
 * The groom's strands in some other shape (a frame of a simulation, in the
 * same layout) with `list` applied, into an array it reuses; undefined when
 * no modifier is on.
 */
export function modifiersShaper(groom: Groom, list: readonly Modifier[]): ((strands: Float32Array) => Float32Array) | undefined {
  if (activeModifiers(list).length === 0) return undefined;
  const out = new Float32Array(groom.model.strands.positions().length);
  return (strands) => { evaluateModifiers(groom, list, out, undefined, strands); return out; };
}

/**
 * Writes the groom's strands with `list` applied into `out` (as long as the
 * strands' points), for the strands in the (first, count) runs of `runs`, or
 * all. `from`: the strands to apply it to, in the strands' layout (another
 * list's result: the stack continued); the groom's own by default.
 */
export function evaluateModifiers(groom: Groom, list: readonly Modifier[], out: Float32Array, runs?: Uint32Array, from?: Float32Array): void {
  const model = groom.model, base = from ?? model.strands.positions(), so = model.strands.offsets();
  if (out.length !== base.length || base.length !== model.strands.positions().length) {
    throw new Error(`evaluateModifiers: the output holds ${out.length / 3} points, the input ${base.length / 3}, the strands ${model.strands.pointCount}`);
  }
  const spans = runs ?? Uint32Array.of(0, model.strands.strandCount);
  let nodes = 0;
  for (let r = 0; r < spans.length; r += 2) {
    const a = spans[r], b = a + spans[r + 1];
    out.set(base.subarray(so[a] * 3, so[b] * 3), so[a] * 3);
    for (let i = a; i < b; i++) nodes = Math.max(nodes, so[i + 1] - so[i]);
  }
  const active = activeModifiers(list);
  if (active.length === 0) return;
  const masks = active.map((m) => scopeMask(groom, m));
  const kinds = active.map((m) => MODIFIER_KINDS.indexOf(m.kind));
  const pass: StrandPass = { p: out, first: 0, count: 0, wisp: 0, arc: new Float64Array(nodes), length: 0, d: new Float64Array(nodes * 3), seed: 0, buffers: groom.prepared.buffers };
  const gp = model.growth.positions;
  for (let r = 0; r < spans.length; r += 2) {
    for (let i = spans[r]; i < spans[r] + spans[r + 1]; i++) {
      const w = model.wisp[i], root = model.pore[i] * 3;
      pass.first = so[i]; pass.count = so[i + 1] - so[i]; pass.wisp = w;
      if (pass.count < 2) continue;
      for (let k = 0; k < active.length; k++) {
        if (!masks[k][w]) continue;
        const m = active[k];
        // Measured again for each modifier, so a run of the stack split anywhere gives the same strands.
        measure(pass);
        if (!(pass.length > 0)) break;
        pass.seed = strandSeed(m.seed, kinds[k], gp[root], gp[root + 1], gp[root + 2]);
        pass.d.fill(0, 0, pass.count * 3);
        (APPLY[m.kind] as (s: StrandPass, q: ModifierParams<ModifierKind>, model: HairModel) => void)(pass, m.params, model);
        displace(pass);
      }
    }
  }
}

/** The strands of `wisps` (any order, repeats allowed) as (first, count) runs, ascending. */
export function wispStrandRuns(model: HairModel, wisps: readonly number[]): Uint32Array {
  const wo = model.wispOffsets, runs: number[] = [];
  for (const w of [...new Set(wisps)].sort((a, b) => a - b)) {
    const last = runs.length - 2;
    if (last >= 0 && runs[last] + runs[last + 1] === wo[w]) runs[last + 1] += wo[w + 1] - wo[w]; else runs.push(wo[w], wo[w + 1] - wo[w]);
  }
  return Uint32Array.from(runs);
}

/** The model as it is shown: the tools' result with `list` applied (the model itself when no modifier is on). */
export function modifiedModel(groom: Groom, list: readonly Modifier[]): HairModel {
  const model = groom.model;
  if (activeModifiers(list).length === 0) return model;
  const out = new Float32Array(model.strands.positions().length);
  evaluateModifiers(groom, list, out);
  return { ...model, strands: new Strands(out, model.strands.offsets()) };
}
