import { defineConfig } from 'vitest/config';

// Two projects: `unit` (Node only, test/) and `browser` (e2e/, headless Chromium). `npm test`
// runs both; `npm run test:unit` the first.
export default defineConfig({
  test: {
    setupFiles: ['test/support/setup.ts'],
    testTimeout: 120_000,
    hookTimeout: 180_000,
    fileParallelism: true,
    maxWorkers: 2,
    projects: [
      { extends: true, test: { name: 'unit', include: ['test/**/*.test.ts'] } },
      { extends: true, test: { name: 'browser', include: ['e2e/**/*.test.ts'] } },
    ],
  },
});
