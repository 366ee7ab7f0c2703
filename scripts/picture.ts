// npm run picture: the README's picture, made by the app itself. Replays the recorded session
// docs/picture/session.json in the page (headless Chromium, the dev server), hides the buttons and
// writes the view as docs/picture/hairsketch.webp, so the picture follows the renderer and the
// default head as they improve. `npm run picture -- --views DIR` also writes front, side and back
// PNGs of the same hairstyle to DIR, for checking it from all round.
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Page } from 'playwright-core';
import { startHarness } from '../e2e/harness.ts';
import { settle } from '../e2e/sketch-pen.ts';
import { Hand, PICTURE_YAW } from './picture-record.ts';

const DIR = resolve(import.meta.dirname, '..', 'docs', 'picture');
const LOG = resolve(DIR, 'session.json');
const OUT = resolve(DIR, 'hairsketch.webp');
const QUALITY = 0.86;

interface Hs {
  load(log: unknown): void;
  frames(): number;
  fillPending?(): boolean;
  strands(): { strands: number };
  state(): { style: { clusters: unknown[] }; camera: Record<string, unknown> };
}

/** The view canvas as WebP bytes (Chromium encodes it; screenshots come only as PNG or JPEG). */
async function webp(page: Page, png: Buffer): Promise<Buffer> {
  const b64 = await page.evaluate(
    async ([data, q]) => {
      const img = await createImageBitmap(await (await fetch(`data:image/png;base64,${data}`)).blob());
      const c = new OffscreenCanvas(img.width, img.height);
      c.getContext('2d')!.drawImage(img, 0, 0);
      const bytes = new Uint8Array(await (await c.convertToBlob({ type: 'image/webp', quality: q })).arrayBuffer());
      let s = '';
      for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
      return btoa(s);
    },
    [png.toString('base64'), QUALITY] as const,
  );
  return Buffer.from(b64, 'base64');
}

async function main(): Promise<void> {
  const viewsAt = process.argv.indexOf('--views');
  const viewsDir = viewsAt >= 0 ? process.argv[viewsAt + 1] : undefined;
  if (viewsAt >= 0 && !viewsDir) throw new Error('--views needs a folder');
  const log = JSON.parse(readFileSync(LOG, 'utf8')) as { viewport: { width: number; height: number } };
  const h = await startHarness();
  try {
    const page = await h.newPage('/', log.viewport);
    await page.waitForFunction(() => (window as unknown as { hairsketch?: { ready?: boolean } }).hairsketch?.ready);
    await page.evaluate((l) => (window as unknown as { hairsketch: Hs }).hairsketch.load(l), log);
    // only the 3D view: no buttons, messages or help over it
    await page.addStyleTag({ content: '#app > :not(#view) { display: none !important; }' });
    await settle(page);
    const stats = await page.evaluate(() => {
      const hs = (window as unknown as { hairsketch: Hs }).hairsketch;
      return { clusters: hs.state().style.clusters.length, strands: hs.strands().strands };
    });
    if (stats.clusters === 0) throw new Error(`${LOG} replays to a bald head`);
    const view = page.locator('#view');
    const image = await webp(page, await view.screenshot({ type: 'png' }));
    writeFileSync(OUT, image);
    console.log(
      `wrote ${OUT}: ${(image.length / 1024).toFixed(0)} KB, ${stats.clusters} clusters, ${stats.strands} strands`,
    );
    if (viewsDir) {
      mkdirSync(viewsDir, { recursive: true });
      await view.screenshot({ path: resolve(viewsDir, 'picture.png') });
      // turn (with the barrel button, as a person would) to the front, the right side and the back
      for (const [name, by] of [
        ['front', -PICTURE_YAW],
        ['side', 90],
        ['back', 90],
      ] as const) {
        const events: unknown[] = [];
        const hand = new Hand((ev) => events.push(ev), log.viewport);
        hand.t = 1e7; // after everything in the log
        hand.turn(by);
        await page.evaluate((evs) => {
          const hs = (window as unknown as { hairsketch: { engine: { handle(ev: unknown): void } } }).hairsketch;
          for (const ev of evs) hs.engine.handle(ev);
        }, events);
        await settle(page);
        const file = resolve(viewsDir, `${name}.png`);
        await view.screenshot({ path: file });
        console.log(`wrote ${file}`);
      }
    }
  } finally {
    await h.close();
  }
}

await main();
