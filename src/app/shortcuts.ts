/**
 * The keyboard: Ctrl+Z / Ctrl+Shift+Z (or Ctrl+Y) undo and redo, Ctrl+S save,
 * Ctrl+O open, Ctrl+Alt+N new, F12 render; number keys and the toolbar's
 * letters (G grab, L length, U puff, S smooth, C clump) pick tools, [ and ]
 * shrink and grow the brush, X toggles symmetry, Z rendered shading, K key
 * hairs, W wisp colours, H hair, P live physics, Escape cancels a stroke; Numpad 1 / 3 / 7 front, side, top
 * (Ctrl: the other side), Home resets the view, arrow keys orbit.
 * Keys typed into a field stay with the field.
 */
import { TOOLBAR } from './toolbar-tools.ts';

/** What one [ or ] press scales the brush's reach by. */
export const RADIUS_STEP = 1.15;

export interface ShortcutActions {
  undo: () => void; redo: () => void; save: () => void; open: () => void; new: () => void; render: () => void;
  rendered: () => void; keys: () => void; hair: () => void; wisps: () => void; escape: () => void; symmetry: () => void; physics: () => void;
  front: () => void; back: () => void; side: () => void; top: () => void; home: () => void;
  tool: (key: string) => void;
  radius: (factor: number) => void;
  orbit: (dx: number, dy: number) => void;
}

const FIELDS = 'input, textarea, select, sl-input, sl-range, sl-select, sl-color-picker, sl-textarea, sl-radio-group, sl-switch';
const STEP = Math.PI / 12;
/** The letters that pick tools, lower case, to the toolbar's key. */
const TOOL_LETTERS = new Map(TOOLBAR.filter((t) => /^[A-Z]$/.test(t.key)).map((t) => [t.key.toLowerCase(), t.key]));

export function attachShortcuts(a: ShortcutActions): void {
  window.addEventListener('keydown', (e) => {
    const target = e.composedPath()[0];
    if (target instanceof Element && target.closest(FIELDS)) return;
    if (e.target instanceof Element && e.target.closest(FIELDS)) return;
    const ctrl = e.ctrlKey || e.metaKey, key = e.key.toLowerCase();
    const run = (f: () => void) => { e.preventDefault(); f(); };
    if (ctrl && key === 'z') return run(e.shiftKey ? a.redo : a.undo);
    if (ctrl && key === 'y') return run(a.redo);
    if (ctrl && key === 's') return run(a.save);
    if (ctrl && key === 'o') return run(a.open);
    if (ctrl && e.altKey && key === 'n') return run(a.new);
    if (e.key === 'F12') return run(a.render);
    if (e.code === 'Numpad1') return run(ctrl ? a.back : a.front);
    if (e.code === 'Numpad3') return run(a.side);
    if (e.code === 'Numpad7') return run(a.top);
    if (ctrl || e.altKey) return;
    if (/^Digit[0-9]$/.test(e.code)) return run(() => a.tool(e.code.slice(5)));
    switch (e.key) {
      case '[': return run(() => a.radius(1 / RADIUS_STEP));
      case ']': return run(() => a.radius(RADIUS_STEP));
      case 'Escape': return a.escape();
      case 'Home': return run(a.home);
      case 'ArrowLeft': return run(() => a.orbit(-STEP, 0));
      case 'ArrowRight': return run(() => a.orbit(STEP, 0));
      case 'ArrowUp': return run(() => a.orbit(0, -STEP));
      case 'ArrowDown': return run(() => a.orbit(0, STEP));
    }
    switch (key) {
      case 'x': return run(a.symmetry);
      case 'z': return run(a.rendered);
      case 'k': return run(a.keys);
      case 'h': return run(a.hair);
      case 'w': return run(a.wisps);
      case 'p': return run(a.physics);
    }
    const letter = TOOL_LETTERS.get(key);
    if (letter) return run(() => a.tool(letter));
  });
}
