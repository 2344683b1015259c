/**
 * The strand colour patch test's page (test/render/strand-colour-patch.test.ts),
 * served from the sources by Vite: HairRenderer given each strand's pigment,
 * then patches, new pigments or none, against a fresh renderer given the
 * result whole, on a sheet of hair; and the app's rendered shading given the
 * style's colour.
 */
import { WebGLRenderer } from 'three';
import { HairRenderer } from '../../src/render/hair-renderer.ts';
import { FINAL, resolveRenderSettings } from '../../src/render/render-settings.ts';
import { strandPigments, type HairColour, type StrandPigments } from '../../src/core/hair-colour.ts';
import { RenderedShading } from '../../src/app/viewport/rendered-shading.ts';
import type { HairMessage, HairPatchMessage } from '../../src/editor/editor-protocol.ts';

export interface ColourPatchResult {
  /** Pixels where the renderer after the case differs from a fresh one given its end state, and where its start differs from that. */
  changedVsFresh: number;
  startVsFresh: number;
  refusals: string[];
}

const gl = new WebGLRenderer({ antialias: false });
const POINTS = 8;
// Every 3rd strand drawn, 2 points a segment: patches land in a subset that is resampled.
const settings = resolveRenderSettings({
  width: 120, height: 120, filter: 2, shadowSize: 256, subdivisions: 2, detail: 1 / 3,
  camera: { position: [0, 0, 30], target: [0, 0, 0], fov: 30 },
}, FINAL);
const BROWN: HairColour = { melanin: 0.5, redness: 0.2, variation: 0.3, seed: 3 };
/** Brown with a blond-red dab on the roots of the sheet's right side. */
const PAINTED: HairColour = { ...BROWN, paint: [{ centre: [3, 5, 0], radius: 4, melanin: 0.25, redness: 1, strength: 1 }] };

/** A sheet of `n` strands hanging from roots along y = 5 (x from -5 to 5), in rows a little apart in depth. */
function hair(n: number): { points: Float32Array; offsets: Uint32Array } {
  const points = new Float32Array(n * POINTS * 3), offsets = new Uint32Array(n + 1);
  for (let s = 0; s < n; s++) {
    const x = -5 + (10 * ((s * 0.618034) % 1)), z = -(s % 5) * 0.2;
    for (let i = 0; i < POINTS; i++) points.set([x + 0.3 * Math.sin(i + s), 5 - i * 1.4, z], (s * POINTS + i) * 3);
    offsets[s + 1] = offsets[s] + POINTS;
  }
  return { points, offsets };
}

/** The strands of `runs` swung sideways, more toward the tip (roots stay). */
function moved(h: { points: Float32Array; offsets: Uint32Array }, runs: number[]): Float32Array {
  const out = h.points.slice();
  for (let k = 0; k < runs.length; k += 2) {
    for (let s = runs[k]; s < runs[k] + runs[k + 1]; s++) {
      for (let i = h.offsets[s] + 1; i < h.offsets[s + 1]; i++) out[i * 3] += 0.4 * (i - h.offsets[s]);
    }
  }
  return out;
}

/** The points of `runs`, one after another, as patchHair takes them. */
function pointsOf(points: Float32Array, offsets: Uint32Array, runs: number[]): Float32Array {
  const parts: number[] = [];
  for (let k = 0; k < runs.length; k += 2) parts.push(...points.subarray(offsets[runs[k]] * 3, offsets[runs[k] + runs[k + 1]] * 3));
  return Float32Array.from(parts);
}

/** The pigments of the strands of `runs`, one after another; with `into`, those strands of `into` set to them instead (a copy). */
function pigmentsOf(p: StrandPigments, runs: number[], into?: StrandPigments): StrandPigments {
  const keys = ['melanin', 'redness', 'tipMelanin', 'tipRedness'] as const;
  const strands: number[] = [];
  for (let k = 0; k < runs.length; k += 2) for (let s = runs[k]; s < runs[k] + runs[k + 1]; s++) strands.push(s);
  if (into) {
    const out = Object.fromEntries(keys.map((key) => [key, into[key].slice()])) as unknown as StrandPigments;
    for (const s of strands) for (const key of keys) out[key][s] = p[key][s];
    return out;
  }
  return Object.fromEntries(keys.map((key) => [key, Float32Array.from(strands, (s) => p[key][s])])) as unknown as StrandPigments;
}

function differing(a: Uint8Array, b: Uint8Array): number {
  let n = 0;
  for (let i = 0; i < a.length; i += 4) if (a[i] !== b[i] || a[i + 1] !== b[i + 1] || a[i + 2] !== b[i + 2]) n++;
  return n;
}

function freshImage(points: Float32Array, offsets: Uint32Array, pigments: StrandPigments | null): Uint8Array {
  const r = new HairRenderer(gl);
  r.setHair(points, offsets, pigments);
  const image = r.render(settings).pixels;
  r.dispose();
  return image;
}

type Case = 'patch' | 'keep' | 'recolour' | 'uncolour';

/**
 * patch: strands moved by patches that carry their new pigments; keep: moved by
 * patches without, keeping theirs; recolour: the same hair given again with new
 * pigments; uncolour: given again with none. Then patches that do not fit are refused.
 */
function run(what: Case, n: number, runs: number[]): ColourPatchResult {
  const h = hair(n), target = moved(h, runs);
  const brown = strandPigments(BROWN, h.points, h.offsets), painted = strandPigments(PAINTED, h.points, h.offsets);
  const r = new HairRenderer(gl);
  r.setHair(h.points, h.offsets, what === 'keep' || what === 'uncolour' ? painted : brown);
  const start = r.render(settings).pixels;
  let end: { points: Float32Array; pigments: StrandPigments | null };
  if (what === 'patch') {
    // A first patch is drawn, then overwritten by a later one before the next draw: the later wins.
    r.patchHair(Uint32Array.from(runs), pointsOf(h.points, h.offsets, runs), pigmentsOf(strandPigments({ ...BROWN, melanin: 0.9 }, h.points, h.offsets), runs));
    r.render(settings);
    r.patchHair(Uint32Array.from(runs), pointsOf(target, h.offsets, runs), pigmentsOf(painted, runs));
    end = { points: target, pigments: pigmentsOf(painted, runs, brown) };
  } else if (what === 'keep') {
    r.patchHair(Uint32Array.from(runs), pointsOf(target, h.offsets, runs));
    end = { points: target, pigments: painted };
  } else {
    const pigments = what === 'recolour' ? painted : null;
    r.setHair(h.points, h.offsets, pigments);
    end = { points: h.points, pigments };
  }
  r.render(settings);
  const refusals: string[] = [];
  const refuse = (f: () => void) => { try { f(); } catch (e) { refusals.push((e as Error).message); } };
  const run0 = runs.slice(0, 2);
  refuse(() => r.patchHair(Uint32Array.from(run0), pointsOf(h.points, h.offsets, run0), pigmentsOf(brown, [run0[0], run0[1] + 1])));
  refuse(() => r.patchHair(Uint32Array.from(run0), pointsOf(h.points, h.offsets, run0), { ...pigmentsOf(brown, run0), redness: new Float32Array(run0[1]).fill(2) }));
  refuse(() => r.setHair(h.points, h.offsets, pigmentsOf(brown, [0, n - 1])));
  const image = r.render(settings).pixels;
  r.dispose();
  const want = freshImage(end.points, h.offsets, end.pigments);
  return { changedVsFresh: differing(image, want), startVsFresh: differing(start, want), refusals };
}

/** A renderer whose hair has no pigments refuses a patch that brings some. */
function refusedWithout(n: number): string {
  const h = hair(n), r = new HairRenderer(gl);
  r.setHair(h.points, h.offsets);
  try {
    r.patchHair(Uint32Array.of(0, 1), h.points.slice(0, POINTS * 3), pigmentsOf(strandPigments(BROWN, h.points, h.offsets), [0, 1]));
    return '';
  } catch (e) {
    return (e as Error).message;
  } finally {
    r.dispose();
  }
}

/**
 * The app's rendered shading: new hair in the painted colour, a stroke's
 * patches, then the colour changed (a preview): at each sync its renderer
 * draws what a fresh one given the view's hair and that colour's pigments draws.
 */
function shading(n: number, runs: number[]): { paintedVsFresh: number; recolouredVsFresh: number; paintedVsBrown: number } {
  const h = hair(n), target = moved(h, runs);
  const view = { points: h.points.slice(), offsets: h.offsets, colour: PAINTED } as HairMessage;
  const rendered = new RenderedShading(gl);
  rendered.setHair(view.points, view.offsets, view.colour);
  rendered.sync().render(settings);
  // The view writes a patch into its hair before the shading is told.
  const points = pointsOf(target, h.offsets, runs);
  view.points.set(target);
  rendered.patch(view, { type: 'hairPatch', strands: Uint32Array.from(runs), points } as HairPatchMessage);
  const painted = rendered.sync().render(settings).pixels;
  rendered.setColour(BROWN, view);
  const recoloured = rendered.sync().render(settings).pixels;
  rendered.sync().dispose();
  const freshPainted = freshImage(target, h.offsets, strandPigments(PAINTED, target, h.offsets));
  const freshBrown = freshImage(target, h.offsets, strandPigments(BROWN, target, h.offsets));
  return { paintedVsFresh: differing(painted, freshPainted), recolouredVsFresh: differing(recoloured, freshBrown), paintedVsBrown: differing(freshPainted, freshBrown) };
}

(window as unknown as { coifColourPatch: unknown }).coifColourPatch = { run, refusedWithout, shading };
(window as unknown as { coifColourPatchReady: boolean }).coifColourPatchReady = true;
