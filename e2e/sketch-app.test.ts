import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { mkdirSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { startHarness, type Harness } from './harness.ts';
import { pen } from './sketch-pen.ts';

let h: Harness;
beforeAll(async () => { h = await startHarness(); mkdirSync('/tmp/shots', { recursive: true }); });
afterAll(async () => { await h?.close(); });

async function openApp(): Promise<Page> {
  const page = await h.newPage('/', { width: 960, height: 720 });
  await page.waitForFunction(() => (window as any).hairsketch?.ready === true, null, { timeout: 120_000 });
  return page;
}

describe('the sketching page', () => {
  it('a level-3 pen stroke implants a cluster whose strands are drawn', async () => {
    const page = await openApp();
    const p = await pen(page);
    await page.screenshot({ path: '/tmp/shots/sketch-empty.png' });
    // a scalp pixel: project a point straight down onto the crown
    const [x, y] = await page.evaluate(() => {
      const hs = (window as any).hairsketch;
      return hs.pixelOf(hs.surfaceHit([0, 60, 6], [0, -1, 0]));
    });
    await p.stroke([[x, y], [x + 10, y + 60], [x + 40, y + 150]], 0.9);
    const st = await page.evaluate(() => (window as any).hairsketch.state().lastStroke);
    console.log(st);
    await page.screenshot({ path: '/tmp/shots/sketch-one.png' });
  });
});
