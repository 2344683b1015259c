/**
 * A page that only renders: `coif render` and the render tests drive it in
 * headless Chromium through `window.coifRender.render(request)`, which grows the
 * hair (or replays a style document) on the mannequin and returns the image,
 * drawn by the engine asked for: WebGPU splatting or the WebGL2 rasteriser,
 * each strand in its own pigment where the groom has a colour.
 */
import { WebGLRenderer } from 'three';
import { createMannequin } from '../core/mannequin.ts';
import { hairAreaCm2 } from '../core/hair-area.ts';
import { prepareHead, type HairModel } from '../core/hair-model.ts';
import { growDrapedHair } from '../physics/grown-hair.ts';
import { resolveParams } from '../core/params.ts';
import { checkHairColour, parseStyleDocument } from '../style/read-style.ts';
import { strandPigments, type HairColour, type StrandPigments } from '../core/hair-colour.ts';
import { styleColourOver, withStyleColour } from '../render/colour-settings.ts';
import { StyleSession } from '../style/style-session.ts';
import { HairRenderer, type RenderResult } from '../render/hair-renderer.ts';
import { WebGpuHairRenderer } from '../render/webgpu/webgpu-renderer.ts';
import { requestRenderDevice } from '../render/webgpu/gpu-device.ts';
import { FINAL, INTERACTIVE, LIGHT_PRESETS, RenderSettingsError, resolveRenderSettings, type RenderSettings } from '../render/render-settings.ts';
import type { RenderRequest } from '../render/render-request.ts';
import type { HeadMesh } from '../core/head-mesh.ts';

/** What an engine is to this page: the two renderers behind one face. */
interface Engine {
  name: 'webgpu' | 'webgl';
  setHead(head: HeadMesh | null): void;
  setHair(points: Float32Array, offsets: Uint32Array, pigments: StrandPigments | null): void;
  invalidateLightMaps(): void;
  render(settings: RenderSettings, sync: boolean): Promise<RenderResult>;
  /** The scene it holds: hair key and head shown. */
  shown: string;
}

const mannequin = createMannequin();
let prepared = prepareHead(mannequin, 256);
let loaded = '';
let model: HairModel | null = null;
let strands: { points: Float32Array; offsets: Uint32Array } = { points: new Float32Array(0), offsets: new Uint32Array(1) };
/** The loaded style document's colour, if it has one. */
let documentColour: HairColour | undefined;

let webgl: Engine | null = null;
function webglEngine(): Engine {
  if (webgl) return webgl;
  const renderer = new HairRenderer(new WebGLRenderer({ antialias: false }));
  webgl = {
    name: 'webgl', shown: '',
    setHead: (h) => renderer.setHead(h), setHair: (p, o, c) => renderer.setHair(p, o, c), invalidateLightMaps: () => renderer.invalidateLightMaps(),
    render: async (s, sync) => renderer.render(s, sync),
  };
  return webgl;
}

/** The WebGPU engine, or null with the reason where the browser gives no adapter. */
let webgpu: Promise<Engine | string> | null = null;
function webgpuEngine(): Promise<Engine | string> {
  webgpu ??= requestRenderDevice().then((device) => {
    if (!device) return 'this browser gives no WebGPU adapter';
    const renderer = new WebGpuHairRenderer(device);
    const engine: Engine = {
      name: 'webgpu', shown: '',
      setHead: (h) => renderer.setHead(h), setHair: (p, o, c) => renderer.setHair(p, o, c), invalidateLightMaps: () => renderer.invalidateLightMaps(),
      render: (s, sync) => renderer.render(s, sync),
    };
    // A lost device (a crashed GPU process) is gone for good: the next request starts again.
    void device.lost.then(() => { webgpu = null; });
    return engine;
  }, (e: Error) => `WebGPU did not start: ${e.message}`);
  return webgpu;
}

function hairFor(req: RenderRequest): HairModel | null {
  if (req.strands) {
    strands = { points: new Float32Array(fromBase64(req.strands.points).buffer), offsets: new Uint32Array(fromBase64(req.strands.offsets).buffer) };
    loaded = `strands ${req.strands.points.length} ${hashText(req.strands.points)}`;
    model = null;
    documentColour = undefined;
    return null;
  }
  const key = JSON.stringify([req.hairs, req.style?.name, req.style?.text, req.imported?.points.length]);
  if (model && key === loaded) return model;
  if (req.style) {
    const doc = parseStyleDocument(req.style.text, req.style.name);
    const params = req.hairs ? resolveParams({ density: densityFor(req.hairs) }, doc.params) : doc.params;
    if (prepared.bufferResolution !== params.collisionResolution) prepared = prepareHead(mannequin, params.collisionResolution);
    const imported = doc.hair && req.imported ? { ref: doc.hair, strands: { points: new Float32Array(fromBase64(req.imported.points).buffer), offsets: new Uint32Array(fromBase64(req.imported.offsets).buffer) } } : undefined;
    model = StyleSession.replay(prepared, { ...doc, params }, { limit: 1, strandBudget: 0 }, imported).shownModel();
    documentColour = doc.colour;
  } else {
    documentColour = undefined;
    const params = resolveParams(req.hairs ? { density: densityFor(req.hairs) } : {});
    if (prepared.bufferResolution !== params.collisionResolution) prepared = prepareHead(mannequin, params.collisionResolution);
    model = growDrapedHair(prepared, params).model;
  }
  loaded = key;
  strands = { points: model.strands.positions(), offsets: model.strands.offsets() };
  return model;
}

let given: { key: string; mesh: HeadMesh } | null = null;

/** The head a request draws: its own (kept while the next asks for the same) or the mannequin. */
function headFor(req: RenderRequest): { key: string; mesh: HeadMesh } {
  if (!req.head) return { key: 'mannequin', mesh: mannequin };
  const key = `head ${req.head.positions.length} ${hashText(req.head.positions)} ${hashText(req.head.indices)}`;
  if (given?.key !== key) {
    const bytes = (text: string) => fromBase64(text).buffer;
    given = { key, mesh: { name: 'head', positions: new Float32Array(bytes(req.head.positions)), normals: new Float32Array(bytes(req.head.normals)), indices: new Uint32Array(bytes(req.head.indices)) } };
  }
  return given;
}

/** A short fingerprint of a long text (test scenes are told apart by it). */
function hashText(text: string): number {
  let h = 2166136261;
  for (let i = 0; i < text.length; i++) h = Math.imul(h ^ text.charCodeAt(i), 16777619);
  return h >>> 0;
}

/** Pores per cm² for about `hairs` strands, within the density's range. */
function densityFor(hairs: number): number {
  return Math.max(1, Math.min(1000, hairs / hairAreaCm2(mannequin, prepared.hairArea)));
}

function fromBase64(text: string): Uint8Array {
  const s = atob(text), out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out;
}

function toBase64(bytes: Uint8Array): string {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

/** Draws the page's scene with `engine`, giving it the hair (each strand in `colour`, if any) and head first where it holds another. */
async function drawWith(engine: Engine, req: RenderRequest, settings: RenderSettings, colour: HairColour | undefined): Promise<RenderResult> {
  const head = req.noHead ? null : headFor(req);
  const shown = `${loaded} ${head ? head.key : 'no head'} ${req.bald ? 'bald' : `hair ${colour ? hashText(JSON.stringify(colour)) : 'uniform'}`}`;
  if (engine.shown !== shown) {
    engine.setHead(head ? head.mesh : null);
    if (req.bald) engine.setHair(new Float32Array(0), new Uint32Array(1), null);
    else engine.setHair(strands.points, strands.offsets, colour ? strandPigments(colour, strands.points, strands.offsets) : null);
    engine.shown = shown;
  }
  if (req.freshMaps) engine.invalidateLightMaps();
  return engine.render(settings, req.timePasses ?? false);
}

(window as unknown as { coifRender: unknown }).coifRender = {
  async render(req: RenderRequest) {
    const base = req.preset === 'interactive' ? INTERACTIVE : FINAL;
    if (req.lights !== undefined && !(req.lights in LIGHT_PRESETS)) {
      throw new RenderSettingsError('lights', `unknown preset "${req.lights}" (presets: ${Object.keys(LIGHT_PRESETS).join(', ')})`);
    }
    const asked = req.settings ?? {};
    const given = req.colour === undefined ? undefined : checkHairColour(req.colour);
    const t = performance.now();
    const m = hairFor(req);
    const modelMs = performance.now() - t;
    // The groom's colour where the request gives none of its own: its root and tip in the settings, each strand's pigment with the hair.
    const colour = styleColourOver(asked, given ?? documentColour);
    const settings = resolveRenderSettings({ ...(req.lights ? { lights: LIGHT_PRESETS[req.lights] } : {}), ...withStyleColour(asked, colour) }, base);
    const notices: string[] = [];
    const wanted = req.engine ?? 'webgl';
    let image: RenderResult | null = null;
    let engine: Engine = webglEngine();
    if (wanted !== 'webgl') {
      const gpu = await webgpuEngine();
      if (typeof gpu === 'string') {
        notices.push(`${gpu}: drawing with WebGL2`);
      } else {
        try {
          image = await drawWith(gpu, req, settings, colour);
          engine = gpu;
        } catch (e) {
          // A bad setting is the user's to fix, whichever engine draws.
          if (e instanceof RenderSettingsError) throw e;
          notices.push(`the WebGPU engine failed (${(e as Error).message}): drawing with WebGL2`);
          gpu.shown = '';
        }
      }
    }
    image ??= await drawWith(engine, req, settings, colour);
    return {
      width: image.width, height: image.height, pixels: toBase64(image.pixels), passes: image.passes, engine: engine.name, notices,
      strands: m ? m.strands.strandCount : strands.offsets.length - 1, segments: m ? m.strands.pointCount - m.strands.strandCount : strands.points.length / 3 - (strands.offsets.length - 1), modelMs,
    };
  },
};
(window as unknown as { coifRenderReady: boolean }).coifRenderReady = true;
