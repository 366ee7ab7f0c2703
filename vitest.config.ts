import { defineConfig } from 'vitest/config';

// Unit and property tests run in Node; e2e/ holds the browser tests (also run by `npm test`).
export default defineConfig({
  test: {
    include: ['test/**/*.test.ts', 'e2e/**/*.test.ts'],
    setupFiles: ['test/setup.ts'],
    testTimeout: 120_000,
    hookTimeout: 180_000,
    fileParallelism: true,
    maxWorkers: 2,
  },
});
