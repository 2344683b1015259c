/**
 * The parameter sliders. Ranges are the useful part of each parameter's full
 * range (PARAM_RANGES); stiffness is logarithmic since it spans decades.
 */
import { PARAM_RANGES, type ModelParams } from '../core/params.ts';

interface Slider { key: keyof ModelParams; min: number; max: number; step: number; log?: boolean; digits: number }

const SLIDERS: Slider[] = [
  { key: 'density', min: 10, max: 400, step: 1, digits: 0 },
  { key: 'wispSize', min: 1, max: 200, step: 1, digits: 0 },
  { key: 'clumpDegree', min: -1, max: 1, step: 0.01, digits: 2 },
  { key: 'clumpRate', min: 0, max: 1, step: 0.01, digits: 2 },
  { key: 'length', min: 1, max: 60, step: 0.5, digits: 1 },
  { key: 'stiffness', min: 200, max: 100000, step: 0.001, log: true, digits: 0 },
  { key: 'gravity', min: 0, max: 30, step: 0.01, digits: 2 },
];

/** Builds the sliders into `root`; `onChange` gets the whole parameter set after each move. */
export function createParamPanel(root: HTMLElement, params: ModelParams, onChange: (p: ModelParams) => void): void {
  for (const s of SLIDERS) {
    const range = PARAM_RANGES[s.key];
    const row = document.createElement('div');
    row.className = 'param';
    const id = `param-${s.key}`;
    row.innerHTML = `<label for="${id}">${range.label}</label><output for="${id}"></output>`;
    const input = document.createElement('input');
    input.type = 'range';
    input.id = id;
    input.name = s.key;
    const toSlider = (v: number) => (s.log ? Math.log(v) : v);
    const fromSlider = (v: number) => (s.log ? Math.exp(v) : v);
    input.min = String(toSlider(s.min));
    input.max = String(toSlider(s.max));
    input.step = String(s.step);
    input.value = String(toSlider(params[s.key]));
    const output = row.querySelector('output')!;
    const show = () => { output.textContent = `${params[s.key].toFixed(s.digits)}${range.unit ? ' ' + range.unit : ''}`; };
    show();
    input.addEventListener('input', () => {
      let v = fromSlider(Number(input.value));
      if (range.integer || s.digits === 0) v = Math.round(v);
      params[s.key] = v;
      show();
      onChange({ ...params });
    });
    row.appendChild(input);
    root.appendChild(row);
  }
}
