/**
 * The head, rasterised by WebGPU render pipelines: its colour at output size,
 * lit with the hair's shadows (the deep opacity maps), over the background;
 * and its depth alone, at the hair's sample size (the hair splat is hidden
 * behind it) and from each light (the head's shadow on the hair).
 */
import type { HeadMesh } from '../../core/head-mesh.ts';
import { bufferWith, compileShader } from './gpu-device.ts';
import { TRANSMITTANCE_WGSL, transmittanceBindings, type DeepOpacityMaps } from './deep-opacity-maps.ts';
import { AMBIENT, HEAD_ALBEDO, SURFACE_BIAS } from '../render-look.ts';
import { SCENE_WGSL } from './scene-uniforms.ts';

export interface HeadGeometry { positions: GPUBuffer; normals: GPUBuffer; indices: GPUBuffer; indexCount: number }

export function uploadHead(device: GPUDevice, head: HeadMesh): HeadGeometry {
  return {
    positions: bufferWith(device, head.positions, GPUBufferUsage.VERTEX, 'head positions'),
    normals: bufferWith(device, head.normals, GPUBufferUsage.VERTEX, 'head normals'),
    indices: bufferWith(device, head.indices, GPUBufferUsage.INDEX, 'head indices'),
    indexCount: head.indices.length,
  };
}

const POSITION_LAYOUT: GPUVertexBufferLayout = { arrayStride: 12, attributes: [{ shaderLocation: 0, offset: 0, format: 'float32x3' }] };
const NORMAL_LAYOUT: GPUVertexBufferLayout = { arrayStride: 12, attributes: [{ shaderLocation: 1, offset: 0, format: 'float32x3' }] };

/** Depth of the head through a view, into a depth32float target (cleared to the far plane). */
export class DepthOnly {
  private readonly pipeline: GPURenderPipeline;
  constructor(private readonly device: GPUDevice) {
    const module = compileShader(device, 'head depth', /* wgsl */ `
        @group(0) @binding(0) var<uniform> viewProj: mat4x4f;
        @vertex fn vs(@location(0) p: vec3f) -> @builtin(position) vec4f { return viewProj * vec4f(p, 1.0); }`);
    this.pipeline = device.createRenderPipeline({
      label: 'head depth', layout: 'auto',
      vertex: { module, entryPoint: 'vs', buffers: [POSITION_LAYOUT] },
      primitive: { topology: 'triangle-list', cullMode: 'none' },
      depthStencil: { format: 'depth32float', depthWriteEnabled: true, depthCompare: 'less' },
    });
  }

  record(encoder: GPUCommandEncoder, target: GPUTextureView, viewProj: Float32Array, head: HeadGeometry | null): void {
    const pass = encoder.beginRenderPass({ label: 'head depth', colorAttachments: [], depthStencilAttachment: { view: target, depthClearValue: 1, depthLoadOp: 'clear', depthStoreOp: 'store' } });
    if (head) {
      pass.setPipeline(this.pipeline);
      const uniform = bufferWith(this.device, viewProj, GPUBufferUsage.UNIFORM, 'head depth view');
      pass.setBindGroup(0, this.device.createBindGroup({ layout: this.pipeline.getBindGroupLayout(0), entries: [{ binding: 0, resource: { buffer: uniform } }] }));
      pass.setVertexBuffer(0, head.positions);
      pass.setIndexBuffer(head.indices, 'uint32');
      pass.drawIndexed(head.indexCount);
    }
    pass.end();
  }
}

const SHADED_WGSL = /* wgsl */ `
${SCENE_WGSL}
@group(0) @binding(0) var<uniform> scene: Scene;
${transmittanceBindings(1)}
${TRANSMITTANCE_WGSL}
struct Varying { @builtin(position) position: vec4f, @location(0) world: vec3f, @location(1) normal: vec3f }
@vertex fn vs(@location(0) p: vec3f, @location(1) n: vec3f) -> Varying {
  var v: Varying;
  v.position = scene.viewProj * vec4f(p, 1.0);
  v.world = p;
  v.normal = n;
  return v;
}
@fragment fn fs(v: Varying) -> @location(0) vec4f {
  let N = normalize(v.normal);
  let world = v.world + N * 0.05;
  let albedo = vec3f(${HEAD_ALBEDO.join(', ')});
  var c = albedo * ${AMBIENT};
  for (var i = 0u; i < scene.samples.w; i++) {
    let light = scene.lights[i];
    c += light.color.rgb * transmittance(i, world, ${SURFACE_BIAS}, ${SURFACE_BIAS}) * albedo * max(dot(N, light.dir.xyz), 0.0);
  }
  return vec4f(c, 1.0);
}
`;

/** Where HeadShading draws: `color` at output size; with `samples` 4, `color` and `depth` are multisampled and resolve into `resolved`. */
export interface HeadTarget { color: GPUTextureView; depth: GPUTextureView; samples: 1 | 4; resolved?: GPUTextureView }

/**
 * The lit head at output size, as linear light in rgba16float over the
 * background; with 4 samples a pixel (the filter's anti-aliasing of its
 * edge: WebGPU multisamples at 1 or 4), shaded once per pixel.
 */
export class HeadShading {
  private readonly pipelines = new Map<number, GPURenderPipeline>();
  constructor(private readonly device: GPUDevice) {
    const module = compileShader(device, 'head', SHADED_WGSL);
    for (const count of [1, 4]) {
      this.pipelines.set(count, device.createRenderPipeline({
        label: `head, ${count} samples`, layout: 'auto',
        vertex: { module, entryPoint: 'vs', buffers: [POSITION_LAYOUT, NORMAL_LAYOUT] },
        fragment: { module, entryPoint: 'fs', targets: [{ format: 'rgba16float' }] },
        primitive: { topology: 'triangle-list', cullMode: 'none' },
        depthStencil: { format: 'depth32float', depthWriteEnabled: true, depthCompare: 'less' },
        multisample: { count },
      }));
    }
  }

  record(encoder: GPUCommandEncoder, target: HeadTarget, scene: GPUBuffer, maps: DeepOpacityMaps, head: HeadGeometry | null, background: readonly number[]): void {
    const pass = encoder.beginRenderPass({
      label: 'head',
      colorAttachments: [{ view: target.color, resolveTarget: target.resolved, clearValue: [background[0], background[1], background[2], 1], loadOp: 'clear', storeOp: target.resolved ? 'discard' : 'store' }],
      depthStencilAttachment: { view: target.depth, depthClearValue: 1, depthLoadOp: 'clear', depthStoreOp: 'discard' },
    });
    if (head) {
      const pipeline = this.pipelines.get(target.samples)!;
      pass.setPipeline(pipeline);
      pass.setBindGroup(0, this.device.createBindGroup({ layout: pipeline.getBindGroupLayout(0), entries: [{ binding: 0, resource: { buffer: scene } }, ...maps.entries(1)] }));
      pass.setVertexBuffer(0, head.positions);
      pass.setVertexBuffer(1, head.normals);
      pass.setIndexBuffer(head.indices, 'uint32');
      pass.drawIndexed(head.indexCount);
    }
    pass.end();
  }
}
