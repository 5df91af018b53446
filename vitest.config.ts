import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['tests/unit/**/*.test.ts', 'tests/cli/**/*.test.ts', 'web/**/*.test.ts'],
    testTimeout: 120_000,
    hookTimeout: 300_000,
    // The command-line tests run the real core on two cores: one file at a time.
    fileParallelism: false,
    // The app's words (web/i18n), registered once as the page does, so that
    // the app's logic says its English in the tests.
    setupFiles: ['web/i18n/catalogue.ts'],
  },
});
