/**
 * The Physics part of the Head panel: live physics on or off (P), and Settle,
 * which drapes the selected hair under its weight and keeps the shape it comes
 * to rest in (an operation like any tool's, undoable), with its parameters.
 */
import type { SlSwitch } from '@shoelace-style/shoelace';
import { toolParamFields } from './tool-panel.ts';
import { el } from './ui-kit.ts';

export interface PhysicsActions {
  physics(on: boolean): void;
  settle(): void;
}

/** `settle`: the settle operation's parameters, edited in place. */
export function createPhysicsPanel(host: HTMLElement, settle: Record<string, number | string>, a: PhysicsActions): { showPhysics(on: boolean): void } {
  const toggle = el('sl-switch', {
    id: 'physics', size: 'small',
    title: 'Physics (P): the hair swings as the head turns and blows in the dryer’s wind, and comes back to the style when it rests. A view of the groom in motion: the style does not change.',
  }, 'Physics (P)') as SlSwitch;
  toggle.addEventListener('sl-change', () => a.physics(toggle.checked));
  const apply = el('sl-button', { id: 'settle-apply', size: 'small', variant: 'primary', title: 'Drape the selected hair (with symmetry, its mirror image too) under its weight and keep the shape it settles in; undoable' }, 'Settle the selection');
  apply.addEventListener('click', a.settle);
  host.append(el('h3', {}, 'Physics'), toggle, el('p', { class: 'hint' }, 'Settle drapes the selected hair under its weight, and it keeps the shape it comes to rest in.'), ...toolParamFields('settle', settle, 'settle'), apply);
  return { showPhysics(on) { toggle.checked = on; } };
}
