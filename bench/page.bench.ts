// Time to the first stroke: the built site (npm run build) served statically, opened in headless
// Chromium; from navigation to the head drawn and input accepted (the page's own readyAt, ms after
// navigation start). Cold: a fresh browser on an empty profile, as a newcomer opens the page, so
// the head and its distance field are built. Warm: that browser closed and started again on the
// same profile, as a user comes back, so they come from the IndexedDB cache. Each visit has a
// browser of its own: a page opened in a browser whose last page just closed waited 0.8-1.6 s for
// its WebGL context while the GPU process was still tearing the old one down, and a shared
// browser left the last visit's GPU work queued ahead of the next page's first paint.
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium, type Page } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS } from '../e2e/harness.ts';
import { buildSite, openApp, serveStatic, waitForHeadCache } from '../e2e/static-site.ts';

const RUNS = 5;

/** Where a visit's time went: ms after navigation at the end of each start-up stage. */
async function stages(page: Page): Promise<Record<string, number>> {
  return page.evaluate(() => {
    const out: Record<string, number> = {};
    const nav = performance.getEntriesByType('navigation')[0] as PerformanceNavigationTiming | undefined;
    if (nav) {
      out.html = nav.responseEnd;
      out.parsed = nav.domInteractive;
    }
    for (const m of performance.getEntriesByType('mark'))
      if (m.name.startsWith('hairsketch:')) out[m.name.slice(11)] = m.startTime;
    return out;
  });
}

const stageLine = (s: Record<string, number>): string =>
  Object.entries(s)
    .map(([k, v]) => `${k} ${v.toFixed(0)}`)
    .join(', ');

const median = (xs: number[]): number => {
  const s = [...xs].sort((a, b) => a - b),
    m = s.length >> 1;
  return s.length % 2 ? s[m]! : (s[m - 1]! + s[m]!) / 2;
};

export async function run(): Promise<Record<string, number>> {
  const dir = await buildSite();
  const site = await serveStatic(dir);
  const cold: number[] = [],
    warm: number[] = [];
  const coldStages: Record<string, number>[] = [];
  try {
    for (let i = 0; i < RUNS; i++) {
      const profile = mkdtempSync(join(tmpdir(), 'hairsketch-bench-'));
      const visit = () =>
        chromium.launchPersistentContext(profile, {
          executablePath: CHROMIUM,
          args: CHROMIUM_ARGS,
          headless: true,
          viewport: { width: 960, height: 720 },
        });
      try {
        const context = await visit();
        try {
          const first = await context.newPage();
          cold.push(await openApp(first, site.url));
          coldStages.push(await stages(first));
          // each visit's stages, to see where a slow one loses its time
          console.error(`page visit ${i + 1}: ${stageLine(coldStages[i]!)}`);
          await waitForHeadCache(first);
        } finally {
          await context.close();
        }
        const again = await visit();
        try {
          const second = await again.newPage();
          const said: string[] = [];
          second.on('console', (m) => {
            if (m.type() === 'warning' || m.type() === 'error') said.push(m.text());
          });
          warm.push(await openApp(second, site.url));
          console.error(`page visit ${i + 1}, again: ${stageLine(await stages(second))}`);
          const source = await second.evaluate(
            () => (window as unknown as { hairsketch: { headSource: string } }).hairsketch.headSource,
          );
          if (source !== 'cache')
            throw new Error(
              `page bench: the second visit ${source} the head instead of reading the cache (visit ${i + 1}; it said: ${said.join(' | ') || 'nothing'})`,
            );
        } finally {
          await again.close();
        }
      } finally {
        rmSync(profile, { recursive: true, force: true });
      }
    }
  } finally {
    await site.close();
    rmSync(dir, { recursive: true, force: true });
  }
  const stageMedians: Record<string, number> = {};
  for (const k of Object.keys(coldStages[0] ?? {}))
    stageMedians[`page_ready_at_${k}_ms`] = median(coldStages.map((s) => s[k] ?? Number.NaN));
  return { page_ready_ms: median(cold), page_ready_warm_ms: median(warm), ...stageMedians };
}
