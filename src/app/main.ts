/**
 * The styling app: menus, toolbar, viewport, tool and hair panels, history and
 * status bar around the editor worker, which holds the hair. The work autosaves
 * after every operation and comes back after a reload or a crash.
 */
import './ui-kit.ts';
import type { SlMenuItem } from '@shoelace-style/shoelace';
import { MOUSE, TOUCH } from 'three';
import { DEFAULT_PARAMS, type ModelParams } from '../core/params.ts';
import { defaultToolParams, TOOL_NAMES, TOOL_PARAMS, type ParamSpec } from '../tools/tool-params.ts';
import type { StrokeSettings, StrokeTool } from '../tools/stroke.ts';
import type { Operation } from '../style/operation.ts';
import { FINAL, INTERACTIVE, LIGHT_PRESETS, resolveRenderSettings } from '../render/render-settings.ts';
import { Viewport } from './viewport.ts';
import { createInputDevices } from './input-devices.ts';
import { createToolPanel, selectionOf, type EditorTools } from './tool-panel.ts';
import { createParamPanel, type HairColour } from './param-panel.ts';
import { createHistoryPanel } from './history-panel.ts';
import { createRenderDialog } from './render-dialog.ts';
import { createExportDialog } from './export-dialog.ts';
import { isHairTool, TOOLBAR, type AppTool } from './toolbar-tools.ts';
import { createToolTargets } from './tool-targets.ts';
import { createViewActions } from './view-actions.ts';
import { createWorkKeeper } from './work-keeper.ts';
import { createUnsavedGuard } from './unsaved-guard.ts';
import { notify } from './notice.ts';
import { copyHairFile, LoadedFiles } from './loaded-files.ts';
import { attachFileInputs, isHairFile } from './file-inputs.ts';
import { createImportDialog } from './import-dialog.ts';
import { attachShortcuts } from './shortcuts.ts';
import { el } from './ui-kit.ts';
import type { FromWorker, HairMessage, HistoryState, ScalpMessage, ToWorker } from '../editor/editor-protocol.ts';
import { hairHooks } from './coif-hooks.ts';

const $ = (id: string) => document.getElementById(id)!;
const viewport = new Viewport($('viewport'));
const view = createViewActions(viewport);
const setHairVisible = view.setHairVisible;

// ---- state
const params: ModelParams = { ...DEFAULT_PARAMS };
const colour: HairColour = { base: [...INTERACTIVE.hairBase], tip: [...INTERACTIVE.hairTip] };
const tools: EditorTools = {
  tool: 'comb',
  params: Object.fromEntries(TOOL_NAMES.map((t) => [t, defaultToolParams(t)])) as EditorTools['params'],
  symmetry: false, regions: [], spots: [], invert: false, selectRadius: 2, isolate: null,
  braidParts: [['back left', 'top left'], ['nape', 'crown'], ['back right', 'top right']],
  scalp: { mode: 'add', region: 'auto', radius: 1.5 },
};
let headName = 'mannequin';
let hair: HairMessage | null = null;
let history: HistoryState = { done: [], undone: [], fixed: 0 };
let lastOp = '';
let lastError = '';
let sent = 0, done = 0;
/** The style document as last saved to (or opened from) a file, or as grown fresh: replacing it loses nothing. */
let cleanDocument = '';
let hairBeforeScalp = true;
let scalp: ScalpMessage | null = null;

// ---- the worker
const worker = new Worker(new URL('./editor-worker.ts', import.meta.url), { type: 'module' });
function post(msg: ToWorker, transfer: Transferable[] = []): void {
  sent++;
  worker.postMessage(msg, transfer);
  showStatus();
}
const busy = () => sent !== done;

worker.onmessage = (e: MessageEvent<FromWorker>) => {
  const msg = e.data;
  switch (msg.type) {
    case 'head':
      viewport.setHead(msg);
      headName = msg.name;
      files.headArrived();
      break;
    case 'hair':
      files.hairArrived(msg.cause, msg.imported);
      hair = msg;
      viewport.setHair(msg);
      history = msg.history;
      historyPanel.show(history);
      paramPanel.show(msg.params);
      Object.assign(params, msg.params);
      if (msg.cause !== 'stroke sample') {
        const label = ['grow', 'new', 'restore', 'open', 'params', 'scalp', 'undo', 'redo', 'history', 'cancel'].includes(msg.cause) ? msg.cause : msg.history.done.at(-1) ?? msg.cause;
        lastOp = `${label} ${msg.ms.toFixed(0)} ms${msg.cause === 'stroke' ? '/sample' : ''}`;
        lastError = '';
        $('message').textContent = '';
      }
      if (msg.document && ['grow', 'new', 'open', 'import'].includes(msg.cause)) cleanDocument = msg.document;
      if (msg.cause === 'restore') {
        cleanDocument = keeper.restoredSavedToFile ? msg.document ?? '' : '';
        keeper.restored(msg.history.done.length);
      }
      if (msg.document) keeper.saveStyle(msg.document, msg.history.done.length, files.head?.name, files.hair?.name, msg.document === cleanDocument);
      break;
    case 'hairPatch':
      if (hair) viewport.patchHair(hair, msg);
      break;
    case 'flags':
      viewport.setFlags(msg.flags);
      break;
    case 'scalp':
      scalp = msg;
      viewport.setScalp(msg.triangles, msg.regions);
      break;
    case 'exported':
      exportDialog.done(msg.files, msg.ms);
      break;
    case 'error':
      if (msg.during === 'export') { exportDialog.failed(msg.message); break; }
      failed(msg.during, msg.message);
      break;
    case 'done':
      done++;
      break;
  }
  showStatus();
};
worker.onerror = (e) => failed('init', `the editor worker failed: ${e.message}`);

function failed(during: ToWorker['type'], message: string): void {
  lastError = message;
  $('message').textContent = message;
  if (during === 'init' || during === 'loadHead' || during === 'importHair') files.failed();
  // The saved work cannot be replayed (made by another version, a file gone, the worker crashed): it is kept aside.
  if ((during === 'init' || during === 'loadHead') && keeper.restoreFailed(message)) return;
  // The panel goes back to the parameters the hair was grown with.
  if (during === 'params' && hair) { paramPanel.show(hair.params); Object.assign(params, hair.params); }
  const what: Partial<Record<ToWorker['type'], string>> = {
    open: 'The style could not be opened', loadHead: 'The head could not be loaded', importHair: 'The hair could not be imported', strokeSample: 'The stroke was undone',
    apply: 'The operation failed', applyToSelection: 'The operation failed', params: 'The hair could not be regrown',
  };
  notify('danger', what[during] ?? 'Something went wrong', `${message}. Your work is unchanged.`);
}

// ---- autosave and restore
const keeper = createWorkKeeper({
  notify,
  startFresh() {
    files.fresh();
    post({ type: 'init', params: { ...params } });
  },
  restore(saved, stored) {
    const style = { name: 'autosave', text: saved.style };
    const hairText = saved.hair ? { hair: copyHairFile(saved.hair) } : {};
    files.restoring(saved.head, saved.hair, stored);
    if (saved.head) post({ type: 'loadHead', name: saved.head.name, bytes: saved.head.bytes.slice(0), params: { ...params }, style, ...hairText });
    else post({ type: 'init', params: { ...params }, style, ...hairText });
  },
  current: () => ({ style: hair?.document, operations: history.done.length, head: files.head, hair: files.hair, savedToFile: !!hair?.document && hair.document === cleanDocument }),
  mayReplace: (what) => mayReplace(what),
});
const files = new LoadedFiles({ head: (h) => keeper.saveHead(h), hair: (h) => keeper.saveHair(h) });
const isUnsaved = () => keeper.restoring || (!!hair?.document && hair.document !== cleanDocument);
const askUnsaved = createUnsavedGuard(isUnsaved, saveStyle);
/** Whether the user lets `what` replace the current work; nothing replaces it before the saved work is claimed. */
async function mayReplace(what: string): Promise<boolean> {
  await started;
  return askUnsaved(what);
}

// ---- status bar
function showStatus(): void {
  const text = $('status-text');
  if (!hair) { text.textContent = `${headName} · growing hair…`; return; }
  const strands = hair.offsets.length - 1, nodes = hair.points.length / 3, keys = hair.keyOffsets.length - 1;
  text.textContent = `${headName} · ${strands.toLocaleString('en')} strands · ${keys.toLocaleString('en')} key hairs · ${nodes.toLocaleString('en')} nodes · frame ${viewport.frameMs.toFixed(0)} ms${lastOp ? ` · ${lastOp}` : ''}${busy() ? ' · working…' : ''}${keeper.status() ? ` · ${keeper.status()}` : ''}`;
}
setInterval(showStatus, 500);

// ---- toolbar and panels
const toolbar = $('toolbar');
for (const t of TOOLBAR) {
  const button = el('sl-icon-button', { id: `tool-${t.id}-button`, name: t.icon, label: t.label, 'data-tool': t.id });
  button.addEventListener('click', () => setTool(t.id));
  toolbar.append(el('sl-tooltip', { content: `${t.label} (${t.key}): ${t.help}`, placement: 'right' }, button));
}
function setTool(t: AppTool): void {
  tools.tool = t;
  for (const b of toolbar.querySelectorAll('sl-icon-button')) b.classList.toggle('active', b.getAttribute('data-tool') === t);
  // The camera tool orbits with the left button (one finger) and pans with the right; with the others those
  // belong to the stroke, and the right or middle button orbits (Shift: pans).
  const camera = t === 'camera';
  Object.assign(viewport.controls.mouseButtons, { LEFT: camera ? MOUSE.ROTATE : null, MIDDLE: camera ? MOUSE.DOLLY : MOUSE.ROTATE, RIGHT: camera ? MOUSE.PAN : MOUSE.ROTATE });
  viewport.controls.touches.ONE = camera ? TOUCH.ROTATE : null;
  // The scalp is edited on the bare head; leaving it shows the hair as the user had it.
  if ((t === 'scalp') !== viewport.scalpVisible) {
    viewport.setScalpVisible(t === 'scalp');
    if (t === 'scalp') { hairBeforeScalp = viewport.hairVisible; setHairVisible(false); } else setHairVisible(hairBeforeScalp);
  }
  toolPanel.refresh();
  viewport.showCursor(null, 0);
}

const sendSelection = () => post({ type: 'select', selection: selectionOf(tools, false), isolate: tools.isolate });
const toolPanel = createToolPanel($('tool-panel'), tools, {
  onSelection: sendSelection,
  lock: (locked) => apply({ tool: 'lock', selection: selectionOf(tools), locked, symmetry: tools.symmetry }),
  braid: () => apply({
    tool: 'braid', params: { ...tools.params.braid } as never, symmetry: tools.symmetry,
    clusters: tools.braidParts.map((p) => (p.length ? { regions: [...p] } : {})) as never,
  }),
  resetScalp: () => post({ type: 'scalpReset' }),
  applyToSelection: () => {
    const tool = tools.tool as 'curler' | 'fluff';
    post({ type: 'applyToSelection', settings: strokeSettings(tool) as StrokeSettings & { tool: 'curler' | 'fluff' } });
  },
});
const paramPanel = createParamPanel($('params'), params, (p) => post({ type: 'params', params: p }), colour, (c) => {
  viewport.setHairColour(c.base, c.tip);
});
const historyPanel = createHistoryPanel($('history-panel'), (n) => post({ type: 'goto', done: n }));
setTool('comb');

function strokeSettings(tool: StrokeTool): StrokeSettings {
  return { tool, params: { ...tools.params[tool] }, selection: selectionOf(tools), symmetry: tools.symmetry } as StrokeSettings;
}
function apply(operation: Operation): void {
  post({ type: 'apply', operation });
}

// ---- gestures
const targets = createToolTargets({
  tools, viewport, post, strokeSettings, scalp: () => scalp,
  selectionPainted: () => { $('select-spots').textContent = `${tools.spots.length} painted spots`; sendSelection(); },
});
const reach = targets.reach;
const input = createInputDevices(viewport, $('devices-panel'), { apply: targets.apply, select: targets.select, reach, notify });

// ---- files
function openStyle(name: string, text: string): void {
  post({ type: 'open', style: { name, text } });
}
function loadHead(name: string, bytes: ArrayBuffer): void {
  files.headSent({ name, bytes: bytes.slice(0) });
  post({ type: 'loadHead', name, bytes, params: { ...params } }, [bytes]);
}
function saveStyle(): void {
  if (!hair?.document) { notify('warning', 'Nothing to save yet', 'The hair is still growing.'); return; }
  const a = el('a', { href: URL.createObjectURL(new Blob([hair.document], { type: 'application/json' })), download: 'style.coif.json' }) as HTMLAnchorElement;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
  cleanDocument = hair.document;
  keeper.saveStyle(hair.document, history.done.length, files.head?.name, files.hair?.name, true);
}
async function openFile(file: File, asHair: boolean): Promise<void> {
  const bytes = await file.arrayBuffer();
  await started;
  // The import dialog is the question itself: it says when the current style is not saved.
  if (asHair || isHairFile(file.name, bytes)) { importDialog.open(file.name, bytes, isUnsaved()); return; }
  if (!(await mayReplace(`Opening ${file.name}`))) return;
  if (/\.(glb|gltf|obj|ply)$/i.test(file.name)) loadHead(file.name, bytes);
  else openStyle(file.name, new TextDecoder().decode(bytes));
}
const importDialog = createImportDialog((h, wispSize) => {
  files.hairSent(copyHairFile(h));
  post({ type: 'importHair', hair: h, params: { ...params, wispSize } }, [h.bytes]);
});
const pickers = attachFileInputs(openFile);

// ---- render
const renderDialog = createRenderDialog(async (choice, progress) => {
  if (!hair) throw new Error('the hair is still growing');
  const settings = resolveRenderSettings({
    width: choice.size, height: choice.size, filter: choice.filter,
    hairBase: colour.base, hairTip: colour.tip, camera: viewport.cameraSettings(), lights: viewport.lightsInHead(LIGHT_PRESETS[choice.lights]),
  }, FINAL);
  // The view draws quick lines meanwhile: its rendered shading shares the renderer's light maps.
  viewport.finalRendering = true;
  try {
    return await viewport.syncHairRenderer().renderAsync(settings, (pass, n) => progress(pass, n));
  } finally {
    viewport.finalRendering = false;
    viewport.invalidate();
  }
});

// ---- export
const exportDialog = createExportDialog((options) => post({ type: 'export', base: headName === 'mannequin' ? 'coif-groom' : `${headName.replace(/\.[^.]+$/, '')}-groom`, options }));

// ---- menus and shortcuts
const actions = {
  new: async () => {
    if (!(await mayReplace('A new style'))) return;
    files.freshOnThisHead();
    post({ type: 'new', params: { ...params } });
  },
  open: pickers.open,
  save: saveStyle,
  'load-head': pickers.head,
  'import-hair': pickers.hair,
  mannequin: async () => {
    if (!(await mayReplace('The mannequin'))) return;
    files.fresh();
    post({ type: 'init', params: { ...params } });
  },
  render: () => renderDialog.open(),
  export: () => exportDialog.open(),
  undo: () => post({ type: 'undo' }),
  redo: () => post({ type: 'redo' }),
  ...view.menu,
};
for (const id of ['file-menu', 'edit-menu', 'view-menu']) {
  $(id).addEventListener('sl-select', (e) => {
    const item = (e as CustomEvent<{ item: SlMenuItem }>).detail.item;
    (actions as Record<string, () => void>)[item.value]?.();
  });
}
$('undo').addEventListener('click', actions.undo);
$('redo').addEventListener('click', actions.redo);
$('render-open').addEventListener('click', actions.render);

attachShortcuts({
  ...actions,
  escape: () => input.cancel(),
  tool: (key) => { const t = TOOLBAR.find((i) => i.key === key); if (t) setTool(t.id); },
  radius: (factor) => {
    if (tools.tool === 'select') tools.selectRadius = Math.min(10, Math.max(0.5, tools.selectRadius * factor));
    else if (tools.tool === 'scalp') tools.scalp.radius = Math.min(8, Math.max(0.3, tools.scalp.radius * factor));
    else if (isHairTool(tools.tool) && 'radius' in TOOL_PARAMS[tools.tool]) {
      const p = tools.params[tools.tool], spec = (TOOL_PARAMS[tools.tool] as Record<string, ParamSpec>).radius as ParamSpec & { kind: 'number' };
      p.radius = Math.min(spec.max, Math.max(spec.min, Number(p.radius) * factor));
    } else return;
    toolPanel.refresh();
  },
  symmetry: () => { tools.symmetry = !tools.symmetry; toolPanel.refresh(); sendSelection(); },
  orbit: view.orbit,
});

const started = keeper.start();

window.coif = {
  state: () => ({
    frames: viewport.frames, hairFrames: viewport.hairFrames, busy: busy() || !hair, strands: hair ? hair.offsets.length - 1 : 0,
    nodes: hair ? hair.points.length / 3 : 0, head: headName, error: lastError, params: { ...params }, history, tool: tools.tool,
    symmetry: tools.symmetry, shading: viewport.shading, radius: reach(), fullFrameMs: viewport.fullMs,
    unsaved: isUnsaved(), autosave: keeper.state(),
  }),
  ...hairHooks(() => hair, viewport),
  setHairVisible,
  loadHead,
  loadStyle: openStyle,
  setCamera(x, y, z) { viewport.camera.position.set(x, y, z); viewport.controls.update(); viewport.invalidate(); },
  setParams(p) { Object.assign(params, p); post({ type: 'params', params: { ...params } }); },
  document: () => hair?.document ?? null,
  ...input.hooks,
};
