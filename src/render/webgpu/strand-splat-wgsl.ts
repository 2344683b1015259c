/**
 * WGSL: the strand splatter shared by the camera's hair pass and the lights'
 * deep opacity maps. One invocation takes one strand, projects its points, and walks
 * each segment's pixels along the major axis; in each column the strand is a band as wide
 * as its real width (cm, projected, tapering from root to tip), and a pixel's
 * coverage is the band's area inside it (REFERENCE "Order-independent
 * transparency", analytic coverage). Every covered pixel goes to the shader's
 * own `plot(pixel, coverage, depth, clipW, t)`, t from 0 at the segment's first
 * point to 1 at its second.
 */
import { flatIndex } from './gpu-device.ts';

export const SPLAT_WORKGROUP = 64;

/** The splat's own uniforms: the view, the target and the strand's width. */
export const SPLAT_VIEW_WGSL = /* wgsl */ `
struct SplatView {
  viewProj: mat4x4f,
  size: vec4u,      // target width, height; z: the light map's layer; w: the camera's filter
  params: vec4f,    // x: pixels per cm at clip w 1, y: root width cm, z: tip width share, w: nearest hair distance, cm
}
`;

export function packSplatView(viewProj: Float32Array, width: number, height: number, layer: number, pixelsPerCm: number, rootWidthCm: number, tipWidth: number, nearCm: number, filter = 1): ArrayBuffer {
  const buffer = new ArrayBuffer(96);
  new Float32Array(buffer).set(viewProj, 0);
  new Uint32Array(buffer).set([width, height, layer, filter], 16);
  new Float32Array(buffer).set([pixelsPerCm, rootWidthCm, tipWidth, nearCm], 20);
  return buffer;
}

/**
 * Expects `view: SplatView`, `points: array<vec4f>` and `firsts: array<u32>` (the first point of each strand, the
 * point count last) bound, and functions `plot` and `joint`. A thread walks a strand (`walkStrand`).
 */
export const SPLAT_WALK_WGSL = /* wgsl */ `
${flatIndex(SPLAT_WORKGROUP)}
const MAX_COLUMNS = 4096.0;
const MAX_HALF_WIDTH = 24.0;

/** A point on the target: pixel x, y, depth z and clip w, and the strand's width there in pixels (negative behind the eye). */
struct ScreenPoint { xy: vec2f, z: f32, w: f32, width: f32 }

fn toScreen(a4: vec4f) -> ScreenPoint {
  let c = view.viewProj * vec4f(a4.xyz, 1.0);
  if (c.w <= 1e-3) { return ScreenPoint(vec2f(0.0), 0.0, c.w, -1.0); }
  let size = vec2f(f32(view.size.x), f32(view.size.y));
  let xy = vec2f((c.x / c.w * 0.5 + 0.5) * size.x, (0.5 - c.y / c.w * 0.5) * size.y);
  return ScreenPoint(xy, c.z / c.w, c.w, view.params.y * mix(1.0, view.params.z, a4.w) * view.params.x / c.w);
}

/** Walks strand s (a thread's): each point projected once, joint(i) called before the segment that ends at point i. */
fn walkStrand(s: u32) {
  if (s + 1u >= arrayLength(&firsts)) { return; }
  let end = firsts[s + 1u];
  var i = firsts[s];
  var a = toScreen(points[i]);
  for (i++; i < end; i++) {
    let b = toScreen(points[i]);
    joint(i);
    walkScreen(a, b);
    a = b;
  }
}

fn walkScreen(a: ScreenPoint, b: ScreenPoint) {
  // Segments reaching behind the eye are left out: the hair is in front of the camera.
  if (a.width < 0.0 || b.width < 0.0) { return; }
  let size = vec2f(f32(view.size.x), f32(view.size.y));
  let s0 = a.xy;
  let s1 = b.xy;
  let d = s1 - s0;
  let xMajor = abs(d.x) >= abs(d.y);
  // u along the major axis, v across; walk with u increasing.
  var p = select(s0.yx, s0, xMajor);
  var q = select(s1.yx, s1, xMajor);
  var t0 = 0.0;
  var t1 = 1.0;
  if (p.x > q.x) { let r = p; p = q; q = r; t0 = 1.0; t1 = 0.0; }
  let len = q.x - p.x;
  if (len < 1e-5) { return; }
  let slope = (q.y - p.y) / len;
  let sec = sqrt(1.0 + slope * slope);
  let major = select(size.y, size.x, xMajor);
  let minor = select(size.x, size.y, xMajor);
  let first = max(floor(p.x), 0.0);
  let last = min(min(floor(q.x), major - 1.0), first + MAX_COLUMNS);
  for (var c = first; c <= last; c += 1.0) {
    let u0 = max(p.x, c);
    let u1 = min(q.x, c + 1.0);
    let du = u1 - u0;
    if (du <= 0.0) { continue; }
    let um = 0.5 * (u0 + u1);
    let t = mix(t0, t1, (um - p.x) / len);
    let vc = p.y + slope * (um - p.x);
    let half = min(0.5 * mix(a.width, b.width, t) * sec, MAX_HALF_WIDTH);
    let lo = vc - half;
    let hi = vc + half;
    let r1 = min(floor(hi), minor - 1.0);
    for (var r = max(floor(lo), 0.0); r <= r1; r += 1.0) {
      let overlap = min(hi, r + 1.0) - max(lo, r);
      if (overlap <= 0.0) { continue; }
      let pixel = select(vec2i(i32(r), i32(c)), vec2i(i32(c), i32(r)), xMajor);
      plot(pixel, min(1.0, overlap * du), mix(a.z, b.z, t), mix(a.w, b.w, t), t);
    }
  }
}
`;
