/**
 * Vitest's global setup: the browser tests and `coif render` need a Chromium.
 * Where none is found, the test command gets the Debian package `chromium`
 * itself when it runs as root with apt (as on a fresh CI machine); otherwise
 * it stops at once with one line saying what to install. The path found is
 * passed to the tests (and the CLI they run) as CHROMIUM_PATH. The app is
 * built once here for every test file that serves it (see app-harness.ts).
 */
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { build } from 'vite';
import type { TestProject } from 'vitest/node';
import { findChromium, missingChromium } from '../src/cli/find-chromium.ts';

function installChromium(): void {
  console.log('notice: no Chromium found; installing the Debian package "chromium" (apt-get), once');
  const env = { ...process.env, DEBIAN_FRONTEND: 'noninteractive' };
  execFileSync('apt-get', ['update', '-qq'], { stdio: 'inherit', env });
  execFileSync('apt-get', ['install', '-y', '-qq', 'chromium'], { stdio: 'inherit', env });
}

declare module 'vitest' {
  export interface ProvidedContext {
    /** The built app (vite build), served by every browser test's harness. */
    appBuild: string;
  }
}

export default async function setup(project: TestProject): Promise<() => void> {
  let chromium = findChromium();
  if (!chromium && process.getuid?.() === 0 && existsSync('/usr/bin/apt-get')) {
    try {
      installChromium();
    } catch (e) {
      console.error(`coif tests: installing Chromium failed (${(e as Error).message.split('\n')[0]}): ${missingChromium()}`);
      process.exit(1);
    }
    chromium = findChromium();
  }
  if (!chromium || !existsSync(chromium)) {
    console.error(`coif tests: ${missingChromium()}`);
    process.exit(1);
  }
  process.env.CHROMIUM_PATH = chromium;
  const outDir = mkdtempSync(join(tmpdir(), 'coif-app-'));
  await build({ logLevel: 'warn', build: { outDir, emptyOutDir: true } });
  project.provide('appBuild', outDir);
  return () => rmSync(outDir, { recursive: true, force: true });
}
