/**
 * One labelled control for a parameter: a slider (linear or logarithmic) with
 * its value and unit, or a choice. Shared by the tool and hair panels.
 */
import type { SlRange, SlSelect } from '@shoelace-style/shoelace';
import { el } from './ui-kit.ts';

export interface NumberField {
  id: string;
  label: string;
  help: string;
  min: number;
  max: number;
  unit: string;
  value: number;
  integer?: boolean;
  /** A logarithmic slider, for values that span decades. */
  log?: boolean;
  /** Called while dragging (live) or on release. */
  onChange(value: number): void;
  live?: boolean;
}

const format = (v: number, integer: boolean) => (integer ? String(Math.round(v)) : Math.abs(v) >= 100 ? v.toFixed(0) : Math.abs(v) >= 10 ? v.toFixed(1) : v.toFixed(2));

export function numberField(f: NumberField): HTMLElement {
  const steps = 1000;
  const to = (v: number) => (f.log ? Math.log(v) : v), from = (v: number) => (f.log ? Math.exp(v) : v);
  const range = el('sl-range', {
    id: f.id, name: f.id, min: to(f.min), max: to(f.max), step: f.integer && !f.log ? 1 : (to(f.max) - to(f.min)) / steps, value: to(f.value), title: f.help,
  }) as SlRange;
  const value = el('output', { class: 'field-value', for: f.id });
  const show = (v: number) => { value.textContent = `${format(v, !!f.integer)}${f.unit ? ` ${f.unit}` : ''}`; };
  range.tooltipFormatter = (v) => format(from(v), !!f.integer);
  show(f.value);
  const read = () => { const v = from(range.value); return f.integer ? Math.round(v) : v; };
  range.addEventListener('sl-input', () => { show(read()); if (f.live) f.onChange(read()); });
  range.addEventListener('sl-change', () => { show(read()); if (!f.live) f.onChange(read()); });
  const label = el('label', { for: f.id, title: f.help }, f.label);
  return el('div', { class: 'field' }, label, value, range);
}

export function choiceField(id: string, label: string, help: string, values: readonly string[], value: string, onChange: (v: string) => void): HTMLElement {
  const select = el('sl-select', { id, name: id, value, size: 'small', hoist: true, title: help }) as SlSelect;
  for (const v of values) select.append(el('sl-option', { value: v }, v));
  select.addEventListener('sl-change', () => onChange(String(select.value)));
  return el('div', { class: 'field' }, el('label', { for: id, title: help }, label), el('span'), select);
}

/** Splits camelCase into words: "clumpRate" → "Clump rate". */
export function labelOf(key: string): string {
  const words = key.replace(/([A-Z])/g, ' $1').toLowerCase();
  return words[0].toUpperCase() + words.slice(1);
}
