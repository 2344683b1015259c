/**
 * The rendering stage of the paper (§5), in WebGL2 through three.js:
 *  1. a shadow map and a density map (deep opacity map) for each shadow-casting light;
 *  2. the head rasterised with its shadows, hair shadows included, at output size;
 *  3. the hair rasterised at filter x output size with Goldman's illumination
 *     (Kajiya-Kay diffuse and specular times rho_reflect / rho_transmit by the
 *     side it is lit from), self-shadowed through the density maps, which gives
 *     the back-lit halo; colours are computed at segment end points and
 *     interpolated, as in the paper (each strand's own pigment where the hair
 *     has one, see setHair), and strands thin from root to tip by
 *     sub-pixel coverage (stochastic, so the filter turns it into partial coverage);
 *  4. the hair image averaged down to output size and blended over the head by coverage.
 * Used by the app and, in headless Chromium, by `coif render`.
 */
import {
  BufferAttribute, Color, type Material, GLSL3, LineSegments, Mesh, PerspectiveCamera, Scene, ShaderMaterial, Sphere,
  Vector3, WebGLRenderTarget, type WebGLRenderer, Box3, HalfFloatType, NearestFilter, PlaneGeometry, OrthographicCamera,
} from 'three';
import type { HeadMesh } from '../core/head-mesh.ts';
import { checkStrandPigments, COLOUR_RADIAL_ROUGHNESS, packPigments, PIGMENT_STRIDE, type StrandPigments } from '../core/hair-colour.ts';
import { chiangColourFactor, EUMELANIN_ABSORPTION, PHEOMELANIN_ABSORPTION } from '../core/melanin.ts';
import { subdivideCardinal, subdivideStrands } from '../core/cardinal-spline.ts';
import { buildHairGeometry, sameLayout, strandsMoved } from './hair-lines.ts';
import { createHeadObject } from './head-view.ts';
import { bindLightMaps, depthOnly, draw, LightMaps, transmittanceChunk } from './light-maps.ts';
import { AMBIENT, HEAD_ALBEDO, SURFACE_BIAS, undisplay } from './render-look.ts';
import { RenderSettingsError, type RenderSettings } from './render-settings.ts';

export interface PassTime { pass: string; ms: number }
export interface RenderResult {
  /** RGBA, rows from the top, width x height. */
  pixels: Uint8Array;
  width: number;
  height: number;
  passes: PassTime[];
}

/** The passes, in order, as `renderAsync` reports them. */
export const PASSES = ['geometry', 'light maps', 'head', 'hair', 'filter'] as const;
/** Strands drawn into the density maps at most (see lightHair). */
const MAP_STRANDS = 40_000;
/** Linear light to display: an exposure curve that never clips, then sRGB gamma. */
const DISPLAY = 'vec3 display(vec3 c) { return pow(1.0 - exp(-1.3 * max(c, vec3(0.0))), vec3(1.0 / 2.2)); }';

export class HairRenderer {
  private head: Mesh | null = null;
  /** The hair as drawn (see hairFor), its strands' points split by `hairOffsets`. */
  private hair: LineSegments | null = null;
  private hairOffsets: Uint32Array = new Uint32Array(1);
  /** The renderer's own copy of the hair, written by setHair and patchHair. */
  private hairSource: { points: Float32Array; offsets: Uint32Array } | null = null;
  /** Each source strand's pigment (packPigments), or null: the hair is the settings' colour. */
  private hairPigments: Float32Array | null = null;
  private hairSubdivisions = 0;
  private hairStride = 0;
  /** The hair as the lights see it: straight segments, every `mapStride`-th strand. */
  private mapHair: LineSegments | null = null;
  private mapOffsets: Uint32Array = new Uint32Array(1);
  private mapStride = 1;
  /** Per strand of the source, 1 where it was patched since `hair` (or `mapHair`) last had it. */
  private hairDirty = new Uint8Array(0);
  private mapDirty = new Uint8Array(0);
  private maps: LightMaps[] = [];
  /** Bumped when the head or the hair changes: light maps made before are stale. */
  private sceneVersion = 0;

  constructor(private readonly renderer: WebGLRenderer) {}

  setHead(head: HeadMesh | null): void {
    this.sceneVersion++;
    this.head?.geometry.dispose();
    this.head = null;
    if (!head) return;
    // The viewport's head object; each pass puts its own material on it.
    this.head = createHeadObject(head);
    (this.head.material as Material).dispose();
    this.head.frustumCulled = false;
  }

  /**
   * The hair (head frame, cm), copied, and each strand's pigment (the groom's
   * colour, painted and varied: hair-colour.ts's strandPigments), which it is
   * drawn in instead of the settings' hairBase and hairTip; null: those. In the
   * strand layout the renderer has (a stroke's end, an undo), only the strands
   * that differ are written, and resampled at the next draw as patchHair's; a
   * new layout's geometry is made again then.
   */
  setHair(points: Float32Array, offsets: Uint32Array, pigments: StrandPigments | null = null): void {
    if (pigments) checkStrandPigments(pigments, offsets.length - 1);
    const packed = pigments && packPigments(pigments);
    const source = this.hairSource;
    if (source && sameLayout(source.offsets, offsets) && points.length === source.points.length) {
      if (copyChanged(source.points, points, offsets, this.hairDirty, this.mapDirty)) this.sceneVersion++;
      this.setPigments(packed);
      return;
    }
    this.sceneVersion++;
    this.hairSource = { points: points.slice(), offsets: offsets.slice() };
    this.hairPigments = packed;
    this.hairSubdivisions = 0;
    this.mapHair?.geometry.dispose();
    this.mapHair = null;
    this.hairDirty = new Uint8Array(offsets.length - 1);
    this.mapDirty = new Uint8Array(offsets.length - 1);
  }

  /**
   * The pigments of setHair for the hair the renderer has (packed): only the
   * strands whose pigment differs are drawn again; the light maps stay (they
   * do not depend on the colour). Pigments given or taken away make the drawn
   * hair again.
   */
  private setPigments(packed: Float32Array | null): void {
    const had = this.hairPigments;
    if (!packed || !had) {
      if (packed || had) { this.hairPigments = packed; this.hairSubdivisions = 0; }
      return;
    }
    for (let s = 0; s < this.hairDirty.length; s++) {
      const i = s * PIGMENT_STRIDE;
      if (had[i] === packed[i] && had[i + 1] === packed[i + 1] && had[i + 2] === packed[i + 2] && had[i + 3] === packed[i + 3]) continue;
      had.set(packed.subarray(i, i + PIGMENT_STRIDE), i);
      this.hairDirty[s] = 1;
    }
  }

  /**
   * Some strands moved, the layout unchanged (a stroke's sample): `strands` is
   * (first strand, count) runs, `points` their points one after another, and
   * `pigments` their pigments (the runs' strands one after another) where they
   * change colour too; without, each keeps its own. They are
   * written into the renderer's hair now; the next draw subdivides and uploads
   * only them and redraws the light maps. Refused whole, the hair unchanged, if
   * the runs do not fit the hair or `points` or `pigments` is not their size.
   */
  patchHair(strands: Uint32Array, points: Float32Array, pigments: StrandPigments | null = null): void {
    const source = this.hairSource;
    if (!source) throw new Error('hair patch: the renderer has no hair to patch');
    const { offsets } = source, count = offsets.length - 1;
    if (strands.length % 2 !== 0) throw new Error(`hair patch: strands has ${strands.length} numbers, not (first, count) pairs`);
    let n = 0;
    for (let k = 0; k < strands.length; k += 2) {
      if (strands[k] + strands[k + 1] > count) throw new Error(`hair patch: strands run ${k / 2} (${strands[k]}, ${strands[k + 1]}) goes past the hair's ${count} strands`);
      n += offsets[strands[k] + strands[k + 1]] - offsets[strands[k]];
    }
    if (points.length !== n * 3) throw new Error(`hair patch: points has ${points.length / 3} points, the strands patched have ${n}`);
    let runStrands = 0;
    for (let k = 1; k < strands.length; k += 2) runStrands += strands[k];
    if (pigments && !this.hairPigments) throw new Error('hair patch: pigments for hair drawn in the settings\' one colour (give setHair pigments first)');
    if (pigments) checkStrandPigments(pigments, runStrands);
    const packed = pigments && packPigments(pigments);
    let at = 0, atStrand = 0;
    for (let k = 0; k < strands.length; k += 2) {
      const s0 = strands[k], s1 = s0 + strands[k + 1], a = offsets[s0] * 3, b = offsets[s1] * 3;
      source.points.set(points.subarray(at, at + b - a), a);
      at += b - a;
      if (packed) this.hairPigments!.set(packed.subarray(atStrand * PIGMENT_STRIDE, (atStrand + s1 - s0) * PIGMENT_STRIDE), s0 * PIGMENT_STRIDE);
      atStrand += s1 - s0;
      this.hairDirty.fill(1, s0, s1);
      this.mapDirty.fill(1, s0, s1);
    }
    // The hair moved: the light maps are drawn again (from the patched map hair).
    this.sceneVersion++;
  }

  /** Renders one image; `sync` waits for each pass so that its time is its own (for benchmarks). */
  render(settings: RenderSettings, sync = false): RenderResult {
    const steps = this.steps(settings, sync);
    for (;;) { const r = steps.next(); if (r.done) return r.value; }
  }

  /** Renders into the canvas (the viewport's rendered shading), whose drawing buffer must be settings' size; no pixels come back. */
  present(settings: RenderSettings): PassTime[] {
    const steps = this.steps(settings, false, true);
    for (;;) { const r = steps.next(); if (r.done) return r.value.passes; }
  }

  /** The same, letting the caller run between passes (a progress bar): `onPass(pass, done, total)`. */
  async renderAsync(settings: RenderSettings, onPass: (pass: string, done: number, total: number) => Promise<void>): Promise<RenderResult> {
    const steps = this.steps(settings, true);
    const gl = this.renderer;
    try {
      for (let done = 1; ; done++) {
        const r = steps.next();
        if (r.done) return r.value;
        // While paused the page may draw its own view with the same renderer: give it back as it was.
        const autoClear = gl.autoClear;
        gl.setRenderTarget(null);
        gl.autoClear = this.pausedAutoClear;
        await onPass(r.value, done, PASSES.length);
        gl.autoClear = autoClear;
      }
    } finally {
      steps.return(undefined as never);
    }
  }

  private pausedAutoClear = true;

  private *steps(settings: RenderSettings, sync: boolean, toScreen = false): Generator<string, RenderResult> {
    const gl = this.renderer;
    // Passes share depth buffers across draws: clearing is done here, not by three.
    const autoClear = this.pausedAutoClear = gl.autoClear;
    gl.autoClear = false;
    const targets: WebGLRenderTarget[] = [];
    const target = (w: number, h: number, options: ConstructorParameters<typeof WebGLRenderTarget>[2]) => { const t = new WebGLRenderTarget(w, h, options); targets.push(t); return t; };
    try {
      const passes: PassTime[] = [];
      let t = performance.now();
      const mark = (pass: string, target?: WebGLRenderTarget) => {
        // Reading a pixel back is the one wait that Chromium's GPU process honours.
        if (sync && target) gl.readRenderTargetPixels(target, 0, 0, 1, 1, target.texture.type === HalfFloatType ? new Uint16Array(4) : new Uint8Array(4));
        const now = performance.now();
        passes.push({ pass, ms: now - t });
        t = now;
      };
      const hair = this.hairFor(settings.subdivisions, Math.max(1, Math.round(1 / settings.detail)));
      mark('geometry');
      yield 'geometry';
      const bounds = this.bounds(hair);
      const W = settings.width, H = settings.height, f = settings.filter;
      const ctx = gl.getContext();
      const limit = Math.min(gl.capabilities.maxTextureSize, ctx.getParameter(ctx.MAX_RENDERBUFFER_SIZE) as number);
      if (Math.max(W, H) * f > limit) throw new RenderSettingsError('filter', `size × filter is ${Math.max(W, H) * f} pixels, more than this GPU's ${limit}; use a smaller size or filter`);
      const camera = new PerspectiveCamera(settings.camera.fov, W / H, 1, 2000);
      camera.position.set(...settings.camera.position);
      if (settings.camera.up) camera.up.set(...settings.camera.up);
      camera.lookAt(new Vector3(...settings.camera.target));
      camera.updateMatrixWorld();

      // 1. Maps for each light that casts shadows.
      const shadowing = settings.shadows ? settings.lights.map((l, i) => (l.shadows ? i : -1)).filter((i) => i >= 0) : [];
      while (this.maps.length < shadowing.length) this.maps.push(new LightMaps(settings.shadowSize));
      this.maps.forEach((m, k) => { if (m.size !== settings.shadowSize) { m.dispose(); this.maps[k] = new LightMaps(settings.shadowSize); } });
      shadowing.forEach((li, k) => {
        const m = this.maps[k];
        // The maps depend on the hair, the head and the light, not on the camera: an orbiting view reuses them.
        const key = `${this.sceneVersion} ${settings.lights[li].direction.join(',')} ${settings.strandOpacity}`;
        if (m.key === key) return;
        m.aim(new Vector3(...settings.lights[li].direction), bounds);
        // A strand crosses fewer texels of a smaller map: its opacity per texel scales with the map's size.
        m.render(gl, this.head, this.lightHair(), settings.strandOpacity * this.mapStride * settings.shadowSize / 1024);
        m.key = key;
      });
      mark('light maps', this.maps[0]?.opacity);
      yield 'light maps';
      const lit = settings.lights.map((l, i) => ({ light: l, maps: shadowing.includes(i) ? this.maps[shadowing.indexOf(i)] : null }));

      // 2. The head at output size.
      const headTarget = target(W, H, { depthBuffer: true, type: HalfFloatType });
      const scene = new Scene();
      gl.setRenderTarget(headTarget);
      // The background is a display colour: cleared as the light that display() turns into it.
      gl.setClearColor(new Color(...settings.background.map(undisplay) as [number, number, number]), 1);
      gl.clear(true, true, true);
      if (this.head) {
        draw(gl, scene, this.head, shadedMaterial(lit, settings, 'head'), camera);
      }
      mark('head', headTarget);
      yield 'head';

      // 3. The hair at filter x output size, behind the head's depth.
      // Linear light in half floats, so that the filter averages light, not display values.
      const hairTarget = target(W * f, H * f, { depthBuffer: true, type: HalfFloatType, minFilter: NearestFilter, magFilter: NearestFilter });
      gl.setRenderTarget(hairTarget);
      gl.setClearColor(0x000000, 0);
      gl.clear(true, true, true);
      if (this.head) {
        draw(gl, scene, this.head, depthOnly, camera);
      }
      if (hair) {
        draw(gl, scene, hair, shadedMaterial(lit, settings, this.hairPigments ? 'pigmented hair' : 'hair'), camera);
      }
      mark('hair', hairTarget);
      yield 'hair';

      // 4. Average the hair down and blend it over the head by coverage.
      compositeMaterial.uniforms.hair.value = hairTarget.texture;
      compositeMaterial.uniforms.head.value = headTarget.texture;
      compositeMaterial.uniforms.factor.value = f;
      if (toScreen) {
        gl.setRenderTarget(null);
        gl.render(quadScene, quadCamera);
        mark('filter');
        return { pixels: new Uint8Array(0), width: W, height: H, passes };
      }
      const out = target(W, H, { depthBuffer: false });
      gl.setRenderTarget(out);
      gl.render(quadScene, quadCamera);
      const pixels = new Uint8Array(W * H * 4);
      gl.readRenderTargetPixels(out, 0, 0, W, H, pixels);
      gl.setRenderTarget(null);
      mark('filter');
      return { pixels: flipRows(pixels, W, H), width: W, height: H, passes };
    } finally {
      for (const t of targets) t.dispose();
      gl.autoClear = autoClear;
      gl.setRenderTarget(null);
    }
  }

  /** The hair as drawn: every `stride`-th strand (level of detail), as Cardinal splines of `subdivisions` points a segment. */
  private hairFor(subdivisions: number, stride: number): LineSegments | null {
    if (!this.hairSource) return null;
    if (this.hair && this.hairSubdivisions === subdivisions && this.hairStride === stride) {
      patchSubset(this.hair, this.hairOffsets, this.hairSource, this.hairDirty, stride, subdivisions, this.hairPigments);
      return this.hair;
    }
    this.hair?.geometry.dispose();
    this.hairDirty.fill(0);
    const subset = everyNth(this.hairSource.points, this.hairSource.offsets, stride);
    const { points, offsets } = subdivisions > 1 ? subdivideCardinal(subset.points, subset.offsets, subdivisions) : subset;
    this.hairOffsets = offsets;
    const g = buildHairGeometry(points, offsets);
    // A random number per strand, for its sub-pixel coverage.
    const seed = new Float32Array(points.length / 3);
    for (let s = 0; s + 1 < offsets.length; s++) seed.fill(((s * 2654435761) >>> 0) / 4294967296, offsets[s], offsets[s + 1]);
    g.setAttribute('seed', new BufferAttribute(seed, 1));
    if (this.hairPigments) {
      // In 65535ths (normalized): half the floats' bytes, on every point of a big groom.
      const pigment = new Uint16Array(offsets[offsets.length - 1] * PIGMENT_STRIDE);
      strandPigmentsOnPoints(pigment, offsets, this.hairPigments, stride, 0, offsets.length - 1);
      g.setAttribute('pigment', new BufferAttribute(pigment, PIGMENT_STRIDE, true));
    }
    this.hair = new LineSegments(g);
    this.hair.frustumCulled = false;
    this.hairSubdivisions = subdivisions;
    this.hairStride = stride;
    return this.hair;
  }

  /**
   * Density is a statistic of many strands, so beyond MAP_STRANDS the maps are
   * drawn from a regular subset with each strand's opacity scaled up to match.
   */
  private lightHair(): LineSegments | null {
    if (!this.hairSource) return this.mapHair;
    if (this.mapHair) {
      patchSubset(this.mapHair, this.mapOffsets, this.hairSource, this.mapDirty, this.mapStride, 1, null);
      return this.mapHair;
    }
    const { points, offsets } = this.hairSource;
    this.mapDirty.fill(0);
    this.mapStride = Math.max(1, Math.round((offsets.length - 1) / MAP_STRANDS));
    const subset = everyNth(points, offsets, this.mapStride);
    this.mapOffsets = subset.offsets;
    this.mapHair = new LineSegments(buildHairGeometry(subset.points, subset.offsets));
    this.mapHair.frustumCulled = false;
    return this.mapHair;
  }

  private bounds(hair: LineSegments | null): Sphere {
    const box = new Box3();
    if (this.head) box.expandByObject(this.head);
    if (hair) box.expandByObject(hair);
    return box.isEmpty() ? new Sphere(new Vector3(), 30) : box.getBoundingSphere(new Sphere());
  }

  /** Makes the next render redraw the light maps (benchmarks of a first frame). */
  invalidateLightMaps(): void {
    this.sceneVersion++;
  }

  dispose(): void {
    this.head?.geometry.dispose();
    this.hair?.geometry.dispose();
    this.mapHair?.geometry.dispose();
    for (const m of this.maps) m.dispose();
  }
}

/** Strands 0, n, 2n, ... of a strand set (all of them for n = 1). */
function everyNth(points: Float32Array, offsets: Uint32Array, n: number): { points: Float32Array; offsets: Uint32Array } {
  if (n <= 1) return { points, offsets };
  const count = Math.ceil((offsets.length - 1) / n);
  const off = new Uint32Array(count + 1);
  for (let k = 0; k < count; k++) off[k + 1] = off[k] + offsets[k * n + 1] - offsets[k * n];
  const pts = new Float32Array(off[count] * 3);
  for (let k = 0; k < count; k++) pts.set(points.subarray(offsets[k * n] * 3, offsets[k * n + 1] * 3), off[k] * 3);
  return { points: pts, offsets: off };
}

/** Copies the strands of `from` whose bits differ from `into` (same layout), marking them in `dirty` and `mapDirty`; true if any did. */
function copyChanged(into: Float32Array, from: Float32Array, offsets: Uint32Array, dirty: Uint8Array, mapDirty: Uint8Array): boolean {
  const a = new Uint32Array(into.buffer, into.byteOffset, into.length), b = new Uint32Array(from.buffer, from.byteOffset, from.length);
  let any = false;
  for (let s = 0; s + 1 < offsets.length; s++) {
    const i0 = offsets[s] * 3, i1 = offsets[s + 1] * 3;
    let i = i0;
    while (i < i1 && a[i] === b[i]) i++;
    if (i === i1) continue;
    into.set(from.subarray(i0, i1), i0);
    dirty[s] = mapDirty[s] = 1;
    any = true;
  }
  return any;
}

/** Drawn strands j0 .. j1 - 1 (split by `offsets`; source strand j * stride) each take their strand's `pigments` (packed) at every point, in 65535ths. */
function strandPigmentsOnPoints(out: Uint16Array, offsets: Uint32Array, pigments: Float32Array, stride: number, j0: number, j1: number): void {
  const q = (v: number) => Math.round(v * 65535);
  for (let j = j0; j < j1; j++) {
    const p = j * stride * PIGMENT_STRIDE, m0 = q(pigments[p]), r0 = q(pigments[p + 1]), m1 = q(pigments[p + 2]), r1 = q(pigments[p + 3]);
    for (let i = offsets[j] * PIGMENT_STRIDE, end = offsets[j + 1] * PIGMENT_STRIDE; i < end; i += PIGMENT_STRIDE) {
      out[i] = m0; out[i + 1] = r0; out[i + 2] = m1; out[i + 3] = r1;
    }
  }
}

/**
 * Writes the strands marked in `dirty` (source numbering) into `lines`, made
 * from every `stride`-th strand of `source` resampled with `subdivisions`
 * points a segment (its strands split by `offsets`), as hairFor would make
 * them, with their `pigments` where the lines have them; strands off the
 * stride are not drawn there. Clears the marks.
 */
function patchSubset(lines: LineSegments, offsets: Uint32Array, source: { points: Float32Array; offsets: Uint32Array }, dirty: Uint8Array, stride: number, subdivisions: number, pigments: Float32Array | null): void {
  const g = lines.geometry, pos = g.getAttribute('position').array as Float32Array;
  const pigment = pigments && g.getAttribute('pigment') as BufferAttribute | undefined;
  const src = source.points, so = source.offsets;
  // Runs of dirty strands on the stride are runs of the subset too: one upload range each.
  for (let j = 0, count = offsets.length - 1; j < count; j++) {
    if (!dirty[j * stride]) continue;
    const j0 = j;
    for (; j < count && dirty[j * stride]; j++) {
      const s = j * stride;
      if (subdivisions > 1) subdivideStrands(pos, offsets[j], src, so, s, s + 1, subdivisions);
      // With every strand drawn as it is, the geometry holds the source array itself.
      else if (pos !== src) pos.set(src.subarray(so[s] * 3, so[s + 1] * 3), offsets[j] * 3);
    }
    strandsMoved(g, offsets, j0, j);
    if (pigment) {
      strandPigmentsOnPoints(pigment.array as Uint16Array, offsets, pigments!, stride, j0, j);
      pigment.addUpdateRange(offsets[j0] * PIGMENT_STRIDE, (offsets[j] - offsets[j0]) * PIGMENT_STRIDE);
      pigment.needsUpdate = true;
    }
  }
  dirty.fill(0);
}

function flipRows(p: Uint8Array, w: number, h: number): Uint8Array {
  const out = new Uint8Array(p.length), row = w * 4;
  for (let y = 0; y < h; y++) out.set(p.subarray((h - 1 - y) * row, (h - y) * row), y * row);
  return out;
}

type Lit = { light: RenderSettings['lights'][number]; maps: LightMaps | null }[];

const materials = new Map<string, ShaderMaterial>();

/**
 * The head's or the hair's shading for these lights. GLSL is generated per light
 * (so samplers are indexed by constants) and compiled once per light setup.
 */
type Shaded = 'head' | 'hair' | 'pigmented hair';

function shadedMaterial(lit: Lit, s: RenderSettings, what: Shaded): ShaderMaterial {
  const key = what + lit.map((l) => (l.maps ? 's' : 'n')).join('');
  let material = materials.get(key);
  if (!material) { material = buildMaterial(lit, what); materials.set(key, material); }
  const u = material.uniforms;
  u.hairBase.value.set(...s.hairBase); u.hairTip.value.set(...s.hairTip); u.specularColor.value.set(...s.specular);
  u.shininess.value = s.shininess; u.reflectance.value = s.reflect; u.transmittance.value = s.transmit; u.tipWidth.value = s.tipWidth;
  // A line is one pixel of the supersampled image: it keeps the share of its fragments that makes the strand strandWidth output pixels wide.
  u.coverage.value = Math.min(1, s.strandWidth * s.filter);
  lit.forEach(({ light, maps }, i) => {
    u[`lightDir${i}`].value.set(...light.direction).normalize();
    u[`lightColor${i}`].value.set(...light.color).multiplyScalar(light.intensity);
    if (maps) bindLightMaps(u, i, maps);
  });
  return material;
}

/**
 * GLSL: the colour of a mass of fibres of the strand's pigment (its `pigment`
 * attribute, as packPigments packs it) at `along`, as hair-colour.ts's
 * pointColours gives each point of the quick lines.
 */
const PIGMENT_COLOUR_GLSL = /* glsl */ `
      in vec4 pigment;
      vec3 pigmentColour(vec4 p, float t) {
        float q = -log(max(1.0 - mix(p.x, p.z, t), 1e-4));
        vec3 sigma = q * mix(vec3(${EUMELANIN_ABSORPTION.join(', ')}), vec3(${PHEOMELANIN_ABSORPTION.join(', ')}), mix(p.y, p.w, t));
        return exp(-sqrt(sigma) * ${chiangColourFactor(COLOUR_RADIAL_ROUGHNESS)});
      }`;

function buildMaterial(lit: Lit, what: Shaded): ShaderMaterial {
  const uniforms: Record<string, { value: unknown }> = {
    hairBase: { value: new Vector3() }, hairTip: { value: new Vector3() }, specularColor: { value: new Vector3() },
    shininess: { value: 1 }, reflectance: { value: 1 }, transmittance: { value: 0 }, tipWidth: { value: 1 }, coverage: { value: 1 },
  };
  const chunks: string[] = [];
  const terms: string[] = [];
  lit.forEach(({ maps }, i) => {
    uniforms[`lightDir${i}`] = { value: new Vector3() };
    uniforms[`lightColor${i}`] = { value: new Vector3() };
    chunks.push(`uniform vec3 lightDir${i};\nuniform vec3 lightColor${i};`);
    if (maps) chunks.push(transmittanceChunk(i));
    const shadow = maps ? `transmittance${i}(world, ${SURFACE_BIAS.toFixed(4)})` : '1.0';
    terms.push(what !== 'head'
      ? `c += lightColor${i} * ${shadow} * goldman(T, lightDir${i}, E, base);`
      : `c += lightColor${i} * ${shadow} * albedo * max(dot(N, lightDir${i}), 0.0);`);
  });
  if (what === 'head') {
    return new ShaderMaterial({
      glslVersion: GLSL3, uniforms,
      vertexShader: /* glsl */ `
        out vec3 vWorld; out vec3 vNormal;
        void main() { vWorld = position; vNormal = normal; gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0); }`,
      fragmentShader: /* glsl */ `
        in vec3 vWorld; in vec3 vNormal; out vec4 color;
        ${chunks.join('\n')}
        void main() {
          vec3 N = normalize(vNormal), world = vWorld + N * 0.05;
          vec3 albedo = vec3(${HEAD_ALBEDO.join(', ')});
          vec3 c = albedo * ${AMBIENT.toFixed(3)};
          ${terms.join('\n          ')}
          color = vec4(c, 1.0);
        }`,
    });
  }
  return new ShaderMaterial({
    glslVersion: GLSL3, uniforms,
    vertexShader: /* glsl */ `
      in vec3 tangent; in float along; in float seed;
      out vec3 vColor; out float vAlong; out float vSeed;
      uniform vec3 hairBase, hairTip, specularColor;
      uniform float shininess, reflectance, transmittance;
      ${what === 'pigmented hair' ? PIGMENT_COLOUR_GLSL : ''}
      ${chunks.join('\n')}
      // Goldman 1997: Kajiya-Kay diffuse and specular, attenuated by the side the light comes from.
      vec3 goldman(vec3 T, vec3 L, vec3 E, vec3 base) {
        float tl = dot(T, L), te = dot(T, E);
        float sinTL = sqrt(max(0.0, 1.0 - tl * tl)), sinTE = sqrt(max(0.0, 1.0 - te * te));
        float spec = pow(max(0.0, sinTL * sinTE - tl * te), shininess);
        vec3 a = cross(T, L), b = cross(T, E);
        float kappa = clamp(dot(a, b) / max(1e-6, length(a) * length(b)), -1.0, 1.0);
        float fdir = 0.5 * (1.0 + kappa) * reflectance + 0.5 * (1.0 - kappa) * transmittance;
        return fdir * (base * sinTL + specularColor * spec);
      }
      void main() {
        vec3 world = position;
        vec3 T = normalize(tangent), E = normalize(cameraPosition - world);
        vec3 base = ${what === 'pigmented hair' ? 'pigmentColour(pigment, along)' : 'mix(hairBase, hairTip, along)'};
        vec3 c = base * ${AMBIENT.toFixed(3)};
        ${terms.join('\n        ')}
        vColor = c; vAlong = along; vSeed = seed;
        gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
      }`,
    fragmentShader: /* glsl */ `
      in vec3 vColor; in float vAlong; in float vSeed; out vec4 color;
      uniform float tipWidth, coverage;
      // An integer hash (Jarzynski and Olano's pcg3d): exact on every GPU, unlike sin() of large pixel coordinates.
      uvec3 pcg3d(uvec3 v) {
        v = v * 1664525u + 1013904223u;
        v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
        v ^= v >> 16u;
        v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
        return v;
      }
      void main() {
        // Thinner than a pixel, and thinner toward the tip: a stable share of the strand's pixels is left out.
        float width = coverage * mix(1.0, tipWidth, vAlong);
        if (float(pcg3d(uvec3(uvec2(gl_FragCoord.xy), floatBitsToUint(vSeed))).x) / 4294967296.0 > width) discard;
        color = vec4(max(vColor, vec3(0.0)), 1.0);
      }`,
  });
}

const compositeMaterial = new ShaderMaterial({
  glslVersion: GLSL3,
  uniforms: { hair: { value: null }, head: { value: null }, factor: { value: 1 } },
  vertexShader: 'void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }',
  fragmentShader: /* glsl */ `
    uniform sampler2D hair, head;
    uniform int factor;
    ${DISPLAY}
    out vec4 color;
    void main() {
      ivec2 p = ivec2(gl_FragCoord.xy);
      vec4 sum = vec4(0.0);
      for (int y = 0; y < 4; y++) for (int x = 0; x < 4; x++) {
        if (x < factor && y < factor) { vec4 h = texelFetch(hair, p * factor + ivec2(x, y), 0); sum += vec4(h.rgb * h.a, h.a); }
      }
      sum /= float(factor * factor);
      vec3 under = texelFetch(head, p, 0).rgb;
      color = vec4(display(sum.rgb + under * (1.0 - sum.a)), 1.0);
    }`,
  depthTest: false, depthWrite: false,
});
const quadScene = new Scene();
quadScene.add(new Mesh(new PlaneGeometry(2, 2), compositeMaterial));
const quadCamera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);
