/**
 * The last pass, a thread per output pixel: the hair's colour is its OIT sums'
 * sum(c a w) / sum(a w), laid over the head's colour by its coverage: the
 * hair covers 1 - exp(-D) of the share of the pixel the head leaves to it,
 * for its optical depth D = sum(-ln(1 - a)), and that share is 1 less the
 * part of D the head hides, over D. The pixel goes out through the display
 * curve as RGBA8, rows from the top.
 */
import { compileShader } from './gpu-device.ts';
import { DEPTH_SCALE, OIT_SUMS } from './hair-pass.ts';

/** Linear light to display, as the WebGL engine: an exposure curve that never clips, then sRGB gamma. */
export const DISPLAY_WGSL = 'fn display(c: vec3f) -> vec3f { return pow(1.0 - exp(-1.3 * max(c, vec3f(0.0))), vec3f(1.0 / 2.2)); }';

const RESOLVE_WGSL = /* wgsl */ `
@group(0) @binding(0) var<uniform> size: vec4u;   // output width, height
@group(0) @binding(1) var<storage, read> sums: array<u32>;
@group(0) @binding(2) var head: texture_2d<f32>;
@group(0) @binding(3) var<storage, read_write> pixels: array<u32>;
${DISPLAY_WGSL}
@compute @workgroup_size(8, 8) fn main(@builtin(global_invocation_id) g: vec3u) {
  if (g.x >= size.x || g.y >= size.y) { return; }
  let under = textureLoad(head, vec2u(g.xy), 0).rgb;
  let c = (g.y * size.x + g.x) * ${OIT_SUMS}u;
  let hair = vec3f(f32(sums[c + 2u]), f32(sums[c + 3u]), f32(sums[c + 4u])) / max(f32(sums[c + 5u]), 1.0);
  let depth = f32(sums[c]);
  let open = select(1.0, 1.0 - f32(sums[c + 1u]) / depth, depth > 0.0);
  let alpha = open * (1.0 - exp(-depth / ${DEPTH_SCALE}.0));
  let sum = hair * alpha + under * (1.0 - alpha);
  pixels[g.y * size.x + g.x] = pack4x8unorm(vec4f(display(sum), 1.0));
}
`;

export class ResolvePass {
  private readonly pipeline: GPUComputePipeline;
  constructor(private readonly device: GPUDevice) {
    this.pipeline = device.createComputePipeline({ label: 'resolve', layout: 'auto', compute: { module: compileShader(device, 'resolve', RESOLVE_WGSL), entryPoint: 'main' } });
  }

  record(encoder: GPUCommandEncoder, size: GPUBuffer, sums: GPUBuffer, head: GPUTextureView, pixels: GPUBuffer, width: number, height: number): void {
    const pass = encoder.beginComputePass({ label: 'resolve' });
    pass.setPipeline(this.pipeline);
    pass.setBindGroup(0, this.device.createBindGroup({
      layout: this.pipeline.getBindGroupLayout(0),
      entries: [{ binding: 0, resource: { buffer: size } }, { binding: 1, resource: { buffer: sums } }, { binding: 2, resource: head }, { binding: 3, resource: { buffer: pixels } }],
    }));
    pass.dispatchWorkgroups(Math.ceil(width / 8), Math.ceil(height / 8));
    pass.end();
  }
}
