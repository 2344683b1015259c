/**
 * The Physics part of the Head panel: live physics on or off (P), and Settle,
 * which drapes the selected hair under its weight and keeps the shape it comes
 * to rest in (an operation like any tool's, undoable), with its parameters;
 * and Record motion, which records the head's turns for an animated export.
 */
import type { SlSwitch } from '@shoelace-style/shoelace';
import { toolParamFields } from './tool-panel.ts';
import { el } from './ui-kit.ts';

export interface PhysicsActions {
  physics(on: boolean): void;
  settle(): void;
  /** Start recording the head's motion, or stop and keep it. */
  record(): void;
}

/** `settle`: the settle operation's parameters, edited in place. */
export function createPhysicsPanel(host: HTMLElement, settle: Record<string, number | string>, a: PhysicsActions): { showPhysics(on: boolean): void; showRecording(on: boolean, note: string): void } {
  const toggle = el('sl-switch', {
    id: 'physics', size: 'small',
    title: 'Physics (P): the hair swings as the head turns and blows in the dryer’s wind, and comes back to the style when it rests. A view of the groom in motion: the style does not change.',
  }, 'Physics (P)') as SlSwitch;
  toggle.addEventListener('sl-change', () => a.physics(toggle.checked));
  const apply = el('sl-button', { id: 'settle-apply', size: 'small', variant: 'primary', title: 'Drape the selected hair (with symmetry, its mirror image too) under its weight and keep the shape it settles in; undoable' }, 'Settle the selection');
  apply.addEventListener('click', a.settle);
  const record = el('sl-button', {
    id: 'record-motion', size: 'small',
    title: 'Record the head’s motion, however it is turned (keys, gamepad, phone, tracker, VR), until Stop; it downloads as head-motion.json and File → Export can bake the hair moving through it',
  }, 'Record motion');
  record.addEventListener('click', a.record);
  const recorded = el('p', { id: 'recorded-motion', class: 'hint' });
  host.append(el('h3', {}, 'Physics'), toggle, el('p', { class: 'hint' }, 'Settle drapes the selected hair under its weight, and it keeps the shape it comes to rest in.'), ...toolParamFields('settle', settle, 'settle'), apply, el('div', { class: 'button-row' }, record), recorded);
  return {
    showPhysics(on) { toggle.checked = on; },
    showRecording(on, note) {
      record.textContent = on ? 'Stop' : 'Record motion';
      record.setAttribute('variant', on ? 'danger' : 'default');
      recorded.textContent = note;
    },
  };
}
