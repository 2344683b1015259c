/**
 * The properties of the active tool, from the one parameter table (TOOL_PARAMS),
 * and what every tool shares: the selection it may touch (regions, brushed
 * spots, invert), symmetry, locking, isolating a region, and the braid's parts.
 */
import type { SlRadioGroup, SlSelect, SlSwitch } from '@shoelace-style/shoelace';
import { REGION_COLOURS } from './viewport.ts';
import { REGION_NAMES } from '../core/hair-area.ts';
import type { RegionName, SelectionSpec } from '../tools/selection.ts';
import { TOOL_PARAMS, type ParamSpec, type ToolName } from '../tools/tool-params.ts';
import { choiceField, labelOf, numberField } from './param-field.ts';
import { isHairTool, PARAM_HELP, TOOLBAR, type AppTool } from './toolbar-tools.ts';
import { coalesced, el } from './ui-kit.ts';

/** Useful slider ends where a parameter's full range is far wider. */
const SLIDER_MAX: Record<string, number> = { radius: 30, strength: 20, seed: 1000 };

export interface EditorTools {
  tool: AppTool;
  params: { [T in ToolName]: Record<string, number | string> };
  symmetry: boolean;
  /** The selection being built: regions, brushed spots (radius: selectRadius), invert. */
  regions: RegionName[];
  spots: { centre: [number, number, number]; radius: number }[];
  invert: boolean;
  selectRadius: number;
  isolate: RegionName | null;
  braidParts: [RegionName[], RegionName[], RegionName[]];
  /** region 'auto': each triangle's region from where it lies on the head. */
  scalp: { mode: ScalpMode; region: RegionName | 'auto'; radius: number };
}

/** What a drag with the scalp tool does. */
export type ScalpMode = 'add' | 'remove' | 'region' | 'growth';

/**
 * The selection as an operation names it, or undefined for all hair. With none
 * made, an isolated region is what the tools reach (`withIsolated`), though it is
 * not shown as a selection.
 */
export function selectionOf(t: EditorTools, withIsolated = true): SelectionSpec | undefined {
  const spec: SelectionSpec = {};
  const regions = t.regions.length ? t.regions : withIsolated && t.isolate && !t.spots.length ? [t.isolate] : [];
  if (regions.length) spec.regions = [...regions];
  if (t.spots.length) spec.spheres = t.spots.map((s) => ({ centre: [...s.centre], radius: s.radius }));
  if (t.invert && (spec.regions || spec.spheres)) spec.invert = true;
  return spec.regions || spec.spheres ? spec : undefined;
}

/** A field for each of `tool`'s parameters (TOOL_PARAMS), with ids `${prefix}-${name}`, editing `values` in place. */
export function toolParamFields(tool: ToolName, values: Record<string, number | string>, prefix: string): HTMLElement[] {
  return Object.entries(TOOL_PARAMS[tool] as Record<string, ParamSpec>).map(([key, spec]) => {
    const id = `${prefix}-${key}`, help = PARAM_HELP[key] ?? labelOf(key);
    return spec.kind === 'choice'
      ? choiceField(id, labelOf(key), help, spec.values, String(values[key]), (v) => { values[key] = v; })
      : numberField({
        id, label: labelOf(key), help, min: spec.min, max: Math.min(spec.max, SLIDER_MAX[key] ?? spec.max), unit: spec.unit,
        value: Number(values[key]), integer: spec.integer, live: true, onChange: (v) => { values[key] = v; },
      });
  });
}

export interface ToolPanelActions {
  /** The selection, symmetry or isolation changed. */
  onSelection(): void;
  lock(locked: boolean): void;
  braid(): void;
  /** Curl or fluff all of the selection at once. */
  applyToSelection(): void;
  resetScalp(): void;
  /** Removes every parting line drawn on the scalp. */
  clearParts(): void;
}

// Shoelace separates a multiple select's values with spaces, so region names travel with a dash.
const optionOf = (r: string) => r.replace(' ', '-');
const regionOf = (v: unknown) => String(v).replace('-', ' ') as RegionName;

/** One option per region, the region's overlay colour beside it where `swatches`. */
function appendRegions(select: SlSelect, swatches = false): void {
  REGION_NAMES.forEach((r, i) => select.append(el('sl-option', { value: optionOf(r) },
    ...(swatches ? [el('span', { class: 'swatch', slot: 'prefix', style: `background:#${REGION_COLOURS[i].toString(16).padStart(6, '0')}` })] : []), r)));
}

export function createToolPanel(root: HTMLElement, t: EditorTools, actions: ToolPanelActions): { refresh(): void } {
  const regionSelect = (id: string, label: string, value: RegionName[], onChange: (v: RegionName[]) => void, help: string) => {
    const s = el('sl-select', { id, label, multiple: true, clearable: true, size: 'small', hoist: true, 'max-options-visible': 2, placeholder: 'all hair', title: help }) as SlSelect;
    appendRegions(s);
    s.value = value.map(optionOf);
    s.addEventListener('sl-change', () => onChange((s.value as string[]).map(regionOf)));
    return s;
  };
  const toggle = (id: string, label: string, checked: boolean, help: string, onChange: (v: boolean) => void) => {
    const s = el('sl-switch', { id, size: 'small', checked, title: help }, label) as SlSwitch;
    s.addEventListener('sl-change', () => onChange(s.checked));
    return s;
  };
  const button = (id: string, label: string, help: string, onClick: () => void, variant = 'default') => {
    const b = el('sl-button', { id, size: 'small', variant, title: help }, label);
    b.addEventListener('click', onClick);
    return b;
  };

  const refresh = coalesced(() => {
    root.replaceChildren();
    const info = TOOLBAR.find((i) => i.id === t.tool)!;
    root.append(el('h2', {}, info.label), el('p', { class: 'hint' }, info.help));
    if (t.tool === 'scalp') {
      const modes: [ScalpMode, string, string][] = [
        ['add', 'Grow', 'Paint hair in: hair grows where you paint'], ['remove', 'Bare', 'Paint hair out: bare skin where you paint'],
        ['region', 'Region', 'Assign region: painted hair belongs to the region chosen below'], ['growth', 'Direction', 'Growth direction: drag on the scalp, and that region’s hair leans the way you drag'],
      ];
      const group = el('sl-radio-group', { id: 'scalp-mode', label: 'Brush', value: t.scalp.mode, size: 'small' }) as SlRadioGroup;
      for (const [v, label, help] of modes) group.append(el('sl-radio-button', { value: v, title: help }, label));
      group.addEventListener('sl-change', () => { t.scalp.mode = group.value as ScalpMode; });
      const region = el('sl-select', { id: 'scalp-region', label: 'Region', value: optionOf(t.scalp.region), size: 'small', hoist: true, title: 'The region painted hair is given (Grow, Region); automatic: by where it lies on the head' }) as SlSelect;
      region.append(el('sl-option', { value: 'auto' }, 'automatic (by position)'));
      appendRegions(region, true);
      region.addEventListener('sl-change', () => { t.scalp.region = region.value === 'auto' ? 'auto' : regionOf(region.value); });
      root.append(group, numberField({ id: 'scalp-radius', label: 'Brush radius', help: 'Radius of the scalp brush', min: 0.3, max: 8, unit: 'cm', value: t.scalp.radius, live: true, onChange: (v) => { t.scalp.radius = v; } }),
        region, el('p', { class: 'hint' }, 'The hair regrows after each change; Ctrl+Z takes a change back. H shows or hides the hair.'),
        button('scalp-reset', 'Reset scalp', 'Back to the hair area and growth Coif proposes for this head', actions.resetScalp));
      return;
    }
    if (isHairTool(t.tool)) {
      const tool = t.tool;
      root.append(...toolParamFields(tool, t.params[tool], 'tool'));
      if (tool === 'curler' || tool === 'fluff') {
        root.append(button('apply-selection', tool === 'curler' ? 'Curl the selection' : 'Fluff the selection', 'Apply to every selected wisp at once', actions.applyToSelection, 'primary'));
      }
      if (tool === 'part') root.append(button('parts-clear', 'Clear parts', 'Remove every parting line drawn on the scalp; the hair regrows', actions.clearParts));
      if (tool === 'braid') {
        const names = ['Left part (A)', 'Middle part (B)', 'Right part (C)'];
        t.braidParts.forEach((part, i) => root.append(regionSelect(`braid-${'abc'[i]}`, names[i], part, (v) => { t.braidParts[i] = v; }, 'The regions this part of the braid is made of')));
        root.append(button('braid-apply', 'Braid', 'Weave the three parts (the mirror image too with symmetry on)', actions.braid, 'primary'));
      }
    }
    if (t.tool === 'camera') return;
    root.append(el('h3', {}, 'Selection'));
    if (t.tool === 'select') {
      root.append(numberField({ id: 'select-radius', label: 'Brush radius', help: 'Radius of the spots painted on the scalp', min: 0.5, max: 10, unit: 'cm', value: t.selectRadius, live: true, onChange: (v) => { t.selectRadius = v; } }));
    }
    root.append(
      regionSelect('select-regions', 'Regions', t.regions, (v) => { t.regions = v; actions.onSelection(); }, 'Hair growing in these regions; none chosen and no spots painted: all hair'),
      el('p', { class: 'hint', id: 'select-spots' }, t.spots.length ? `${t.spots.length} painted spots` : 'No painted spots (use Select to paint)'),
      el('div', { class: 'row' },
        button('select-clear', 'Clear', 'Select all hair again', () => { t.regions = []; t.spots = []; t.invert = false; actions.onSelection(); refresh(); }),
        toggle('select-invert', 'Invert', t.invert, 'Select everything else', (v) => { t.invert = v; actions.onSelection(); })),
      el('div', { class: 'row' },
        button('lock', 'Lock', 'No tool changes locked hair (shown grey)', () => actions.lock(true)),
        button('unlock', 'Unlock', 'Let the tools change the selected hair again', () => actions.lock(false))),
      toggle('symmetry', 'Symmetry (X)', t.symmetry, 'Every stroke also acts on the mirror image across the face', (v) => { t.symmetry = v; actions.onSelection(); }),
    );
    const isolate = el('sl-select', { id: 'isolate', label: 'Isolate region', clearable: true, size: 'small', hoist: true, placeholder: 'show all hair', title: 'Show only this region; with no other selection the tools change only it' }) as SlSelect;
    appendRegions(isolate);
    isolate.value = t.isolate ? optionOf(t.isolate) : '';
    isolate.addEventListener('sl-change', () => { t.isolate = isolate.value ? regionOf(isolate.value) : null; actions.onSelection(); });
    root.append(isolate);
  });
  refresh();
  return { refresh };
}
