/**
 * The hair patch test's page (test/render/hair-patch.test.ts), served from the
 * sources by Vite: the renderer given some strands by HairRenderer.patchHair
 * against a fresh renderer given the patched hair whole, on the mannequin.
 */
import { WebGLRenderer } from 'three';
import { createMannequin } from '../../src/core/mannequin.ts';
import { meshBounds } from '../../src/core/head-mesh.ts';
import { HairRenderer } from '../../src/render/hair-renderer.ts';
import { FINAL, resolveRenderSettings, type RenderSettings } from '../../src/render/render-settings.ts';
import { RenderedShading } from '../../src/app/viewport/rendered-shading.ts';
import type { HairMessage, HairPatchMessage } from '../../src/editor/editor-protocol.ts';

export interface PatchCase {
  strands: number;
  subdivisions: number;
  detail: number;
  /** (first strand, count) runs moved, in several patches (see run). */
  runs: number[];
}
/** A stroke of `samples` patches through the rendered shading, as the view gives them: sample k moves run k mod the runs' count. */
export interface ShadingCase { strands: number; runs: number[]; samples: number }
export interface PatchResult {
  /** Pixels (of width x height) where the patched renderer differs from the fresh one, and where the unpatched hair differs from it. */
  patchedVsFresh: number;
  unpatchedVsFresh: number;
  /** The same after patches that were refused. */
  refusedVsFresh: number;
  refusals: string[];
  pixels: number;
}

const POINTS = 10;
const gl = new WebGLRenderer({ antialias: false });
const head = createMannequin();
const [x0, y0, z0, x1, y1, z1] = meshBounds(head.positions);

/** Strands of POINTS points rooted on a cap over the head, falling outward and down. */
function hair(n: number): { points: Float32Array; offsets: Uint32Array } {
  const points = new Float32Array(n * POINTS * 3), offsets = new Uint32Array(n + 1);
  const c = [(x0 + x1) / 2, y0 + (y1 - y0) * 0.8, (z0 + z1) / 2], r = (x1 - x0) * 0.3;
  for (let s = 0; s < n; s++) {
    // A golden-angle spiral over the cap: evenly spread, the same every time.
    const u = (s + 0.5) / n, phi = s * 2.399963, cos = 1 - 0.9 * u, sin = Math.sqrt(1 - cos * cos);
    const d = [sin * Math.cos(phi), cos, sin * Math.sin(phi)];
    for (let i = 0; i < POINTS; i++) {
      const k = (s * POINTS + i) * 3, t = i * 1.6;
      points[k] = c[0] + d[0] * (r + t);
      points[k + 1] = c[1] + d[1] * r - 0.05 * t * t;
      points[k + 2] = c[2] + d[2] * (r + t);
    }
    offsets[s + 1] = offsets[s] + POINTS;
  }
  return { points, offsets };
}

/** The strands of `runs` swung sideways and lifted, more toward the tip (roots stay). */
function moved(h: { points: Float32Array; offsets: Uint32Array }, runs: number[], amount: number): Float32Array {
  const out = h.points.slice();
  for (let k = 0; k < runs.length; k += 2) {
    for (let s = runs[k]; s < runs[k] + runs[k + 1]; s++) {
      for (let i = h.offsets[s] + 1; i < h.offsets[s + 1]; i++) {
        const f = amount * (i - h.offsets[s]) / POINTS;
        out[i * 3] += 4 * f; out[i * 3 + 1] += 3 * f; out[i * 3 + 2] -= 2 * f;
      }
    }
  }
  return out;
}

/** The points of `runs`, one after another, as a HairPatchMessage carries them. */
function pointsOf(points: Float32Array, offsets: Uint32Array, runs: number[]): Float32Array {
  const parts: Float32Array[] = [];
  for (let k = 0; k < runs.length; k += 2) parts.push(points.subarray(offsets[runs[k]] * 3, offsets[runs[k] + runs[k + 1]] * 3));
  const out = new Float32Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const p of parts) { out.set(p, at); at += p.length; }
  return out;
}

function differing(a: Uint8Array, b: Uint8Array): number {
  let n = 0;
  for (let i = 0; i < a.length; i += 4) if (a[i] !== b[i] || a[i + 1] !== b[i + 1] || a[i + 2] !== b[i + 2] || a[i + 3] !== b[i + 3]) n++;
  return n;
}

function renderer(points: Float32Array, offsets: Uint32Array): HairRenderer {
  const r = new HairRenderer(gl);
  r.setHead(head);
  r.setHair(points, offsets);
  return r;
}

const settingsOf = (subdivisions: number, detail: number): RenderSettings =>
  resolveRenderSettings({ width: 160, height: 160, filter: 2, shadowSize: 512, subdivisions, detail }, FINAL);

function run(c: PatchCase): PatchResult {
  const settings = settingsOf(c.subdivisions, c.detail);
  const h = hair(c.strands), target = moved(h, c.runs, 1);
  const patched = renderer(h.points.slice(), h.offsets);
  const unpatched = patched.render(settings).pixels;
  // Drawn once somewhere else; then, before the next draw, moved twice more: the later patch of a strand wins.
  patched.patchHair(Uint32Array.from(c.runs), pointsOf(moved(h, c.runs, -0.5), h.offsets, c.runs));
  patched.render(settings);
  patched.patchHair(Uint32Array.from(c.runs), pointsOf(moved(h, c.runs, 0.3), h.offsets, c.runs));
  const first = c.runs.slice(0, 2);
  patched.patchHair(Uint32Array.from(first), pointsOf(target, h.offsets, first));
  patched.patchHair(Uint32Array.from(c.runs.slice(2)), pointsOf(target, h.offsets, c.runs.slice(2)));
  const image = patched.render(settings).pixels;
  const fresh = renderer(target, h.offsets);
  const want = fresh.render(settings).pixels;
  fresh.dispose();
  // Patches that do not fit the hair are refused whole.
  const refusals: string[] = [];
  const refuse = (strands: number[], points: Float32Array) => {
    try { patched.patchHair(Uint32Array.from(strands), points); } catch (e) { refusals.push((e as Error).message); }
  };
  refuse([0, 2, c.strands - 1, 2], new Float32Array(4 * POINTS * 3));
  refuse([0, 2], new Float32Array(2 * POINTS * 3 - 3));
  refuse([0, 2, 5], new Float32Array(2 * POINTS * 3));
  const after = patched.render(settings).pixels;
  patched.dispose();
  return {
    patchedVsFresh: differing(image, want), unpatchedVsFresh: differing(unpatched, want), refusedVsFresh: differing(after, want),
    refusals, pixels: settings.width * settings.height,
  };
}

/** Pixels where the rendered shading's renderer, after a stroke's patches and a sync, differs from a fresh renderer given the stroke's hair. */
function shading(c: ShadingCase): { patchedVsFresh: number; unpatchedVsFresh: number } {
  const settings = settingsOf(2, 1 / 3);
  const h = hair(c.strands);
  // The view's hair: the patches are written into it before the shading is told (see HairDrawables.patch).
  const view = { points: h.points.slice(), offsets: h.offsets } as HairMessage;
  const rendered = new RenderedShading(gl);
  rendered.setHead(head);
  rendered.setHair(view.points, view.offsets);
  const unpatched = rendered.sync().render(settings).pixels;
  for (let k = 0; k < c.samples; k++) {
    const run = c.runs.slice((2 * k) % c.runs.length, (2 * k) % c.runs.length + 2);
    const points = pointsOf(moved(h, run, (k + 1) / c.samples), h.offsets, run);
    view.points.set(points, h.offsets[run[0]] * 3);
    rendered.patch(view, { type: 'hairPatch', strands: Uint32Array.from(run), points } as HairPatchMessage);
  }
  const image = rendered.sync().render(settings).pixels;
  rendered.sync().dispose();
  const fresh = renderer(view.points.slice(), h.offsets);
  const want = fresh.render(settings).pixels;
  fresh.dispose();
  return { patchedVsFresh: differing(image, want), unpatchedVsFresh: differing(unpatched, want) };
}

/**
 * The whole hair again in the same layout (a stroke's end, an undo): the strands
 * that differ are taken, and giving it again unchanged changes nothing. The
 * renderer keeps copies: the caller's arrays are scribbled on after each setHair.
 */
function replaced(c: PatchCase): { patchedVsFresh: number; unpatchedVsFresh: number; givenVsOriginal: number } {
  const settings = settingsOf(c.subdivisions, c.detail);
  const h = hair(c.strands);
  const given = h.points.slice();
  const r = renderer(given, h.offsets);
  given.fill(100);
  const unpatched = r.render(settings).pixels;
  const original = renderer(h.points, h.offsets);
  const givenVsOriginal = differing(unpatched, original.render(settings).pixels);
  original.dispose();
  const target = moved(h, c.runs, 1);
  r.setHair(target, h.offsets);
  const again = target.slice();
  target.fill(100);
  r.render(settings);
  r.setHair(again, h.offsets);
  const image = r.render(settings).pixels;
  r.dispose();
  const fresh = renderer(again, h.offsets);
  const want = fresh.render(settings).pixels;
  fresh.dispose();
  return { patchedVsFresh: differing(image, want), unpatchedVsFresh: differing(unpatched, want), givenVsOriginal };
}

(window as unknown as { coifPatch: unknown }).coifPatch = { run, shading, replaced };
(window as unknown as { coifPatchReady: boolean }).coifPatchReady = true;
