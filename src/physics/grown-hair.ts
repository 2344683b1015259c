/**
 * Grown hair as Coif grows it by default: the modeling stage of the paper
 * (growHair), with the key hairs draped under their weight for
 * `params.settleSteps` steps before the strands follow them. With 0 steps
 * (documents from before the drape) it is the paper's hair, bit for bit.
 */
import type { HairModel, PreparedHead, StageTimes } from '../core/hair-model.ts';
import { growHair } from '../core/hair-model.ts';
import type { ModelParams } from '../core/params.ts';
import { DEFAULT_DRAPE, drapeKeys } from './drape.ts';

export function growDrapedHair(prepared: PreparedHead, params: ModelParams, now?: () => number): { model: HairModel; times: StageTimes } {
  if (params.settleSteps === 0) return growHair(prepared, params, now);
  return growHair(prepared, params, now, (model) => {
    const active = new Uint8Array(model.keys.strandCount).fill(1);
    drapeKeys(prepared.head, prepared.buffers, model, active, { ...DEFAULT_DRAPE, steps: params.settleSteps }, params.gravity, params.length / params.segments);
  });
}
