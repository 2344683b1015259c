/**
 * The buffers and textures a frame draws into, kept from one frame to the
 * next while their size stays: creating them every frame costs an allocation
 * and a clear each, and the interactive view draws many frames of one size.
 */
export class FrameTargets {
  private readonly held = new Map<string, { key: string; resource: GPUBuffer | GPUTexture }>();

  constructor(private readonly device: GPUDevice) {}

  /** A buffer of `size` bytes named `label` (its contents are the last frame's). */
  buffer(label: string, size: number, usage: GPUBufferUsageFlags): GPUBuffer {
    return this.take(label, `${size} ${usage}`, () => this.device.createBuffer({ label, size, usage })) as GPUBuffer;
  }

  /** A w × h texture named `label`, bindable and drawable into, of `sampleCount` samples a texel. */
  texture(label: string, w: number, h: number, format: GPUTextureFormat, usage = 0, sampleCount = 1): GPUTexture {
    const all = usage | GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.TEXTURE_BINDING;
    return this.take(label, `${w} ${h} ${format} ${all} ${sampleCount}`, () => this.device.createTexture({ label, size: [w, h], format, usage: all, sampleCount })) as GPUTexture;
  }

  private take(label: string, key: string, make: () => GPUBuffer | GPUTexture): GPUBuffer | GPUTexture {
    const got = this.held.get(label);
    if (got?.key === key) return got.resource;
    got?.resource.destroy();
    const resource = make();
    this.held.set(label, { key, resource });
    return resource;
  }

  destroy(): void {
    for (const { resource } of this.held.values()) resource.destroy();
    this.held.clear();
  }
}
