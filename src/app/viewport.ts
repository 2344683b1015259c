/**
 * The 3D view: head, hair, key hairs and the brush cursor, an orbit camera, and
 * two shadings. 'quick' draws shaded lines; 'rendered' draws the renderer's
 * interactive preset (shadows, density maps, back-light). Where the GPU is too
 * slow to draw every strand at pointer speed (a software GPU), the view draws a
 * share of the strands while it moves or the hair is being styled, and all of
 * them, in the chosen shading, once it rests (see viewport/frame-scheduler.ts).
 */
import {
  AmbientLight, Color, DirectionalLight, HemisphereLight, type LineSegments, PerspectiveCamera, Scene, Vector2, Vector3, WebGLRenderer, Group,
  type Matrix4, type Quaternion,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { HairRenderer } from '../render/hair-renderer.ts';
import { INTERACTIVE, resolveRenderSettings, type RenderSettings } from '../render/render-settings.ts';
import type { HairMessage, HairPatchMessage, HeadMessage } from '../editor/editor-protocol.ts';
import type { HairColour } from '../core/hair-colour.ts';
import type { Pick, PointerView } from '../input/mouse-tool.ts';
import type { HeadSurface } from '../input/six-dof-tool.ts';
import type { HeadPoint } from '../input/tool-driver.ts';
import { toQuaternion, type Pose } from '../input/pose.ts';
import type { XrPlacement } from '../input/webxr-styling.ts';
import { HairDrawables } from './viewport/hair-drawables.ts';
import { pickAt } from './viewport/picker.ts';
import { FrameScheduler } from './viewport/frame-scheduler.ts';
import { RenderedShading } from './viewport/rendered-shading.ts';
import { XrPlacer } from './viewport/xr-placement.ts';
import { createArrow, createCursor, createToolGlyph, setArrow } from './viewport/overlays.ts';
import { HeadDrawable } from './viewport/head-drawable.ts';
import { ReferenceBackdrop, type BackdropLayer } from './viewport/reference-backdrop.ts';
import type { ReferenceView } from '../style/style-document.ts';

export { REGION_COLOURS } from './viewport/overlays.ts';

export type Shading = 'quick' | 'rendered';

/** A full quick frame this fast means a real GPU: the view then shows the rendered shading by default. */
const AUTO_RENDERED_MS = 12;
/** Turns and moves smaller than these (a tracker at rest streaming its noise) do not count as the view moving. */
const STILL_RADIANS = 0.05 * Math.PI / 180;
const STILL_CM = 0.01;

/**
 * Spaces: the head, its hair and everything drawn on them live in `model`, in
 * the head frame (cm); the model turns in the world with the head's pose (the
 * rotor), and the camera orbits in the world. Picks come back in the head frame.
 */
export class Viewport implements PointerView, HeadSurface, XrPlacement {
  readonly renderer = new WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  readonly camera = new PerspectiveCamera(35, 1, 1, 1000);
  readonly controls: OrbitControls;
  private readonly scene = new Scene();
  /** The head and all that sits on it, turned by the head's pose. */
  private readonly model = new Group();
  private readonly hair = new HairDrawables(this.model);
  private readonly scheduler = new FrameScheduler();
  private readonly rendered: RenderedShading;
  private readonly xr: XrPlacer;
  private readonly tool: Group;
  private readonly toolRing: Group;
  private toolReach = 1;
  private readonly cursor: Group;
  private readonly arrow: LineSegments;
  private readonly head = new HeadDrawable(this.model);
  private readonly backdrop = new ReferenceBackdrop(this.model);
  /** A final render is in progress on the same renderer: the view keeps to quick lines. */
  finalRendering = false;
  shading: Shading = 'quick';
  /** Until the user picks a shading, 'rendered' is chosen where the GPU draws every strand fast (see AUTO_RENDERED_MS). */
  autoShading = true;
  /** Told when the view picks its shading by itself. */
  onShading: ((s: Shading) => void) | null = null;
  hairVisible = true;
  settings: RenderSettings = INTERACTIVE;
  /** Called at the start of every animation frame (with the XR frame in a session), before the view draws. */
  onFrame: ((time: number, xrFrame?: XRFrame) => void) | null = null;

  constructor(private readonly host: HTMLElement) {
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    host.appendChild(this.renderer.domElement);
    this.scene.background = new Color(0x2a2d33);
    this.camera.position.set(42, 10, 78);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(0, -3, 0);
    this.controls.enableDamping = true;
    this.controls.update();
    this.scene.add(new HemisphereLight(0xf2f0ff, 0x302820, 1.1), new AmbientLight(0xffffff, 0.15));
    const key = new DirectionalLight(0xffffff, 2.2);
    key.position.set(-30, 50, 40);
    const rim = new DirectionalLight(0xffe8d0, 0.8);
    rim.position.set(30, 20, -40);
    this.scene.add(key, rim);
    this.scene.add(this.model);
    this.cursor = createCursor();
    this.toolRing = createCursor();
    this.toolRing.visible = true;
    this.tool = createToolGlyph(this.toolRing);
    this.arrow = createArrow();
    this.model.add(this.cursor, this.tool, this.arrow);
    this.rendered = new RenderedShading(this.renderer);
    this.xr = new XrPlacer(this.camera, this.controls, this.model);
    this.controls.addEventListener('change', () => this.invalidate());
    new ResizeObserver(() => this.resize()).observe(host);
    this.resize();
    this.renderer.setAnimationLoop((time, xrFrame) => { this.onFrame?.(time, xrFrame); this.frame(); });
  }

  /** GPU time of the last full frame, ms. */
  get fullMs(): number { return this.scheduler.fullMs; }
  /** Frames drawn, frames drawn with every strand, time of the last frame (ms). */
  get frames(): number { return this.scheduler.frames; }
  get hairFrames(): number { return this.scheduler.hairFrames; }
  get frameMs(): number { return this.scheduler.frameMs; }
  /** A stroke or a brush is being dragged: the view is not at rest, however long the pointer pauses. */
  get interacting(): boolean { return this.scheduler.interacting; }
  set interacting(v: boolean) { this.scheduler.interacting = v; }
  /** The strand flags shown (src/core/strand-flags.ts). */
  get strandFlags(): Uint8Array | null { return this.hair.flags; }
  get keyHairsVisible(): boolean { return this.hair.keyHairsVisible; }
  get wispColours(): boolean { return this.hair.wispColours; }
  get element(): HTMLElement { return this.renderer.domElement; }
  get scalpVisible(): boolean { return this.head.scalpVisible; }

  invalidate(): void { this.scheduler.invalidate(); }

  setHead(msg: HeadMessage): void {
    const head = { name: msg.name, positions: msg.positions, normals: msg.normals, indices: msg.indices };
    this.head.set(head);
    this.rendered.setHead(head);
    this.invalidate();
  }

  setHair(msg: HairMessage): void {
    this.hair.set(msg);
    this.rendered.setHair(msg.points, msg.offsets, msg.colour);
    this.scheduler.hairFrames = 0;
    this.invalidate();
  }

  /** Some strands moved during a stroke (see patchHairGeometry); `hair` is the message they are patched into too. */
  patchHair(hair: HairMessage, msg: HairPatchMessage): void {
    if (!this.hair.loaded) return;
    this.hair.patch(hair, msg);
    this.rendered.patch(hair, msg);
    this.invalidate();
  }

  /** Live physics: the hair in motion (see HairDrawables.setMotion), or the style's strands again (null). */
  setMotion(points: Float32Array | null, stride: number): void {
    if (!points && !this.hair.moving) return;
    this.hair.setMotion(points, stride);
    this.invalidate();
  }

  /** Strand i's points in motion (a copy), or null where it is not moving or not drawn. */
  motionStrand(i: number): Float32Array | null { return this.hair.motionStrand(i); }
  /** The hair in motion is shown (live physics). */
  get moving(): boolean { return this.hair.moving; }
  /** Every how many strands the view draws while it moves: the share live physics moves. */
  get movingStride(): number { return this.scheduler.movingStride; }

  setFlags(flags: Uint8Array): void {
    this.hair.setFlags(flags);
    this.invalidate();
  }

  /** The hair area as an overlay on the head, each triangle in its region's colour. */
  setScalp(triangles: Uint32Array, regions: Uint8Array): void {
    this.head.setScalp(triangles, regions);
    this.invalidate();
  }

  setScalpVisible(v: boolean): void {
    this.head.setScalpVisible(v);
    this.invalidate();
  }

  setHairVisible(v: boolean): void {
    this.hairVisible = v;
    this.scheduler.hairFrames = 0;
    this.invalidate();
  }

  setKeyHairsVisible(v: boolean): void {
    this.hair.setKeyHairsVisible(v);
    this.invalidate();
  }

  /** The style's colour on `hair`, each strand its own in the quick lines and the rendered shading (a preview while it is edited); undefined: the one colour of setHairColour. */
  setStyleColour(colour: HairColour | undefined, hair: HairMessage): void {
    this.hair.setStyleColour(colour, hair.points, hair.offsets);
    this.rendered.setColour(colour, hair);
    this.invalidate();
  }

  /** Root and tip colours (linear light) of hair with no style colour: the rendered shading uses them as they are, the quick lines their display average. */
  setHairColour(base: RenderSettings['hairBase'], tip: RenderSettings['hairTip']): void {
    this.settings = { ...this.settings, hairBase: base, hairTip: tip };
    this.hair.setColour(base, tip);
    this.invalidate();
  }

  /** The reference photo behind the head in `view`, or none (null). */
  setReference(view: ReferenceView, layer: BackdropLayer | null): void {
    this.backdrop.set(view, layer);
    this.invalidate();
  }

  /** Each wisp in its own colour (quick shading). */
  setWispColours(v: boolean): void {
    this.hair.wispColours = v;
    this.invalidate();
  }

  /** The user's choice: no longer picked by the GPU's speed. */
  setShading(s: Shading): void {
    this.autoShading = false;
    this.shading = s;
    this.invalidate();
  }

  /** The final renderer on this view's canvas (a Render dialog), given the hair as it is now. */
  syncHairRenderer(): HairRenderer { return this.rendered.sync(); }

  /** The brush cursor: a ring of `radius` at the pick, facing the view, or hidden. */
  showCursor(pick: Pick | null, radius: number): void {
    this.cursor.visible = !!pick && pick.on !== 'air';
    if (pick) {
      this.cursor.position.copy(pick.point);
      this.cursor.scale.setScalar(radius);
      this.cursor.lookAt(this.camera.position);
    }
    // The cursor moving is the view moving: a slow GPU draws fewer strands meanwhile.
    this.invalidate();
  }

  /** The growth drag's arrow from where it was pressed to the pointer, or hidden. */
  showArrow(from: Vector3 | null, to?: Vector3): void {
    const view = this.camera.getWorldDirection(new Vector3()).applyQuaternion(this.model.quaternion.clone().invert());
    setArrow(this.arrow, from, to, view);
    this.invalidate();
  }

  /** The hair (a key hair near the ray) or head under the pointer, nearest first; else the point at `fallbackDepth` along the ray. */
  pick(clientX: number, clientY: number, fallbackDepth?: number, headOnly = false): Pick {
    // The camera as it is now, not as the last frame drew it (a view key or setCamera moves it between frames).
    this.camera.updateMatrixWorld();
    const rect = this.renderer.domElement.getBoundingClientRect();
    const x = ((clientX - rect.left) / rect.width) * 2 - 1, y = -(((clientY - rect.top) / rect.height) * 2 - 1);
    return pickAt(x, y, {
      camera: this.camera, head: this.head.mesh, hair: this.hairVisible && !headOnly ? this.hair : null, worldToHead: this.worldToHead(),
      fallbackDepth: fallbackDepth ?? this.camera.position.distanceTo(this.controls.target),
    });
  }

  /** The head's orientation in the world (the rotor's). */
  setHeadOrientation(q: Quaternion): void {
    // A sensor at rest still streams: a turn too small to see leaves the view at rest.
    if (this.model.quaternion.angleTo(q) < STILL_RADIANS) return;
    this.model.quaternion.copy(q);
    this.model.updateMatrixWorld();
    this.invalidate();
  }

  placeForXr(on: boolean): void {
    this.shading = this.xr.place(on, this.shading);
    if (!on) this.resize();
    this.invalidate();
  }

  headOrientation(): Quaternion { return this.model.quaternion.clone(); }

  /** The top of the head (head frame), where a tracked tool touches when calibrating; null before a head is shown. */
  crown(): Vector3 | null { return this.head.crown(); }

  worldToHead(): Matrix4 {
    this.model.updateMatrixWorld();
    return this.model.matrixWorld.clone().invert();
  }

  /** A head-frame point in the world. */
  headToWorld(p: Vector3): Vector3 {
    this.model.updateMatrixWorld();
    return p.clone().applyMatrix4(this.model.matrixWorld);
  }

  cameraInHead(): { position: Vector3; up: Vector3 } {
    const inv = this.model.quaternion.clone().invert();
    return {
      position: this.camera.position.clone().applyMatrix4(this.worldToHead()),
      up: new Vector3(0, 1, 0).applyQuaternion(this.camera.quaternion).applyQuaternion(inv),
    };
  }

  nearestHeadPoint(p: Vector3, within: number): HeadPoint | null { return this.head.nearestPoint(p, within); }

  /** The tracked tool, drawn at a head-frame pose with a ring of `reach`, or hidden. */
  showTool(pose: Pose | null, reach = this.toolReach): void {
    const t = this.tool;
    if (!pose && !t.visible) return;
    if (pose && t.visible && reach === this.toolReach && t.position.distanceTo(new Vector3(...pose.position)) < STILL_CM
      && t.quaternion.angleTo(toQuaternion(pose.orientation)) < STILL_RADIANS) return;
    t.visible = !!pose;
    this.toolReach = reach;
    if (pose) {
      t.position.set(...pose.position);
      toQuaternion(pose.orientation, t.quaternion);
      this.toolRing.scale.setScalar(Math.max(0.2, reach));
    }
    this.invalidate();
  }

  /**
   * The view's camera as the renderer's settings name it, and the world's
   * lights, in the head frame: the renderer draws the head unturned, so the
   * view and the lights turn the other way.
   */
  cameraSettings(): RenderSettings['camera'] {
    const m = this.worldToHead(), inv = this.model.quaternion.clone().invert();
    return {
      position: this.camera.position.clone().applyMatrix4(m).toArray(), target: this.controls.target.clone().applyMatrix4(m).toArray(),
      up: this.camera.up.clone().applyQuaternion(inv).toArray(), fov: this.camera.fov,
    };
  }

  /** Lights fixed in the world, in the head frame (see cameraSettings). */
  lightsInHead(lights: RenderSettings['lights']): RenderSettings['lights'] {
    const inv = this.model.quaternion.clone().invert();
    return lights.map((l) => ({ ...l, direction: new Vector3(...l.direction).applyQuaternion(inv).toArray() }));
  }

  private resize(): void {
    const w = Math.max(1, this.host.clientWidth), h = Math.max(1, this.host.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.invalidate();
  }

  private frame(): void {
    this.controls.update();
    const xr = this.renderer.xr.isPresenting;
    const hairShown = this.hair.loaded && this.hairVisible;
    const planned = this.scheduler.plan(performance.now(), xr, hairShown);
    if (!planned) return;
    // The hair in motion is its own share of the strands, in quick lines: not a full frame, nor one to time.
    const plan = this.hair.moving ? { ...planned, all: false, timed: false } : planned;
    const t = performance.now();
    this.hair.show(hairShown, plan.stride);
    // The renderer's image has no backdrop: while a reference photo shows, the view draws quick lines.
    const backdrop = this.backdrop.aim(xr ? null : this.camera.getWorldDirection(new Vector3()).applyQuaternion(this.model.quaternion.clone().invert()));
    // A headset draws each eye itself: the rendered shading (one image) and a GPU wait per frame have no place there.
    if (this.shading === 'rendered' && plan.timed && !this.hair.flagged && !this.finalRendering && !backdrop) this.drawRendered();
    else this.renderer.render(this.scene, this.camera);
    if (plan.timed) this.timeFullFrame(t);
    this.scheduler.finish(plan, performance.now() - t);
  }

  private drawRendered(): void {
    try {
      const size = this.renderer.getDrawingBufferSize(new Vector2());
      const settings = resolveRenderSettings({ ...this.settings, width: size.x, height: size.y, camera: this.cameraSettings(), lights: this.lightsInHead(this.settings.lights) }, INTERACTIVE);
      this.rendered.present(settings, this.scene, this.model, this.camera, [this.cursor, this.arrow, this.head.scalp, this.tool, ...this.hair.overlays]);
    } catch (e) {
      // A view the renderer refuses (too large a canvas for this GPU): quick lines from now on.
      console.warn('rendered shading failed; back to quick shading:', (e as Error).message);
      this.shading = 'quick';
      this.onShading?.('quick');
      this.renderer.render(this.scene, this.camera);
    }
  }

  /** A full frame at rest: wait for the GPU (one pixel read back) to learn what it costs; a fast GPU earns the rendered shading. */
  private timeFullFrame(start: number): void {
    const gl = this.renderer.getContext();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
    this.scheduler.timeFull(performance.now() - start);
    if (this.autoShading && this.shading === 'quick' && this.scheduler.fullMs < AUTO_RENDERED_MS) {
      this.shading = 'rendered';
      this.onShading?.('rendered');
      this.invalidate();
    }
  }
}
