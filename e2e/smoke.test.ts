import { afterAll, beforeAll, expect, it } from 'vitest';
import { startHarness, type Harness } from './harness.ts';

let h: Harness;
beforeAll(async () => {
  h = await startHarness();
});
afterAll(async () => {
  await h?.close();
});

it('the start page loads with WebGL2 available', async () => {
  const page = await h.newPage('/');
  const gl2 = await page.evaluate(() => !!document.createElement('canvas').getContext('webgl2'));
  expect(gl2).toBe(true);
  expect(await page.title()).toBe('hairsketch');
});
