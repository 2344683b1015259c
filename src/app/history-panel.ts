/**
 * The history: the grown hair, then every step in order (operations, scalp
 * edits, modifier and colour changes); redoable ones follow, dimmed. Clicking
 * one steps back (or forward) to just after it.
 */
import type { HistoryState } from '../editor/editor-protocol.ts';
import { el } from './ui-kit.ts';

export function createHistoryPanel(root: HTMLElement, goto: (done: number) => void): { show(h: HistoryState): void } {
  const list = el('ol', { class: 'history', id: 'history', 'aria-label': 'History' });
  root.append(list);
  return {
    show(h) {
      const items: HTMLElement[] = [];
      const item = (label: string, done: number, kind: 'done' | 'current' | 'undone' | 'fixed') => {
        const li = el('li', { class: kind, 'data-done': done, tabindex: kind === 'fixed' || kind === 'current' ? -1 : 0, title: kind === 'fixed' ? 'Beyond the undo limit' : kind === 'current' ? 'The hair as it is now' : 'Go to just after this step' }, label);
        if (kind === 'done' || kind === 'undone') {
          li.addEventListener('click', () => goto(done));
          li.addEventListener('keydown', (e) => { if (e.key === 'Enter') goto(done); });
        }
        items.push(li);
      };
      const n = h.done.length;
      item('Grown hair', 0, n === 0 ? 'current' : h.fixed > 0 ? 'fixed' : 'done');
      h.done.forEach((label, i) => item(label, i + 1, i + 1 === n ? 'current' : i + 1 < h.fixed ? 'fixed' : 'done'));
      h.undone.forEach((label, i) => item(label, n + i + 1, 'undone'));
      list.replaceChildren(...items);
      // Scrolls the list only, not the panel around it.
      const current = list.querySelector<HTMLElement>('.current');
      if (current) list.scrollTop = Math.max(0, current.offsetTop - list.offsetTop - list.clientHeight + current.offsetHeight * 2);
    },
  };
}
