/** Short human names for modifiers and for a change of the list, as the history and Modifiers panels show them. */
import type { Modifier, ModifierKind } from './modifier-params.ts';

export const MODIFIER_LABELS: Record<ModifierKind, string> = {
  frizz: 'Frizz', noise: 'Noise', curl: 'Curl variation', clump: 'Clump variation', flyaways: 'Flyaways',
};

const same = (a: unknown, b: unknown) => JSON.stringify(a) === JSON.stringify(b);

/** What changed from `before` to `after`, by the first modifier that differs. */
export function modifierChangeLabel(before: readonly Modifier[], after: readonly Modifier[]): string {
  let i = 0;
  while (i < before.length && i < after.length && same(before[i], after[i])) i++;
  if (after.length > before.length) return `Add ${MODIFIER_LABELS[after[i].kind].toLowerCase()}`;
  if (after.length < before.length) return `Remove ${MODIFIER_LABELS[before[i].kind].toLowerCase()}`;
  const a = before[i], b = after[i];
  if (!a) return 'Modifiers';
  const name = MODIFIER_LABELS[b.kind];
  if (a.kind !== b.kind) return 'Reorder modifiers';
  if (a.enabled !== b.enabled) return `${b.enabled ? 'Enable' : 'Disable'} ${name.toLowerCase()}`;
  if (a.seed !== b.seed) return `${name} · seed`;
  if (!same(a.scope, b.scope)) return `${name} · scope`;
  const changed = Object.keys(b.params).find((k) => (a.params as Record<string, number>)[k] !== (b.params as Record<string, number>)[k]);
  return changed ? `${name} · ${changed}` : name;
}
