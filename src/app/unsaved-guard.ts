/**
 * Asks before work that is not saved to a file is replaced (New, Open,
 * Mannequin, Load head, a dropped file), as every editor does: save it first,
 * discard it, or keep it. Autosave keeps only the newest work, so what is
 * replaced without a file is gone.
 */
import type { SlDialog } from '@shoelace-style/shoelace';
import { el } from './ui-kit.ts';

export function createUnsavedGuard(isUnsaved: () => boolean, save: () => void): (what: string) => Promise<boolean> {
  const text = el('p');
  const saveFirst = el('sl-button', { id: 'unsaved-save', slot: 'footer', variant: 'primary' }, 'Save, then go on');
  const discard = el('sl-button', { id: 'unsaved-discard', slot: 'footer', variant: 'danger', outline: true }, 'Discard changes');
  const keep = el('sl-button', { id: 'unsaved-cancel', slot: 'footer' }, 'Cancel');
  const dialog = el('sl-dialog', { id: 'unsaved-dialog', label: 'Unsaved changes' }, text, keep, discard, saveFirst) as SlDialog;
  document.body.append(dialog);
  let answer: ((go: boolean) => void) | null = null;
  const close = (go: boolean) => { answer?.(go); answer = null; void dialog.hide(); };
  saveFirst.addEventListener('click', () => { save(); close(true); });
  discard.addEventListener('click', () => close(true));
  keep.addEventListener('click', () => close(false));
  // Escape, the close button or a click outside keep the work.
  dialog.addEventListener('sl-hide', (e) => {
    if (e.target !== dialog) return;
    answer?.(false);
    answer = null;
    // Shoelace loses a show() that comes while it still animates the hide: the next question waits for it.
    hidden = new Promise((done) => dialog.addEventListener('sl-after-hide', () => done(), { once: true }));
  });
  let hidden = Promise.resolve();

  return async (what) => {
    if (!isUnsaved()) return true;
    answer?.(false);
    await hidden;
    text.textContent = `${what} replaces your current style, which is not saved to a file.`;
    const given = new Promise<boolean>((resolve) => { answer = resolve; });
    void dialog.show();
    return given;
  };
}
