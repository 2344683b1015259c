/**
 * Settle: the selected hair drapes under its weight (physics/drape.ts) and
 * keeps the shape it comes to rest in. Locked hair holds still, and the
 * moving hair feels it; symmetry settles the mirror image of the selection too.
 */
import { drapeKeys } from '../physics/drape.ts';
import type { Groom } from './groom.ts';
import { finishStep, touchWisp } from './groom.ts';
import type { SelectionSpec } from './selection.ts';
import { mirrorSelection, selectionMask } from './selection.ts';
import type { ToolParams } from './tool-params.ts';

export function settle(groom: Groom, spec: SelectionSpec | undefined, params: ToolParams<'settle'>, symmetry: boolean): void {
  const active = selectionMask(groom, spec);
  if (symmetry) {
    const mirror = selectionMask(groom, mirrorSelection(groom, spec));
    for (let w = 0; w < active.length; w++) active[w] |= mirror[w];
  }
  for (let w = 0; w < active.length; w++) {
    if (groom.locked[w]) active[w] = 0;
    // Logged before the drape writes the key hairs, so the step undoes.
    if (active[w]) touchWisp(groom, w);
  }
  const { prepared, params: model } = groom;
  drapeKeys(prepared.head, prepared.buffers, groom.model, active, params, model.gravity, model.length / model.segments);
  finishStep(groom);
}
