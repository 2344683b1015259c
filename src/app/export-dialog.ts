/**
 * The Export dialog: the groom as interchange files (see src/io/groom-export.ts),
 * with presets for the tools people take it to; or the hair in motion, baked
 * through a head motion into animated Alembic in the worker
 * (src/editor/motion-bake.ts), with its progress; the files downloaded.
 */
import type { SlDialog, SlInput, SlProgressBar, SlSelect } from '@shoelace-style/shoelace';
import type { GroomExportOptions } from '../io/groom-export.ts';
import type { MotionBakeOptions } from '../editor/motion-bake.ts';
import { MAX_HEAD_MOTION_BYTES, parseHeadMotion } from '../physics/head-motion.ts';
import type { RecordedMotion } from './motion-recorder.ts';
import { downloadFile, el, labelledSelect } from './ui-kit.ts';

const PRESETS: Record<string, { label: string; options: GroomExportOptions }> = {
  blender: { label: 'Blender (USD, Z up, metres)', options: { format: 'usd', up: 'z', units: 'm', curves: 'all', head: 'obj' } },
  unreal: { label: 'Unreal Engine groom (Alembic, centimetres)', options: { format: 'abc', up: 'y', units: 'cm', curves: 'all', head: 'glb' } },
  maya: { label: 'Maya, Houdini (USD, Y up, centimetres)', options: { format: 'usd', up: 'y', units: 'cm', curves: 'all', head: 'obj' } },
  research: { label: 'Research (cyHair)', options: { format: 'hair', up: 'y', units: 'cm', curves: 'strands', head: 'obj' } },
};

type Field = keyof GroomExportOptions;
const FIELDS: [Field, string, [string, string][]][] = [
  ['format', 'Format', [['usd', 'USD (.usda)'], ['abc', 'Alembic (.abc)'], ['hair', 'cyHair (.hair)'], ['data', 'USC-HairSalon (.data)'], ['ply', 'PLY strands (.ply)'], ['obj', 'OBJ polylines (.obj)']]],
  ['curves', 'Curves', [['all', 'Strands and guides'], ['strands', 'Strands'], ['guides', 'Guides (key hairs)']]],
  ['up', 'Up axis', [['y', 'Y up'], ['z', 'Z up']]],
  ['units', 'Units', [['cm', 'centimetres'], ['m', 'metres'], ['mm', 'millimetres']]],
  ['head', 'Head beside it', [['obj', 'OBJ, same frame'], ['glb', 'glTF binary (.glb)'], ['none', 'none']]],
];

const MOTIONS: [string, string][] = [['turntable', 'Turntable (a turn every 4 s)'], ['nod', 'Nod (25° down and up each second)']];

export interface ExportActions {
  exportGroom(options: GroomExportOptions): void;
  bake(options: MotionBakeOptions): void;
  cancelBake(): void;
  /** The motion recorded in this session, if any. */
  recorded(): RecordedMotion | null;
}

export interface ExportDialog {
  open(): void;
  done(files: { name: string; bytes: Uint8Array; what: string }[], ms: number): void;
  /** A bake's frames done so far. */
  progress(frame: number, frames: number): void;
  failed(message: string): void;
}

export function createExportDialog(a: ExportActions): ExportDialog {
  const kind = labelledSelect('export-kind', 'Export', [['still', 'The groom as it is'], ['animated', 'The hair in motion (animated Alembic)']], 'still');
  const preset = labelledSelect('export-preset', 'For', [...Object.entries(PRESETS).map(([k, p]): [string, string] => [k, p.label]), ['custom', 'Custom']], 'blender');
  const fields = Object.fromEntries(FIELDS.map(([k, label, opts]) => [k, labelledSelect(`export-${k}`, label, opts, String(PRESETS.blender.options[k]))])) as Record<Field, SlSelect>;
  const still = el('div', { class: 'export-choices' }, preset, ...Object.values(fields));

  // The motion: a built-in, the one recorded in this session, or one loaded from a file (checked as it is loaded).
  const motion = labelledSelect('export-motion', 'Head motion', MOTIONS, 'turntable');
  let loaded: { name: string; text: string; seconds: number } | null = null;
  const picker = el('input', { type: 'file', accept: '.json,application/json', hidden: true }) as HTMLInputElement;
  const load = el('sl-button', { id: 'export-motion-file', size: 'small', title: 'A recorded head motion (coif-head-motion JSON, as Record motion in the Head panel downloads)' }, 'Load a motion…');
  const seconds = el('sl-input', { id: 'export-seconds', label: 'Seconds', type: 'number', min: 0.05, max: 600, step: 0.05, value: 4, size: 'small' }) as unknown as SlInput;
  const fps = el('sl-input', { id: 'export-fps', label: 'Frames a second', type: 'number', min: 1, max: 240, value: 24, size: 'small' }) as unknown as SlInput;
  const curves = labelledSelect('export-bake-curves', 'Curves', [['guides', 'Guides (key hairs, light)'], ['strands', 'Every strand']], 'guides');
  const animated = el('div', { class: 'export-choices', hidden: true }, motion, seconds, fps, curves, load, picker);
  const hint = el('p', { class: 'hint', hidden: true }, 'The hair swings as the head moves (the style is its rest shape), in the world frame: centimetres, Y up, frame k at k / fps s from frame 1. Blender reads it as an animated curves object, Unreal as a groom cache.');

  const state = el('p', { class: 'export-state', role: 'status' });
  const bar = el('sl-progress-bar', { value: 0, hidden: true }) as SlProgressBar;
  const go = el('sl-button', { id: 'export', variant: 'primary', slot: 'footer' }, 'Export');
  const cancel = el('sl-button', { id: 'export-cancel', slot: 'footer', hidden: true }, 'Cancel');
  const close = el('sl-button', { slot: 'footer', class: 'close' }, 'Close');
  const dialog = el('sl-dialog', { id: 'export-dialog', label: 'Export' },
    el('div', { class: 'export-choices' }, kind), still, animated, hint, state, bar, close, cancel, go) as SlDialog;
  document.body.append(dialog);
  close.addEventListener('click', () => void dialog.hide());

  kind.addEventListener('sl-change', () => {
    const moving = kind.value === 'animated';
    still.hidden = moving;
    animated.hidden = !moving;
    hint.hidden = !moving;
  });
  preset.addEventListener('sl-change', () => {
    const p = PRESETS[String(preset.value)];
    if (p) for (const k of Object.keys(fields) as Field[]) fields[k].value = String(p.options[k]);
  });
  for (const f of Object.values(fields)) f.addEventListener('sl-change', () => {
    const now = Object.fromEntries((Object.keys(fields) as Field[]).map((k) => [k, String(fields[k].value)]));
    const match = Object.entries(PRESETS).find(([, p]) => (Object.keys(fields) as Field[]).every((k) => String(p.options[k]) === now[k]));
    preset.value = match ? match[0] : 'custom';
  });

  /** The motion choices as they stand: the built-ins, then the recorded and the loaded motions where there are. */
  function showMotions(): void {
    const recorded = a.recorded();
    const options: [string, string][] = [...MOTIONS];
    if (recorded) options.push(['recorded', `Recorded in this session (${recorded.seconds.toFixed(1)} s)`]);
    if (loaded) options.push(['file', `${loaded.name} (${loaded.seconds.toFixed(1)} s)`]);
    const value = String(motion.value);
    motion.replaceChildren(...options.map(([v, text]) => el('sl-option', { value: v }, text)));
    motion.value = options.some(([v]) => v === value) ? value : 'turntable';
  }
  load.addEventListener('click', () => picker.click());
  picker.addEventListener('change', async () => {
    const file = picker.files?.[0];
    picker.value = '';
    if (!file) return;
    try {
      if (file.size > MAX_HEAD_MOTION_BYTES) throw new Error(`${file.name}: ${(file.size / 1e6).toFixed(1)} MB, more than the ${MAX_HEAD_MOTION_BYTES / 2 ** 20} MiB a head motion may be`);
      const text = await file.text();
      const samples = parseHeadMotion(text, file.name);
      loaded = { name: file.name, text, seconds: samples[samples.length - 1].t };
    } catch (e) {
      // The motion chosen before stays.
      state.textContent = `${(e as Error).message}. That file is not used.`;
      return;
    }
    showMotions();
    motion.value = 'file';
    state.textContent = `Loaded ${file.name}.`;
  });
  /** The motion chosen, as the bake takes it. */
  function chosenMotion(): MotionBakeOptions['motion'] {
    const v = String(motion.value), recorded = a.recorded();
    if (v === 'recorded' && recorded) return { name: recorded.name, text: recorded.text };
    if (v === 'file' && loaded) return { name: loaded.name, text: loaded.text };
    return v === 'nod' ? 'nod' : 'turntable';
  }

  let baking = false;
  const finished = () => { baking = false; go.removeAttribute('loading'); cancel.hidden = true; bar.hidden = true; };
  go.addEventListener('click', () => {
    if (go.hasAttribute('loading')) return;
    go.setAttribute('loading', '');
    if (kind.value === 'animated') {
      baking = true;
      cancel.hidden = false;
      bar.value = 0;
      bar.hidden = false;
      state.textContent = 'Baking…';
      a.bake({ motion: chosenMotion(), seconds: Number(seconds.value), fps: Number(fps.value), curves: curves.value === 'strands' ? 'strands' : 'guides' });
      return;
    }
    state.textContent = 'Writing…';
    a.exportGroom(Object.fromEntries((Object.keys(fields) as Field[]).map((k) => [k, String(fields[k].value)])) as unknown as GroomExportOptions);
  });
  cancel.addEventListener('click', () => { if (baking) a.cancelBake(); });
  return {
    open: () => { state.textContent = ''; showMotions(); void dialog.show(); },
    done(files, ms) {
      finished();
      for (const f of files) downloadFile(f.name, f.bytes as BlobPart);
      state.textContent = `Saved ${files.map((f) => `${f.name} (${f.what}, ${(f.bytes.length / 1e6).toFixed(1)} MB)`).join(', ')} in ${(ms / 1000).toFixed(1)} s.`;
    },
    progress(frame, frames) {
      bar.value = (100 * frame) / frames;
      state.textContent = `Baking frame ${frame} of ${frames}…`;
    },
    failed(message) {
      finished();
      state.textContent = `The export failed: ${message}. Your work is unchanged.`;
    },
  };
}
