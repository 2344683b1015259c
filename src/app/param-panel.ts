/**
 * The hair panel: the modeling parameters (regrowing the hair, with the style
 * replayed on it, when one is released) and the hair colour. Slider ranges are
 * the useful part of each parameter's full range (PARAM_RANGES); stiffness is
 * logarithmic since it spans decades.
 */
import type { SlColorPicker } from '@shoelace-style/shoelace';
import { PARAM_RANGES, type ModelParams } from '../core/params.ts';
import { hexFromRgb, rgbFromHex, type Rgb } from '../render/render-settings.ts';
import { numberField } from './param-field.ts';
import { coalesced, el } from './ui-kit.ts';

interface Slider { key: keyof ModelParams; min: number; max: number; log?: boolean; help: string }

const SLIDERS: Slider[] = [
  { key: 'density', min: 10, max: 400, help: 'Hairs per cm² of scalp: more is thicker hair (and slower)' },
  { key: 'wispSize', min: 1, max: 200, help: 'Strands that follow one key hair' },
  { key: 'clumpDegree', min: -1, max: 1, help: 'How much the strands of a wisp gather at its tip (negative: they spread)' },
  { key: 'clumpRate', min: 0, max: 1, help: 'Where along the hair the clumping starts' },
  { key: 'length', min: 1, max: 60, help: 'Length of the hair as grown' },
  { key: 'stiffness', min: 200, max: 100000, log: true, help: 'Bending stiffness: stiff hair stands off the head, soft hair falls' },
  { key: 'gravity', min: 0, max: 30, help: 'Pull of gravity on the hair' },
];

export interface HairColour { base: Rgb; tip: Rgb }

export interface ParamPanel {
  /** Shows these values (after an undo, an open or a restore). */
  show(p: ModelParams): void;
}

export function createParamPanel(root: HTMLElement, params: ModelParams, onChange: (p: ModelParams) => void, colour: HairColour, onColour: (c: HairColour) => void): ParamPanel {
  const fields = new Map<keyof ModelParams, HTMLElement>();
  const build = coalesced(() => {
    root.replaceChildren();
    for (const s of SLIDERS) {
      const range = PARAM_RANGES[s.key];
      const f = numberField({
        id: `param-${s.key}`, label: range.label, help: s.help, min: s.min, max: s.max, unit: range.unit, value: params[s.key],
        integer: range.integer || s.key === 'density', log: s.log,
        onChange: (v) => { params[s.key] = v; onChange({ ...params }); },
      });
      fields.set(s.key, f);
      root.append(f);
    }
    const picker = (id: string, label: string, which: keyof HairColour) => {
      const p = el('sl-color-picker', { id, label, size: 'small', hoist: true, value: hexFromRgb(colour[which]), title: `${label} of the hair` }) as SlColorPicker;
      p.addEventListener('sl-change', () => { colour[which] = rgbFromHex(p.value.slice(0, 7)) ?? colour[which]; onColour({ ...colour }); });
      return el('div', { class: 'colour' }, p, el('span', {}, label));
    };
    root.append(el('div', { class: 'colours' }, picker('hair-base', 'Root colour', 'base'), picker('hair-tip', 'Tip colour', 'tip')));
  });
  build();
  return {
    show(p) {
      if (SLIDERS.every((s) => p[s.key] === params[s.key])) return;
      Object.assign(params, p);
      build();
    },
  };
}
