/**
 * The 3D view: head, hair, key hairs and the brush cursor, an orbit camera, and
 * two shadings. 'quick' draws shaded lines; 'rendered' draws the renderer's
 * interactive preset (shadows, density maps, back-light). Where the GPU is too
 * slow to draw every strand at pointer speed (a software GPU), the view draws a
 * share of the strands while it moves or the hair is being styled, and all of
 * them, in the chosen shading, once it rests.
 */
import {
  AmbientLight, BufferGeometry, Color, DirectionalLight, Float32BufferAttribute, HemisphereLight, Line, LineBasicMaterial, LineSegments,
  type Material, Mesh, MeshBasicMaterial, PerspectiveCamera, Raycaster, Scene, Vector2, Vector3, WebGLRenderer, BufferAttribute, Group,
  Matrix4, Quaternion,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { acceleratedRaycast, computeBoundsTree, type MeshBVH } from 'three-mesh-bvh';
import { createHairLines, createHairMaterial, LOD_STRIDES, moveHairGeometry, patchHairGeometry, setStrandFlags, setWispTints } from '../render/hair-lines.ts';
import { createHeadObject } from '../render/head-view.ts';
import { HairRenderer } from '../render/hair-renderer.ts';
import { INTERACTIVE, resolveRenderSettings, type RenderSettings } from '../render/render-settings.ts';
import type { HairMessage, HairPatchMessage, HeadMessage } from './editor-protocol.ts';
import type { Pick, PointerView } from '../input/mouse-tool.ts';
import type { HeadSurface } from '../input/six-dof-tool.ts';
import type { HeadPoint } from '../input/tool-driver.ts';
import { toQuaternion, type Pose } from '../input/pose.ts';
import type { XrPlacement } from '../input/webxr-styling.ts';
import { STRAND_HIDDEN, STRAND_SELECTED } from '../core/strand-flags.ts';

export type Shading = 'quick' | 'rendered';

/** One colour per region (REGION_NAMES order), for the scalp overlay and its legend. */
export const REGION_COLOURS = [0xe6194b, 0xf58231, 0xffe119, 0xbfef45, 0x3cb44b, 0x42d4f4, 0x4363d8, 0x911eb4, 0xf032e6, 0xa9a9a9];

/** A full frame slower than this is replaced by fewer strands while the view moves. */
const FLUID_MS = 50;
/** A full quick frame this fast means a real GPU: the view then shows the rendered shading by default. */
const AUTO_RENDERED_MS = 12;
/** The view rests this long after the last change before a full frame is drawn. */
const REST_MS = 300;
/** Turns and moves smaller than these (a tracker at rest streaming its noise) do not count as the view moving. */
const STILL_RADIANS = 0.05 * Math.PI / 180;
const STILL_CM = 0.01;
/** How close to the view ray a key-hair node must pass to be picked, cm. */
const PICK_WIDTH = 0.8;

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
  private readonly tool: Group;
  private readonly toolRing: Group;
  private readonly hairMaterial = createHairMaterial();
  private head: Mesh | null = null;
  private hair: LineSegments | null = null;
  /** While the view moves, every lodStride-th strand is drawn (see LOD_STRIDES). */
  private lodStride = 1;
  /** GPU time of the last full frame, ms. */
  fullMs = 0;
  /** A reduced frame is showing: a full one is due once the view rests. */
  private reduced = false;
  private keys: LineSegments | null = null;
  private keyPoints: Float32Array = new Float32Array(0);
  private keyOffsets: Uint32Array = new Uint32Array(1);
  private offsets: Uint32Array = new Uint32Array(1);
  private readonly cursor: Group;
  private readonly arrow: LineSegments;
  private scalp: Mesh | null = null;
  private headPositions: Float32Array = new Float32Array(0);
  private headIndices: Uint32Array = new Uint32Array(0);
  scalpVisible = false;
  private readonly finalRenderer: HairRenderer;
  /** The hair the final renderer has not been given yet (it copies and rebuilds, so only when it draws). */
  private rendererHair: HairMessage | null = null;
  private readonly keyMaterial = new LineBasicMaterial({ color: 0x7fd4ff, depthTest: false, transparent: true, opacity: 0.85 });
  private readonly scalpMaterial = new MeshBasicMaterial({ vertexColors: true, transparent: true, opacity: 0.55, polygonOffset: true, polygonOffsetFactor: -2, polygonOffsetUnits: -2, depthWrite: false });
  /** Per wisp: 1 where its strands are hidden (another region isolated), so its key hair is not picked. */
  private hiddenWisps: Uint8Array = new Uint8Array(0);
  private wispOffsets: Uint32Array = new Uint32Array(1);
  /** Some strands are selected or hidden: shown in quick shading, which draws the flags. */
  private flagged = false;
  /** A final render is in progress on the same renderer: the view keeps to quick lines. */
  finalRendering = false;
  /** A stroke or a brush is being dragged: the view is not at rest, however long the pointer pauses. */
  interacting = false;
  private dirty = true;
  private lastChange = 0;
  /** Frames drawn, frames drawn with hair, time of the last frame (ms). */
  frames = 0;
  hairFrames = 0;
  frameMs = 0;
  shading: Shading = 'quick';
  /** Until the user picks a shading, 'rendered' is chosen where the GPU draws every strand fast (see AUTO_RENDERED_MS). */
  autoShading = true;
  /** Told when the view picks its shading by itself. */
  onShading: ((s: Shading) => void) | null = null;
  hairVisible = true;
  keyHairsVisible = false;
  settings: RenderSettings = INTERACTIVE;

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
    this.model.add(this.cursor);
    this.toolRing = createCursor();
    this.toolRing.visible = true;
    this.tool = createToolGlyph(this.toolRing);
    this.model.add(this.tool);
    const arrow = new BufferGeometry();
    arrow.setAttribute('position', new BufferAttribute(new Float32Array(18), 3));
    this.arrow = new LineSegments(arrow, new LineBasicMaterial({ color: 0xffe08a, depthTest: false, transparent: true }));
    this.arrow.renderOrder = 3;
    this.arrow.frustumCulled = false;
    this.arrow.visible = false;
    this.model.add(this.arrow);
    this.finalRenderer = new HairRenderer(this.renderer);
    this.controls.addEventListener('change', () => this.invalidate());
    new ResizeObserver(() => this.resize()).observe(host);
    this.resize();
    this.renderer.setAnimationLoop((time, xrFrame) => { this.onFrame?.(time, xrFrame); this.frame(); });
  }

  invalidate(): void {
    this.dirty = true;
    this.lastChange = performance.now();
  }

  setHead(msg: HeadMessage): void {
    if (this.head) { this.model.remove(this.head); this.head.geometry.dispose(); (this.head.material as Material).dispose(); }
    const head = { name: msg.name, positions: msg.positions, normals: msg.normals, indices: msg.indices };
    this.head = createHeadObject(head);
    this.head.geometry.computeBoundsTree = computeBoundsTree;
    // Indirect: the index stays in the head's order, so a hit's faceIndex is the head's triangle.
    this.head.geometry.computeBoundsTree({ indirect: true });
    this.head.raycast = acceleratedRaycast;
    this.model.add(this.head);
    this.headPositions = msg.positions;
    this.headIndices = msg.indices;
    this.finalRenderer.setHead(head);
    this.invalidate();
  }

  setHair(msg: HairMessage): void {
    const sameLayout = this.hair && sameArray(this.offsets, msg.offsets);
    this.strandFlags = msg.flags;
    if (sameLayout) {
      moveHairGeometry(this.hair!.geometry, msg.points, msg.offsets);
      setStrandFlags(this.hair!.geometry, msg.offsets, msg.flags);
      setWispTints(this.hair!.geometry, msg.offsets, msg.wispOffsets);
    } else {
      if (this.hair) { this.model.remove(this.hair); this.hair.geometry.dispose(); }
      this.hair = createHairLines(msg.points, msg.offsets, this.hairMaterial);
      this.hair.visible = this.hairVisible;
      this.model.add(this.hair);
      this.offsets = msg.offsets;
      setStrandFlags(this.hair.geometry, msg.offsets, msg.flags);
      setWispTints(this.hair.geometry, msg.offsets, msg.wispOffsets);
    }
    this.setKeyHairs(msg.keyPoints, msg.keyOffsets);
    // The rendered shading draws from positions it keeps: give it its own copy.
    this.finalRenderer.setHair(msg.points.slice(), msg.offsets);
    this.hairFrames = 0;
    this.invalidate();
  }

  /** Some strands moved during a stroke (see patchHairGeometry); `hair` is the message they are patched into too. */
  patchHair(hair: HairMessage, msg: HairPatchMessage): void {
    if (!this.hair) return;
    patchHairGeometry(this.hair.geometry, this.offsets, hair.points, msg.strands, msg.points);
    hair.keyPoints = msg.keyPoints;
    this.setKeyHairs(msg.keyPoints, hair.keyOffsets);
    this.rendererHair = hair;
    this.invalidate();
  }

  /** The strand flags shown (src/core/strand-flags.ts). */
  strandFlags: Uint8Array | null = null;

  setFlags(flags: Uint8Array): void {
    this.strandFlags = flags;
    this.noteFlags(flags);
    if (!this.hair) return;
    setStrandFlags(this.hair.geometry, this.offsets, flags);
    this.invalidate();
  }

  private noteFlags(flags: Uint8Array): void {
    const wo = this.wispOffsets;
    this.hiddenWisps = new Uint8Array(Math.max(0, wo.length - 1));
    for (let w = 0; w + 1 < wo.length; w++) if (flags[wo[w]] & STRAND_HIDDEN) this.hiddenWisps[w] = 1;
    this.flagged = flags.some((f) => (f & (STRAND_SELECTED | STRAND_HIDDEN)) !== 0);
  }

  /** The hair area as an overlay on the head, each triangle in its region's colour. */
  setScalp(triangles: Uint32Array, regions: Uint8Array): void {
    if (this.scalp) { this.model.remove(this.scalp); this.scalp.geometry.dispose(); }
    const p = this.headPositions, idx = this.headIndices;
    const pos = new Float32Array(triangles.length * 9), col = new Float32Array(triangles.length * 9);
    const c = new Color();
    triangles.forEach((t, i) => {
      c.setHex(REGION_COLOURS[regions[i]]);
      for (let k = 0; k < 3; k++) {
        const v = idx[t * 3 + k] * 3;
        pos.set([p[v], p[v + 1], p[v + 2]], i * 9 + k * 3);
        col.set([c.r, c.g, c.b], i * 9 + k * 3);
      }
    });
    const g = new BufferGeometry();
    g.setAttribute('position', new BufferAttribute(pos, 3));
    g.setAttribute('color', new BufferAttribute(col, 3));
    // Drawn just in front of the skin it covers.
    this.scalp = new Mesh(g, this.scalpMaterial);
    this.scalp.visible = this.scalpVisible;
    this.scalp.renderOrder = 1;
    this.model.add(this.scalp);
    this.invalidate();
  }

  setScalpVisible(v: boolean): void {
    this.scalpVisible = v;
    if (this.scalp) this.scalp.visible = v;
    this.invalidate();
  }

  setHairVisible(v: boolean): void {
    this.hairVisible = v;
    this.hairFrames = 0;
    this.invalidate();
  }

  setKeyHairsVisible(v: boolean): void {
    this.keyHairsVisible = v;
    if (this.keys) this.keys.visible = v;
    this.invalidate();
  }

  /** Root and tip colours (linear light): the rendered shading uses them as they are, the quick lines their display average. */
  setHairColour(base: RenderSettings['hairBase'], tip: RenderSettings['hairTip']): void {
    this.settings = { ...this.settings, hairBase: base, hairTip: tip };
    const mid = base.map((b, i) => ((b + tip[i]) / 2) ** (1 / 2.2) * 1.6) as [number, number, number];
    (this.hairMaterial.uniforms.color.value as Color).setRGB(...mid);
    this.invalidate();
  }

  /** Each wisp in its own colour (quick shading). */
  setWispColours(v: boolean): void {
    this.hairMaterial.uniforms.showWisps.value = v ? 1 : 0;
    this.invalidate();
  }

  get wispColours(): boolean { return this.hairMaterial.uniforms.showWisps.value === 1; }

  /** The user's choice: no longer picked by the GPU's speed. */
  setShading(s: Shading): void {
    this.autoShading = false;
    this.shading = s;
    this.invalidate();
  }

  /** The final renderer on this view's canvas (a Render dialog). */
  get hairRenderer(): HairRenderer {
    if (this.rendererHair) {
      // The rendered shading draws from positions it keeps: give it its own copy.
      this.finalRenderer.setHair(this.rendererHair.points.slice(), this.rendererHair.offsets);
      this.rendererHair = null;
    }
    return this.finalRenderer;
  }

  /** The brush cursor: a ring of `radius` at the pick, facing the view, or hidden. */
  showCursor(pick: Pick | null, radius: number): void {
    this.cursor.visible = !!pick && pick.on !== 'air';
    // The cursor moving is the view moving: a slow GPU draws fewer strands meanwhile.
    this.lastChange = performance.now();
    if (pick) {
      this.cursor.position.copy(pick.point);
      this.cursor.scale.setScalar(radius);
      this.cursor.lookAt(this.camera.position);
    }
    this.dirty = true;
  }

  /** The growth drag's arrow from where it was pressed to the pointer, or hidden. */
  showArrow(from: Vector3 | null, to?: Vector3): void {
    const arrow = this.arrow;
    arrow.visible = !!from && !!to;
    if (from && to) {
      const view = this.camera.getWorldDirection(new Vector3()).applyQuaternion(this.model.quaternion.clone().invert());
      const d = to.clone().sub(from), len = d.length(), side = new Vector3().crossVectors(d, view).normalize().multiplyScalar(Math.min(0.6, len * 0.25));
      const back = to.clone().addScaledVector(d, -Math.min(0.8, len * 0.3) / Math.max(len, 1e-6));
      const p = arrow.geometry.getAttribute('position') as BufferAttribute;
      p.setXYZ(0, from.x, from.y, from.z); p.setXYZ(1, to.x, to.y, to.z);
      p.setXYZ(2, to.x, to.y, to.z); p.setXYZ(3, back.x + side.x, back.y + side.y, back.z + side.z);
      p.setXYZ(4, to.x, to.y, to.z); p.setXYZ(5, back.x - side.x, back.y - side.y, back.z - side.z);
      p.needsUpdate = true;
    }
    this.invalidate();
  }

  /** The hair (a key hair near the ray) or head under the pointer, nearest first; else the point at `fallbackDepth` along the ray. */
  pick(clientX: number, clientY: number, fallbackDepth?: number, headOnly = false): Pick {
    const rect = this.renderer.domElement.getBoundingClientRect();
    const ndc = new Vector2(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
    const caster = new Raycaster();
    caster.setFromCamera(ndc, this.camera);
    let best = Infinity;
    let on: Pick['on'] = 'air';
    let face: number | undefined;
    if (this.head) {
      // In the world (the raycast places the head by its matrix); the turn keeps distances.
      const hit = caster.intersectObject(this.head, false)[0];
      if (hit) { best = hit.distance; on = 'head'; face = hit.faceIndex ?? undefined; }
    }
    const { origin, direction } = caster.ray.applyMatrix4(this.worldToHead());
    if (this.hairVisible && !headOnly) {
      const kp = this.keyPoints, ko = this.keyOffsets, w2 = PICK_WIDTH * PICK_WIDTH;
      for (let w = 0; w + 1 < ko.length; w++) {
        if (this.hiddenWisps[w]) continue;
        for (let i = ko[w] * 3; i < ko[w + 1] * 3; i += 3) {
          const dx = kp[i] - origin.x, dy = kp[i + 1] - origin.y, dz = kp[i + 2] - origin.z;
          const t = dx * direction.x + dy * direction.y + dz * direction.z;
          if (t <= 0 || t >= best) continue;
          if (dx * dx + dy * dy + dz * dz - t * t <= w2) { best = t; on = 'hair'; }
        }
      }
    }
    const depth = on === 'air' ? fallbackDepth ?? this.camera.position.distanceTo(this.controls.target) : best;
    direction.normalize();
    return { point: origin.clone().addScaledVector(direction, depth), ray: direction.clone(), on, ...(on === 'head' ? { face } : {}) };
  }

  /** The head's orientation in the world (the rotor's). */
  setHeadOrientation(q: Quaternion): void {
    // A sensor at rest still streams: a turn too small to see leaves the view at rest.
    if (this.model.quaternion.angleTo(q) < STILL_RADIANS) return;
    this.model.quaternion.copy(q);
    this.model.updateMatrixWorld();
    this.invalidate();
  }

  get element(): HTMLElement { return this.renderer.domElement; }

  /** Called at the start of every animation frame (with the XR frame in a session), before the view draws. */
  onFrame: ((time: number, xrFrame?: XRFrame) => void) | null = null;

  placeForXr(on: boolean): void {
    // The headset moves the camera (in metres): the desktop view comes back as it was.
    if (on) this.viewBeforeXr = { position: this.camera.position.clone(), quaternion: this.camera.quaternion.clone(), target: this.controls.target.clone() };
    else if (this.viewBeforeXr) {
      this.camera.position.copy(this.viewBeforeXr.position);
      this.camera.quaternion.copy(this.viewBeforeXr.quaternion);
      this.controls.target.copy(this.viewBeforeXr.target);
      this.controls.update();
    }
    // Life size (the head frame is cm, XR metres), at a hairdresser's working height in front of the user.
    this.model.scale.setScalar(on ? 0.01 : 1);
    this.model.position.set(0, on ? 1.35 : 0, on ? -0.45 : 0);
    // The headset's views take their depth range from the camera: metres there, centimetres here.
    this.camera.near = on ? 0.02 : 1;
    this.camera.far = on ? 20 : 1000;
    this.camera.updateProjectionMatrix();
    if (!on) { this.resize(); this.shading = this.shadingBeforeXr ?? this.shading; }
    else { this.shadingBeforeXr = this.shading; this.shading = 'quick'; }
    this.model.updateMatrixWorld();
    this.invalidate();
  }
  private shadingBeforeXr: Shading | null = null;
  private viewBeforeXr: { position: Vector3; quaternion: Quaternion; target: Vector3 } | null = null;

  headOrientation(): Quaternion { return this.model.quaternion.clone(); }

  /** The top of the head (head frame), where a tracked tool touches when calibrating; null before a head is shown. */
  crown(): Vector3 | null {
    const p = this.headPositions;
    if (!p.length) return null;
    let top = 1;
    for (let i = 4; i < p.length; i += 3) if (p[i] > p[top]) top = i;
    return new Vector3(p[top - 1], p[top], p[top + 1]);
  }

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

  nearestHeadPoint(p: Vector3, within: number): HeadPoint | null {
    const tree = this.head?.geometry.boundsTree as MeshBVH | undefined;
    const hit = tree?.closestPointToPoint(p, undefined, 0, within);
    return hit ? { point: hit.point.clone(), face: hit.faceIndex } : null;
  }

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
    this.lastChange = performance.now();
    this.dirty = true;
  }
  private toolReach = 1;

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

  private setKeyHairs(points: Float32Array, offsets: Uint32Array): void {
    this.keyPoints = points;
    this.keyOffsets = offsets;
    if (this.keys) { this.model.remove(this.keys); this.keys.geometry.dispose(); }
    const g = new BufferGeometry();
    g.setAttribute('position', new BufferAttribute(points, 3));
    const index = new Uint32Array(2 * (offsets[offsets.length - 1] - (offsets.length - 1)));
    let k = 0;
    for (let s = 0; s + 1 < offsets.length; s++) for (let i = offsets[s]; i + 1 < offsets[s + 1]; i++) { index[k++] = i; index[k++] = i + 1; }
    g.setIndex(new BufferAttribute(index, 1));
    this.keys = new LineSegments(g, this.keyMaterial);
    this.keys.renderOrder = 2;
    this.keys.frustumCulled = false;
    this.keys.visible = this.keyHairsVisible;
    this.model.add(this.keys);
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
    const now = performance.now();
    // A headset shows each frame once: in XR every frame is drawn, and kept fluid.
    const xr = this.renderer.xr.isPresenting;
    const moving = xr || this.interacting || now - this.lastChange < REST_MS;
    if (!xr && !this.dirty && !(this.reduced && !moving)) return;
    this.dirty = false;
    const hairShown = !!this.hair && this.hairVisible;
    const reduce = hairShown && moving && this.lodStride > 1;
    const t = performance.now();
    if (this.hair) {
      this.hair.visible = hairShown;
      const counts = this.hair.geometry.userData.lodCount as Record<number, number>;
      this.hair.geometry.setDrawRange(0, reduce ? counts[this.lodStride] : Infinity);
    }
    // A headset draws each eye itself: the rendered shading (one image) and a GPU wait per frame have no place there.
    if (this.shading === 'rendered' && hairShown && !reduce && !this.flagged && !this.finalRendering && !xr) {
      try {
        this.presentRendered();
      } catch (e) {
        // A view the renderer refuses (too large a canvas for this GPU): quick lines from now on.
        console.warn('rendered shading failed; back to quick shading:', (e as Error).message);
        this.shading = 'quick';
        this.onShading?.('quick');
        this.renderer.render(this.scene, this.camera);
      }
    } else {
      this.renderer.render(this.scene, this.camera);
    }
    if (hairShown && !reduce && !xr) {
      // A full frame at rest: wait for the GPU (one pixel read back) to learn what it costs.
      const gl = this.renderer.getContext();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
      this.fullMs = performance.now() - t;
      this.adaptLod();
      if (this.autoShading && this.shading === 'quick' && this.fullMs < AUTO_RENDERED_MS) {
        this.shading = 'rendered';
        this.onShading?.('rendered');
        this.invalidate();
      }
    }
    this.frameMs = performance.now() - t;
    this.reduced = reduce;
    this.frames++;
    if (hairShown && !reduce) this.hairFrames++;
  }

  /** A moving view draws what a fluid frame allows of the strands. */
  private adaptLod(): void {
    const want = this.fullMs / FLUID_MS;
    this.lodStride = want <= 1 ? 1 : LOD_STRIDES.find((s, k) => s >= want && (LOD_STRIDES[k + 1] ?? 0) < want) ?? LOD_STRIDES[0];
  }

  private presentRendered(): void {
    const size = this.renderer.getDrawingBufferSize(new Vector2());
    const settings = resolveRenderSettings({ ...this.settings, width: size.x, height: size.y, camera: this.cameraSettings(), lights: this.lightsInHead(this.settings.lights) }, INTERACTIVE);
    this.hairRenderer.present(settings);
    // The overlays go on top of the rendered image.
    const autoClear = this.renderer.autoClear;
    this.renderer.autoClear = false;
    const overlays = [this.cursor, this.arrow, this.keys, this.scalp, this.tool];
    const shown = [...this.scene.children, ...this.model.children].filter((c) => c.visible && c !== this.model);
    for (const c of shown) c.visible = overlays.includes(c as never) || c instanceof DirectionalLight;
    const background = this.scene.background;
    this.scene.background = null;
    this.renderer.render(this.scene, this.camera);
    this.scene.background = background;
    for (const c of shown) c.visible = true;
    this.renderer.autoClear = autoClear;
  }
}

function sameArray(a: Uint32Array, b: Uint32Array): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

/** A tracked tool: a handle behind its tip (+Z, toward the hand) and a ring of its reach across where it points. */
function createToolGlyph(ring: Group): Group {
  const g = new BufferGeometry();
  g.setAttribute('position', new Float32BufferAttribute([0, 0, 0, 0, 0, 12, -0.4, 0, 12, 0.4, 0, 12], 3));
  g.setIndex([0, 1, 2, 3]);
  const handle = new LineSegments(g, new LineBasicMaterial({ color: 0x8ad4ff, depthTest: false, transparent: true }));
  const group = new Group();
  group.add(handle, ring);
  group.renderOrder = 3;
  group.visible = false;
  return group;
}

/** A unit ring with a centre dot, scaled to the tool's reach. */
function createCursor(): Group {
  const ring: number[] = [];
  for (let k = 0; k <= 64; k++) { const a = (k / 64) * Math.PI * 2; ring.push(Math.cos(a), Math.sin(a), 0); }
  const g = new BufferGeometry();
  g.setAttribute('position', new Float32BufferAttribute(ring, 3));
  const material = new LineBasicMaterial({ color: 0xffb35c, depthTest: false, transparent: true });
  const group = new Group();
  group.add(new Line(g, material));
  const dot = new BufferGeometry();
  dot.setAttribute('position', new Float32BufferAttribute([-0.08, 0, 0, 0.08, 0, 0, 0, -0.08, 0, 0, 0.08, 0], 3));
  group.add(new LineSegments(dot, material));
  group.renderOrder = 3;
  group.visible = false;
  return group;
}
