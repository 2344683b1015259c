/// <reference types="@webgpu/types" />
/**
 * The WebGPU device the render engine runs on: `null` where the browser has no
 * WebGPU or no adapter (then the WebGL2 engine draws). The device asks for the
 * adapter's own buffer limits, since a 2048² supersampled image needs more than
 * the default 128 MiB binding.
 */
export async function requestRenderDevice(): Promise<GPUDevice | null> {
  if (typeof navigator === 'undefined' || !navigator.gpu) return null;
  const adapter = await navigator.gpu.requestAdapter();
  if (!adapter) return null;
  return adapter.requestDevice({
    requiredLimits: {
      maxStorageBufferBindingSize: adapter.limits.maxStorageBufferBindingSize,
      maxBufferSize: adapter.limits.maxBufferSize,
      maxStorageBuffersPerShaderStage: Math.min(8, adapter.limits.maxStorageBuffersPerShaderStage),
    },
  });
}

/** A buffer holding `data`, for the given usages (plus COPY_DST). */
export function bufferWith(device: GPUDevice, data: ArrayBufferView, usage: GPUBufferUsageFlags, label: string): GPUBuffer {
  const buffer = device.createBuffer({ label, size: Math.max(16, Math.ceil(data.byteLength / 4) * 4), usage: usage | GPUBufferUsage.COPY_DST, mappedAtCreation: true });
  new Uint8Array(buffer.getMappedRange()).set(new Uint8Array(data.buffer, data.byteOffset, data.byteLength));
  buffer.unmap();
  return buffer;
}

/** Workgroups for `threads` invocations of `size` each, spread over x and y (x is capped at 65535 per dimension). */
export function workgroups(threads: number, size: number): [number, number] {
  const groups = Math.max(1, Math.ceil(threads / size));
  const x = Math.min(groups, 65535);
  return [x, Math.ceil(groups / x)];
}

/** WGSL: the flat invocation index of a 1D dispatch spread by `workgroups` (workgroup size given). */
export const flatIndex = (size: number) => `fn flatIndex(g: vec3u, n: vec3u) -> u32 { return g.x + g.y * n.x * ${size}u; }`;

const modules: { label: string; module: GPUShaderModule }[] = [];

/** A shader module, kept so that a failed render can say which WGSL did not compile (see `shaderErrors`). */
export function compileShader(device: GPUDevice, label: string, code: string): GPUShaderModule {
  const module = device.createShaderModule({ label, code });
  modules.push({ label, module });
  return module;
}

/** The compile errors of every shader made by `compileShader`, one line each: `label:line:column message`. */
export async function shaderErrors(): Promise<string[]> {
  const out: string[] = [];
  for (const { label, module } of modules) {
    for (const m of (await module.getCompilationInfo()).messages) if (m.type === 'error') out.push(`${label}:${m.lineNum}:${m.linePos} ${m.message}`);
  }
  return out;
}
