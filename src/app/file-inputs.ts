/**
 * Where files come in: File → Open and Load head (their file pickers), Import
 * hair, and a file dropped on the window. Each goes to one `open`, which tells
 * a style from a head from a strand file (isHairFile).
 */

/** A strand file rather than a head: by its extension, and for PLY and OBJ (both can be either) by what it holds. */
export function isHairFile(name: string, bytes: ArrayBuffer): boolean {
  if (/\.(hair|data|abc|usda)$/i.test(name)) return true;
  const head = new TextDecoder('latin1').decode(bytes.slice(0, 4096));
  if (/\.ply$/i.test(name)) return /element strand/.test(head);
  if (/\.obj$/i.test(name)) return !/^f /m.test(new TextDecoder('latin1').decode(bytes)) && /^l /m.test(new TextDecoder('latin1').decode(bytes));
  return false;
}

/** Wires the pickers (`#open-file`, `#head-file`, `#hair-file`) and dropping; returns what opens each picker. */
export function attachFileInputs(open: (file: File, asHair: boolean) => Promise<void>): { open(): void; head(): void; hair(): void } {
  const input = (id: string, asHair: boolean) => {
    const picker = document.getElementById(id) as HTMLInputElement;
    picker.addEventListener('change', async () => {
      const file = picker.files?.[0];
      // Cleared first: choosing the same file again is a change too.
      picker.value = '';
      if (file) await open(file, asHair);
    });
    return () => picker.click();
  };
  const dropHint = document.getElementById('drop-hint')!;
  window.addEventListener('dragover', (e) => { e.preventDefault(); dropHint.hidden = false; });
  window.addEventListener('dragleave', (e) => { if (!e.relatedTarget) dropHint.hidden = true; });
  window.addEventListener('drop', async (e) => {
    e.preventDefault();
    dropHint.hidden = true;
    const file = e.dataTransfer?.files[0];
    if (file) await open(file, false);
  });
  return { open: input('open-file', false), head: input('head-file', false), hair: input('hair-file', true) };
}
