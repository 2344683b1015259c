/**
 * The hair seen from the camera, in three compute passes:
 *  1. head depth range: each output pixel's nearest and farthest sample of
 *     the head's depth (so that only pixels on the head's edge look at their
 *     samples);
 *  2. shade: a thread per control point (before the Cardinal subdivision)
 *     shades it (tangent from its neighbours, the hair BSDF for its strand's
 *     material, of the strand's own pigment where the hair has them, every light through its deep opacity map) into a colour per
 *     control point; the subdivided points between interpolate them, as the
 *     paper does (colours at segment end points), which divides the BSDF's
 *     cost by `subdivisions`. A point the camera cannot see (off the image or
 *     behind the head), nor the segments on either side, is not shaded;
 *  3. splat: a thread per strand walks its segments' pixels at the output
 *     size: a strand's coverage of a pixel is the area of its band inside it
 *     (analytic, so it needs no supersampling). The head hides it in the
 *     share of the pixel's filter x filter samples whose head depth is
 *     nearer. The pixel gets the strand's optical depth -ln(1 - a), the part
 *     of it hidden, and its colour in the weighted blended OIT sums (McGuire
 *     and Bavoil 2013) sum(c a w) and sum(a w), all in fixed-point atomics. A
 *     thread sums its run of plots in one pixel before it adds them there:
 *     the atomics are the splat's cost. Integer sums do not depend on the
 *     order the threads run in, so the same input gives the same pixels bit
 *     for bit.
 */
import { bufferWith, compileShader, flatIndex, workgroups } from './gpu-device.ts';
import { TRANSMITTANCE_WGSL, transmittanceBindings, type DeepOpacityMaps } from './deep-opacity-maps.ts';
import { HAIR_SHADING_WGSL } from './hair-shading-wgsl.ts';
import { SCENE_WGSL } from './scene-uniforms.ts';
import { SPLAT_VIEW_WGSL, SPLAT_WALK_WGSL, SPLAT_WORKGROUP } from './strand-splat-wgsl.ts';
import { COLOR_SOURCE_SHIFT, type PackedStrands } from './strand-buffers.ts';

export interface GpuStrands { points: GPUBuffer; strandOf: GPUBuffer; firsts: GPUBuffer; pointCount: number; strandCount: number }
/**
 * The hair the camera sees: its control points (shaded), the subdivided points
 * (splatted), where each takes its colour (`colorSources`) and each source
 * strand's pigment (`strandPigmentsBuffer`).
 */
export interface CameraHair { control: GpuStrands; drawn: GpuStrands; colorSources: GPUBuffer; pigments: GPUBuffer }

export function uploadStrands(device: GPUDevice, s: PackedStrands): GpuStrands {
  return {
    points: bufferWith(device, s.points, GPUBufferUsage.STORAGE, 'hair points'),
    strandOf: bufferWith(device, s.strandOf, GPUBufferUsage.STORAGE, 'hair strand of point'),
    firsts: bufferWith(device, s.firsts, GPUBufferUsage.STORAGE, 'hair first point of strand'),
    pointCount: s.pointCount, strandCount: s.strandCount,
  };
}

/**
 * The OIT sums per output pixel, u32: the optical depth sum(-ln(1 - a)), the
 * part of it the head hides, r, g, b (times a w) and a w. Their bytes for an image.
 */
export const OIT_SUMS = 6;
export const oitBytes = (width: number, height: number) => width * height * OIT_SUMS * 4;
/** Fixed-point scales: colour and weight sums (a pixel's sum(c a w) stays under 2^32 / this), optical depth. */
export const WEIGHT_SCALE = 1 << 18;
export const DEPTH_SCALE = 1 << 16;
/** The OIT weight halves every this many cm behind the nearest hair: the front strands give the colour. */
const WEIGHT_HALVING_CM = 1.5;
const SHADE_WORKGROUP = 64;

const SHADE_WGSL = /* wgsl */ `
${SCENE_WGSL}
@group(0) @binding(0) var<uniform> scene: Scene;
@group(0) @binding(1) var<storage, read> points: array<vec4f>;
@group(0) @binding(2) var<storage, read> strandOf: array<u32>;
@group(0) @binding(3) var<storage, read_write> colors: array<vec2u>;
${transmittanceBindings(4)}
@group(0) @binding(7) var<uniform> hairShading: HairShading;
@group(0) @binding(8) var<storage, read> headRange: array<vec2f>;
@group(0) @binding(9) var<uniform> headSize: vec4u;
// Each strand's pigment (packPigments), or one entry of x < 0: the uniform's melanin for all.
@group(0) @binding(10) var<storage, read> pigments: array<vec4f>;
${TRANSMITTANCE_WGSL}
${HAIR_SHADING_WGSL}
${flatIndex(SHADE_WORKGROUP)}
/** Whether the camera cannot see x: off the image, or behind the head in all of its pixel's samples. */
fn unseen(x: vec3f) -> bool {
  let c = scene.viewProj * vec4f(x, 1.0);
  if (c.w <= 1e-3) { return true; }
  let q = vec2f((c.x / c.w * 0.5 + 0.5) * f32(headSize.x), (0.5 - c.y / c.w * 0.5) * f32(headSize.y));
  let z = c.z / c.w;
  if (q.x < 0.0 || q.y < 0.0 || q.x >= f32(headSize.x) || q.y >= f32(headSize.y) || z < 0.0 || z > 1.0) { return true; }
  return z >= headRange[u32(q.y) * headSize.x + u32(q.x)].y;
}
@compute @workgroup_size(${SHADE_WORKGROUP}) fn main(@builtin(global_invocation_id) g: vec3u, @builtin(num_workgroups) n: vec3u) {
  let i = flatIndex(g, n);
  let count = arrayLength(&strandOf);
  if (i >= count) { return; }
  let p = points[i];
  let s = strandOf[i];
  var prev = i;
  var next = i;
  if (i > 0u && strandOf[i - 1u] == s) { prev = i - 1u; }
  if (i + 1u < count && strandOf[i + 1u] == s) { next = i + 1u; }
  let a = points[prev].xyz;
  let b = points[next].xyz;
  // A point the camera cannot see, nor its segments (their ends and middles), colours nothing: it is not shaded.
  if (unseen(p.xyz) && unseen(a) && unseen(b) && unseen(0.5 * (a + p.xyz)) && unseen(0.5 * (b + p.xyz))) {
    colors[i] = vec2u(0u);
    return;
  }
  let d = b - a;
  let T = select(vec3f(0.0, 1.0, 0.0), normalize(d), dot(d, d) > 1e-20);
  let E = normalize(scene.camPos.xyz - p.xyz);
  let c = clamp(shadeHair(T, E, p.w, f32(s), p.xyz, pigments[min(s, arrayLength(&pigments) - 1u)]), vec3f(0.0), vec3f(64.0));
  colors[i] = vec2u(pack2x16float(c.rg), pack2x16float(vec2f(c.b, 0.0)));
}
`;

/** Per output pixel, the nearest and the farthest of its samples' head depths. */
const DEPTH_RANGE_WGSL = /* wgsl */ `
@group(0) @binding(0) var<uniform> size: vec4u;   // output width, height, filter, sample row (floats)
@group(0) @binding(1) var<storage, read> headDepth: array<f32>;
@group(0) @binding(2) var<storage, read_write> range: array<vec2f>;
@compute @workgroup_size(8, 8) fn main(@builtin(global_invocation_id) g: vec3u) {
  if (g.x >= size.x || g.y >= size.y) { return; }
  let f = size.z;
  var lo = 1.0;
  var hi = 0.0;
  for (var y = 0u; y < f; y++) {
    for (var x = 0u; x < f; x++) {
      let d = headDepth[(g.y * f + y) * size.w + g.x * f + x];
      lo = min(lo, d);
      hi = max(hi, d);
    }
  }
  range[g.y * size.x + g.x] = vec2f(lo, hi);
}
`;

const SPLAT_WGSL = /* wgsl */ `
${SPLAT_VIEW_WGSL}
@group(0) @binding(0) var<uniform> view: SplatView;
@group(0) @binding(1) var<storage, read> points: array<vec4f>;
@group(0) @binding(2) var<storage, read> firsts: array<u32>;
@group(0) @binding(3) var<storage, read> colors: array<vec2u>;
@group(0) @binding(7) var<storage, read> colorSources: array<u32>;
// The head's depth per sample, rows headSize.w floats apart (a copy of its depth texture: a texture load per plot is slow on SwiftShader).
@group(0) @binding(4) var<storage, read> headDepth: array<f32>;
@group(0) @binding(6) var<uniform> headSize: vec4u;
@group(0) @binding(8) var<storage, read> headRange: array<vec2f>;
@group(0) @binding(5) var<storage, read_write> sums: array<atomic<u32>>;
var<private> color0: vec3f;
var<private> color1: vec3f;
const NONE = 0xffffffffu;
/** The output pixel whose sums this thread is gathering, and them: optical depth, its hidden part, colour times a w, a w. */
var<private> pending = NONE;
var<private> pendingDepth = vec2f(0.0);
var<private> pendingSum = vec4f(0.0);
var<private> columnT = -1.0;
var<private> columnWeight = 0.0;
var<private> columnColor = vec3f(0.0);
fn flush() {
  if (pending == NONE) { return; }
  let i = pending * ${OIT_SUMS}u;
  atomicAdd(&sums[i], u32(pendingDepth.x + 0.5));
  let hidden = u32(pendingDepth.y + 0.5);
  if (hidden > 0u) { atomicAdd(&sums[i + 1u], hidden); }
  atomicAdd(&sums[i + 2u], u32(pendingSum.r + 0.5));
  atomicAdd(&sums[i + 3u], u32(pendingSum.g + 0.5));
  atomicAdd(&sums[i + 4u], u32(pendingSum.b + 0.5));
  atomicAdd(&sums[i + 5u], max(1u, u32(pendingSum.a + 0.5)));
  pending = NONE;
  pendingDepth = vec2f(0.0);
  pendingSum = vec4f(0.0);
}
/** The share of output pixel p's samples in which the head is nearer than z. */
fn hiddenShare(p: vec2i, z: f32, range: vec2f) -> f32 {
  if (z < range.x) { return 0.0; }
  if (z >= range.y) { return 1.0; }
  let f = view.size.w;
  var n = 0u;
  for (var y = 0u; y < f; y++) {
    for (var x = 0u; x < f; x++) {
      n += select(0u, 1u, z >= headDepth[(u32(p.y) * f + y) * headSize.w + u32(p.x) * f + x]);
    }
  }
  return f32(n) / f32(f * f);
}
fn plot(p: vec2i, coverage: f32, z: f32, clipW: f32, t: f32) {
  if (z < 0.0 || z > 1.0) { return; }
  let out = u32(p.y) * view.size.x + u32(p.x);
  let hidden = hiddenShare(p, z, headRange[out]);
  if (hidden >= 1.0) { return; }
  let a = min(coverage, 0.999);
  let depth = -log(1.0 - a) * ${DEPTH_SCALE}.0;
  if (out != pending) { flush(); pending = out; }
  pendingDepth += vec2f(depth, depth * hidden);
  // The weight and colour are the column's (t and clipW are): worked out once for its pixels.
  if (t != columnT) {
    columnT = t;
    columnWeight = clamp(exp2(-(clipW - view.params.w) / ${WEIGHT_HALVING_CM}), 1.0 / 256.0, 1.0) * ${WEIGHT_SCALE}.0;
    columnColor = mix(color0, color1, t);
  }
  let w = columnWeight * a * (1.0 - hidden);
  pendingSum += vec4f(columnColor * w, w);
}
/** The segment ending at point i is next: its colours. */
fn joint(i: u32) {
  color0 = color1;
  color1 = colorOf(i);
  columnT = -1.0;
}
fn unpackColor(c: vec2u) -> vec3f { return vec3f(unpack2x16float(c.x), unpack2x16float(c.y).x); }
/** Point i's colour: its control point's, or the mix of two where it lies between them. */
fn colorOf(i: u32) -> vec3f {
  let e = colorSources[i];
  let j = e >> ${COLOR_SOURCE_SHIFT}u;
  let f = f32(e & ${(1 << COLOR_SOURCE_SHIFT) - 1}u) / ${1 << COLOR_SOURCE_SHIFT}.0;
  let c = unpackColor(colors[j]);
  if (f == 0.0) { return c; }
  return mix(c, unpackColor(colors[j + 1u]), f);
}
${SPLAT_WALK_WGSL}
// A thread per strand: each point is projected and coloured once, and a run of plots goes on across its joints.
@compute @workgroup_size(${SPLAT_WORKGROUP}) fn main(@builtin(global_invocation_id) g: vec3u, @builtin(num_workgroups) n: vec3u) {
  let s = flatIndex(g, n);
  if (s + 1u >= arrayLength(&firsts)) { return; }
  color1 = colorOf(firsts[s]);
  walkStrand(s);
  flush();
}
`;

/** The head's depth as the splat reads it: per sample (rows `size.w` floats apart), and its range per output pixel. */
export interface HeadDepth {
  samples: GPUBuffer;
  /** vec4u: output width, height, filter, sample row in floats. */
  size: GPUBuffer;
  width: number; height: number;
}

export class HairPass {
  private readonly shadePipeline: GPUComputePipeline;
  private readonly rangePipeline: GPUComputePipeline;
  private readonly splatPipeline: GPUComputePipeline;
  private colors: GPUBuffer | null = null;
  private range: GPUBuffer | null = null;

  constructor(private readonly device: GPUDevice) {
    this.shadePipeline = device.createComputePipeline({ label: 'hair shade', layout: 'auto', compute: { module: compileShader(device, 'hair shade', SHADE_WGSL), entryPoint: 'main' } });
    this.rangePipeline = device.createComputePipeline({ label: 'head depth range', layout: 'auto', compute: { module: compileShader(device, 'head depth range', DEPTH_RANGE_WGSL), entryPoint: 'main' } });
    this.splatPipeline = device.createComputePipeline({ label: 'hair splat', layout: 'auto', compute: { module: compileShader(device, 'hair splat', SPLAT_WGSL), entryPoint: 'main' } });
  }

  /** Shades `hair` and splats it into `sums` (cleared here) at the output size, behind the head. */
  record(encoder: GPUCommandEncoder, hair: CameraHair, scene: GPUBuffer, shading: GPUBuffer, maps: DeepOpacityMaps, splatView: GPUBuffer, head: HeadDepth, sums: GPUBuffer): void {
    const device = this.device;
    encoder.clearBuffer(sums);
    if (hair.drawn.pointCount < 2) return;
    const { control, drawn } = hair;
    if (!this.colors || this.colors.size < control.pointCount * 8) {
      this.colors?.destroy();
      this.colors = device.createBuffer({ label: 'hair colours, per control point', size: control.pointCount * 8, usage: GPUBufferUsage.STORAGE });
    }
    const rangeBytes = head.width * head.height * 8;
    if (!this.range || this.range.size !== rangeBytes) {
      this.range?.destroy();
      this.range = device.createBuffer({ label: 'head depth range per pixel', size: rangeBytes, usage: GPUBufferUsage.STORAGE });
    }
    const colors = { binding: 3, resource: { buffer: this.colors } };
    const range = { buffer: this.range };
    let pass = encoder.beginComputePass({ label: 'head depth range' });
    pass.setPipeline(this.rangePipeline);
    pass.setBindGroup(0, device.createBindGroup({
      layout: this.rangePipeline.getBindGroupLayout(0),
      entries: [{ binding: 0, resource: { buffer: head.size } }, { binding: 1, resource: { buffer: head.samples } }, { binding: 2, resource: range }],
    }));
    pass.dispatchWorkgroups(Math.ceil(head.width / 8), Math.ceil(head.height / 8));
    pass.end();
    pass = encoder.beginComputePass({ label: 'hair shade' });
    pass.setPipeline(this.shadePipeline);
    pass.setBindGroup(0, device.createBindGroup({
      layout: this.shadePipeline.getBindGroupLayout(0),
      entries: [{ binding: 0, resource: { buffer: scene } }, { binding: 1, resource: { buffer: control.points } }, { binding: 2, resource: { buffer: control.strandOf } }, colors, ...maps.entries(4), { binding: 7, resource: { buffer: shading } },
        { binding: 8, resource: range }, { binding: 9, resource: { buffer: head.size } }, { binding: 10, resource: { buffer: hair.pigments } }],
    }));
    pass.dispatchWorkgroups(...workgroups(control.pointCount, SHADE_WORKGROUP));
    pass.end();
    pass = encoder.beginComputePass({ label: 'hair splat' });
    pass.setPipeline(this.splatPipeline);
    pass.setBindGroup(0, device.createBindGroup({
      layout: this.splatPipeline.getBindGroupLayout(0),
      entries: [
        { binding: 0, resource: { buffer: splatView } }, { binding: 1, resource: { buffer: drawn.points } }, { binding: 2, resource: { buffer: drawn.firsts } }, colors,
        { binding: 4, resource: { buffer: head.samples } }, { binding: 5, resource: { buffer: sums } }, { binding: 6, resource: { buffer: head.size } }, { binding: 7, resource: { buffer: hair.colorSources } },
        { binding: 8, resource: range },
      ],
    }));
    pass.dispatchWorkgroups(...workgroups(drawn.strandCount, SPLAT_WORKGROUP));
    pass.end();
  }

  destroy(): void {
    this.colors?.destroy();
    this.range?.destroy();
  }
}
