// The page fetches nothing a file names: every page carries the Content-Security-Policy (meta and
// server header), and hostile glTF/GLB files that point at another server make no request to it.
import { createServer, type Server } from 'node:http';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { PAGE_CSP, SERVER_CSP } from '../src/app/csp.ts';
import { glbOf, triangleGltf } from '../test/support/glb.ts';
import { startHarness, type Harness } from './harness.ts';

let h: Harness;
let bait: Server;
let baitUrl = '';
const hits: string[] = [];
beforeAll(async () => {
  h = await startHarness();
  // Another origin that counts every request made to it.
  bait = createServer((req, res) => {
    hits.push(req.url ?? '');
    res.end('x');
  });
  await new Promise<void>((r) => bait.listen(0, '127.0.0.1', r));
  const a = bait.address();
  baitUrl = `http://127.0.0.1:${typeof a === 'object' && a ? a.port : 0}`;
});
afterAll(async () => {
  await h?.close();
  await new Promise((r) => bait?.close(r));
});

describe('Content-Security-Policy', () => {
  it('is in the meta of every page and in the server header', async () => {
    for (const path of ['/', '/bench.html', '/demo.html']) {
      const res = await fetch(h.baseUrl + path);
      expect(res.headers.get('content-security-policy'), path).toBe(SERVER_CSP);
      const html = await res.text();
      const meta = /<meta\s+http-equiv="Content-Security-Policy"\s+content="([^"]*)"/.exec(html);
      expect(meta?.[1], path).toBe(PAGE_CSP);
    }
  });

  it('a hostile GLB or glTF is refused and requests nothing; the page itself cannot reach another origin', async () => {
    const page: Page = await h.newPage('/', { width: 640, height: 480 });
    page.on('dialog', (d) => void d.accept());
    const outside: string[] = [];
    page.on('request', (r) => {
      if (!r.url().startsWith(h.baseUrl) && !r.url().startsWith('data:') && !r.url().startsWith('blob:'))
        outside.push(r.url());
    });
    await page.waitForFunction(() => (window as any).hairsketch?.ready === true, null, { timeout: 120_000 });
    const open = async (name: string, buffer: Buffer) => {
      const chooser = page.waitForEvent('filechooser');
      await page.click('#btn-load');
      await (await chooser).setFiles({ name, mimeType: 'application/octet-stream', buffer });
      await page.waitForFunction((n) => (window as any).hairsketch.files.message?.text.includes(n), `open ${name}`, {
        timeout: 60_000,
      });
      const text = await page.evaluate(() => (window as any).hairsketch.files.message.text as string);
      expect(text).toContain('refers to a separate file');
      return text;
    };
    const glb = triangleGltf((j) => {
      (j.buffers as Record<string, unknown>[]).push({ uri: `${baitUrl}/buffer.bin`, byteLength: 4 });
    });
    expect(await open('hostile.glb', Buffer.from(glbOf(glb.json, glb.bin)))).toContain('hostile.glb');
    const img = triangleGltf((j) => {
      (j.buffers as Record<string, unknown>[])[0]!.uri =
        `data:application/octet-stream;base64,${Buffer.from(glb.bin).toString('base64')}`;
      j.images = [{ uri: `${baitUrl}/skin.png` }];
    });
    const spelt = JSON.stringify(img.json).replace('"uri":"http', '"\\u0075ri":"http');
    expect(await open('hostile.gltf', Buffer.from(spelt))).toContain('images[0]');

    // Even if a loader asked, the policy would stop it: an image and a fetch to the other origin.
    const blocked = await page.evaluate(async (url) => {
      const seen: string[] = [];
      document.addEventListener('securitypolicyviolation', (e) => seen.push(e.violatedDirective));
      const im = new Image();
      im.src = `${url}/probe.png`;
      document.body.append(im);
      const fetched = await fetch(`${url}/probe`).then(
        () => 'fetched',
        () => 'refused',
      );
      await new Promise((r) => setTimeout(r, 300));
      return { fetched, seen };
    }, baitUrl);
    expect(blocked.fetched).toBe('refused');
    expect(blocked.seen).toEqual(expect.arrayContaining(['img-src', 'connect-src']));
    expect(hits).toEqual([]);
    expect(outside.filter((u) => !u.includes('/probe'))).toEqual([]);
    await page.close();
  });
});
