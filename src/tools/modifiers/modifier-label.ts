/** Short human names for modifiers and for a change of the list, as the history and Modifiers panels show them. */
import type { Modifier, ModifierKind } from './modifier-params.ts';

export const MODIFIER_LABELS: Record<ModifierKind, string> = {
  frizz: 'Frizz', noise: 'Noise', curl: 'Curl variation', clump: 'Clump variation', flyaways: 'Flyaways',
};

const same = (a: unknown, b: unknown) => JSON.stringify(a) === JSON.stringify(b);

/** The index of the first modifier that differs between two lists (the shorter one's length where one begins the other). */
export function firstChange(a: readonly Modifier[], b: readonly Modifier[]): number {
  let i = 0;
  while (i < a.length && i < b.length && same(a[i], b[i])) i++;
  return i;
}

/** What changed from `before` to `after`, by the first modifier that differs. */
export function modifierChangeLabel(before: readonly Modifier[], after: readonly Modifier[]): string {
  const i = firstChange(before, after);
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
