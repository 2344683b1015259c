/**
 * Serves the real app (built once by the test run's global setup) with the
 * real server code and opens it in the system Chromium (WebGL2 on
 * SwiftShader, so it runs on machines without a GPU).
 */
import type { AddressInfo } from 'node:net';
import type { Server } from 'node:http';
import { inject } from 'vitest';
import { chromium, type Browser, type Page } from 'playwright-core';
import { createStaticServer } from '../../src/server/static-server.ts';
import { createTrackerRelay } from '../../src/server/tracker-relay.ts';
import { requireChromium } from '../../src/cli/find-chromium.ts';

export interface AppHarness {
  url: string;
  browser: Browser;
  /** What the tracker relay logged. */
  relayLog: string[];
  /** A page of the app in a fresh browser profile, or as another tab beside `beside` (the same storage); `init` runs in it before the app. */
  open(query?: string, beside?: Page, init?: () => void): Promise<Page>;
  close(): Promise<void>;
}

export async function startApp(): Promise<AppHarness> {
  const server: Server = createStaticServer(inject('appBuild'));
  const relayLog: string[] = [];
  const relay = createTrackerRelay({ log: (line) => relayLog.push(line) });
  relay.attach(server);
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  const url = `http://127.0.0.1:${(server.address() as AddressInfo).port}/`;
  const browser = await chromium.launch({
    executablePath: requireChromium(),
    args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
  });
  return {
    url, browser, relayLog,
    async open(query = '', beside?: Page, init?: () => void) {
      const page = await (beside?.context() ?? await browser.newContext({ viewport: { width: 900, height: 700 } })).newPage();
      if (init) await page.addInitScript(init);
      const errors: string[] = [];
      page.on('pageerror', (e) => errors.push(e.message));
      await page.goto(url + query);
      (page as Page & { errors: string[] }).errors = errors;
      return page;
    },
    async close() {
      await browser.close();
      relay.close();
      await new Promise((r) => server.close(r));
    },
  };
}

/** Waits until hair is grown and at least one frame with it have been drawn. */
export async function waitForHair(page: Page, timeout = 120_000): Promise<void> {
  await page.waitForFunction(() => {
    const s = window.coif?.state();
    return !!s && !s.busy && s.hairFrames >= 1;
  }, undefined, { timeout, polling: 200 });
}
