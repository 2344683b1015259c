/**
 * The Modifiers panel: the style's modifiers, in the order they apply after
 * the tools: add one, remove it, move it up or down, turn it off, and edit its
 * seed, scope (all hair, a region, or the current selection) and parameters,
 * live while a slider is dragged (the drag is one undoable step). The editor
 * re-evaluates the modifiers alone: no stroke is replayed.
 */
import type { SlSelect, SlSwitch } from '@shoelace-style/shoelace';
import { REGION_NAMES } from '../core/hair-area.ts';
import type { ParamSpec } from '../tools/tool-params.ts';
import type { RegionName, SelectionSpec } from '../tools/selection.ts';
import { MODIFIER_KINDS, MODIFIER_PARAMS, newModifier, type Modifier, type ModifierKind } from '../tools/modifiers/modifier-params.ts';
import { MODIFIER_LABELS } from '../tools/modifiers/modifier-label.ts';
import { labelOf, numberField } from './param-field.ts';
import { coalesced, el } from './ui-kit.ts';

export interface ModifierHost {
  /** The list as the user made it; `merge`: a slider still being dragged (joins the last step). */
  change(list: Modifier[], merge: boolean): void;
  /** The tools' selection now, for a modifier scoped to it. */
  selection(): SelectionSpec | undefined;
}

const HELP: Record<ModifierKind, string> = {
  frizz: 'A fine jitter of every node, growing toward the tips',
  noise: 'A smooth, slow displacement along each strand',
  curl: 'A helix about each strand, its radius, period and phase its own',
  clump: 'Each strand drawn toward its wisp’s key hair or pushed from it, by a share of its own',
  flyaways: 'A share of the strands whose tips stray from the groom',
};

/** The scope menu's value for a scope: all, a region's name, or 'selection' for anything else. */
function scopeValue(scope: SelectionSpec | undefined): string {
  if (!scope) return 'all';
  const keys = Object.keys(scope);
  return keys.length === 1 && scope.regions?.length === 1 ? `region:${scope.regions[0]}` : 'selection';
}

const same = (a: unknown, b: unknown) => JSON.stringify(a) === JSON.stringify(b);

export function createModifierPanel(root: HTMLElement, host: ModifierHost): { show(list: readonly Modifier[]): void } {
  let list: Modifier[] = [];
  /** A list from the editor that came while a control was held: shown once it is let go. */
  let waiting: Modifier[] | null = null;
  let held = false;
  /** A dragged slider's change sent and not yet answered, and the latest one since (sent on the answer): the editor never falls behind the drag. */
  let inFlight = false;
  let pending: Modifier[] | null = null;
  const items = el('div', { id: 'modifier-list' });
  const add = el('sl-select', { id: 'modifier-add', size: 'small', placeholder: 'Add a modifier…', hoist: true, title: 'Add a modifier at the end of the list' }) as SlSelect;
  for (const kind of MODIFIER_KINDS) add.append(el('sl-option', { value: kind, title: HELP[kind] }, MODIFIER_LABELS[kind]));
  add.addEventListener('sl-change', () => {
    const kind = String(add.value) as ModifierKind;
    if (!MODIFIER_KINDS.includes(kind)) return;
    add.value = '';
    commit([...list, newModifier(kind, list.length + 1)], false);
  });
  root.append(el('h3', {}, 'Modifiers'), el('p', { class: 'hint' }, 'Applied in order after the tools, to all hair, a region or a selection; editing one never replays the strokes.'), items, add);
  root.addEventListener('pointerdown', () => { held = true; });
  window.addEventListener('pointerup', () => {
    held = false;
    if (waiting) { const w = waiting; waiting = null; adopt(w); }
  });

  function commit(next: Modifier[], merge: boolean): void {
    const rebuild = next.length !== list.length || next.some((m, i) => m.kind !== list[i].kind);
    list = next;
    if (merge && inFlight) pending = structuredClone(next);
    else { pending = null; inFlight = merge; host.change(structuredClone(next), merge); }
    if (rebuild) render();
  }

  /** Changes modifier k with `edit` (on a copy). */
  function edit(k: number, change: (m: Modifier) => void, merge = false): void {
    const next = structuredClone(list);
    change(next[k]);
    commit(next, merge);
  }

  function adopt(next: Modifier[]): void {
    if (same(next, list)) return;
    list = next;
    render();
  }

  const render = coalesced(() => items.replaceChildren(...list.map(card)));

  function card(m: Modifier, k: number): HTMLElement {
    const id = `modifier-${k}`;
    const on = el('sl-switch', { id: `${id}-on`, size: 'small', title: 'Apply this modifier (off: kept in the list)', ...(m.enabled ? { checked: true } : {}) }, MODIFIER_LABELS[m.kind]) as SlSwitch;
    on.addEventListener('sl-change', () => edit(k, (x) => { x.enabled = on.checked; }));
    const button = (text: string, title: string, disabled: boolean, act: () => void) => {
      const b = el('sl-button', { size: 'small', title, ...(disabled ? { disabled: true } : {}) }, text);
      b.addEventListener('click', act);
      return b;
    };
    const move = (to: number) => { const next = structuredClone(list); [next[k], next[to]] = [next[to], next[k]]; commit(next, false); render(); };
    const buttons = el('div', { class: 'button-row' },
      button('↑', 'Apply it earlier', k === 0, () => move(k - 1)),
      button('↓', 'Apply it later', k === list.length - 1, () => move(k + 1)),
      button('✕', 'Remove it', false, () => commit(list.filter((_, i) => i !== k), false)));

    // Shoelace's values are space-separated lists: region names are given with underscores.
    const scope = el('sl-select', { id: `${id}-scope`, size: 'small', hoist: true, value: scopeValue(m.scope).replace(/ /g, '_'), title: 'The hair it changes: all, a region, or the tools’ selection as it is now' }) as SlSelect;
    scope.append(el('sl-option', { value: 'all' }, 'All hair'), el('sl-option', { value: 'selection' }, 'The selection'));
    for (const r of REGION_NAMES) scope.append(el('sl-option', { value: `region:${r.replace(/ /g, '_')}` }, r));
    scope.addEventListener('sl-change', () => {
      const v = String(scope.value);
      const spec: SelectionSpec | undefined = v === 'all' ? undefined : v === 'selection' ? host.selection() : { regions: [v.slice(7).replace(/_/g, ' ') as RegionName] };
      edit(k, (x) => { if (spec) x.scope = structuredClone(spec); else delete x.scope; });
    });
    const seed = el('sl-input', { id: `${id}-seed`, type: 'number', size: 'small', min: 0, max: 0xffffffff, step: 1, value: m.seed, title: 'The random choices: another seed, other strands' }) as HTMLInputElement;
    seed.addEventListener('sl-change', () => {
      const v = Number(seed.value);
      if (Number.isInteger(v) && v >= 0 && v <= 0xffffffff) edit(k, (x) => { x.seed = v; }); else seed.value = String(list[k].seed);
    });

    const fields = Object.entries(MODIFIER_PARAMS[m.kind] as Record<string, ParamSpec & { kind: 'number' }>).map(([name, spec]) => numberField({
      id: `${id}-${name}`, label: labelOf(name), help: `${MODIFIER_LABELS[m.kind]}, ${labelOf(name).toLowerCase()}: ${spec.min} to ${spec.max}${spec.unit ? ` ${spec.unit}` : ''}`, min: spec.min, max: spec.max, unit: spec.unit,
      value: (m.params as Record<string, number>)[name], live: true,
      onChange: (v) => edit(k, (x) => { (x.params as Record<string, number>)[name] = v; }, true),
    }));
    return el('div', { class: 'modifier', id, title: HELP[m.kind] }, el('div', { class: 'button-row' }, on, buttons),
      el('div', { class: 'field' }, el('label', { for: `${id}-scope` }, 'Scope'), el('span'), scope),
      el('div', { class: 'field' }, el('label', { for: `${id}-seed` }, 'Seed'), el('span'), seed), ...fields);
  }

  return {
    show(next) {
      inFlight = false;
      if (pending) { const p = pending; pending = null; inFlight = true; host.change(p, true); return; }
      const copy = structuredClone([...next]);
      if (held) waiting = copy; else adopt(copy);
    },
  };
}
