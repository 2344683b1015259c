/**
 * Deep opacity maps (Yuksel and Keyser 2008; REFERENCE "Self-shadowing") for
 * each shadow-casting light, made by the strand splatter:
 *  1. the head's depth from the light (a depth-only render pass);
 *  2. the depth of the first hair (a splat with atomicMax of 1 - depth);
 *  3. the hair's optical depth in three layers behind it and the rest in a
 *     fourth (a splat adding each strand's coverage of a texel, fixed point).
 * A strand covers a texel by its real width, so a map's opacity is the hair's
 * physical density seen from the light. Maps of all lights share one buffer
 * (layer k of the lights that cast shadows).
 */
import { LAYERS_CM } from '../light-maps.ts';
import { bufferWith, compileShader, workgroups } from './gpu-device.ts';
import type { DepthOnly, HeadGeometry } from './head-pass.ts';
import { packSplatView, SPLAT_VIEW_WGSL, SPLAT_WALK_WGSL, SPLAT_WORKGROUP } from './strand-splat-wgsl.ts';
import type { GpuStrands } from './hair-pass.ts';
import type { View } from './views.ts';

/** Fixed-point scale of the optical depth in the maps (and TRANSMITTANCE_WGSL's reading of it). */
const OPACITY_SCALE = 4096;

const FIRST_WGSL = /* wgsl */ `
${SPLAT_VIEW_WGSL}
@group(0) @binding(0) var<uniform> view: SplatView;
@group(0) @binding(1) var<storage, read> points: array<vec4f>;
@group(0) @binding(2) var<storage, read> firsts: array<u32>;
@group(0) @binding(3) var<storage, read_write> first: array<atomic<u32>>;
fn plot(p: vec2i, coverage: f32, z: f32, clipW: f32, t: f32) {
  if (z < 0.0 || z > 1.0) { return; }
  let i = view.size.z * view.size.x * view.size.y + u32(p.y) * view.size.x + u32(p.x);
  // 1 - depth is positive, so its bits order as the floats do: the max is the nearest hair (0: none).
  atomicMax(&first[i], bitcast<u32>(1.0 - z));
}
fn joint(i: u32) {}
${SPLAT_WALK_WGSL}
@compute @workgroup_size(${SPLAT_WORKGROUP}) fn main(@builtin(global_invocation_id) g: vec3u, @builtin(num_workgroups) n: vec3u) {
  walkStrand(flatIndex(g, n));
}
`;

const LAYERS_WGSL = /* wgsl */ `
${SPLAT_VIEW_WGSL}
@group(0) @binding(0) var<uniform> view: SplatView;
@group(0) @binding(1) var<storage, read> points: array<vec4f>;
@group(0) @binding(2) var<storage, read> firsts: array<u32>;
@group(0) @binding(3) var<storage, read> first: array<u32>;
@group(0) @binding(4) var<storage, read_write> layers: array<atomic<u32>>;
@group(0) @binding(5) var<uniform> ends: vec4f;
fn plot(p: vec2i, coverage: f32, z: f32, clipW: f32, t: f32) {
  if (z < 0.0 || z > 1.0) { return; }
  let i = view.size.z * view.size.x * view.size.y + u32(p.y) * view.size.x + u32(p.x);
  let behind = z - (1.0 - bitcast<f32>(first[i]));
  let layer = select(select(select(3u, 2u, behind < ends.z), 1u, behind < ends.y), 0u, behind < ends.x);
  atomicAdd(&layers[i * 4u + layer], u32(coverage * ${OPACITY_SCALE}.0 + 0.5));
}
fn joint(i: u32) {}
${SPLAT_WALK_WGSL}
@compute @workgroup_size(${SPLAT_WORKGROUP}) fn main(@builtin(global_invocation_id) g: vec3u, @builtin(num_workgroups) n: vec3u) {
  walkStrand(flatIndex(g, n));
}
`;

/**
 * WGSL: `transmittance(light, world, headBias, hairBias)`, the share of light
 * `light` reaching a point (0 behind the head), each bias toward the light in
 * map depth units. The four texels around the point are read and blended
 * bilinearly, so shadow edges are soft, not a texel's steps; within a texel the
 * opacity grows linearly between the layer ends (Yuksel and Keyser 2008).
 * A strand looks up at least a first layer nearer the light (`hairBias`), so
 * the outer hair does not shadow itself with its own layer's opacity.
 * Expects `scene: Scene` and the maps bound as `lightHeadDepth`, `lightFirst`
 * and `lightLayers`.
 */
export const TRANSMITTANCE_WGSL = /* wgsl */ `
fn texelTransmittance(k: u32, size: u32, texel: vec2u, headZ: f32, z: f32, l: vec3f) -> f32 {
  if (headZ > textureLoad(lightHeadDepth, texel, k, 0)) { return 0.0; }
  let i = k * size * size + texel.y * size + texel.x;
  let behind = z - (1.0 - bitcast<f32>(lightFirst[i]));
  if (behind <= 0.0) { return 1.0; }
  let o = vec4f(lightLayers[i]) / ${OPACITY_SCALE}.0;
  let omega = o.x * clamp(behind / l.x, 0.0, 1.0) + o.y * clamp((behind - l.x) / (l.y - l.x), 0.0, 1.0)
    + o.z * clamp((behind - l.y) / (l.z - l.y), 0.0, 1.0) + select(0.0, o.w, behind > l.z);
  return exp(-omega);
}
fn transmittance(li: u32, world: vec3f, headBias: f32, hairBias: f32) -> f32 {
  let light = scene.lights[li];
  if (light.dir.w < 0.0) { return 1.0; }
  let k = u32(light.dir.w);
  let c = light.viewProj * vec4f(world, 1.0);
  let uv = vec2f(c.x * 0.5 + 0.5, 0.5 - c.y * 0.5);
  if (any(uv < vec2f(0.0)) || any(uv >= vec2f(1.0))) { return 1.0; }
  let size = scene.mapInfo.x;
  // Texel centres sit at half-integers: the four around the point and its weights.
  let p = uv * f32(size) - 0.5;
  let base = floor(p);
  let f = p - base;
  let last = vec2i(i32(size) - 1);
  let t0 = vec2u(clamp(vec2i(base), vec2i(0), last));
  let t1 = vec2u(clamp(vec2i(base) + 1, vec2i(0), last));
  let headZ = c.z - headBias;
  let z = c.z - hairBias;
  let l = light.layers.xyz;
  let top = mix(texelTransmittance(k, size, t0, headZ, z, l), texelTransmittance(k, size, vec2u(t1.x, t0.y), headZ, z, l), f.x);
  let bottom = mix(texelTransmittance(k, size, vec2u(t0.x, t1.y), headZ, z, l), texelTransmittance(k, size, t1, headZ, z, l), f.x);
  return mix(top, bottom, f.y);
}
`;

/** The WGSL declarations TRANSMITTANCE_WGSL reads, at bindings `from` .. `from + 2` of group 0. */
export const transmittanceBindings = (from: number) => /* wgsl */ `
@group(0) @binding(${from}) var lightHeadDepth: texture_depth_2d_array;
@group(0) @binding(${from + 1}) var<storage, read> lightFirst: array<u32>;
@group(0) @binding(${from + 2}) var<storage, read> lightLayers: array<vec4u>;
`;

export class DeepOpacityMaps {
  readonly headDepth: GPUTexture;
  readonly first: GPUBuffer;
  readonly layers: GPUBuffer;
  /** What map k was last made for (the renderer's cache key). */
  readonly keys: string[] = [];
  private readonly firstPipeline: GPUComputePipeline;
  private readonly layersPipeline: GPUComputePipeline;

  constructor(private readonly device: GPUDevice, readonly size: number, readonly count: number, private readonly depthOnly: DepthOnly) {
    const n = Math.max(1, count);
    this.headDepth = device.createTexture({ label: 'light head depth', size: [size, size, n], format: 'depth32float', usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.TEXTURE_BINDING });
    this.first = device.createBuffer({ label: 'light first hair', size: size * size * n * 4, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST });
    this.layers = device.createBuffer({ label: 'light opacity layers', size: size * size * n * 16, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST });
    this.firstPipeline = device.createComputePipeline({ label: 'first hair', layout: 'auto', compute: { module: compileShader(device, 'first hair', FIRST_WGSL), entryPoint: 'main' } });
    this.layersPipeline = device.createComputePipeline({ label: 'opacity layers', layout: 'auto', compute: { module: compileShader(device, 'opacity layers', LAYERS_WGSL), entryPoint: 'main' } });
  }

  /** The layer ends of `view`'s maps, in its depth units. */
  static layerEnds(view: View): [number, number, number] {
    return LAYERS_CM.map((cm) => cm / view.depthRangeCm) as [number, number, number];
  }

  /**
   * Records map `k` for a light seen through `view`: the head's depth, then the
   * hair's (every strand `widthScale` times as wide when a subset stands for all).
   */
  record(encoder: GPUCommandEncoder, k: number, view: View, head: HeadGeometry | null, hair: GpuStrands | null, rootWidthCm: number, tipWidth: number): void {
    const S = this.size, texels = S * S;
    this.depthOnly.record(encoder, this.headDepth.createView({ dimension: '2d', baseArrayLayer: k, arrayLayerCount: 1 }), view.viewProj, head);
    encoder.clearBuffer(this.first, k * texels * 4, texels * 4);
    encoder.clearBuffer(this.layers, k * texels * 16, texels * 16);
    if (!hair || hair.pointCount < 2) return;
    const device = this.device;
    const uniform = bufferWith(device, new Uint8Array(packSplatView(view.viewProj, S, S, k, view.pixelsPerCm, rootWidthCm, tipWidth, 0)), GPUBufferUsage.UNIFORM, 'light view');
    const ends = bufferWith(device, new Float32Array([...DeepOpacityMaps.layerEnds(view), 0]), GPUBufferUsage.UNIFORM, 'layer ends');
    const [x, y] = workgroups(hair.strandCount, SPLAT_WORKGROUP);
    const geometry = [{ binding: 0, resource: { buffer: uniform } }, { binding: 1, resource: { buffer: hair.points } }, { binding: 2, resource: { buffer: hair.firsts } }];
    let pass = encoder.beginComputePass({ label: 'first hair' });
    pass.setPipeline(this.firstPipeline);
    pass.setBindGroup(0, device.createBindGroup({ layout: this.firstPipeline.getBindGroupLayout(0), entries: [...geometry, { binding: 3, resource: { buffer: this.first } }] }));
    pass.dispatchWorkgroups(x, y);
    pass.end();
    pass = encoder.beginComputePass({ label: 'opacity layers' });
    pass.setPipeline(this.layersPipeline);
    pass.setBindGroup(0, device.createBindGroup({
      layout: this.layersPipeline.getBindGroupLayout(0),
      entries: [...geometry, { binding: 3, resource: { buffer: this.first } }, { binding: 4, resource: { buffer: this.layers } }, { binding: 5, resource: { buffer: ends } }],
    }));
    pass.dispatchWorkgroups(x, y);
    pass.end();
  }

  /** Bind group entries for `transmittanceBindings(from)`. */
  entries(from: number): GPUBindGroupEntry[] {
    return [
      { binding: from, resource: this.headDepth.createView({ dimension: '2d-array' }) },
      { binding: from + 1, resource: { buffer: this.first } },
      { binding: from + 2, resource: { buffer: this.layers } },
    ];
  }

  destroy(): void {
    this.headDepth.destroy();
    this.first.destroy();
    this.layers.destroy();
  }
}
