/**
 * Toasts in the corner. One with actions (links, buttons) stays until it is
 * closed or its owner hides it; the others go after a few seconds.
 */
import type { SlAlert } from '@shoelace-style/shoelace';
import { el } from './ui-kit.ts';

export type NoticeVariant = 'primary' | 'success' | 'warning' | 'danger';
export type Notify = (variant: NoticeVariant, title: string, text: string, ...actions: HTMLElement[]) => SlAlert;

export const notify: Notify = (variant, title, text, ...actions) => {
  const icon = variant === 'danger' || variant === 'warning' ? 'exclamation-triangle' : 'info-circle';
  const alert = el('sl-alert', { variant, closable: true, duration: actions.length ? Infinity : variant === 'danger' ? 12000 : 6000 },
    el('sl-icon', { slot: 'icon', name: icon }), el('strong', {}, title), el('br'), text,
    ...(actions.length ? [el('span', { class: 'notice-actions' }, ...actions)] : [])) as SlAlert;
  alert.classList.add('notice');
  // Files offered in it (a head can be megabytes) are let go with it.
  alert.addEventListener('sl-after-hide', () => { for (const a of alert.querySelectorAll<HTMLAnchorElement>('a[href^="blob:"]')) URL.revokeObjectURL(a.href); });
  document.body.append(alert);
  void alert.toast();
  return alert;
};

/** A link that downloads `bytes` as `name`. */
export function downloadLink(text: string, name: string, bytes: BlobPart, type = 'application/octet-stream'): HTMLElement {
  return el('a', { href: URL.createObjectURL(new Blob([bytes], { type })), download: name }, text);
}

/** A small button in a notice. */
export function noticeButton(id: string, text: string, onClick: () => void): HTMLElement {
  const b = el('sl-button', { id, size: 'small' }, text);
  b.addEventListener('click', onClick);
  return b;
}
