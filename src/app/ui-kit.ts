/**
 * The UI library: Shoelace web components (dark theme), loaded one by one so
 * the bundle holds only what the app uses, and its Bootstrap icons served
 * from the build itself (the app works offline).
 */
import '@shoelace-style/shoelace/dist/themes/dark.css';
import '@shoelace-style/shoelace/dist/components/alert/alert.js';
import '@shoelace-style/shoelace/dist/components/button/button.js';
import '@shoelace-style/shoelace/dist/components/color-picker/color-picker.js';
import '@shoelace-style/shoelace/dist/components/dialog/dialog.js';
import '@shoelace-style/shoelace/dist/components/divider/divider.js';
import '@shoelace-style/shoelace/dist/components/dropdown/dropdown.js';
import '@shoelace-style/shoelace/dist/components/icon/icon.js';
import '@shoelace-style/shoelace/dist/components/icon-button/icon-button.js';
import '@shoelace-style/shoelace/dist/components/input/input.js';
import '@shoelace-style/shoelace/dist/components/menu/menu.js';
import '@shoelace-style/shoelace/dist/components/menu-item/menu-item.js';
import '@shoelace-style/shoelace/dist/components/option/option.js';
import '@shoelace-style/shoelace/dist/components/progress-bar/progress-bar.js';
import '@shoelace-style/shoelace/dist/components/qr-code/qr-code.js';
import '@shoelace-style/shoelace/dist/components/radio-button/radio-button.js';
import '@shoelace-style/shoelace/dist/components/radio-group/radio-group.js';
import '@shoelace-style/shoelace/dist/components/range/range.js';
import '@shoelace-style/shoelace/dist/components/select/select.js';
import '@shoelace-style/shoelace/dist/components/switch/switch.js';
import '@shoelace-style/shoelace/dist/components/tooltip/tooltip.js';
import type { SlSelect } from '@shoelace-style/shoelace';
import { registerIconLibrary } from '@shoelace-style/shoelace/dist/utilities/icon-library.js';

const icons = import.meta.glob('/node_modules/@shoelace-style/shoelace/dist/assets/icons/{arrow-clockwise,arrow-counterclockwise,arrows-vertical,brush,camera,cloud,cursor,distribute-vertical,eraser,exclamation-triangle,funnel,hand-index,hurricane,image,info-circle,link-45deg,palette2,phone,plus-circle,scissors,signpost-split,tornado,water,wind}.svg', { query: '?url', import: 'default', eager: true }) as Record<string, string>;
const byName = new Map(Object.entries(icons).map(([path, url]) => [path.slice(path.lastIndexOf('/') + 1, -4), url]));

registerIconLibrary('default', { resolver: (name) => byName.get(name) ?? '' });

/** Creates an element with attributes and children. */
export function el<K extends string>(tag: K, attrs: Record<string, string | boolean | number> = {}, ...children: (Node | string)[]): HTMLElement {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === false) continue;
    e.setAttribute(k, v === true ? '' : String(v));
  }
  e.append(...children);
  return e;
}

/**
 * `fn` once after the current task, however often it is asked for: panels that
 * rebuild never remove components in the task that created them (Shoelace's
 * range fails when taken out before its first render).
 */
export function coalesced(fn: () => void): () => void {
  let queued = false;
  return () => {
    if (queued) return;
    queued = true;
    queueMicrotask(() => { queued = false; fn(); });
  };
}

/** A small labelled drop-down of (value, text) options, for the dialogs. */
export function labelledSelect(id: string, label: string, options: [string, string][], value: string): SlSelect {
  const s = el('sl-select', { id, label, value, size: 'small', hoist: true }) as SlSelect;
  for (const [v, text] of options) s.append(el('sl-option', { value: v }, text));
  return s;
}

/** Downloads `bytes` as the file `name` (the browser's download, as a link clicked). */
export function downloadFile(name: string, bytes: BlobPart, type = 'application/octet-stream'): void {
  const a = el('a', { href: URL.createObjectURL(new Blob([bytes], { type })), download: name }) as HTMLAnchorElement;
  a.click();
  // Let go of the bytes once the browser has them.
  setTimeout(() => URL.revokeObjectURL(a.href), 60_000);
}
