/**
 * The viewer: the mannequin (or a loaded head) with its hair in an orbit view,
 * a panel that regrows the hair when a parameter changes, and a status line.
 */
import { AmbientLight, Color, DirectionalLight, HemisphereLight, type LineSegments, type Mesh, PerspectiveCamera, Scene, WebGLRenderer } from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { DEFAULT_PARAMS, type ModelParams } from '../core/params.ts';
import { createHairLines, createHairMaterial } from '../render/hair-lines.ts';
import { createHeadObject } from '../render/head-view.ts';
import { createParamPanel } from './param-panel.ts';
import { createRenderPanel } from './render-panel.ts';
import { HairRenderer } from '../render/hair-renderer.ts';
import { FINAL, LIGHT_PRESETS, resolveRenderSettings } from '../render/render-settings.ts';
import type { FromWorker, ToWorker } from './worker-protocol.ts';

const viewport = document.getElementById('viewport')!;
const status = document.getElementById('status')!;
const message = document.getElementById('message')!;

const renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
viewport.appendChild(renderer.domElement);
const scene = new Scene();
scene.background = new Color(0x2a2d33);
const camera = new PerspectiveCamera(35, 1, 1, 1000);
camera.position.set(42, 10, 78);
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.set(0, -3, 0);
controls.enableDamping = true;
controls.update();
scene.add(new HemisphereLight(0xf2f0ff, 0x302820, 1.1));
scene.add(new AmbientLight(0xffffff, 0.15));
const key = new DirectionalLight(0xffffff, 2.2);
key.position.set(-30, 50, 40);
scene.add(key);
const rim = new DirectionalLight(0xffe8d0, 0.8);
rim.position.set(30, 20, -40);
scene.add(rim);

const hairMaterial = createHairMaterial();
let headObject: Mesh | null = null;
let hairObject: LineSegments | null = null;
let headName = 'mannequin';
let strandCount = 0, nodeCount = 0, keyHairs = 0, modelMs = 0;
let frames = 0, hairFrames = 0, busy = true, lastError = '';
let hairOffsets: Uint32Array = new Uint32Array(1);

function resize(): void {
  const w = viewport.clientWidth, h = viewport.clientHeight;
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  // Centre the head in the part of the view the panel leaves free.
  const panel = document.getElementById('panel')!;
  const shift = w > 2 * panel.offsetWidth ? (panel.offsetWidth + 12) / 2 : 0;
  camera.setViewOffset(w, h, shift, 0, w, h);
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);
resize();

function showStatus(): void {
  status.textContent = busy
    ? `${headName} · growing hair…`
    : `${headName} · ${strandCount.toLocaleString('en')} strands · ${keyHairs.toLocaleString('en')} key hairs · ${nodeCount.toLocaleString('en')} nodes · model ${modelMs.toFixed(0)} ms`;
}

// One growth at a time; while one runs, only the newest request waits.
const worker = new Worker(new URL('./model-worker.ts', import.meta.url), { type: 'module' });
const params: ModelParams = { ...DEFAULT_PARAMS };
let running = 0, queued: ModelParams | null = null, nextId = 1;
function post(msg: ToWorker, transfer: Transferable[] = []): void { worker.postMessage(msg, transfer); }
function requestGrowth(p: ModelParams): void {
  if (running) { queued = p; return; }
  running = nextId++;
  busy = true;
  showStatus();
  post({ type: 'grow', id: running, params: p });
}
function settle(): void {
  running = 0;
  if (queued) { const p = queued; queued = null; requestGrowth(p); }
}

worker.onmessage = (e: MessageEvent<FromWorker>) => {
  const msg = e.data;
  switch (msg.type) {
    case 'head': {
      if (headObject) { scene.remove(headObject); headObject.geometry.dispose(); }
      headObject = createHeadObject({ name: msg.name, positions: msg.positions, normals: msg.normals, indices: msg.indices });
      finalRenderer?.setHead({ name: msg.name, positions: msg.positions, normals: msg.normals, indices: msg.indices });
      scene.add(headObject);
      invalidate();
      headName = msg.name;
      message.textContent = '';
      break;
    }
    case 'hair': {
      if (hairObject) { scene.remove(hairObject); hairObject.geometry.dispose(); }
      hairObject = createHairLines(msg.points, msg.offsets, hairMaterial);
      finalRenderer?.setHair(msg.points, msg.offsets);
      hairObject.visible = hairVisible;
      scene.add(hairObject);
      invalidate();
      strandCount = msg.offsets.length - 1;
      hairOffsets = msg.offsets;
      nodeCount = msg.points.length / 3;
      keyHairs = msg.keyHairs;
      modelMs = msg.ms;
      busy = false;
      hairFrames = 0;
      showStatus();
      settle();
      break;
    }
    case 'error':
      lastError = msg.message;
      message.textContent = msg.message;
      busy = false;
      showStatus();
      settle();
      break;
  }
};
worker.onerror = (e) => { message.textContent = `modeling worker failed: ${e.message}`; };
running = -1;
post({ type: 'init', params: { ...params } });

createParamPanel(document.getElementById('params')!, params, (p) => requestGrowth(p));

// Final images of what the view shows, with the renderer `coif render` uses.
let finalRenderer: HairRenderer | null = null;
createRenderPanel(document.getElementById('render-settings')!, async (choice, progress) => {
  if (!headObject || !hairObject) throw new Error('the hair is still growing');
  if (!finalRenderer) {
    finalRenderer = new HairRenderer(renderer);
    const g = headObject.geometry;
    finalRenderer.setHead({ name: headName, positions: g.getAttribute('position').array as Float32Array, normals: g.getAttribute('normal').array as Float32Array, indices: g.getIndex()!.array as Uint32Array });
    const h = hairObject.geometry;
    finalRenderer.setHair(h.getAttribute('position').array as Float32Array, hairOffsets);
  }
  const settings = resolveRenderSettings({
    width: choice.size, height: choice.size, filter: choice.filter, lights: LIGHT_PRESETS[choice.lights],
    camera: { position: camera.position.toArray(), target: controls.target.toArray(), fov: camera.fov },
  }, FINAL);
  try {
    return await finalRenderer.renderAsync(settings, (pass, done) => progress(pass, done));
  } finally {
    invalidate();
  }
});

const fileInput = document.getElementById('head-file') as HTMLInputElement;
fileInput.addEventListener('change', async () => {
  const file = fileInput.files?.[0];
  fileInput.value = '';
  if (!file) return;
  await loadHead(file.name, await file.arrayBuffer());
});
document.getElementById('mannequin')!.addEventListener('click', () => {
  running = -1;
  busy = true;
  showStatus();
  post({ type: 'init', params: { ...params } });
});

async function loadHead(name: string, bytes: ArrayBuffer): Promise<void> {
  running = -1;
  busy = true;
  lastError = '';
  showStatus();
  post({ type: 'loadHead', name, bytes, params: { ...params } }, [bytes]);
}

let hairVisible = true;
// Draw only when something changed: a frame of 80,000 strands is costly on a laptop or a software GPU.
let dirty = true;
const invalidate = () => { dirty = true; };
controls.addEventListener('change', invalidate);
window.addEventListener('resize', invalidate);
renderer.setAnimationLoop(() => {
  controls.update();
  if (!dirty) return;
  dirty = false;
  renderer.render(scene, camera);
  frames++;
  if (hairObject && !busy) hairFrames++;
});

/** Hooks for tests and scripting: the same engine the panel drives. */
(window as unknown as { coif: unknown }).coif = {
  state: () => ({ frames, hairFrames, busy, strands: strandCount, nodes: nodeCount, head: headName, error: lastError, params: { ...params } }),
  setHairVisible(v: boolean) { hairVisible = v; if (hairObject) hairObject.visible = v; hairFrames = 0; invalidate(); },
  loadHead,
  setCamera(x: number, y: number, z: number) { camera.position.set(x, y, z); controls.update(); invalidate(); },
  setParams(p: Partial<ModelParams>) { Object.assign(params, p); requestGrowth({ ...params }); },
  /** Shows the hair of a style document (`*.coif.json` text) on the current head. */
  loadStyle(name: string, text: string) {
    running = nextId++;
    busy = true;
    lastError = '';
    showStatus();
    post({ type: 'style', id: running, name, text });
  },
};
