import { configDefaults, defineConfig } from 'vitest/config';

/** Tests that drive Chromium: only a run that includes one of them looks for (or installs) it. */
const CHROMIUM_TESTS = ['test/browser/**/*.test.ts', 'test/render/**/*.test.ts', 'test/cli/render-command.test.ts', 'test/cli/import-command.test.ts', 'test/dataset/dataset-render.test.ts'];

export default defineConfig({
  test: {
    // Two workers on two cores: most of a browser test's time is Chromium's and the editor worker's, not the test's.
    maxWorkers: 2,
    testTimeout: 90_000,
    hookTimeout: 120_000,
    // What the browser tests poll for (a notice, a saved record) comes a frame or a save later; under the full run's
    // load that can be over expect.poll's default second, and a poll ends as soon as its condition holds.
    expect: { poll: { timeout: 10_000 } },
    projects: [
      { extends: true, test: { name: 'node', include: ['test/**/*.test.ts'], exclude: [...configDefaults.exclude, ...CHROMIUM_TESTS] } },
      // Finds (or, as root with apt, installs) the Chromium these tests drive.
      { extends: true, test: { name: 'chromium', include: CHROMIUM_TESTS, globalSetup: ['test/chromium-setup.ts'] } },
    ],
  },
});
