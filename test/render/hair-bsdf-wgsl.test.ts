/// <reference types="@webgpu/types" />
/**
 * HAIR_BSDF_WGSL on a real WebGPU (Chromium, SwiftShader's Vulkan on the CPU):
 * it compiles, the uniform packHairShading writes reads back field by field,
 * and strandMaterial and hairLobes give what the TypeScript mirror gives.
 */
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { chromium, type Browser, type Page } from 'playwright-core';
import type { Vec3 } from '../../src/core/vec3.ts';
import { requireChromium } from '../../src/cli/find-chromium.ts';
import {
  HAIR_BSDF_WGSL, HAIR_SHADING_BYTES, hairLobes, hairShadingFromSettings, packHairShading, strandMaterial, type HairShading,
} from '../../src/render/hair-bsdf.ts';
import { resolveRenderSettings } from '../../src/render/render-settings.ts';

/** One evaluation: directions, then seed, along and the light's transmittance. */
interface Case { T: Vec3; L: Vec3; V: Vec3; seed: number; along: number; transmittance: number }
/** Per case: the material's absorption, roughness, radial roughness, then the lobes r, tt, trt, ms and hairShade (4 floats each). */
const OUT_FLOATS = 4 * 7;

const KERNEL = /* wgsl */ `
struct Case { T: vec4f, L: vec4f, V: vec4f, extra: vec4f }
@group(0) @binding(0) var<uniform> shading: HairShading;
@group(0) @binding(1) var<storage, read> cases: array<Case>;
@group(0) @binding(2) var<storage, read_write> outs: array<vec4f>;
@group(0) @binding(3) var<storage, read_write> echo: array<f32, ${HAIR_SHADING_BYTES / 4}>;

@compute @workgroup_size(1)
fn main(@builtin(global_invocation_id) id: vec3u) {
  let c = cases[id.x];
  let m = strandMaterial(shading, c.extra.x, c.extra.y);
  let l = hairLobes(c.T.xyz, c.L.xyz, c.V.xyz, m, c.extra.z);
  let o = id.x * 7u;
  outs[o] = vec4f(m.absorption, 0.0);
  outs[o + 1u] = vec4f(m.roughness, m.radialRoughness, m.cuticleTilt, m.ior);
  outs[o + 2u] = vec4f(l.r, 0.0);
  outs[o + 3u] = vec4f(l.tt, 0.0);
  outs[o + 4u] = vec4f(l.trt, 0.0);
  outs[o + 5u] = vec4f(l.ms, 0.0);
  outs[o + 6u] = vec4f(hairShade(c.T.xyz, c.L.xyz, c.V.xyz, m, c.extra.z), 0.0);
  if (id.x == 0u) {
    let u = shading;
    let fields = array<f32, ${HAIR_SHADING_BYTES / 4}>(
      u.rootPigment.x, u.rootPigment.y, u.rootPigment.z, u.rootMelanin, u.tipPigment.x, u.tipPigment.y, u.tipPigment.z, u.tipMelanin,
      u.specularTint.x, u.specularTint.y, u.specularTint.z, u.roughness, u.radialRoughness, u.cuticleTilt, u.ior, u.melaninVariation,
      u.roughnessVariation, 0.0, 0.0, 0.0);
    for (var i = 0u; i < ${HAIR_SHADING_BYTES / 4}u; i++) { echo[i] = fields[i]; }
  }
}
`;

/** Runs the kernel in the page: the outputs per case and the uniform as the shader read it. */
async function runOnGpu(page: Page, code: string, uniform: number[], cases: number[]): Promise<{ outs: number[]; echo: number[]; errors: string[] }> {
  return page.evaluate(async ({ code, uniform, cases, outFloats, echoFloats }) => {
    const adapter = await navigator.gpu?.requestAdapter();
    if (!adapter) return { outs: [], echo: [], errors: ['no WebGPU adapter'] };
    const device = await adapter.requestDevice();
    device.pushErrorScope('validation');
    const module = device.createShaderModule({ code });
    const errors = (await module.getCompilationInfo()).messages.filter((m) => m.type === 'error').map((m) => `${m.lineNum}:${m.linePos} ${m.message}`);
    const pipeline = device.createComputePipeline({ layout: 'auto', compute: { module, entryPoint: 'main' } });
    const buffer = (data: Float32Array<ArrayBuffer>, usage: number) => {
      const b = device.createBuffer({ size: data.byteLength, usage: usage | GPUBufferUsage.COPY_DST });
      device.queue.writeBuffer(b, 0, data);
      return b;
    };
    const n = cases.length / 16;
    const outs = device.createBuffer({ size: n * outFloats * 4, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC });
    const echo = device.createBuffer({ size: echoFloats * 4, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC });
    const read = device.createBuffer({ size: (n * outFloats + echoFloats) * 4, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
    const bind = device.createBindGroup({
      layout: pipeline.getBindGroupLayout(0),
      entries: [
        { binding: 0, resource: { buffer: buffer(new Float32Array(uniform), GPUBufferUsage.UNIFORM) } },
        { binding: 1, resource: { buffer: buffer(new Float32Array(cases), GPUBufferUsage.STORAGE) } },
        { binding: 2, resource: { buffer: outs } },
        { binding: 3, resource: { buffer: echo } },
      ],
    });
    const enc = device.createCommandEncoder();
    const pass = enc.beginComputePass();
    pass.setPipeline(pipeline);
    pass.setBindGroup(0, bind);
    pass.dispatchWorkgroups(n);
    pass.end();
    enc.copyBufferToBuffer(outs, 0, read, 0, n * outFloats * 4);
    enc.copyBufferToBuffer(echo, 0, read, n * outFloats * 4, echoFloats * 4);
    device.queue.submit([enc.finish()]);
    const scoped = await device.popErrorScope();
    if (scoped) errors.push(scoped.message);
    await read.mapAsync(GPUMapMode.READ);
    const all = Array.from(new Float32Array(read.getMappedRange()));
    device.destroy();
    return { outs: all.slice(0, n * outFloats), echo: all.slice(n * outFloats), errors };
  }, { code, uniform, cases, outFloats: OUT_FLOATS, echoFloats: HAIR_SHADING_BYTES / 4 });
}

/** Deterministic unit vectors. */
function directions(n: number, seed: number): Vec3[] {
  let s = seed;
  const rnd = () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
  return Array.from({ length: n }, () => {
    const z = 2 * rnd() - 1, p = 2 * Math.PI * rnd(), r = Math.sqrt(1 - z * z);
    return [r * Math.cos(p), z, r * Math.sin(p)] as Vec3;
  });
}

function casesFor(seed: number): Case[] {
  const d = directions(3 * 40, seed);
  const cases: Case[] = [
    { T: [0, 1, 0], L: [0, 0, -1], V: [0, 0, 1], seed: 1, along: 0, transmittance: 1 }, // back-lit: TT
    { T: [0, 1, 0], L: [0, 0, 1], V: [0, -0.0698, 0.99756], seed: 2, along: 0.3, transmittance: 1 }, // the R peak
    { T: [0, 1, 0], L: [0.6, 0, 0.8], V: [0, 0, 1], seed: 3, along: 1, transmittance: 0 },
  ];
  for (let i = 0; i < 40; i++) cases.push({ T: d[3 * i], L: d[3 * i + 1], V: d[3 * i + 2], seed: 1000 + i * 37, along: (i % 5) / 4, transmittance: [1, 0.6, 0.2, 0.01][i % 4] });
  return cases;
}

const flat = (cases: Case[]) => cases.flatMap((c) => [...c.T, 0, ...c.L, 0, ...c.V, 0, c.seed, c.along, c.transmittance, 0]);

/** The mirror's numbers for a case, laid out as the kernel writes them. */
function mirror(u: HairShading, c: Case): number[] {
  const m = strandMaterial(u, c.seed, c.along);
  const l = hairLobes(c.T, c.L, c.V, m, c.transmittance);
  const shade = [0, 1, 2].map((k) => c.transmittance * (l.r[k] + l.tt[k] + l.trt[k]) + l.ms[k]);
  return [...m.absorption, 0, m.roughness, m.radialRoughness, m.cuticleTilt, m.ior, ...l.r, 0, ...l.tt, 0, ...l.trt, 0, ...l.ms, 0, ...shade, 0];
}

describe('HAIR_BSDF_WGSL on WebGPU', () => {
  let server: Server;
  let browser: Browser;
  let page: Page;
  beforeAll(async () => {
    // WebGPU needs a secure context: a page from loopback is one, about:blank is not.
    server = createServer((_, res) => res.writeHead(200, { 'content-type': 'text/html' }).end('<!doctype html><title>hair-bsdf</title>'));
    await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
    browser = await chromium.launch({
      executablePath: requireChromium(),
      args: ['--enable-unsafe-webgpu', '--use-webgpu-adapter=swiftshader', '--use-vulkan=swiftshader', '--enable-features=Vulkan'],
    });
    page = await browser.newPage();
    await page.goto(`http://127.0.0.1:${(server.address() as AddressInfo).port}/`);
  });
  afterAll(async () => {
    await browser?.close();
    await new Promise((r) => server?.close(r));
  });

  const materials: [string, object][] = [
    ['blond by melanin, varied', { melanin: 0.2, tipMelanin: 0.1, redness: 0.3, melaninVariation: 0.4, roughnessVariation: 0.5, roughness: 0.25, cuticleTilt: 3 }],
    ['dark from the old colours', { hairBase: [0.03, 0.02, 0.01], hairTip: [0.1, 0.06, 0.03], specular: [0.5, 0.5, 0.5], radialRoughness: 0.6, roughness: 0.6 }],
  ];
  for (const [name, settings] of materials) {
    it(`compiles, reads the packed uniform and matches the TypeScript mirror to 1e-4: ${name}`, async () => {
      const u = hairShadingFromSettings(resolveRenderSettings(settings));
      const packed = packHairShading(u);
      const cases = casesFor(name.length);
      const gpu = await runOnGpu(page, HAIR_BSDF_WGSL + KERNEL, Array.from(packed), flat(cases));
      expect(gpu.errors).toEqual([]);
      expect(gpu.echo).toEqual(Array.from(packed));
      const bad: string[] = [];
      cases.forEach((c, i) => {
        const want = mirror(u, c);
        want.forEach((w, k) => {
          const got = gpu.outs[i * OUT_FLOATS + k];
          if (!(Math.abs(got - w) <= 1e-4 * Math.max(1, Math.abs(w)))) bad.push(`case ${i} float ${k}: GPU ${got}, mirror ${w}`);
        });
      });
      expect(bad).toEqual([]);
      // The cases are not all zero: the back-lit one transmits, the R peak reflects.
      expect(gpu.outs[3 * 4 + 1]).toBeGreaterThan(0.01);
      expect(gpu.outs[OUT_FLOATS + 2 * 4 + 1]).toBeGreaterThan(0.01);
    });
  }
});
