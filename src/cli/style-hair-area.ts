/** The hair area a style grows on, for --hairs: the style's edited scalp where it has one, not the one Coif detects. */
import { hairAreaCm2 } from '../core/hair-area.ts';
import type { PreparedHead } from '../core/hair-model.ts';
import { PARAM_RANGES, resolveParams } from '../core/params.ts';
import { StyleSession } from '../style/style-session.ts';
import type { StyleDocument } from '../style/style-document.ts';

/** The hair area (cm²) that replaying `doc` on `prepared` grows on; without a document, `prepared`'s own. */
export function styleHairAreaCm2(prepared: PreparedHead, doc?: StyleDocument): number {
  const area = doc?.scalp?.area;
  if (!area) return hairAreaCm2(prepared.head, prepared.hairArea);
  // The session applies the edit as a replay does (checked, named scalp.area): a sparse hair is grown only to have it.
  const sparse = resolveParams({ density: PARAM_RANGES.density.min }, doc.params);
  const edited = StyleSession.grow(prepared, sparse, doc.head, { limit: 1, strandBudget: 0 }, { area }).prepared;
  return hairAreaCm2(edited.head, edited.hairArea);
}
