// Time to the first stroke: the built site (npm run build) served statically, opened in headless
// Chromium; from navigation to the head drawn and input accepted (the page's own readyAt, ms after
// navigation start). Cold: a fresh browser profile each time, so the head and its distance field
// are built. Warm: a second visit in the same profile, so they come from the IndexedDB cache.
import { rmSync } from 'node:fs';
import { chromium } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS } from '../e2e/harness.ts';
import { buildSite, openApp, serveStatic, waitForHeadCache } from '../e2e/static-site.ts';

const RUNS = 5;

const median = (xs: number[]): number => {
  const s = [...xs].sort((a, b) => a - b),
    m = s.length >> 1;
  return s.length % 2 ? s[m]! : (s[m - 1]! + s[m]!) / 2;
};

export async function run(): Promise<Record<string, number>> {
  const dir = await buildSite();
  const site = await serveStatic(dir);
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS, headless: true });
  const cold: number[] = [],
    warm: number[] = [];
  try {
    for (let i = 0; i < RUNS; i++) {
      const context = await browser.newContext({ viewport: { width: 960, height: 720 } });
      const first = await context.newPage();
      cold.push(await openApp(first, site.url));
      await waitForHeadCache(first);
      await first.close();
      const second = await context.newPage();
      const said: string[] = [];
      second.on('console', (m) => {
        if (m.type() === 'warning' || m.type() === 'error') said.push(m.text());
      });
      warm.push(await openApp(second, site.url));
      const source = await second.evaluate(
        () => (window as unknown as { hairsketch: { headSource: string } }).hairsketch.headSource,
      );
      if (source !== 'cache')
        throw new Error(
          `page bench: the second visit ${source} the head instead of reading the cache (visit ${i + 1}; it said: ${said.join(' | ') || 'nothing'})`,
        );
      await context.close();
    }
  } finally {
    await browser.close();
    await site.close();
    rmSync(dir, { recursive: true, force: true });
  }
  return { page_ready_ms: median(cold), page_ready_warm_ms: median(warm) };
}
