/**
 * The styling app: menus, toolbar, viewport, tool and hair panels, history and
 * status bar around the editor worker, which holds the hair. The work autosaves
 * after every operation and comes back after a reload or a crash.
 */
import './ui-kit.ts';
import type { SlMenuItem } from '@shoelace-style/shoelace';
import { MOUSE, TOUCH, Vector3 } from 'three';
import { DEFAULT_PARAMS, type ModelParams } from '../core/params.ts';
import { defaultToolParams, TOOL_NAMES, TOOL_PARAMS, type ParamSpec } from '../tools/tool-params.ts';
import type { StrokeSettings, StrokeTool } from '../tools/stroke.ts';
import type { ToolSample } from '../tools/tool-sample.ts';
import type { Operation } from '../style/operation.ts';
import { FINAL, INTERACTIVE, LIGHT_PRESETS, resolveRenderSettings } from '../render/render-settings.ts';
import { Viewport } from './viewport.ts';
import { createInputDevices } from './input-devices.ts';
import type { HeadPoint, ToolMode, ToolTarget } from '../input/tool-driver.ts';
import { createToolPanel, selectionOf, type EditorTools } from './tool-panel.ts';
import { createParamPanel, type HairColour } from './param-panel.ts';
import { createHistoryPanel } from './history-panel.ts';
import { createRenderDialog } from './render-dialog.ts';
import { createExportDialog } from './export-dialog.ts';
import { isHairTool, TOOLBAR, type AppTool } from './toolbar-tools.ts';
import type { HeadFile } from './autosave.ts';
import { createWorkKeeper } from './work-keeper.ts';
import { createUnsavedGuard } from './unsaved-guard.ts';
import { notify } from './notice.ts';
import { createImportDialog } from './import-dialog.ts';
import { attachShortcuts } from './shortcuts.ts';
import { el } from './ui-kit.ts';
import type { FromWorker, HairFileText, HairMessage, HistoryState, ScalpMessage, ToWorker } from './editor-protocol.ts';
import { REGION_NAMES } from '../core/hair-area.ts';
import { hairHooks } from './coif-hooks.ts';

const $ = (id: string) => document.getElementById(id)!;
const viewport = new Viewport($('viewport'));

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
/** The loaded head file (kept for autosave); undefined for the mannequin. */
let headFile: HeadFile | undefined;
let pendingHead: HeadFile | undefined;
/** The strand file the style starts from (kept for autosave), and one on its way to the worker. */
let hairFile: HairFileText | undefined;
let pendingHair: HairFileText | undefined;
let hair: HairMessage | null = null;
let history: HistoryState = { done: [], undone: [], fixed: 0 };
let lastOp = '';
let lastError = '';
let sent = 0, done = 0;
/** The style document as last saved to (or opened from) a file, or as grown fresh: replacing it loses nothing. */
let cleanDocument = '';
let hairBeforeScalp = true;
let scalp: ScalpMessage | null = null;

/** The region of a head triangle, or -1 where no hair grows. */
function regionAt(face: number | undefined): number {
  if (!scalp || face === undefined) return -1;
  const t = scalp.triangles;
  let lo = 0, hi = t.length - 1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    if (t[mid] === face) return scalp.regions[mid];
    if (t[mid] < face) lo = mid + 1; else hi = mid - 1;
  }
  return -1;
}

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
      if (headFile !== pendingHead) {
        headFile = pendingHead;
        keeper.saveHead(headFile);
      }
      break;
    case 'hair':
      // An import keeps its strand file (saved once); hair that is not imported (fresh, a head, a grown style opened) lets it go.
      if ((msg.cause === 'import' || msg.cause === 'restore') && hairFile !== pendingHair) {
        hairFile = pendingHair;
        keeper.saveHair(hairFile);
      } else if (!msg.imported && hairFile) {
        hairFile = undefined;
        keeper.saveHair(undefined);
      }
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
      if (msg.document) keeper.saveStyle(msg.document, msg.history.done.length, headFile?.name, hairFile?.name, msg.document === cleanDocument);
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
  if (during === 'init' || during === 'loadHead') {
    // The worker kept the hair it had: so do the files kept with it.
    pendingHead = headFile;
    pendingHair = hairFile;
    // The saved work cannot be replayed (made by another version, a file gone, the worker crashed): it is kept aside.
    if (keeper.restoreFailed(message)) return;
  }
  if (during === 'importHair') pendingHair = hairFile;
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
    pendingHead = pendingHair = undefined;
    post({ type: 'init', params: { ...params } });
  },
  restore(saved, stored) {
    const style = { name: 'autosave', text: saved.style };
    const hairText = saved.hair ? { hair: { ...saved.hair, bytes: saved.hair.bytes.slice(0), ...(saved.hair.madeOn ? { madeOn: { ...saved.hair.madeOn, bytes: saved.hair.madeOn.bytes.slice(0) } } : {}) } } : {};
    pendingHair = saved.hair;
    pendingHead = saved.head;
    // Already stored: the head and hair messages must not write them again.
    if (stored) { hairFile = saved.hair; headFile = saved.head; }
    if (saved.head) post({ type: 'loadHead', name: saved.head.name, bytes: saved.head.bytes.slice(0), params: { ...params }, style, ...hairText });
    else post({ type: 'init', params: { ...params }, style, ...hairText });
  },
  current: () => ({ style: hair?.document, operations: history.done.length, head: headFile, hair: hairFile, savedToFile: !!hair?.document && hair.document === cleanDocument }),
  mayReplace: (what) => mayReplace(what),
});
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
/** The active tool's reach, cm: the brush cursor's radius. */
function reach(): number {
  if (tools.tool === 'select') return tools.selectRadius;
  if (tools.tool === 'scalp') return tools.scalp.radius;
  if (tools.tool === 'braid') return tools.params.braid.width as number;
  return isHairTool(tools.tool) ? Number(tools.params[tools.tool].radius) : 0;
}
/** What the apply button does with the tool chosen now. */
function toolMode(): ToolMode {
  const t = tools.tool;
  if (t === 'select') return { kind: 'paint' };
  if (t === 'scalp') return tools.scalp.mode === 'growth' ? { kind: 'growth' } : { kind: 'paint' };
  if (isHairTool(t) && t !== 'braid') return { kind: 'stroke', tool: t };
  return { kind: 'none' };
}
function paintSelection(c: Vector3): void {
  const last = tools.spots.at(-1);
  if (last && c.distanceTo(new Vector3(...last.centre)) < tools.selectRadius / 2) return;
  tools.spots.push({ centre: [c.x, c.y, c.z], radius: tools.selectRadius });
  $('select-spots').textContent = `${tools.spots.length} painted spots`;
  sendSelection();
}
/** Every device's tool comes down to these (see src/input/tool-driver.ts). */
const toolTarget: ToolTarget = {
  mode: toolMode,
  beginStroke: (tool) => post({ type: 'strokeBegin', settings: strokeSettings(tool) }),
  sample: (s: ToolSample) => post({ type: 'strokeSample', sample: s }),
  endStroke: (commit) => post({ type: 'strokeEnd', commit }),
  growthDrag: (from: HeadPoint, to, finished) => {
    if (!finished) { viewport.showArrow(from.point, to); return; }
    const region = regionAt(from.face);
    const dir = to.clone().sub(from.point);
    if (region < 0 || dir.length() < 0.3) return;
    post({ type: 'scalpGrowth', region, dir: [dir.x, dir.y, dir.z] });
  },
  paint: (at) => {
    if (tools.tool !== 'scalp') { paintSelection(at.point); return; }
    const { mode, region, radius } = tools.scalp;
    if (mode === 'growth') return;
    post({ type: 'scalpPaint', mode, centre: [at.point.x, at.point.y, at.point.z], radius, ...(region === 'auto' ? {} : { region: REGION_NAMES.indexOf(region) }) });
  },
  idle: () => viewport.showArrow(null),
};
/** A tracked tool's select button paints the selection, whichever tool is chosen. */
const selectTarget: ToolTarget = { ...toolTarget, mode: () => ({ kind: 'paint' }), paint: (at) => paintSelection(at.point) };
const input = createInputDevices(viewport, $('devices-panel'), { apply: toolTarget, select: selectTarget, reach, notify });

// ---- files
function openStyle(name: string, text: string): void {
  post({ type: 'open', style: { name, text } });
}
function loadHead(name: string, bytes: ArrayBuffer): void {
  pendingHead = { name, bytes: bytes.slice(0) };
  pendingHair = undefined;
  post({ type: 'loadHead', name, bytes, params: { ...params } }, [bytes]);
}
function saveStyle(): void {
  if (!hair?.document) { notify('warning', 'Nothing to save yet', 'The hair is still growing.'); return; }
  const a = el('a', { href: URL.createObjectURL(new Blob([hair.document], { type: 'application/json' })), download: 'style.coif.json' }) as HTMLAnchorElement;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
  cleanDocument = hair.document;
  keeper.saveStyle(hair.document, history.done.length, headFile?.name, hairFile?.name, true);
}
/** A strand file rather than a head: by its extension, and for PLY and OBJ (both can be either) by what it holds. */
function isHairFile(name: string, bytes: ArrayBuffer): boolean {
  if (/\.(hair|data|abc|usda)$/i.test(name)) return true;
  const head = new TextDecoder('latin1').decode(bytes.slice(0, 4096));
  if (/\.ply$/i.test(name)) return /element strand/.test(head);
  if (/\.obj$/i.test(name)) return !/^f /m.test(new TextDecoder('latin1').decode(bytes)) && /^l /m.test(new TextDecoder('latin1').decode(bytes));
  return false;
}
async function openFile(file: File, asHair = false): Promise<void> {
  const bytes = await file.arrayBuffer();
  await started;
  // The import dialog is the question itself: it says when the current style is not saved.
  if (asHair || isHairFile(file.name, bytes)) { importDialog.open(file.name, bytes, isUnsaved()); return; }
  if (!(await mayReplace(`Opening ${file.name}`))) return;
  if (/\.(glb|gltf|obj|ply)$/i.test(file.name)) loadHead(file.name, bytes);
  else openStyle(file.name, new TextDecoder().decode(bytes));
}
const importDialog = createImportDialog((h, wispSize) => {
  pendingHair = { ...h, bytes: h.bytes.slice(0), ...(h.madeOn ? { madeOn: { ...h.madeOn, bytes: h.madeOn.bytes.slice(0) } } : {}) };
  post({ type: 'importHair', hair: h, params: { ...params, wispSize } }, [h.bytes]);
});
const hairInput = $('hair-file') as HTMLInputElement;
hairInput.addEventListener('change', async () => {
  const file = hairInput.files?.[0];
  hairInput.value = '';
  if (file) await openFile(file, true);
});
const openInput = $('open-file') as HTMLInputElement, headInput = $('head-file') as HTMLInputElement;
for (const input of [openInput, headInput]) {
  input.addEventListener('change', async () => {
    const file = input.files?.[0];
    input.value = '';
    if (file) await openFile(file);
  });
}
const dropHint = $('drop-hint');
window.addEventListener('dragover', (e) => { e.preventDefault(); dropHint.hidden = false; });
window.addEventListener('dragleave', (e) => { if (!e.relatedTarget) dropHint.hidden = true; });
window.addEventListener('drop', async (e) => {
  e.preventDefault();
  dropHint.hidden = true;
  const file = e.dataTransfer?.files[0];
  if (file) await openFile(file);
});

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
    pendingHair = undefined;
    post({ type: 'new', params: { ...params } });
  },
  open: () => openInput.click(),
  save: saveStyle,
  'load-head': () => headInput.click(),
  'import-hair': () => hairInput.click(),
  mannequin: async () => {
    if (!(await mayReplace('The mannequin'))) return;
    pendingHead = pendingHair = undefined;
    post({ type: 'init', params: { ...params } });
  },
  render: () => renderDialog.open(),
  export: () => exportDialog.open(),
  undo: () => post({ type: 'undo' }),
  redo: () => post({ type: 'redo' }),
  rendered: () => setShading(viewport.shading === 'quick'),
  keys: () => setKeyHairs(!viewport.keyHairsVisible),
  hair: () => setHairVisible(!viewport.hairVisible),
  wisps: () => { viewport.setWispColours(!viewport.wispColours); menuItem('wisps').checked = viewport.wispColours; },
  front: () => viewFrom(0, 0, 1), back: () => viewFrom(0, 0, -1), side: () => viewFrom(1, 0, 0), top: () => viewFrom(0, 1, 0.001),
  home: () => { viewport.camera.position.set(42, 10, 78); viewport.controls.target.set(0, -3, 0); viewport.controls.update(); },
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

function menuItem(value: string): SlMenuItem { return document.querySelector(`#view-menu sl-menu-item[value="${value}"]`) as SlMenuItem; }
viewport.onShading = (s) => { menuItem('rendered').checked = s === 'rendered'; };
function setShading(rendered: boolean): void { viewport.setShading(rendered ? 'rendered' : 'quick'); menuItem('rendered').checked = rendered; }
function setKeyHairs(v: boolean): void { viewport.setKeyHairsVisible(v); menuItem('keys').checked = v; }
function setHairVisible(v: boolean): void { viewport.setHairVisible(v); menuItem('hair').checked = v; }
function viewFrom(x: number, y: number, z: number): void {
  const c = viewport.controls, d = viewport.camera.position.distanceTo(c.target);
  viewport.camera.position.copy(c.target).addScaledVector(new Vector3(x, y, z).normalize(), d);
  c.update();
}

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
  orbit: (dx, dy) => {
    const c = viewport.controls, offset = viewport.camera.position.clone().sub(c.target);
    offset.applyAxisAngle(new Vector3(0, 1, 0), dx);
    const right = new Vector3().crossVectors(new Vector3(0, 1, 0), offset).normalize();
    offset.applyAxisAngle(right, dy);
    viewport.camera.position.copy(c.target).add(offset);
    c.update();
  },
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
