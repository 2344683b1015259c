/**
 * A groom's 2D maps for one view, as hair-reconstruction datasets use them
 * (HairNet's orientation maps, HairStep's strand maps): the image direction of
 * the visible strand, the depth of the nearest surface, and the hair mask,
 * drawn on the CPU (Node, no GPU) through the app renderer's camera, so that a
 * map lies on a render of the same size pixel for pixel.
 *
 * Spaces: `World` is the head frame (cm); `clip` is three.js's clip space of
 * the render camera (hair-renderer.ts: PerspectiveCamera, near 1, lookAt);
 * `px` is image pixels, x right from the left edge, y down from the top edge
 * (the row order of PNGs and of `coif render`); pixel (c, r) covers
 * [c, c + 1) × [r, r + 1) and is sampled at its centre. Maps are row by row
 * from the top row. Directions are written x right, y UP (image up), unit.
 *
 * Drawing: the head's front faces (the renderer's three.js meshes cull back
 * faces) as triangles, then every strand segment as a line one pixel wide
 * (strands are far thinner than a pixel at dataset sizes) stepped along its
 * major axis, both depth-tested on 1 / depth, which is linear across the
 * screen. Where strands cross, the nearest wins: the map then holds a real
 * strand's direction, as the renderer's depth buffer shows it, where a mean
 * over the nearest layer would blur crossing strands into a direction no
 * strand has (and directed vectors of opposite strands cancel). Surfaces
 * nearer than the near plane are clipped there; there is no far plane (the
 * renderer's, 2000 cm, is beyond any view of a head).
 */
import { PerspectiveCamera, Vector3, type Matrix4 } from 'three';
import { PNG } from 'pngjs';
import type { HeadMesh } from '../core/head-mesh.ts';
import type { Strands } from '../core/strands.ts';
import type { RenderSettings } from './render-settings.ts';

/** Position, target and up in the head frame (cm), vertical field of view in degrees. */
export type MapCamera = RenderSettings['camera'];

/** The render camera's near plane, cm (hair-renderer.ts): nearer surfaces are cut off. */
export const MAP_NEAR_CM = 1;

export interface StrandMaps {
  width: number;
  height: number;
  /** Unit image direction (x right, y up) of the visible strand, root to tip, 2 per pixel; 0, 0 where hair is not nearest. */
  direction: Float32Array;
  /** Distance along the camera's view axis to the nearest surface (hair or head), cm; Infinity where nothing. */
  depth: Float32Array;
  /** 1 where hair is the nearest surface, 0 elsewhere (background or visible head). */
  hair: Uint8Array;
}

/** World to clip space of the renderer's camera for a width × height image (hair-renderer.ts builds it so). */
export function mapViewProjection(camera: MapCamera, width: number, height: number): Matrix4 {
  const c = new PerspectiveCamera(camera.fov, width / height, MAP_NEAR_CM, 2000);
  c.position.set(...camera.position);
  if (camera.up) c.up.set(...camera.up);
  c.lookAt(new Vector3(...camera.target));
  c.updateMatrixWorld();
  return c.projectionMatrix.clone().multiply(c.matrixWorldInverse);
}

/**
 * A World point's place in the map: `out` = [x px, y px (down), depth cm].
 * Depth ≤ 0 (or < MAP_NEAR_CM) means the point is behind the camera (or clipped).
 */
export function projectToMap(viewProj: Matrix4, width: number, height: number, x: number, y: number, z: number, out: number[] = [0, 0, 0]): number[] {
  const e = viewProj.elements;
  const w = e[3] * x + e[7] * y + e[11] * z + e[15];
  out[0] = ((e[0] * x + e[4] * y + e[8] * z + e[12]) / w + 1) * width / 2;
  out[1] = (1 - (e[1] * x + e[5] * y + e[9] * z + e[13]) / w) * height / 2;
  out[2] = w;
  return out;
}

// Per strand point: x px, y px, 1 / depth (0: nearer than the near plane). Grown, never shrunk.
let pointsPx = new Float32Array(0);
// Nearest 1 / depth per pixel (0: nothing) and the strand segment there (its first point; -1: none).
let nearest = new Float32Array(0);
let owner = new Int32Array(0);
// A clipped segment's or polygon's ends (x px, y px, 1 / depth each), and a segment's ends in clip space.
const clipped = new Float64Array(12), segmentClip = new Float64Array(6);

/**
 * Draws the maps of `head` and `strands` (both World) seen by `camera` in a
 * `width` × `height` image (integers ≥ 1).
 */
export function strandMaps(head: HeadMesh, strands: Strands, camera: MapCamera, width: number, height: number): StrandMaps {
  if (!Number.isInteger(width) || !Number.isInteger(height) || width < 1 || height < 1) {
    throw new RangeError(`strandMaps: width and height must be integers ≥ 1 (got ${width} × ${height})`);
  }
  const e = mapViewProjection(camera, width, height).elements;
  const n = width * height;
  if (nearest.length < n) { nearest = new Float32Array(n); owner = new Int32Array(n); }
  nearest.fill(0, 0, n);
  owner.fill(-1, 0, n);
  const view: View = { e, width, height };
  drawHead(head, view);
  drawStrands(strands, view);

  const direction = new Float32Array(2 * n), depth = new Float32Array(n), hair = new Uint8Array(n);
  const pts = strands.positions();
  for (let i = 0; i < n; i++) {
    depth[i] = nearest[i] > 0 ? 1 / nearest[i] : Infinity;
    const j = owner[i];
    if (j < 0) continue;
    hair[i] = 1;
    let dx: number, dy: number;
    if (pointsPx[j * 3 + 2] > 0 && pointsPx[j * 3 + 5] > 0) {
      dx = pointsPx[j * 3 + 3] - pointsPx[j * 3];
      dy = pointsPx[j * 3 + 4] - pointsPx[j * 3 + 1];
    } else {
      clipSegment(pts, j, view);
      dx = clipped[3] - clipped[0];
      dy = clipped[4] - clipped[1];
    }
    const len = Math.sqrt(dx * dx + dy * dy);
    // Image y is up in the map, down in pixels.
    direction[2 * i] = dx / len;
    direction[2 * i + 1] = -dy / len;
  }
  return { width, height, direction, depth, hair };
}

interface View {
  /** World to clip, column-major. */
  e: ArrayLike<number>;
  width: number;
  height: number;
}

/** The head's triangles that face the camera, into `nearest`. */
function drawHead(head: HeadMesh, v: View): void {
  const p = head.positions, idx = head.indices, e = v.e;
  const count = p.length / 3;
  // x px, y px, 1 / depth per vertex (0: nearer than the near plane), then clip x, y, w for clipping.
  const px = new Float64Array(count * 3), cl = new Float64Array(count * 3);
  for (let i = 0; i < count; i++) {
    const x = p[i * 3], y = p[i * 3 + 1], z = p[i * 3 + 2];
    const cx = e[0] * x + e[4] * y + e[8] * z + e[12], cy = e[1] * x + e[5] * y + e[9] * z + e[13], w = e[3] * x + e[7] * y + e[11] * z + e[15];
    cl[i * 3] = cx; cl[i * 3 + 1] = cy; cl[i * 3 + 2] = w;
    if (w < MAP_NEAR_CM) continue;
    px[i * 3] = (cx / w + 1) * v.width / 2;
    px[i * 3 + 1] = (1 - cy / w) * v.height / 2;
    px[i * 3 + 2] = 1 / w;
  }
  for (let t = 0; t < idx.length; t += 3) {
    const a = idx[t], b = idx[t + 1], c = idx[t + 2];
    const inA = px[a * 3 + 2] > 0, inB = px[b * 3 + 2] > 0, inC = px[c * 3 + 2] > 0;
    if (inA && inB && inC) {
      triangle(px, a, b, c, v);
    } else if (inA || inB || inC) {
      // Cut at the near plane (in clip space, where it is a plane): a triangle or a quad, drawn as a fan.
      let k = 0;
      for (let s = 0; s < 3; s++) {
        const i0 = s === 0 ? a : s === 1 ? b : c, i1 = s === 0 ? b : s === 1 ? c : a;
        const w0 = cl[i0 * 3 + 2], w1 = cl[i1 * 3 + 2];
        if (w0 >= MAP_NEAR_CM) k = clipVertex(cl, i0, i0, 0, k, v);
        if ((w0 >= MAP_NEAR_CM) !== (w1 >= MAP_NEAR_CM)) k = clipVertex(cl, i0, i1, (MAP_NEAR_CM - w0) / (w1 - w0), k, v);
      }
      for (let s = 1; s + 1 < k; s++) triangle(clipped, 0, s, s + 1, v);
    }
  }
}

/** Writes the point a fraction `f` from vertex i0 to i1 (clip space `cl`) as the k-th of `clipped`; returns k + 1. */
function clipVertex(cl: Float64Array, i0: number, i1: number, f: number, k: number, v: View): number {
  const cx = cl[i0 * 3] + (cl[i1 * 3] - cl[i0 * 3]) * f;
  const cy = cl[i0 * 3 + 1] + (cl[i1 * 3 + 1] - cl[i0 * 3 + 1]) * f;
  const w = cl[i0 * 3 + 2] + (cl[i1 * 3 + 2] - cl[i0 * 3 + 2]) * f;
  clipped[k * 3] = (cx / w + 1) * v.width / 2;
  clipped[k * 3 + 1] = (1 - cy / w) * v.height / 2;
  clipped[k * 3 + 2] = 1 / w;
  return k + 1;
}

/**
 * Fills the triangle of vertices a, b, c of `q` (x px, y px, 1 / depth each)
 * into `nearest` if it faces the camera (counter-clockwise in the image, y
 * up). Each edge is evaluated from its lower-numbered vertex, so the two
 * triangles beside it get exactly opposite values and pixel centres on it are
 * filled by at least one (no cracks).
 */
function triangle(q: ArrayLike<number>, a: number, b: number, c: number, v: View): void {
  const ax = q[a * 3], ay = q[a * 3 + 1], bx = q[b * 3], by = q[b * 3 + 1], cx = q[c * 3], cy = q[c * 3 + 1];
  // Twice the signed area with y down: negative for counter-clockwise with y up, the front.
  const area = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
  if (!(area < 0)) return;
  const W = v.width, H = v.height;
  const c0 = Math.max(0, Math.ceil(Math.min(ax, bx, cx) - 0.5)), c1 = Math.min(W - 1, Math.floor(Math.max(ax, bx, cx) - 0.5));
  const r0 = Math.max(0, Math.ceil(Math.min(ay, by, cy) - 0.5)), r1 = Math.min(H - 1, Math.floor(Math.max(ay, by, cy) - 0.5));
  if (c0 > c1 || r0 > r1) return;
  const ia = q[a * 3 + 2], ib = q[b * 3 + 2], ic = q[c * 3 + 2], inv = 1 / area;
  for (let r = r0; r <= r1; r++) {
    const y = r + 0.5;
    for (let col = c0; col <= c1; col++) {
      const x = col + 0.5;
      // Weights of a, b, c: the edges opposite them, each over the area (all ≥ 0 inside).
      const wa = edge(q, b, c, x, y) * inv, wb = edge(q, c, a, x, y) * inv, wc = edge(q, a, b, x, y) * inv;
      if (wa < 0 || wb < 0 || wc < 0) continue;
      const iw = wa * ia + wb * ib + wc * ic, i = r * W + col;
      if (iw > nearest[i]) nearest[i] = iw;
    }
  }
}

/** (Twice) the signed area of (i, j, point), computed from the lower-numbered of i, j so that edge (j, i) gives exactly its negative. */
function edge(q: ArrayLike<number>, i: number, j: number, x: number, y: number): number {
  if (i > j) return -edge(q, j, i, x, y);
  const ix = q[i * 3], iy = q[i * 3 + 1];
  return (q[j * 3] - ix) * (y - iy) - (x - ix) * (q[j * 3 + 1] - iy);
}

/** Every strand segment as a line into `nearest`, marking `owner` where it is nearest. */
function drawStrands(strands: Strands, v: View): void {
  const p = strands.positions(), off = strands.offsets(), e = v.e;
  const points = p.length / 3;
  if (pointsPx.length < points * 3) pointsPx = new Float32Array(points * 3);
  const q = pointsPx, hw = v.width / 2, hh = v.height / 2;
  // The matrix's rows for x px, y px and w, with the viewport folded in.
  const x0 = e[0] * hw, x1 = e[4] * hw, x2 = e[8] * hw, x3 = e[12] * hw;
  const y0 = -e[1] * hh, y1 = -e[5] * hh, y2 = -e[9] * hh, y3 = -e[13] * hh;
  const w0 = e[3], w1 = e[7], w2 = e[11], w3 = e[15];
  for (let i = 0; i < points * 3; i += 3) {
    const x = p[i], y = p[i + 1], z = p[i + 2];
    const w = w0 * x + w1 * y + w2 * z + w3;
    if (w < MAP_NEAR_CM) { q[i + 2] = 0; continue; }
    const iw = 1 / w;
    q[i] = (x0 * x + x1 * y + x2 * z + x3) * iw + hw;
    q[i + 1] = (y0 * x + y1 * y + y2 * z + y3) * iw + hh;
    q[i + 2] = iw;
  }
  for (let s = 0; s + 1 < off.length; s++) {
    for (let j = off[s]; j + 1 < off[s + 1]; j++) {
      const w0 = q[j * 3 + 2], w1 = q[j * 3 + 5];
      if (w0 > 0 && w1 > 0) {
        line(q[j * 3], q[j * 3 + 1], w0, q[j * 3 + 3], q[j * 3 + 4], w1, j, v);
      } else if (w0 > 0 || w1 > 0) {
        clipSegment(p, j, v);
        line(clipped[0], clipped[1], clipped[2], clipped[3], clipped[4], clipped[5], j, v);
      }
    }
  }
}

/** Segment j (World points j, j + 1 of `p`, one in front of the near plane) cut there, into `clipped` (its first two ends, in order). */
function clipSegment(p: Float32Array, j: number, v: View): void {
  const cl = segmentClip, e = v.e;
  for (let k = 0; k < 2; k++) {
    const x = p[(j + k) * 3], y = p[(j + k) * 3 + 1], z = p[(j + k) * 3 + 2];
    cl[k * 3] = e[0] * x + e[4] * y + e[8] * z + e[12];
    cl[k * 3 + 1] = e[1] * x + e[5] * y + e[9] * z + e[13];
    cl[k * 3 + 2] = e[3] * x + e[7] * y + e[11] * z + e[15];
  }
  const f = (MAP_NEAR_CM - cl[2]) / (cl[5] - cl[2]);
  if (cl[2] >= MAP_NEAR_CM) { clipVertex(cl, 0, 0, 0, 0, v); clipVertex(cl, 0, 1, f, 1, v); }
  else { clipVertex(cl, 0, 1, f, 0, v); clipVertex(cl, 1, 1, 0, 1, v); }
}

/**
 * A line one pixel wide from (x0, y0) to (x1, y1) (px, 1 / depth iw0, iw1):
 * along its major axis, each pixel whose centre column (row) lies in
 * [start, end) takes the line's point there, so consecutive segments neither
 * overlap nor leave gaps.
 */
function line(x0: number, y0: number, iw0: number, x1: number, y1: number, iw1: number, seg: number, v: View): void {
  const W = v.width, H = v.height, dx = x1 - x0, dy = y1 - y0;
  const xMajor = Math.abs(dx) >= Math.abs(dy), d = xMajor ? dx : dy;
  if (d === 0) return;
  // Stepping toward +x (+y): a, the start, is the end nearer 0 on the major axis; u across it.
  const forward = d > 0, len = forward ? d : -d;
  const a = xMajor ? (forward ? x0 : x1) : (forward ? y0 : y1), ua = xMajor ? (forward ? y0 : y1) : (forward ? x0 : x1);
  const slope = (xMajor ? dy : dx) / d, dw = (iw1 - iw0) / d;
  const size = xMajor ? W : H, across = xMajor ? H : W, step = xMajor ? 1 : W, stride = xMajor ? W : 1;
  let k = Math.ceil(a - 0.5);
  if (k < 0) k = 0;
  const end = Math.min(size, Math.ceil(a + len - 0.5));
  const t = k + 0.5 - a;
  let u = ua + slope * t, iw = (forward ? iw0 : iw1) + dw * t, i = k * step;
  for (; k < end; k++, u += slope, iw += dw, i += step) {
    if (!(u >= 0 && u < across)) continue;
    const at = i + (u | 0) * stride;
    if (iw > nearest[at]) { nearest[at] = iw; owner[at] = seg; }
  }
}

/**
 * The orientation map as an RGB PNG in the layout of HairStep's strand maps
 * (its scripts/img2strand.py): R = 255 where hair is nearest, G = 0.5 + 0.5 dx
 * and B = 0.5 + 0.5 dy (x right, y up) scaled to 0..255; black elsewhere.
 */
export function orientationPng(m: StrandMaps): Buffer {
  const n = m.width * m.height, data = Buffer.alloc(n * 3);
  for (let i = 0; i < n; i++) {
    if (!m.hair[i]) continue;
    data[i * 3] = 255;
    data[i * 3 + 1] = Math.round((0.5 + 0.5 * m.direction[2 * i]) * 255);
    data[i * 3 + 2] = Math.round((0.5 + 0.5 * m.direction[2 * i + 1]) * 255);
  }
  return encode(m, data, 2, 8);
}

/** One PNG depth unit, cm (0.1 mm): 16 bits reach 655.35 cm. */
export const DEPTH_PNG_CM = 0.01;

/**
 * The depth map as a 16-bit grayscale PNG: depth in units of 0.1 mm
 * (DEPTH_PNG_CM), rounded, at most 65535; 0 where nothing is.
 */
export function depthPng(m: StrandMaps): Buffer {
  const n = m.width * m.height, values = new Uint16Array(n);
  for (let i = 0; i < n; i++) {
    const d = m.depth[i];
    if (d !== Infinity) values[i] = Math.min(65535, Math.max(1, Math.round(d / DEPTH_PNG_CM)));
  }
  return encode(m, Buffer.from(values.buffer, values.byteOffset, values.byteLength), 0, 16);
}

/** The hair mask as an 8-bit grayscale PNG: 255 where hair is nearest, 0 elsewhere. */
export function maskPng(m: StrandMaps): Buffer {
  const n = m.width * m.height, data = Buffer.alloc(n);
  for (let i = 0; i < n; i++) data[i] = m.hair[i] ? 255 : 0;
  return encode(m, data, 0, 8);
}

/** `data`: the pixels in `colorType` without alpha, 16-bit samples in the platform's byte order. */
function encode(m: StrandMaps, data: Buffer, colorType: 0 | 2, bitDepth: 8 | 16): Buffer {
  const png = new PNG({ width: m.width, height: m.height, colorType, inputColorType: colorType, inputHasAlpha: false, bitDepth });
  png.data = data;
  return PNG.sync.write(png, { colorType, inputColorType: colorType, inputHasAlpha: false, bitDepth });
}
