/**
 * The second render engine: the paper's §5 stages as WebGPU passes, with the
 * hair splatted in compute at its real width (see README.md for the passes).
 * The same settings and the same result as the WebGL2 engine (`HairRenderer`),
 * but asynchronous: `render` resolves once the pixels are read back.
 */
import type { HeadMesh } from '../../core/head-mesh.ts';
import { checkStrandPigments, packPigments, type StrandPigments } from '../../core/hair-colour.ts';
import { ROOT_WIDTH_CM } from '../../io/strand-export.ts';
import { hairShadingFromSettings, packHairShading } from '../hair-bsdf.ts';
import type { PassTime, RenderResult } from '../hair-renderer.ts';
import { RenderSettingsError, type RenderSettings } from '../render-settings.ts';
import { DeepOpacityMaps } from './deep-opacity-maps.ts';
import { FrameTargets } from './frame-targets.ts';
import { bufferWith, shaderErrors } from './gpu-device.ts';
import { HairPass, oitBytes, uploadStrands, type CameraHair, type GpuStrands } from './hair-pass.ts';
import { DepthOnly, HeadShading, uploadHead, type HeadGeometry } from './head-pass.ts';
import { undisplay } from '../render-look.ts';
import { ResolvePass } from './resolve-pass.ts';
import { packScene, type SceneLight } from './scene-uniforms.ts';
import { boundingSphere, colorSources, packStrands, strandPigmentsBuffer } from './strand-buffers.ts';
import { packSplatView } from './strand-splat-wgsl.ts';
import { cameraView, lightView } from './views.ts';

/** Strands drawn into the light maps at most: beyond it a regular subset, each strand as wide as those it stands for. */
const MAP_STRANDS = 20_000;

export class WebGpuHairRenderer {
  private head: HeadGeometry | null = null;
  private headPositions: Float32Array | null = null;
  private hairSource: { points: Float32Array; offsets: Uint32Array } | null = null;
  /** Each source strand's pigment (packPigments), or null: the hair is the settings' colour. */
  private hairPigments: Float32Array | null = null;
  private hair: { gpu: CameraHair; subdivisions: number; stride: number } | null = null;
  private mapHair: { gpu: GpuStrands; stride: number } | null = null;
  private bounds: [number, number, number, number] | null = null;
  private maps: DeepOpacityMaps | null = null;
  /** Bumped when the head or the hair changes: light maps made before are stale. */
  private sceneVersion = 0;
  private readonly depthOnly: DepthOnly;
  private readonly headShading: HeadShading;
  private readonly hairPass: HairPass;
  private readonly resolve: ResolvePass;
  private readonly targets: FrameTargets;

  constructor(readonly device: GPUDevice) {
    this.depthOnly = new DepthOnly(device);
    this.headShading = new HeadShading(device);
    this.hairPass = new HairPass(device);
    this.resolve = new ResolvePass(device);
    this.targets = new FrameTargets(device);
  }

  setHead(head: HeadMesh | null): void {
    this.sceneVersion++;
    this.bounds = null;
    this.destroyHead();
    this.headPositions = head?.positions ?? null;
    if (head) this.head = uploadHead(this.device, head);
  }

  /** The hair (head frame, cm) and each strand's pigment (as HairRenderer.setHair takes them; null: the settings' colour). */
  setHair(points: Float32Array, offsets: Uint32Array, pigments: StrandPigments | null = null): void {
    if (pigments) checkStrandPigments(pigments, offsets.length - 1);
    this.sceneVersion++;
    this.bounds = null;
    this.hairSource = { points, offsets };
    this.hairPigments = pigments && packPigments(pigments);
    this.destroyHair();
  }

  /** Makes the next render redraw the light maps (benchmarks of a first frame). */
  invalidateLightMaps(): void {
    this.sceneVersion++;
  }

  /** Renders one image; `sync` waits for each pass so that its time is its own (for benchmarks). */
  async render(settings: RenderSettings, sync = false): Promise<RenderResult> {
    const device = this.device;
    const W = settings.width, H = settings.height, f = settings.filter;
    const SW = W * f, SH = H * f;
    if (oitBytes(W, H) > device.limits.maxStorageBufferBindingSize || Math.max(SW, SH) > device.limits.maxTextureDimension2D) {
      throw new RenderSettingsError('filter', `size × filter is ${Math.max(SW, SH)} pixels a side, more than this GPU's WebGPU limits allow; use a smaller size or filter`);
    }
    device.pushErrorScope('out-of-memory');
    device.pushErrorScope('validation');
    const transient: (GPUBuffer | GPUTexture)[] = [];
    const outcome = await this.draw(settings, sync, transient).then((r) => ({ r }), (e: unknown) => ({ e }));
    const validation = await device.popErrorScope();
    const memory = await device.popErrorScope();
    for (const r of transient) r.destroy();
    // WebGPU reports a mistake of ours as an error scope's error, not as an exception.
    const error = validation ?? memory;
    if (error) throw new Error(`WebGPU: ${[...await shaderErrors(), error.message.split('\n')[0]].join('; ')}`);
    if ('e' in outcome) throw outcome.e;
    return outcome.r;
  }

  private async draw(settings: RenderSettings, sync: boolean, transient: (GPUBuffer | GPUTexture)[]): Promise<RenderResult> {
    const device = this.device;
    const W = settings.width, H = settings.height, f = settings.filter;
    const SW = W * f, SH = H * f;
    const passes: PassTime[] = [];
    let t = performance.now();
    const mark = async (pass: string, encoder: GPUCommandEncoder | null) => {
      if (encoder) device.queue.submit([encoder.finish()]);
      if (sync && encoder) await device.queue.onSubmittedWorkDone();
      const now = performance.now();
      passes.push({ pass, ms: now - t });
      t = now;
    };
    const stride = Math.max(1, Math.round(1 / settings.detail));
    const hair = this.hairFor(settings.subdivisions, stride);
    const mapHair = this.lightHair();
    const bounds = this.bounds ??= boundingSphere([
      ...(this.headPositions ? [{ data: this.headPositions, stride: 3 }] : []),
      ...(this.hairSource ? [{ data: this.hairSource.points, stride: 3 }] : []),
    ]);
    await mark('geometry', null);
    const uniform = (data: ArrayBufferView, label: string) => {
      const b = bufferWith(device, data, GPUBufferUsage.UNIFORM, label);
      transient.push(b);
      return b;
    };

    // 1. Deep opacity maps for each light that casts shadows (kept while the scene and the light stay).
    const shadowing = settings.shadows ? settings.lights.map((l, i) => (l.shadows ? i : -1)).filter((i) => i >= 0) : [];
    if (!this.maps || this.maps.size !== settings.shadowSize || this.maps.count < shadowing.length) {
      this.maps?.destroy();
      this.maps = new DeepOpacityMaps(device, settings.shadowSize, shadowing.length, this.depthOnly);
    }
    const maps = this.maps;
    let encoder = device.createCommandEncoder({ label: 'light maps' });
    const lights: SceneLight[] = settings.lights.map((light, i) => {
      const k = shadowing.indexOf(i);
      if (k < 0) return { settings: light, map: -1, view: null, layers: [1, 1, 1] };
      const view = lightView(light.direction, bounds, maps.size);
      const key = `${this.sceneVersion} ${light.direction.join(',')} ${settings.tipWidth}`;
      if (maps.keys[k] !== key) {
        maps.record(encoder, k, view, this.head, mapHair?.gpu ?? null, ROOT_WIDTH_CM * (mapHair?.stride ?? 1), settings.tipWidth);
        maps.keys[k] = key;
      }
      return { settings: light, map: k, view, layers: DeepOpacityMaps.layerEnds(view) };
    });
    await mark('light maps', encoder);

    // 2. The head: its colour at output size, its depth at sample size.
    const camera = cameraView(settings, SW, SH);
    const background = settings.background.map(undisplay);
    const scene = uniform(new Uint8Array(packScene(settings, camera, lights)), 'scene');
    const texture = this.targets.texture.bind(this.targets);
    const headColor = texture('head colour', W, H, 'rgba16float');
    const headDepth = texture('head depth, sample size', SW, SH, 'depth32float', GPUTextureUsage.COPY_SRC);
    encoder = device.createCommandEncoder({ label: 'head' });
    // The filter's samples anti-alias the head's edge (multisampled: WebGPU has 1 or 4 samples a pixel).
    const headTarget = f === 1
      ? { color: headColor.createView(), depth: texture('head depth', W, H, 'depth32float').createView(), samples: 1 as const }
      : { color: texture('head colour, 4 samples', W, H, 'rgba16float', 0, 4).createView(), depth: texture('head depth, 4 samples', W, H, 'depth32float', 0, 4).createView(), samples: 4 as const, resolved: headColor.createView() };
    this.headShading.record(encoder, headTarget, scene, maps, this.head, background);
    this.depthOnly.record(encoder, headDepth.createView(), camera.viewProj, this.head);
    // The splat reads the head's depth as a buffer (rows padded to WebGPU's 256-byte copy alignment).
    const depthRow = Math.ceil(SW / 64) * 64;
    const headDepthBuffer = this.targets.buffer('head depth, sample size, as a buffer', depthRow * SH * 4, GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST);
    encoder.copyTextureToBuffer({ texture: headDepth, aspect: 'depth-only' }, { buffer: headDepthBuffer, bytesPerRow: depthRow * 4 }, [SW, SH]);
    await mark('head', encoder);

    // 3. The hair at sample size, behind the head.
    const sums = this.targets.buffer('OIT sums', oitBytes(W, H), GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST);
    encoder = device.createCommandEncoder({ label: 'hair' });
    if (hair) {
      const c = bounds;
      const nearCm = Math.max(0, Math.hypot(camera.eye[0] - c[0], camera.eye[1] - c[1], camera.eye[2] - c[2]) - c[3]);
      // A subset of the strands stands for all: each is as wide as the strands it stands for together.
      // The splat walks the output pixels (its coverage is analytic); the filter's samples are the head's.
      const splatView = uniform(new Uint8Array(packSplatView(camera.viewProj, W, H, 0, camera.pixelsPerCm / f, ROOT_WIDTH_CM * stride, settings.tipWidth, nearCm, f)), 'camera splat view');
      const shading = uniform(packHairShading(hairShadingFromSettings(settings)), 'hair shading');
      const head = { samples: headDepthBuffer, size: uniform(new Uint32Array([W, H, f, depthRow]), 'head depth size'), width: W, height: H };
      this.hairPass.record(encoder, hair.gpu, scene, shading, maps, splatView, head, sums);
    } else {
      encoder.clearBuffer(sums);
    }
    await mark('hair', encoder);

    // 4. Resolve, filter and read back.
    const pixels = this.targets.buffer('pixels', W * H * 4, GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC);
    const readback = this.targets.buffer('readback', W * H * 4, GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST);
    encoder = device.createCommandEncoder({ label: 'filter' });
    this.resolve.record(encoder, uniform(new Uint32Array([W, H, 0, 0]), 'resolve size'), sums, headColor.createView(), pixels, W, H);
    encoder.copyBufferToBuffer(pixels, 0, readback, 0, W * H * 4);
    device.queue.submit([encoder.finish()]);
    await readback.mapAsync(GPUMapMode.READ);
    const out = new Uint8Array(readback.getMappedRange().slice(0));
    readback.unmap();
    await mark('filter', null);
    return { pixels: out, width: W, height: H, passes };
  }

  /** The hair as drawn: every `stride`-th strand, shaded at its points and drawn as Cardinal splines of `subdivisions` points a segment. */
  private hairFor(subdivisions: number, stride: number): { gpu: CameraHair } | null {
    if (!this.hairSource || this.hairSource.offsets.length < 2) return null;
    if (this.hair?.subdivisions === subdivisions && this.hair.stride === stride) return this.hair;
    this.destroyCameraHair();
    const { points, offsets } = this.hairSource;
    const control = uploadStrands(this.device, packStrands(points, offsets, 1, stride));
    const drawn = subdivisions === 1 ? control : uploadStrands(this.device, packStrands(points, offsets, subdivisions, stride));
    const sources = bufferWith(this.device, colorSources(offsets, subdivisions, stride), GPUBufferUsage.STORAGE, 'hair colour sources');
    const pigments = bufferWith(this.device, strandPigmentsBuffer(this.hairPigments), GPUBufferUsage.STORAGE, 'hair pigment per strand');
    this.hair = { gpu: { control, drawn, colorSources: sources, pigments }, subdivisions, stride };
    return this.hair;
  }

  private destroyCameraHair(): void {
    if (!this.hair) return;
    const { control, drawn, colorSources: sources, pigments } = this.hair.gpu;
    for (const b of new Set([control.points, control.strandOf, control.firsts, drawn.points, drawn.strandOf, drawn.firsts, sources, pigments])) b.destroy();
    this.hair = null;
  }

  /** The hair as the lights see it: straight segments, at most MAP_STRANDS strands. */
  private lightHair(): { gpu: GpuStrands; stride: number } | null {
    if (this.mapHair || !this.hairSource || this.hairSource.offsets.length < 2) return this.mapHair;
    const { points, offsets } = this.hairSource;
    const stride = Math.max(1, Math.round((offsets.length - 1) / MAP_STRANDS));
    this.mapHair = { gpu: uploadStrands(this.device, packStrands(points, offsets, 1, stride)), stride };
    return this.mapHair;
  }

  private destroyHead(): void {
    if (!this.head) return;
    for (const b of [this.head.positions, this.head.normals, this.head.indices]) b.destroy();
    this.head = null;
  }

  private destroyHair(): void {
    this.destroyCameraHair();
    this.mapHair?.gpu.points.destroy();
    this.mapHair?.gpu.strandOf.destroy();
    this.mapHair?.gpu.firsts.destroy();
    this.mapHair = null;
  }

  dispose(): void {
    this.destroyHead();
    this.destroyHair();
    this.maps?.destroy();
    this.hairPass.destroy();
    this.targets.destroy();
    this.device.destroy();
  }
}
