/**
 * The dataset's per-view maps: directions of known strands and of a real
 * groom against an independent projection (three.js's Vector3.project with
 * the renderer's camera and its top-down rows), the z-test against the head,
 * depths of known planes, and the PNG encodings read back.
 */
import { describe, expect, it } from 'vitest';
import { PNG } from 'pngjs';
import { PerspectiveCamera, Vector3 } from 'three';
import type { HeadMesh } from '../../src/core/head-mesh.ts';
import { Strands } from '../../src/core/strands.ts';
import { growHair } from '../../src/core/hair-model.ts';
import { resolveParams } from '../../src/core/params.ts';
import { FINAL } from '../../src/render/render-settings.ts';
import {
  DEPTH_PNG_CM, depthPng, mapViewProjection, maskPng, orientationPng, projectToMap, strandMaps, type MapCamera, type StrandMaps,
} from '../../src/render/strand-maps.ts';
import { mannequinPrepared, RESOLUTION } from '../tools/fixtures.ts';

const NO_HEAD: HeadMesh = { name: 'none', positions: new Float32Array(0), normals: new Float32Array(0), indices: new Uint32Array(0) };
const NO_HAIR = new Strands(new Float32Array(0), new Uint32Array(1));

/** Strands from point lists (World, cm). */
function strandsOf(lines: number[][][]): Strands {
  const offsets = new Uint32Array(lines.length + 1);
  lines.forEach((l, i) => { offsets[i + 1] = offsets[i] + l.length; });
  return new Strands(Float32Array.from(lines.flat(2)), offsets);
}

/** A square of half-size `h` in the plane z = `z`, facing +z (or -z when `back`). */
function square(h: number, z: number, back = false): HeadMesh {
  const positions = Float32Array.from([-h, -h, z, h, -h, z, h, h, z, -h, h, z]);
  return { name: 'square', positions, normals: new Float32Array(12), indices: Uint32Array.from(back ? [0, 2, 1, 0, 3, 2] : [0, 1, 2, 0, 2, 3]) };
}

/** The renderer's camera, built as hair-renderer.ts builds it. */
function threeCamera(c: MapCamera, width: number, height: number): PerspectiveCamera {
  const camera = new PerspectiveCamera(c.fov, width / height, 1, 2000);
  camera.position.set(...c.position);
  if (c.up) camera.up.set(...c.up);
  camera.lookAt(new Vector3(...c.target));
  camera.updateMatrixWorld();
  return camera;
}

/** [x px, y px down, depth along the view axis cm] by three.js's own projection; the renderer's rows run top-down (flipRows). */
function threeProject(camera: PerspectiveCamera, width: number, height: number, x: number, y: number, z: number): [number, number, number] {
  const depth = -new Vector3(x, y, z).applyMatrix4(camera.matrixWorldInverse).z;
  const ndc = new Vector3(x, y, z).project(camera);
  return [(ndc.x + 1) / 2 * width, (1 - ndc.y) / 2 * height, depth];
}

const degrees = (ax: number, ay: number, bx: number, by: number) => Math.acos(Math.min(1, (ax * bx + ay * by) / Math.hypot(ax, ay) / Math.hypot(bx, by))) * 180 / Math.PI;

function hairPixels(m: StrandMaps): number[] {
  const out: number[] = [];
  m.hair.forEach((h, i) => { if (h) out.push(i); });
  return out;
}

describe('strand maps', () => {
  it('gives straight strands their direction in the image, root to tip, x right and y up', () => {
    const W = 256, H = 192;
    for (const [camera, image] of [
      [{ position: [0, 0, 60], target: [0, 0, 0], fov: 35 }, (c: number, s: number) => [c, s]],
      // Up along +x: the image's up is world +x and its right world -y.
      [{ position: [0, 0, 60], target: [0, 0, 0], fov: 35, up: [1, 0, 0] }, (c: number, s: number) => [-s, c]],
    ] as [MapCamera, (c: number, s: number) => number[]][]) {
      for (const deg of [0, 37, 90, 143, 200, 271, 315]) {
        const c = Math.cos(deg * Math.PI / 180), s = Math.sin(deg * Math.PI / 180);
        // 10 cm from (1, -2, 0) in the plane facing the camera, in five segments.
        const strand = Array.from({ length: 6 }, (_, k) => [1 + 2 * k * c, -2 + 2 * k * s, 0]);
        const m = strandMaps(NO_HEAD, strandsOf([strand]), camera, W, H);
        const [ex, ey] = image(c, s);
        const pixels = hairPixels(m);
        // 10 cm at 60 cm is 10 / (2 tan 17.5° · 60) of the height; one pixel per step along the major axis, no gaps.
        const lengthPx = 10 * H / (2 * Math.tan(17.5 * Math.PI / 180) * 60);
        expect(pixels.length).toBeGreaterThanOrEqual(Math.floor(lengthPx * Math.max(Math.abs(ex), Math.abs(ey))) - 1);
        for (const i of pixels) {
          expect(degrees(m.direction[2 * i], m.direction[2 * i + 1], ex, ey)).toBeLessThan(1);
          expect(Math.hypot(m.direction[2 * i], m.direction[2 * i + 1])).toBeCloseTo(1, 5);
          expect(m.depth[i]).toBeCloseTo(60, 4);
        }
      }
    }
  });

  it('shows the nearer of two crossing strands, whichever comes first', () => {
    const camera: MapCamera = { position: [0, 0, 60], target: [0, 0, 0], fov: 35 }, W = 101, H = 101;
    const across = [[-5, 0, 0], [5, 0, 0]], up = [[0, -5, 5], [0, 5, 5]];
    for (const lines of [[across, up], [up, across]]) {
      const m = strandMaps(NO_HEAD, strandsOf(lines), camera, W, H);
      // The crossing is on the axis, at the middle pixel; the upright strand is 5 cm nearer.
      const i = 50 * W + 50;
      expect([m.hair[i], m.direction[2 * i], m.direction[2 * i + 1]]).toEqual([1, 0, 1]);
      expect(m.depth[i]).toBeCloseTo(55, 4);
      expect(m.depth[50 * W + 40]).toBeCloseTo(60, 4);
      expect(m.direction[2 * (50 * W + 40)]).toBe(1);
    }
  });

  it('agrees with the projected directions of the strands nearest there on a real groom', () => {
    const prepared = mannequinPrepared();
    const strands = growHair(prepared, resolveParams({ density: 5, wispSize: 16, length: 30, segments: 16, collisionResolution: RESOLUTION })).model.strands;
    const W = 160, H = 128, camera = FINAL.camera;
    const m = strandMaps(prepared.head, strands, camera, W, H);
    const cam = threeCamera(camera, W, H), p = strands.positions(), off = strands.offsets();
    // Each pixel's passing segments (within 0.75 px of its centre), by three.js's projection: depth there, how far
    // it changes within a pixel (the map samples the segment within one), and image direction.
    const near = new Map<number, number[]>();
    for (let s = 0; s < strands.strandCount; s++) {
      for (let j = off[s]; j + 1 < off[s + 1]; j++) {
        const a = threeProject(cam, W, H, p[j * 3], p[j * 3 + 1], p[j * 3 + 2]), b = threeProject(cam, W, H, p[j * 3 + 3], p[j * 3 + 4], p[j * 3 + 5]);
        const dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
        if (len2 === 0) continue;
        for (let r = Math.max(0, Math.floor(Math.min(a[1], b[1]) - 1)); r <= Math.min(H - 1, Math.max(a[1], b[1]) + 1); r++) {
          for (let c = Math.max(0, Math.floor(Math.min(a[0], b[0]) - 1)); c <= Math.min(W - 1, Math.max(a[0], b[0]) + 1); c++) {
            const t = Math.min(1, Math.max(0, ((c + 0.5 - a[0]) * dx + (r + 0.5 - a[1]) * dy) / len2));
            if (Math.hypot(a[0] + t * dx - c - 0.5, a[1] + t * dy - r - 0.5) > 0.75) continue;
            // 1 / depth is linear across the screen.
            const depth = 1 / ((1 - t) / a[2] + t / b[2]);
            const list = near.get(r * W + c) ?? [];
            list.push(depth, Math.abs(b[2] - a[2]) / Math.sqrt(len2), dx, -dy);
            near.set(r * W + c, list);
          }
        }
      }
    }
    const pixels = hairPixels(m);
    expect(pixels.length).toBeGreaterThan(1500);
    let agree = 0;
    for (const i of pixels) {
      const list = near.get(i) ?? [];
      let best = 180;
      for (let k = 0; k < list.length; k += 4) {
        if (Math.abs(list[k] - m.depth[i]) < 0.01 + list[k + 1]) best = Math.min(best, degrees(m.direction[2 * i], m.direction[2 * i + 1], list[k + 2], list[k + 3]));
      }
      if (best < 1) agree++;
    }
    expect(agree / pixels.length).toBeGreaterThan(0.995);
  });

  it('hides hair behind the head', () => {
    const head = mannequinPrepared().head;
    // Straight strands 4 cm behind the back of the head (z ≈ -10), within its outline seen from the front.
    const behind = strandsOf(Array.from({ length: 7 }, (_, k) => [[-3 + k, 8, -14], [-3 + k, 4, -14], [-3 + k, 0, -14]]));
    const W = 128, H = 128;
    const fromBack = strandMaps(head, behind, { position: [0, 4, -100], target: [0, 4, 0], fov: 20 }, W, H);
    const fromFront = strandMaps(head, behind, { position: [0, 4, 100], target: [0, 4, 0], fov: 20 }, W, H);
    expect(hairPixels(fromBack).length).toBeGreaterThan(7 * 20);
    expect(hairPixels(fromFront).length).toBe(0);
    // Where the strands are seen from behind, the front view sees the face, nearer than the strands.
    const cam = threeCamera({ position: [0, 4, 100], target: [0, 4, 0], fov: 20 }, W, H);
    const [x, y, depth] = threeProject(cam, W, H, 0, 4, -14);
    const i = Math.floor(y) * W + Math.floor(x);
    expect(fromFront.depth[i]).toBeLessThan(depth - 15);
    expect(fromFront.depth[i]).toBeGreaterThan(100 - 12.5);
  });

  it('gives the depth along the view axis of a plane seen at a slant, and of the head\'s front', () => {
    const W = 96, H = 64;
    // Second camera: so close over a plane that reaches behind it that the plane is cut at the near plane.
    for (const camera of [{ position: [10, 5, 40], target: [0, 0, 0], fov: 35 }, { position: [0, 0, 3], target: [50, 0, -3], fov: 35 }] as MapCamera[]) {
      const m = strandMaps(square(100, 0), NO_HAIR, camera, W, H);
      const cam = threeCamera(camera, W, H), eye = new Vector3(...camera.position);
      const forward = new Vector3(...camera.target).sub(eye).normalize();
      let seen = 0;
      for (let r = 0; r < H; r++) {
        for (let c = 0; c < W; c++) {
          // The pixel centre's ray, where it meets z = 0.
          const far = new Vector3((c + 0.5) / W * 2 - 1, 1 - (r + 0.5) / H * 2, 0.5).unproject(cam);
          const ray = far.sub(eye), t = -eye.z / ray.z;
          const hit = ray.z < 0 && t > 0 ? eye.clone().addScaledVector(ray, t) : null;
          const expected = hit && Math.abs(hit.x) <= 100 && Math.abs(hit.y) <= 100 ? hit.sub(eye).dot(forward) : Infinity;
          if (expected === Infinity) { expect(m.depth[r * W + c]).toBe(Infinity); continue; }
          seen++;
          expect(Math.abs(m.depth[r * W + c] - expected)).toBeLessThan(1e-4 * expected);
          expect(m.hair[r * W + c]).toBe(0);
        }
      }
      expect(seen).toBeGreaterThan(W * H / 4);
    }
    // Seen from behind, the square is its back: culled, as the renderer's meshes cull back faces.
    expect(strandMaps(square(100, 0, true), NO_HAIR, { position: [10, 5, 40], target: [0, 0, 0], fov: 35 }, W, H).depth.every((d) => d === Infinity)).toBe(true);

    // The head's frontmost point, seen straight on: nothing nearer, and within a pixel's slope of it.
    const head = mannequinPrepared().head, p = head.positions;
    let front = 0;
    for (let v = 0; v < p.length; v += 3) if (p[v + 2] > p[front + 2]) front = v;
    const camera: MapCamera = { position: [p[front], p[front + 1], 100], target: [p[front], p[front + 1], 0], fov: 30 };
    const m = strandMaps(head, NO_HAIR, camera, 256, 256);
    const i = 128 * 256 + 128, depth = 100 - p[front + 2];
    expect(m.depth[i]).toBeGreaterThanOrEqual(depth - 1e-4);
    expect(m.depth[i]).toBeLessThan(depth + 0.05);
    expect(Math.min(...m.depth)).toBeGreaterThanOrEqual(depth - 1e-4);
  });

  it('puts a known point where three.js projects it, with its depth, in the mask', () => {
    const W = 200, H = 150, camera = FINAL.camera, cam = threeCamera(camera, W, H);
    const m4 = mapViewProjection(camera, W, H);
    for (const q of [[3, 2, 1], [-7, 12, -4], [0, -20, 9]]) {
      const got = projectToMap(m4, W, H, q[0], q[1], q[2]), want = threeProject(cam, W, H, q[0], q[1], q[2]);
      for (let k = 0; k < 3; k++) expect(got[k]).toBeCloseTo(want[k], 6);
    }
    // A strand 1 cm long through P along the camera's right: level in the image, at P's depth throughout.
    const right = new Vector3().setFromMatrixColumn(cam.matrixWorld, 0), P = new Vector3(3, 2, 1);
    const a = P.clone().addScaledVector(right, -0.5), b = P.clone().addScaledVector(right, 0.5);
    const m = strandMaps(NO_HEAD, strandsOf([[a.toArray(), b.toArray()]]), camera, W, H);
    const [x, y, depth] = threeProject(cam, W, H, P.x, P.y, P.z);
    const at = Math.floor(y) * W + Math.floor(x);
    expect(m.hair[at]).toBe(1);
    expect(m.depth[at]).toBeCloseTo(depth, 3);
    expect(m.direction[2 * at]).toBeCloseTo(1, 5);
    const pixels = hairPixels(m);
    const lengthPx = threeProject(cam, W, H, b.x, b.y, b.z)[0] - threeProject(cam, W, H, a.x, a.y, a.z)[0];
    expect(Math.abs(pixels.length - lengthPx)).toBeLessThanOrEqual(1);
    for (const i of pixels) expect(Math.floor(i / W)).toBe(Math.floor(y));
    // Nothing elsewhere.
    expect(m.depth.filter((d) => d !== Infinity).length).toBe(pixels.length);
  });

  it('writes PNGs that read back as the maps', () => {
    const prepared = mannequinPrepared();
    const strands = growHair(prepared, resolveParams({ density: 3, wispSize: 16, length: 30, segments: 12, collisionResolution: RESOLUTION })).model.strands;
    const m = strandMaps(prepared.head, strands, FINAL.camera, 64, 48), n = 64 * 48;
    const orientation = PNG.sync.read(orientationPng(m)), depth = PNG.sync.read(depthPng(m), { skipRescale: true }), mask = PNG.sync.read(maskPng(m));
    for (const png of [orientation, depth, mask]) expect([png.width, png.height]).toEqual([64, 48]);
    expect([orientation.colorType, orientation.depth, depth.colorType, depth.depth, mask.colorType, mask.depth]).toEqual([2, 8, 0, 16, 0, 8]);
    let hair = 0, head = 0;
    for (let i = 0; i < n; i++) {
      const h = m.hair[i];
      hair += h;
      if (!h && m.depth[i] !== Infinity) head++;
      const rgb = [orientation.data[i * 4], orientation.data[i * 4 + 1], orientation.data[i * 4 + 2]];
      expect(rgb).toEqual(h ? [255, Math.round((0.5 + 0.5 * m.direction[2 * i]) * 255), Math.round((0.5 + 0.5 * m.direction[2 * i + 1]) * 255)] : [0, 0, 0]);
      expect(mask.data[i * 4]).toBe(h ? 255 : 0);
      const d = (depth.data as unknown as Uint16Array)[i * 4];
      if (m.depth[i] === Infinity) expect(d).toBe(0);
      else expect(Math.abs(d * DEPTH_PNG_CM - m.depth[i])).toBeLessThanOrEqual(DEPTH_PNG_CM / 2);
    }
    expect(hair).toBeGreaterThan(50);
    expect(head).toBeGreaterThan(50);
  });
});
