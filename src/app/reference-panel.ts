/**
 * The Reference images panel: a photo of the front, side or back of the person
 * being styled, shown behind the head in the matching view
 * (viewport/reference-backdrop.ts), with its opacity, height and offset, shown
 * or hidden. The style document names each photo by its file, with its
 * settings; the image itself is kept beside the autosaved work, so a reload
 * brings it back. A style that names photos not at hand keeps their settings,
 * says they are missing, and takes them once they are loaded again.
 */
import type { SlRadioGroup, SlSwitch } from '@shoelace-style/shoelace';
import { REFERENCE_VIEWS, type ReferenceImage, type ReferenceView } from '../style/style-document.ts';
import { checkReferences, REFERENCE_REACH, REFERENCE_SCALE } from '../style/read-style.ts';
import type { ReferenceFile } from './autosave.ts';
import type { BackdropLayer } from './viewport/reference-backdrop.ts';
import type { Notify } from './notice.ts';
import { numberField } from './param-field.ts';
import { coalesced, el } from './ui-kit.ts';

/** The largest photo read, in bytes and pixels a side. */
const MAX_BYTES = 64 << 20;
const MAX_SIDE = 16384;
/** A new photo: about a head and shoulders high, centred on the head, seen through. */
const DEFAULTS = { opacity: 0.6, scale: 32, offset: [0, 0] as [number, number], visible: true };
const VIEW_NAMES: Record<ReferenceView, string> = { front: 'Front', side: 'Side', back: 'Back' };

/** The image type by its first bytes (PNG, JPEG, WebP), or null. */
function imageType(b: Uint8Array): string | null {
  if (b.length >= 8 && b[0] === 0x89 && b[1] === 0x50 && b[2] === 0x4e && b[3] === 0x47) return 'image/png';
  if (b.length >= 3 && b[0] === 0xff && b[1] === 0xd8 && b[2] === 0xff) return 'image/jpeg';
  const ascii = (from: number, to: number) => String.fromCharCode(...b.subarray(from, to));
  if (b.length >= 12 && ascii(0, 4) === 'RIFF' && ascii(8, 12) === 'WEBP') return 'image/webp';
  return null;
}

/** A photo from outside, decoded (turned as the file says); throws naming the file where it is not one this panel reads. */
export async function decodeReference(file: ReferenceFile): Promise<ImageBitmap> {
  if (file.bytes.byteLength > MAX_BYTES) throw new Error(`${file.name} is ${(file.bytes.byteLength / 2 ** 20).toFixed(0)} MB, more than the ${MAX_BYTES / 2 ** 20} MB a reference image may be`);
  const type = imageType(new Uint8Array(file.bytes, 0, Math.min(16, file.bytes.byteLength)));
  if (!type) throw new Error(`${file.name} is not a PNG, JPEG or WebP image`);
  let image: ImageBitmap;
  try {
    image = await createImageBitmap(new Blob([file.bytes], { type }));
  } catch (e) {
    throw new Error(`${file.name} could not be decoded as ${type.slice(6).toUpperCase()} (${(e as Error).message || 'a broken image'})`, { cause: e });
  }
  if (image.width > MAX_SIDE || image.height > MAX_SIDE || !image.width || !image.height) {
    image.close();
    throw new Error(`${file.name} is ${image.width} × ${image.height} pixels; a reference image may be up to ${MAX_SIDE} a side`);
  }
  return image;
}

export interface ReferenceHost {
  /** Shows a photo behind the head in its view, or none there. */
  show(view: ReferenceView, layer: BackdropLayer | null): void;
  /** The photo of `view` is now this one (undefined: none): it is autosaved. */
  saveFile(view: ReferenceView, file: ReferenceFile | undefined): void;
  /** The list changed (a photo, or a setting once let go): the document takes it. */
  changed(): void;
  notify: Notify;
}

export interface ReferencePanel {
  /** The references for the document, in view order, missing photos too. */
  list(): ReferenceImage[];
  /** The photos at hand, by view, for autosave. */
  files(): Record<ReferenceView, ReferenceFile | undefined>;
  /** A style was opened or restored: its references replace these, with the photos at hand (kept or autosaved) that it names. */
  adopt(list: readonly ReferenceImage[]): Promise<void>;
}

interface Held { file: ReferenceFile; image: ImageBitmap }

/** `stored`: the photos autosaved with the work, for the restore. */
export function createReferencePanel(root: HTMLElement, host: ReferenceHost, stored: Promise<Partial<Record<ReferenceView, ReferenceFile>>>): ReferencePanel {
  const refs = new Map<ReferenceView, ReferenceImage>();
  const held = new Map<ReferenceView, Held>();
  let view: ReferenceView = 'front';
  let adoptions = 0;
  // The autosaved photos, decoded once (one that no longer decodes is missing).
  const ready = stored.then(async (files) => {
    for (const v of REFERENCE_VIEWS) {
      const file = files[v];
      if (!file || held.has(v)) continue;
      try {
        const image = await decodeReference(file);
        if (held.has(v)) image.close(); else held.set(v, { file, image });
      } catch { /* shown as missing */ }
    }
  });

  const picker = el('input', { id: 'reference-file', type: 'file', accept: 'image/png,image/jpeg,image/webp', hidden: true }) as HTMLInputElement;
  picker.addEventListener('change', () => {
    const f = picker.files?.[0];
    picker.value = '';
    if (f) void load(view, f);
  });
  document.body.append(picker);

  const at = (v: ReferenceView) => { const r = refs.get(v), h = held.get(v); return r && h && h.file.name === r.file ? h : null; };
  const show = (v: ReferenceView) => {
    const r = refs.get(v), h = at(v);
    host.show(v, r && h ? { settings: r, image: h.image } : null);
  };
  function drop(v: ReferenceView): void {
    held.get(v)?.image.close();
    held.delete(v);
  }

  async function load(v: ReferenceView, f: File): Promise<void> {
    const file: ReferenceFile = { name: f.name, type: f.type, bytes: await f.arrayBuffer() };
    let image: ImageBitmap;
    try {
      image = await decodeReference(file);
    } catch (e) {
      host.notify('danger', 'The reference image could not be loaded', `${(e as Error).message}. Your work is unchanged.`);
      return;
    }
    drop(v);
    held.set(v, { file, image });
    // A photo loaded again (or another in its place) keeps the alignment it had.
    refs.set(v, { ...DEFAULTS, ...refs.get(v), view: v, file: file.name });
    host.saveFile(v, file);
    show(v);
    host.changed();
    build();
  }

  function remove(v: ReferenceView): void {
    drop(v);
    refs.delete(v);
    host.saveFile(v, undefined);
    show(v);
    host.changed();
    build();
  }

  /** A setting of the current view's photo: shown at once, taken into the document when `commit`. */
  function edit(v: ReferenceView, change: Partial<ReferenceImage>, commit: boolean): void {
    const r = refs.get(v);
    if (!r) return;
    refs.set(v, { ...r, ...change });
    show(v);
    if (commit) host.changed();
  }

  const build = coalesced(() => {
    const views = el('sl-radio-group', { id: 'reference-view', size: 'small', value: view, label: 'View' }) as SlRadioGroup;
    for (const v of REFERENCE_VIEWS) views.append(el('sl-radio-button', { value: v }, `${VIEW_NAMES[v]}${refs.has(v) ? ' •' : ''}`));
    views.addEventListener('sl-change', () => { view = views.value as ReferenceView; build(); });
    const r = refs.get(view), h = at(view), v = view;
    const status = el('p', { id: 'reference-status', class: r && !h ? 'warning' : 'hint' },
      !r ? `No photo from the ${v}: load one, and it shows behind the head when you look from the ${v}.`
        : h ? `${r.file}, ${h.image.width} × ${h.image.height} pixels` : `${r.file} is not at hand: load it again to see it (its settings are kept).`);
    const loadButton = el('sl-button', { id: 'reference-load', size: 'small', title: 'A PNG, JPEG or WebP photo taken from this side' }, r ? 'Replace…' : 'Load…');
    loadButton.addEventListener('click', () => picker.click());
    const controls: HTMLElement[] = [];
    if (r) {
      const removeButton = el('sl-button', { id: 'reference-remove', size: 'small' }, 'Remove');
      removeButton.addEventListener('click', () => remove(v));
      controls.push(removeButton);
    }
    const fields: HTMLElement[] = [];
    if (r) {
      const visible = el('sl-switch', { id: 'reference-visible', size: 'small', checked: r.visible, title: 'Show the photo behind the head in its view' }, 'Show') as SlSwitch;
      visible.addEventListener('sl-change', () => edit(v, { visible: visible.checked }, true));
      const slider = (id: string, label: string, help: string, min: number, max: number, unit: string, value: number, set: (x: number) => Partial<ReferenceImage>) => {
        const f = numberField({ id, label, help, min, max, unit, value, live: true, onChange: (x) => edit(v, set(x), false) });
        // Shown while dragged; the document takes it when let go.
        f.querySelector('sl-range')!.addEventListener('sl-change', () => host.changed());
        return f;
      };
      const limit = Math.min(REFERENCE_REACH, 50);
      fields.push(visible,
        slider('reference-opacity', 'Opacity', 'How strongly the photo shows behind the head', 0, 1, '', r.opacity, (x) => ({ opacity: x })),
        slider('reference-scale', 'Height', 'The photo’s height in the head’s centimetres (the head is about 25 cm tall)', REFERENCE_SCALE.min, Math.min(REFERENCE_SCALE.max, 150), 'cm', r.scale, (x) => ({ scale: x })),
        slider('reference-x', 'Right', 'Moves the photo right (left if negative), as this view sees it', -limit, limit, 'cm', r.offset[0], (x) => ({ offset: [x, refs.get(v)!.offset[1]] })),
        slider('reference-y', 'Up', 'Moves the photo up (down if negative)', -limit, limit, 'cm', r.offset[1], (x) => ({ offset: [refs.get(v)!.offset[0], x] })));
    }
    root.replaceChildren(el('h3', {}, 'Reference images'), views, status, el('div', { class: 'button-row' }, loadButton, ...controls), ...fields);
  });
  build();

  return {
    list: () => checkReferences(REFERENCE_VIEWS.flatMap((v) => refs.get(v) ?? [])),
    // Photos held but not named (the saved work's, while it is set aside) are kept too: a retry finds them.
    files: () => Object.fromEntries(REFERENCE_VIEWS.map((v) => [v, held.get(v)?.file])) as Record<ReferenceView, ReferenceFile | undefined>,
    async adopt(list) {
      const mine = ++adoptions;
      refs.clear();
      for (const r of checkReferences([...list])) refs.set(r.view, r);
      await ready;
      // A later style came meanwhile: it decides.
      if (mine !== adoptions) return;
      for (const v of REFERENCE_VIEWS) {
        // A photo the style does not name is no longer the work's.
        if (held.has(v) && !at(v)) { drop(v); host.saveFile(v, undefined); }
        show(v);
      }
      const missing = [...refs.values()].filter((r) => !at(r.view));
      if (missing.length) {
        host.notify('warning', 'Reference images not at hand', `The style names ${missing.map((r) => `${r.file} (${r.view})`).join(', ')}. Load them in the Reference images panel to see them; their settings are kept.`);
      }
      build();
    },
  };
}

/** The references a style's text names: none where it names none, or is broken (the editor then refuses it whole). */
export function referencesIn(text: string): ReferenceImage[] {
  try {
    const o = JSON.parse(text) as { references?: ReferenceImage[] } | null;
    return o?.references === undefined ? [] : checkReferences(o.references);
  } catch {
    return [];
  }
}
