// The built site (npm run build) for browser tests and the page benchmark: built into a folder
// and served by a plain static file server, as any web host would, under a sub-path and with a
// strict Content-Security-Policy header on top of whatever the pages carry themselves.
import { createReadStream, existsSync, mkdtempSync, statSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { tmpdir } from 'node:os';
import { extname, join, normalize, resolve, sep } from 'node:path';
import type { Page } from 'playwright-core';
import { build } from 'vite';

const root = resolve(import.meta.dirname, '..');

/** No inline scripts, no eval; workers only from the site itself or blob: URLs. */
export const STRICT_CSP = [
  "default-src 'self'",
  "script-src 'self'",
  "worker-src 'self' blob:",
  "style-src 'self'",
  "img-src 'self' data: blob:",
  "connect-src 'self'",
  "object-src 'none'",
  "base-uri 'self'",
].join('; ');

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.json': 'application/json',
  '.png': 'image/png',
  '.webp': 'image/webp',
  '.svg': 'image/svg+xml',
  '.wasm': 'application/wasm',
};

/** Runs the production build into a fresh temporary folder and returns it. */
export async function buildSite(): Promise<string> {
  const outDir = mkdtempSync(join(tmpdir(), 'hairsketch-site-'));
  await build({
    root,
    configFile: resolve(root, 'vite.config.ts'),
    build: { outDir, emptyOutDir: true, reportCompressedSize: false },
    logLevel: 'error',
  });
  return outDir;
}

export interface StaticSite {
  /** The site's address, ending in the sub-path and '/'. */
  readonly url: string;
  close(): Promise<void>;
}

/** Serves `dir` read-only under `prefix` on a free loopback port. */
export async function serveStatic(dir: string, prefix = '/hairsketch/', csp = STRICT_CSP): Promise<StaticSite> {
  const server: Server = createServer((req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    if (!path.startsWith(prefix)) {
      res.writeHead(404).end();
      return;
    }
    let file = normalize(join(dir, path.slice(prefix.length)));
    if (!file.startsWith(dir + sep) && file !== dir) {
      res.writeHead(403).end();
      return;
    }
    if (existsSync(file) && statSync(file).isDirectory()) file = join(file, 'index.html');
    if (!existsSync(file)) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, {
      'Content-Type': TYPES[extname(file)] ?? 'application/octet-stream',
      'Content-Security-Policy': csp,
    });
    createReadStream(file).pipe(res);
  });
  await new Promise<void>((ok) => server.listen(0, '127.0.0.1', ok));
  const addr = server.address();
  const port = typeof addr === 'object' && addr ? addr.port : 0;
  return {
    url: `http://127.0.0.1:${port}${prefix}`,
    close: () => new Promise((ok) => server.close(() => ok())),
  };
}

/** Waits until the page has written the default head to its IndexedDB cache (it does so when idle). */
export async function waitForHeadCache(page: Page): Promise<void> {
  // page.evaluate awaits the count (a promise handed to waitForFunction may read as truthy at once)
  const count = (): Promise<number> =>
    page.evaluate(
      () =>
        new Promise<number>((ok) => {
          const req = indexedDB.open('hairsketch-head');
          req.onsuccess = () => {
            const db = req.result;
            if (!db.objectStoreNames.contains('surfaces')) {
              db.close();
              ok(0);
              return;
            }
            const n = db.transaction('surfaces', 'readonly').objectStore('surfaces').count();
            n.onsuccess = () => {
              db.close();
              ok(n.result);
            };
            n.onerror = () => ok(0);
          };
          req.onerror = () => ok(0);
        }),
    );
  const until = Date.now() + 60_000;
  while ((await count()) !== 1) {
    if (Date.now() > until) throw new Error('the head was not cached within 60 s');
    await new Promise((r) => setTimeout(r, 500));
  }
}

/** Opens the app and waits until it says it is ready; returns when that was (ms after navigation). */
export async function openApp(page: Page, url: string): Promise<number> {
  // generous: the head is built on a first visit, and CI machines are often busy
  await page.goto(url, { timeout: 90_000 });
  await page.waitForFunction(
    () => (window as unknown as { hairsketch?: { ready?: boolean } }).hairsketch?.ready,
    null,
    {
      timeout: 90_000,
    },
  );
  return page.evaluate(() => (window as unknown as { hairsketch: { readyAt: number } }).hairsketch.readyAt);
}
