/**
 * The Import hair dialog: a strand file from another tool, how to read its
 * coordinates (units, up axis) and how finely to group it into wisps, before
 * it becomes the start of a fresh style on the current head.
 */
import type { SlDialog, SlInput } from '@shoelace-style/shoelace';
import type { HairFileText } from '../editor/editor-protocol.ts';
import { el, labelledSelect } from './ui-kit.ts';
import { axesFrom, SIGNED_AXES } from '../core/axes.ts';

export function createImportDialog(start: (hair: HairFileText, wispSize: number) => void): { open(name: string, bytes: ArrayBuffer, unsaved: boolean): void } {
  const units = labelledSelect('import-units', 'Units', [['auto', 'Guess from the hair’s size'], ['cm', 'centimetres'], ['m', 'metres'], ['mm', 'millimetres']], 'auto');
  const axisOptions = SIGNED_AXES.map((a): [string, string] => [a, a.toUpperCase()]);
  const up = labelledSelect('import-up', 'Up', axisOptions, '+y');
  const front = labelledSelect('import-front', 'Front (where the face looks)', axisOptions, '+z');
  const wisps = el('sl-input', { id: 'import-wisp-size', label: 'Strands a wisp', type: 'number', min: 1, max: 1000, value: 32, size: 'small' }) as unknown as SlInput;
  const file = el('p', { class: 'hint' });
  const hint = el('p', { class: 'hint', role: 'alert' });
  const unsavedWarning = el('p', { id: 'import-unsaved', class: 'warning' }, 'Your current style is not saved to a file: importing replaces it. Save it first with Ctrl+S to keep it.');
  // The head the strands were made on: fitted with it, they land on the scalp they grew from.
  const madeOnInput = el('input', { id: 'import-made-on', type: 'file', accept: '.ply,.obj,.glb,.gltf' }) as HTMLInputElement;
  const madeOnLabel = el('label', { class: 'hint', for: 'import-made-on' }, 'The head they were made on (optional: .ply, .obj, .glb), to fit them as it fits this frame ');
  const go = el('sl-button', { id: 'import', variant: 'primary', slot: 'footer' }, 'Import');
  const cancel = el('sl-button', { slot: 'footer' }, 'Cancel');
  const dialog = el('sl-dialog', { id: 'import-dialog', label: 'Import hair' }, file,
    el('div', { class: 'export-choices' }, units, wisps, up, front),
    el('p', { class: 'hint' }, 'Y up, +Z front: Coif, Maya, glTF. Z up, −Y front: Blender. X up, −Y front: CT2Hair’s scans.'),
    el('p', {}, madeOnLabel, madeOnInput),
    el('p', { class: 'hint' }, 'The strands’ roots go onto this head’s scalp; each wisp’s longest strand becomes its key hair, which the tools move. This starts a fresh style (the current one stays in its saved file).'),
    unsavedWarning, hint, cancel, go) as SlDialog;
  document.body.append(dialog);
  let pending: { name: string; bytes: ArrayBuffer } | null = null;
  cancel.addEventListener('click', () => void dialog.hide());
  go.addEventListener('click', async () => {
    if (!pending) return;
    const n = Math.round(Number(wisps.value));
    const head = madeOnInput.files?.[0];
    const madeOn = head ? { madeOn: { name: head.name, bytes: await head.arrayBuffer() } } : {};
    let axes;
    try {
      axes = axesFrom(String(up.value), String(front.value));
    } catch (e) {
      hint.textContent = `${(e as Error).message}: choose a front across the up.`;
      return;
    }
    start({ ...pending, units: String(units.value) as HairFileText['units'], axes, ...madeOn }, Number.isFinite(n) ? Math.min(1000, Math.max(1, n)) : 32);
    pending = null;
    void dialog.hide();
  });
  return {
    open(name, bytes, unsaved) {
      pending = { name, bytes };
      unsavedWarning.hidden = !unsaved;
      hint.textContent = '';
      file.textContent = `${name} (${(bytes.byteLength / 1e6).toFixed(2)} MB)`;
      void dialog.show();
    },
  };
}
