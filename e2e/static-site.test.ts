// The built site (npm run build) served by a plain static file server under a sub-path, with a
// strict Content-Security-Policy: the app starts, draws the head, takes a stroke, and on the
// second visit takes the head from its IndexedDB cache with the same result.
import { rmSync } from 'node:fs';
import { type Browser, chromium, type Page } from 'playwright-core';
import { afterAll, beforeAll, expect, it } from 'vitest';
import { CHROMIUM, CHROMIUM_ARGS } from './harness.ts';
import { pen } from './sketch-pen.ts';
import { buildSite, openApp, type StaticSite, serveStatic, waitForHeadCache } from './static-site.ts';

let dir: string;
let site: StaticSite;
let browser: Browser;

beforeAll(async () => {
  dir = await buildSite();
  site = await serveStatic(dir);
  browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS, headless: true });
});
afterAll(async () => {
  await browser?.close();
  await site?.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

/** Everything the page reported as broken: uncaught errors, console errors, CSP violations. */
function watch(page: Page): string[] {
  const problems: string[] = [];
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(`console: ${m.text()}`);
  });
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()}`));
  return problems;
}

async function open(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const seen: string[] = [];
    (window as unknown as { cspViolations: string[] }).cspViolations = seen;
    addEventListener('securitypolicyviolation', (e) =>
      seen.push(`${e.violatedDirective} ${e.blockedURI} ${e.sourceFile}:${e.lineNumber}:${e.columnNumber}`),
    );
  });
  await openApp(page, site.url);
}

type Probe = { headSource: string; clusters: string; frames: number; csp: string[] };
const probe = (page: Page): Promise<Probe> =>
  page.evaluate(() => {
    const w = window as unknown as {
      hairsketch: { headSource: string; frames(): number; state(): { style: { clusters: unknown[] } } };
      cspViolations: string[];
    };
    return {
      headSource: w.hairsketch.headSource,
      clusters: JSON.stringify(w.hairsketch.state().style.clusters),
      frames: w.hairsketch.frames(),
      csp: w.cspViolations,
    };
  });

async function implant(page: Page): Promise<Probe> {
  // a hard stroke from the top of the head down the side implants one cluster
  const [x, y] = await page.evaluate(() => {
    const hs = (
      window as unknown as {
        hairsketch: { pixelOf(p: unknown): number[]; surfaceHit(o: unknown, d: unknown): unknown };
      }
    ).hairsketch;
    return hs.pixelOf(hs.surfaceHit([3, 60, 6], [0, -1, 0]));
  });
  const p = await pen(page);
  await p.stroke(
    [
      [x!, y!],
      [x! + 8, y! + 50],
      [x! + 30, y! + 140],
    ],
    0.9,
  );
  await page.waitForFunction(
    () =>
      (window as unknown as { hairsketch: { state(): { style: { clusters: unknown[] } } } }).hairsketch.state().style
        .clusters.length > 0,
  );
  return probe(page);
}

it('the built app works from a sub-path under a strict CSP, and a second visit uses the cached head', async () => {
  const context = await browser.newContext({ viewport: { width: 960, height: 720 } });
  const first = await context.newPage();
  const problems = watch(first);
  await open(first);
  const before = await probe(first);
  expect(before.headSource).toBe('built');
  expect(before.frames).toBeGreaterThan(0);
  const a = await implant(first);
  // the head is written to the cache once the page is idle
  await waitForHeadCache(first);
  await first.close();

  // the autosave would bring the cluster back: start from an empty head on the second visit
  const second = await context.newPage();
  problems.push(...watch(second));
  await open(second);
  await second.evaluate(() =>
    (window as unknown as { hairsketch: { engine: { handle(e: unknown): void } } }).hairsketch.engine.handle({
      type: 'command',
      name: 'new',
      t: 0,
    }),
  );
  const b = await implant(second);
  expect(b.headSource).toBe('cache');
  // the same stroke on the cached head makes exactly the same cluster
  expect(b.clusters).toBe(a.clusters);
  expect([...a.csp, ...b.csp]).toEqual([]);
  expect(problems).toEqual([]);
  await context.close();
}, 300_000);

it('the built render demo loads from the same folder', async () => {
  const page = await browser.newPage({ viewport: { width: 640, height: 480 } });
  const problems = watch(page);
  await page.goto(`${site.url}demo.html`, { timeout: 90_000 });
  await page.waitForFunction(() => (window as unknown as { demo?: { ready?: boolean } }).demo?.ready, null, {
    timeout: 90_000,
  });
  expect(problems.filter((p) => !p.includes('Content Security Policy'))).toEqual([]);
  await page.close();
}, 150_000);
