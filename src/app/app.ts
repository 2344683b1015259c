/**
 * The styling app: menus, toolbar, viewport, tool and hair panels, history and
 * status bar around the editor worker, which holds the hair. The work autosaves
 * after every operation and comes back after a reload or a crash.
 */
import './ui-kit.ts';
import type { SlMenuItem } from '@shoelace-style/shoelace';
import { MOUSE, TOUCH } from 'three';
import type { StrokeSettings, StrokeTool } from '../tools/stroke.ts';
import type { Operation } from '../style/operation.ts';
import { FINAL, LIGHT_PRESETS, resolveRenderSettings } from '../render/render-settings.ts';
import { Viewport } from './viewport.ts';
import { createInputDevices } from './input-devices.ts';
import { createToolPanel, selectionOf } from './tool-panel.ts';
import { createParamPanel } from './param-panel.ts';
import { createColourPanel } from './colour-panel.ts';
import { colourRenderSettings } from '../render/colour-settings.ts';
import type { HairColour } from '../core/hair-colour.ts';
import { createHistoryPanel } from './history-panel.ts';
import { createRenderDialog } from './render-dialog.ts';
import { createExportDialog } from './export-dialog.ts';
import { TOOLBAR, type AppTool } from './toolbar-tools.ts';
import { createToolTargets, scaleReach } from './tool-targets.ts';
import { createViewActions } from './view-actions.ts';
import { createWorkKeeper } from './work-keeper.ts';
import { createUnsavedGuard } from './unsaved-guard.ts';
import { notify } from './notice.ts';
import { paramsFromAddress } from './address-params.ts';
import { copyHairFile, LoadedFiles } from './loaded-files.ts';
import { attachFileInputs, isHairFile } from './file-inputs.ts';
import { createImportDialog } from './import-dialog.ts';
import { attachShortcuts } from './shortcuts.ts';
import { downloadFile, el } from './ui-kit.ts';
import type { FromWorker, HairMessage, ToWorker } from '../editor/editor-protocol.ts';
import { hairHooks } from './coif-hooks.ts';
import { createAppState, hasUnsavedStyle, isBusy, statusLine } from './app-state.ts';
import { createPhysicsView } from './physics-view.ts';
import { createPhysicsPanel } from './physics-panel.ts';
import { MotionRecorder } from './motion-recorder.ts';
import { sampleAt } from '../input/tool-driver.ts';
import { createReferencePanel, referencesIn } from './reference-panel.ts';
import { REFERENCE_VIEWS, withReferences, type ReferenceImage } from '../style/style-document.ts';
import { loadReferences } from './autosave.ts';
import { createModifierPanel } from './modifier-panel.ts';

/** Causes of a hair message that name themselves in the status bar; others show the operation they did. */
const NAMED_CAUSES = ['grow', 'new', 'restore', 'open', 'params', 'scalp', 'undo', 'redo', 'history', 'cancel'];
/** Causes after which the document is as a file has it (nothing to lose by replacing it). */
const CLEAN_CAUSES = ['grow', 'new', 'open', 'import'];
const FAILURES: Partial<Record<ToWorker['type'], string>> = {
  open: 'The style could not be opened', loadHead: 'The head could not be loaded', importHair: 'The hair could not be imported', strokeSample: 'The stroke was undone',
  apply: 'The operation failed', applyToSelection: 'The operation failed', params: 'The hair could not be regrown', physics: 'Physics stopped',
};

/** Builds the app into the page's elements (index.html) and starts the editor: restores the saved work or grows fresh hair. */
export function startApp(doc: Document): void {
  const $ = (id: string) => doc.getElementById(id)!;
  const state = createAppState();
  const { params, colour, tools } = state;
  const address = paramsFromAddress(location.search, params);
  Object.assign(params, address.params);
  if (address.error) notify('warning', 'A parameter in the address was left out', `${address.error}; the hair grows with the defaults.`);
  const viewport = new Viewport($('viewport'));
  const view = createViewActions(viewport);
  const setHairVisible = view.setHairVisible;

  // ---- the worker
  const worker = new Worker(new URL('./editor-worker.ts', import.meta.url), { type: 'module' });
  function post(msg: ToWorker, transfer: Transferable[] = []): void {
    state.sent++;
    worker.postMessage(msg, transfer);
    showStatus();
  }
  worker.onmessage = (e: MessageEvent<FromWorker>) => {
    const msg = e.data;
    switch (msg.type) {
      case 'head':
        viewport.setHead(msg);
        state.headName = msg.name;
        files.headArrived();
        break;
      case 'hair':
        hairArrived(msg);
        break;
      case 'hairPatch':
        if (state.hair) viewport.patchHair(state.hair, msg);
        break;
      case 'hairMotion':
        physics.arrived(msg);
        if (msg.points && physics.on) state.physics = `physics ${(msg.ms.stepMs / Math.max(1, msg.ms.steps)).toFixed(1)} ms/step, follow ${msg.ms.followMs.toFixed(1)} ms`;
        // A frame's answer: the status bar shows it at its next refresh.
        return;
      case 'flags':
        viewport.setFlags(msg.flags);
        break;
      case 'scalp':
        state.scalp = msg;
        viewport.setScalp(msg.triangles, msg.regions);
        break;
      case 'exported':
        exportDialog.done(msg.files, msg.ms);
        break;
      case 'bakeProgress':
        exportDialog.progress(msg.frame, msg.frames);
        break;
      case 'error':
        if (msg.during === 'export' || msg.during === 'bake') exportDialog.failed(msg.message);
        else failed(msg.during, msg.message);
        break;
      case 'done':
        state.done++;
        break;
    }
    showStatus();
  };
  worker.onerror = (e) => failed('init', `the editor worker failed: ${e.message}`);

  function hairArrived(msg: HairMessage): void {
    files.hairArrived(msg.cause, msg.imported);
    // The reference images are the app's: a style opened or restored brings its own, and the editor's document takes them.
    if (msg.cause === 'open' || msg.cause === 'restore') void references.adopt(opening);
    if (msg.document) { editorDocument = msg.document; msg.document = withReferences(msg.document, references.list()); }
    state.hair = msg;
    state.history = msg.history;
    viewport.setHair(msg);
    colourPanel.show(msg.colour);
    showRenderedColour(msg.colour);
    historyPanel.show(msg.history);
    paramPanel.show(msg.params);
    modifierPanel.show(msg.modifiers);
    Object.assign(params, msg.params);
    if (msg.cause !== 'stroke sample') {
      const label = NAMED_CAUSES.includes(msg.cause) ? msg.cause : msg.history.done.at(-1) ?? msg.cause;
      state.lastOp = `${label} ${msg.ms.toFixed(0)} ms${msg.cause === 'stroke' ? '/sample' : ''}`;
      state.lastError = '';
      $('message').textContent = '';
    }
    if (msg.document && CLEAN_CAUSES.includes(msg.cause)) state.cleanDocument = msg.document;
    if (msg.cause === 'restore') {
      state.cleanDocument = keeper.restoredSavedToFile ? msg.document ?? '' : '';
      keeper.restored(msg.history.done.length);
    }
    if (msg.document) keeper.saveStyle(msg.document, msg.history.done.length, files.head?.name, files.hair?.name, msg.document === state.cleanDocument);
  }

  /** The style's references changed: the document as the editor last wrote it takes them, and is autosaved. */
  function referencesChanged(): void {
    if (!state.hair?.document || editorDocument === undefined) return;
    state.hair.document = withReferences(editorDocument, references.list());
    keeper.saveStyle(state.hair.document, state.history.done.length, files.head?.name, files.hair?.name, state.hair.document === state.cleanDocument);
  }
  /** The document as the editor wrote it (without references), and the references of the style being opened or restored. */
  let editorDocument: string | undefined;
  let opening: ReferenceImage[] = [];

  function failed(during: ToWorker['type'], message: string): void {
    state.lastError = message;
    $('message').textContent = message;
    if (during === 'init' || during === 'loadHead' || during === 'importHair') files.failed();
    // The saved work cannot be replayed (made by another version, a file gone, the worker crashed): it is kept aside.
    if ((during === 'init' || during === 'loadHead') && keeper.restoreFailed(message)) return;
    if (during === 'physics') physics.set(false);
    // The panel goes back to the parameters the hair was grown with.
    if (during === 'params' && state.hair) { paramPanel.show(state.hair.params); Object.assign(params, state.hair.params); }
    notify('danger', FAILURES[during] ?? 'Something went wrong', `${message}. Your work is unchanged.`);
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
      opening = referencesIn(saved.style);
      const hairText = saved.hair ? { hair: copyHairFile(saved.hair) } : {};
      files.restoring(saved.head, saved.hair, stored);
      if (saved.head) post({ type: 'loadHead', name: saved.head.name, bytes: saved.head.bytes.slice(0), params: { ...params }, style, ...hairText });
      else post({ type: 'init', params: { ...params }, style, ...hairText });
    },
    current: () => ({ style: state.hair?.document, operations: state.history.done.length, head: files.head, hair: files.hair, savedToFile: !!state.hair?.document && !hasUnsavedStyle(state), references: references.files() }),
    mayReplace: (what) => mayReplace(what),
  });
  const files = new LoadedFiles({ head: (h) => keeper.saveHead(h), hair: (h) => keeper.saveHair(h) });
  const isUnsaved = () => keeper.restoring || hasUnsavedStyle(state);
  const askUnsaved = createUnsavedGuard(isUnsaved, saveStyle);
  /** Whether the user lets `what` replace the current work; nothing replaces it before the saved work is claimed. */
  async function mayReplace(what: string): Promise<boolean> {
    await started;
    return askUnsaved(what);
  }

  // ---- status bar
  function showStatus(): void { $('status-text').textContent = statusLine(state, viewport.frameMs, keeper.status()); }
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
      if (t === 'scalp') { state.hairBeforeScalp = viewport.hairVisible; setHairVisible(false); } else setHairVisible(state.hairBeforeScalp);
    }
    toolPanel.refresh();
    viewport.showCursor(null, 0);
  }

  const sendSelection = () => post({ type: 'select', selection: selectionOf(tools, false), isolate: tools.isolate });
  const apply = (operation: Operation) => post({ type: 'apply', operation });
  const strokeSettings = (tool: StrokeTool): StrokeSettings =>
    ({ tool, params: { ...tools.params[tool] }, selection: selectionOf(tools), symmetry: tools.symmetry }) as StrokeSettings;
  const toolPanel = createToolPanel($('tool-panel'), tools, {
    onSelection: sendSelection,
    lock: (locked) => apply({ tool: 'lock', selection: selectionOf(tools), locked, symmetry: tools.symmetry }),
    braid: () => apply({
      tool: 'braid', params: { ...tools.params.braid } as never, symmetry: tools.symmetry,
      clusters: tools.braidParts.map((p) => (p.length ? { regions: [...p] } : {})) as never,
    }),
    resetScalp: () => post({ type: 'scalpReset' }),
    clearParts: () => post({ type: 'scalpPartsClear' }),
    applyToSelection: () => {
      const tool = tools.tool as 'curler' | 'fluff';
      post({ type: 'applyToSelection', settings: strokeSettings(tool) as StrokeSettings & { tool: 'curler' | 'fluff' } });
    },
  });
  const paramPanel = createParamPanel($('params'), params, (p) => post({ type: 'params', params: p }), colour, (c) => {
    viewport.setHairColour(c.base, c.tip);
  });
  const referenceRoot = el('section', { id: 'reference-panel', 'aria-label': 'Reference images' });
  doc.querySelector('.sidebar-scroll')!.append(referenceRoot);
  const references = createReferencePanel(referenceRoot, {
    show: (v, layer) => viewport.setReference(v, layer), saveFile: (v, f) => keeper.saveReference(v, f), changed: referencesChanged, notify,
  }, loadReferences(REFERENCE_VIEWS));
  // The style's colour: its panel after the hair's; the view and the rendered shading draw each strand in it (the settings keep its root and tip).
  const colourRoot = el('section', { id: 'colour-panel', 'aria-label': 'Colour' });
  $('params').closest('section')!.after(colourRoot);
  const showRenderedColour = (c: HairColour | null | undefined) => {
    const s = c ? colourRenderSettings(c) : { hairBase: colour.base, hairTip: colour.tip };
    viewport.setHairColour(s.hairBase, s.hairTip);
  };
  const colourPanel = createColourPanel(colourRoot, {
    preview: (c) => { if (state.hair) viewport.setStyleColour(c ?? undefined, state.hair); showRenderedColour(c); },
    commit: (c) => post({ type: 'colour', colour: c }),
  });
  const historyPanel = createHistoryPanel($('history-panel'), (n) => post({ type: 'goto', done: n }));
  const modifierRoot = el('section', { id: 'modifier-panel', 'aria-label': 'Modifiers' });
  doc.querySelector('.sidebar-scroll')!.append(modifierRoot);
  const modifierPanel = createModifierPanel(modifierRoot, { change: (modifiers, merge) => post({ type: 'modifiers', modifiers, merge }), selection: () => selectionOf(tools, false) });
  setTool('comb');

  // ---- gestures
  const targets = createToolTargets({
    tools, viewport, post, strokeSettings, scalp: () => state.scalp,
    colour: colourPanel,
    selectionPainted: () => { $('select-spots').textContent = `${tools.spots.length} painted spots`; sendSelection(); },
  });
  const input = createInputDevices(viewport, $('devices-panel'), { apply: targets.apply, select: targets.select, reach: targets.reach, notify });

  // ---- live physics: a view of the groom in motion, driven once a frame after the devices have set the head's pose
  const physics = createPhysicsView({
    viewport, post, postPose: (msg) => worker.postMessage(msg), hasHair: () => !!state.hair,
    wind: () => {
      const pose = tools.tool === 'dryer' ? input.heldTool() : null;
      return pose ? { sample: sampleAt('dryer', pose), params: { ...tools.params.dryer } as never } : undefined;
    },
    changed: (on) => { physicsPanel.showPhysics(on); state.physics = on ? 'physics on' : ''; },
  });
  const deviceFrame = viewport.onFrame;
  viewport.onFrame = (time, frame) => {
    deviceFrame?.(time, frame);
    physics.frame();
    if (recorder.recording) recorder.frame(performance.now(), viewport.headOrientation().toArray());
  };
  const physicsPanel = createPhysicsPanel($('devices-panel'), tools.params.settle, {
    physics: (on) => physics.set(on),
    settle: () => apply({ tool: 'settle', params: { ...tools.params.settle } as never, selection: selectionOf(tools), symmetry: tools.symmetry }),
    record: () => { if (recorder.recording) stopRecording(); else { recorder.begin(); physicsPanel.showRecording(true, 'Recording the head’s motion: turn it with any device, then Stop.'); } },
  });

  // ---- recording the head's motion, for an animated export (and as a file)
  const recorder = new MotionRecorder();
  recorder.onFull = () => { stopRecording(); notify('warning', 'The recording is full', 'It stopped at the most samples a head motion holds, and was saved.'); };
  function stopRecording(): void {
    const m = recorder.end();
    if (!m) { physicsPanel.showRecording(false, 'Nothing was recorded: no frame was drawn.'); return; }
    downloadFile(m.name, m.text, 'application/json');
    physicsPanel.showRecording(false, `Recorded ${m.seconds.toFixed(1)} s (${m.samples} poses) as ${m.name}; File → Export can bake the hair moving through it.`);
  }

  // ---- files
  const openStyle = (name: string, text: string) => { opening = referencesIn(text); post({ type: 'open', style: { name, text } }); };
  function loadHead(name: string, bytes: ArrayBuffer): void {
    files.headSent({ name, bytes: bytes.slice(0) });
    post({ type: 'loadHead', name, bytes, params: { ...params } }, [bytes]);
  }
  function saveStyle(): void {
    const text = state.hair?.document;
    if (!text) { notify('warning', 'Nothing to save yet', 'The hair is still growing.'); return; }
    const a = el('a', { href: URL.createObjectURL(new Blob([text], { type: 'application/json' })), download: 'style.coif.json' }) as HTMLAnchorElement;
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
    state.cleanDocument = text;
    keeper.saveStyle(text, state.history.done.length, files.head?.name, files.hair?.name, true);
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

  // ---- render and export
  const renderDialog = createRenderDialog(async (choice, progress) => {
    if (!state.hair) throw new Error('the hair is still growing');
    const settings = resolveRenderSettings({
      width: choice.size, height: choice.size, filter: choice.filter,
      ...(state.hair.colour ? colourRenderSettings(state.hair.colour) : { hairBase: colour.base, hairTip: colour.tip }), camera: viewport.cameraSettings(), lights: viewport.lightsInHead(LIGHT_PRESETS[choice.lights]),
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
  let bakes = 0;
  const exportBase = () => state.headName === 'mannequin' ? 'coif-groom' : `${state.headName.replace(/\.[^.]+$/, '')}-groom`;
  const exportDialog = createExportDialog({
    exportGroom: (options) => post({ type: 'export', base: exportBase(), options }),
    bake: (options) => post({ type: 'bake', id: ++bakes, base: exportBase(), options }),
    cancelBake: () => worker.postMessage({ type: 'cancelBake', id: bakes }),
    recorded: () => recorder.last,
  });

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
    radius: (factor) => { if (scaleReach(tools, factor)) toolPanel.refresh(); },
    symmetry: () => { tools.symmetry = !tools.symmetry; toolPanel.refresh(); sendSelection(); },
    physics: () => physics.set(!physics.on),
    orbit: view.orbit,
  });

  const started = keeper.start();

  window.coif = {
    state: () => {
      const hair = state.hair;
      return {
        frames: viewport.frames, hairFrames: viewport.hairFrames, busy: isBusy(state) || !hair, strands: hair ? hair.offsets.length - 1 : 0,
        nodes: hair ? hair.points.length / 3 : 0, head: state.headName, error: state.lastError, params: { ...params }, history: state.history, tool: tools.tool,
        symmetry: tools.symmetry, shading: viewport.shading, radius: targets.reach(), fullFrameMs: viewport.fullMs,
        unsaved: isUnsaved(), autosave: keeper.state(),
      };
    },
    ...hairHooks(() => state.hair, viewport),
    setHairVisible,
    loadHead,
    loadStyle: openStyle,
    setCamera(x, y, z) { viewport.camera.position.set(x, y, z); viewport.controls.update(); viewport.invalidate(); },
    setParams(p) { Object.assign(params, p); post({ type: 'params', params: { ...params } }); },
    document: () => state.hair?.document ?? null,
    physics: () => ({ on: physics.on, moving: viewport.moving, ...physics.last }),
    ...input.hooks,
  };
}
