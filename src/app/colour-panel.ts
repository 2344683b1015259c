/**
 * The Colour panel: the style's hair colour as pigment (src/core/hair-colour.ts):
 * melanin and redness at the root and at the tip, each strand's variation and
 * its seed, and a brush that paints colour on the scalp, for highlights and
 * ombré: the strands rooted under a dab take its pigment, by its strength.
 * Sliders show their colour live in the view and give it to the editor when
 * let go; a paint stroke goes to the editor when the button comes up. The
 * colour is kept in the style document, so it is autosaved with the work.
 * Without a style colour the hair is the Hair panel's root and tip colours.
 */
import type { SlSwitch } from '@shoelace-style/shoelace';
import { DEFAULT_HAIR_COLOUR, melaninColour, type HairColour } from '../core/hair-colour.ts';
import type { Vec3 } from '../core/vec3.ts';
import { hexFromRgb } from '../render/render-settings.ts';
import { numberField } from './param-field.ts';
import { el } from './ui-kit.ts';

export interface ColourHost {
  /** Shows `colour` in the view, before the editor has it (null: the Hair panel's colours). */
  preview(colour: HairColour | null): void;
  /** The colour as the user left it, for the editor and the document. */
  commit(colour: HairColour | null): void;
}

export interface ColourPanel {
  /** The style's colour as the editor has it (a hair message's). */
  show(colour: HairColour | undefined): void;
  /** The colour brush is on: presses on the head paint colour. */
  readonly painting: boolean;
  /** The colour brush's radius, cm. */
  readonly radius: number;
  /** A dab of the colour brush at a head-frame point (while painting). */
  dab(at: Vec3): void;
  /** The paint stroke is over: its dabs go to the editor. */
  strokeDone(): void;
}

/** A dab closer than this share of the radius to the last one adds nothing a user would see. */
const DAB_SPACING = 0.3;

export function createColourPanel(root: HTMLElement, host: ColourHost): ColourPanel {
  let colour: HairColour | null = null;
  /** Dabs painted since the stroke began, not yet given to the editor. */
  let painted = 0;
  const brush = { radius: 1.5, melanin: 0.2, redness: 0.5, strength: 0.6 };
  let painting = false;

  const styled = el('sl-switch', { id: 'colour-style', size: 'small', title: 'Give the style its own hair colour, kept in its document and exported with the hair' }, 'Style colour') as SlSwitch;
  const swatches = el('div', { class: 'colours' });
  const fields = el('div', { id: 'colour-fields' });
  const paintSwitch = el('sl-switch', { id: 'colour-paint', size: 'small', title: 'Paint colour on the scalp with any tool’s button: the strands rooted there take it (highlights, ombré)' }, 'Paint colour') as SlSwitch;
  const brushFields = el('div', { id: 'colour-brush' });
  const clear = el('sl-button', { id: 'colour-clear', size: 'small', title: 'Remove every dab of painted colour' }, 'Clear paint');
  root.append(el('h3', {}, 'Colour'), styled, swatches, fields, paintSwitch, brushFields, clear);

  const swatch = (label: string, m: number, r: number) =>
    el('div', { class: 'colour' }, el('span', { class: 'swatch', style: `display:inline-block;width:1.2em;height:1.2em;border-radius:3px;background:${hexFromRgb(melaninColour(m, r))}` }), el('span', {}, label));

  /** Redraws the fields from `colour`. */
  function render(): void {
    styled.checked = !!colour;
    fields.replaceChildren();
    swatches.replaceChildren();
    for (const e of [paintSwitch, clear]) (e as HTMLElement & { disabled: boolean }).disabled = !colour;
    brushFields.hidden = !colour || !painting;
    if (!colour) return;
    const c = colour;
    swatches.append(swatch('Root', c.melanin, c.redness), swatch('Tip', c.tipMelanin ?? c.melanin, c.tipRedness ?? c.redness));
    const field = (id: string, label: string, help: string, key: 'melanin' | 'redness' | 'tipMelanin' | 'tipRedness' | 'variation', fallback = 0) => numberField({
      id, label, help, min: 0, max: 1, unit: '', value: c[key] ?? fallback, live: true,
      onChange: (v) => { set({ ...c, [key]: v }); },
    });
    fields.append(
      field('colour-melanin', 'Melanin', 'How dark the hair is at the root: 0 white, 1 black (Blender’s Principled Hair “Melanin”)', 'melanin'),
      field('colour-redness', 'Redness', 'Pheomelanin’s share of the melanin at the root: 0 ash, 1 red', 'redness'),
      field('colour-tip-melanin', 'Tip melanin', 'The melanin at the tips: the strand blends from the root’s', 'tipMelanin', c.melanin),
      field('colour-tip-redness', 'Tip redness', 'The redness at the tips', 'tipRedness', c.redness),
      field('colour-variation', 'Variation', 'Each strand’s melanin varies by up to this share of it, its own for the seed', 'variation'),
      numberField({ id: 'colour-seed', label: 'Seed', help: 'Another pattern of the variation', min: 0, max: 999, unit: '', value: c.seed, integer: true, onChange: (v) => { set({ ...c, seed: v }); commit(); } }),
    );
    clear.textContent = `Clear paint (${c.paint?.length ?? 0})`;
  }

  /** A change from a control: shown now, given to the editor when the control is let go (commit). */
  function set(next: HairColour): void {
    colour = next;
    host.preview(colour);
    swatches.replaceChildren(swatch('Root', next.melanin, next.redness), swatch('Tip', next.tipMelanin ?? next.melanin, next.tipRedness ?? next.redness));
  }
  function commit(): void {
    host.commit(colour);
    render();
  }
  // Sliders show while dragged (live) and go to the editor once let go.
  fields.addEventListener('sl-change', (e) => { if ((e.target as HTMLElement).id !== 'colour-seed') commit(); });

  styled.addEventListener('sl-change', () => {
    colour = styled.checked ? structuredClone(DEFAULT_HAIR_COLOUR) as HairColour : null;
    if (!colour) painting = paintSwitch.checked = false;
    host.preview(colour);
    commit();
  });
  paintSwitch.addEventListener('sl-change', () => { painting = paintSwitch.checked; render(); });
  clear.addEventListener('click', () => {
    if (!colour?.paint?.length) return;
    colour = { ...colour, paint: [] };
    host.preview(colour);
    commit();
  });
  const brushField = (id: string, label: string, help: string, key: keyof typeof brush, min: number, max: number, unit = '') =>
    numberField({ id, label, help, min, max, unit, value: brush[key], onChange: (v) => { brush[key] = v; } });
  brushFields.append(
    brushField('colour-brush-radius', 'Radius', 'The colour brush’s reach on the scalp', 'radius', 0.3, 8, 'cm'),
    brushField('colour-brush-melanin', 'Paint melanin', 'The melanin the brush paints (low: lighter streaks)', 'melanin', 0, 1),
    brushField('colour-brush-redness', 'Paint redness', 'The redness the brush paints', 'redness', 0, 1),
    brushField('colour-brush-strength', 'Strength', 'How far one dab takes the strands under its centre toward its pigment', 'strength', 0, 1),
  );
  render();

  return {
    show(c) {
      // A stroke being painted keeps its dabs; the editor's answer to it comes after.
      if (painted) return;
      colour = c ? structuredClone(c) : null;
      if (!colour) painting = paintSwitch.checked = false;
      render();
    },
    get painting() { return painting && !!colour; },
    get radius() { return brush.radius; },
    dab(at) {
      if (!colour) return;
      const paint = colour.paint ?? [], last = paint.at(-1);
      if (painted && last && Math.hypot(at[0] - last.centre[0], at[1] - last.centre[1], at[2] - last.centre[2]) < brush.radius * DAB_SPACING) return;
      colour = { ...colour, paint: [...paint, { centre: [...at], radius: brush.radius, melanin: brush.melanin, redness: brush.redness, strength: brush.strength }] };
      painted++;
      host.preview(colour);
    },
    strokeDone() {
      if (!painted) return;
      painted = 0;
      commit();
    },
  };
}
