import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['test/**/*.test.ts'],
    // Finds (or, as root with apt, installs) the Chromium the browser tests drive.
    globalSetup: ['test/chromium-setup.ts'],
    testTimeout: 60_000,
    hookTimeout: 120_000,
  },
});
