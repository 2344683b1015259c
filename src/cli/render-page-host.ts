/**
 * The render page in headless Chromium, served from the sources by Vite: what
 * `coif render` and the render benchmark draw with.
 */
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { RenderRequest } from '../render/render-request.ts';

/** A failure outside the user's options: no browser, no WebGL, a page error. Exit code 1. */
export class RenderError extends Error {
  override name = 'RenderError';
}

export interface RenderReply {
  width: number; height: number; pixels: string;
  passes: { pass: string; ms: number }[];
  strands: number; segments: number; modelMs: number;
  /** The engine that drew, and why it is not the one asked for (if so). */
  engine: 'webgpu' | 'webgl'; notices: string[];
}

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '../..');

export async function openRenderPage(chromiumPath: string) {
  const { createServer } = await import('vite');
  const server = await createServer({ root: ROOT, configFile: resolve(ROOT, 'vite.config.ts'), logLevel: 'silent', server: { port: 0, host: '127.0.0.1', hmr: false } });
  await server.listen();
  const { chromium } = await import('playwright-core');
  // WebGL2 and WebGPU on the CPU (SwiftShader) everywhere; COIF_GPU=1 lets Chromium use the GPU where there is one.
  // (WebGPU is still behind a flag on Linux; without Vulkan on SwiftShader its device is lost at the first frame.)
  const args = process.env.COIF_GPU === '1'
    ? ['--ignore-gpu-blocklist', '--enable-gpu', '--enable-unsafe-webgpu']
    : ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', '--enable-unsafe-webgpu', '--use-webgpu-adapter=swiftshader', '--use-vulkan=swiftshader', '--enable-features=Vulkan'];
  const browser = await chromium.launch({ executablePath: chromiumPath, args })
    .catch(async (e: Error) => { await server.close(); throw new RenderError(`Chromium at ${chromiumPath} did not start: ${e.message.split('\n')[0]}`); });
  const close = async () => {
    try { await browser.close(); } finally { await server.close(); }
  };
  try {
    const page = await browser.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    // Vite transforms the page's modules on its first load: on a busy machine that takes a while.
    await page.goto(`${server.resolvedUrls!.local[0]}render.html`, { timeout: 120_000 });
    await page.waitForFunction(() => (window as unknown as { coifRenderReady?: boolean }).coifRenderReady, undefined, { timeout: 120_000 })
      .catch(() => { throw new RenderError(`the render page did not start${errors.length ? ': ' + errors.join('; ') : ''}`); });
    return {
      page,
      render: (request: RenderRequest): Promise<RenderReply> =>
        page.evaluate((req) => (window as unknown as { coifRender: { render(r: RenderRequest): RenderReply } }).coifRender.render(req), request)
          .catch((e: Error) => { throw new RenderError(e.message.replace(/^.*?Error: /s, '').split('\n')[0]); }),
      close,
    };
  } catch (e) {
    await close();
    throw e;
  }
}
