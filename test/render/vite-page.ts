/** A test page of this repository served by Vite and opened in the system Chromium (WebGL2 on SwiftShader). */
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createServer } from 'vite';
import { chromium, type Page } from 'playwright-core';
import { requireChromium } from '../../src/cli/find-chromium.ts';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '../..');

/** Opens `path` (from the repository's root) and waits until the page sets `window[ready]`. */
export async function openVitePage(path: string, ready: string): Promise<{ page: Page; close(): Promise<void> }> {
  const server = await createServer({ root: ROOT, configFile: resolve(ROOT, 'vite.config.ts'), logLevel: 'silent', server: { port: 0, host: '127.0.0.1', hmr: false } });
  await server.listen();
  const browser = await chromium.launch({ executablePath: requireChromium(), args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'] })
    .catch(async (e: unknown) => { await server.close(); throw e; });
  const close = async () => {
    try { await browser.close(); } finally { await server.close(); }
  };
  try {
    const page = await browser.newPage();
    // Vite transforms the page's modules on its first load: on a busy machine that takes a while.
    await page.goto(`${server.resolvedUrls!.local[0]}${path}`, { timeout: 120_000 });
    await page.waitForFunction((flag) => (window as unknown as Record<string, unknown>)[flag] === true, ready, { timeout: 120_000 });
    return { page, close };
  } catch (e) {
    await close();
    throw e;
  }
}
