/**
 * The render benchmark's comb sample in rendered shading (bench/render.bench.ts):
 * the default hair on the mannequin in the view's RenderedShading at the
 * interactive preset, and a comb stroke's samples as the view gets them: each
 * a patch of the wisps the stroke has touched so far, then a frame drawn and waited on.
 */
import { Group, PerspectiveCamera, Scene, Vector3, WebGLRenderer } from 'three';
import { createMannequin } from '../src/core/mannequin.ts';
import { prepareHead } from '../src/core/hair-model.ts';
import { growDrapedHair } from '../src/physics/grown-hair.ts';
import { resolveParams } from '../src/core/params.ts';
import { INTERACTIVE, resolveRenderSettings } from '../src/render/render-settings.ts';
import { RenderedShading } from '../src/app/viewport/rendered-shading.ts';
import type { HairMessage, HairPatchMessage } from '../src/editor/editor-protocol.ts';

/** The comb's default reach, cm (src/tools/tool-params.ts), and its stroke across the crown (head frame, cm). */
const RADIUS = 3;
const FROM = new Vector3(-6, 16, 8), TO = new Vector3(8, 10, -6);

/** Per sample, and per stroke end (the whole hair again, the stroke's strands changed in it), ms. */
export interface CombResult { strands: number; patched: number; ms: number[]; endMs: number[] }

const W = 1280, H = 720;
const gl = new WebGLRenderer({ antialias: false });
gl.setSize(W, H, false);
const head = createMannequin();
const params = resolveParams({});
const { model } = growDrapedHair(prepareHead(head, params.collisionResolution), params);
const offsets = model.strands.offsets(), keys = model.keys.positions(), wo = model.wispOffsets;
const nodes = params.segments + 1;
const settings = resolveRenderSettings({ width: W, height: H }, INTERACTIVE);
const camera = new PerspectiveCamera(settings.camera.fov, W / H, 1, 2000);
camera.position.set(...settings.camera.position);
camera.lookAt(new Vector3(...settings.camera.target));

/** A frame of the rendered shading, waited for (one pixel read back). */
function frame(rendered: RenderedShading): void {
  rendered.present(settings, new Scene(), new Group(), camera, []);
  const c = gl.getContext();
  c.readPixels(0, 0, 1, 1, c.RGBA, c.UNSIGNED_BYTE, new Uint8Array(4));
}

function comb(samples: number): CombResult {
  const view = { points: model.strands.positions().slice(), offsets } as HairMessage;
  const rendered = new RenderedShading(gl);
  rendered.setHead(head);
  rendered.setHair(view.points, offsets);
  // The first frame builds the geometry and compiles the shaders.
  frame(rendered);
  const touched = new Uint8Array(wo.length - 1);
  const brush = new Vector3(), ms: number[] = [], endMs: number[] = [];
  let patched = 0, strokeRuns: number[] = [];
  for (let k = 1; k <= samples; k++) {
    brush.lerpVectors(FROM, TO, k / samples);
    for (let w = 0; w < touched.length; w++) {
      for (let i = w * nodes; i < (w + 1) * nodes && !touched[w]; i++) {
        if (Math.hypot(keys[i * 3] - brush.x, keys[i * 3 + 1] - brush.y, keys[i * 3 + 2] - brush.z) < RADIUS) touched[w] = 1;
      }
    }
    // The touched wisps' strands as (first, count) runs and their points, combed a little (the tips move most).
    const runs: number[] = [];
    for (let w = 0; w < touched.length; w++) {
      if (!touched[w]) continue;
      const last = runs.length - 2;
      if (last >= 0 && runs[last] + runs[last + 1] === wo[w]) runs[last + 1] += wo[w + 1] - wo[w]; else runs.push(wo[w], wo[w + 1] - wo[w]);
    }
    let n = 0;
    for (let r = 0; r < runs.length; r += 2) n += offsets[runs[r] + runs[r + 1]] - offsets[runs[r]];
    const points = new Float32Array(n * 3);
    let at = 0;
    for (let r = 0; r < runs.length; r += 2) {
      for (let i = offsets[runs[r]]; i < offsets[runs[r] + runs[r + 1]]; i++, at += 3) {
        view.points[i * 3] += 0.02 * (i - offsets[runs[r]]);
        points.set(view.points.subarray(i * 3, i * 3 + 3), at);
      }
    }
    strokeRuns = runs;
    patched = runs.reduce((s, v, r) => (r % 2 ? s + v : s), 0);
    const t = performance.now();
    rendered.patch(view, { type: 'hairPatch', strands: Uint32Array.from(runs), points } as HairPatchMessage);
    frame(rendered);
    ms.push(performance.now() - t);
  }
  // Strokes ending: the whole hair, as the editor sends it then, with the stroke's strands moved once more.
  for (let k = 0; k < samples; k++) {
    for (let r = 0; r < strokeRuns.length; r += 2) {
      for (let i = offsets[strokeRuns[r]]; i < offsets[strokeRuns[r] + strokeRuns[r + 1]]; i++) view.points[i * 3 + 1] += 0.01 * (i - offsets[strokeRuns[r]]);
    }
    const t = performance.now();
    rendered.setHair(view.points, offsets);
    frame(rendered);
    endMs.push(performance.now() - t);
  }
  rendered.sync().dispose();
  return { strands: offsets.length - 1, patched, ms, endMs };
}

(window as unknown as { coifComb: unknown }).coifComb = { comb };
(window as unknown as { coifCombReady: boolean }).coifCombReady = true;
