// Dense shadowed hair shows no isolated black pixels: the back of the default head under 200
// clusters, close up, rendered with the transparency and, as the reference, as opaque MSAA
// ribbons (which never showed them). Half-float OIT accumulation flushed faint deep layers to
// zero and left such pixels (about 1 in 10,000 of the hair's pixels, up to 13 in this view).
import { afterAll, beforeAll, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { startHarness, type Harness } from './harness.ts';

const W = 480,
  H = 360;
let h: Harness;
let page: Page;
beforeAll(async () => {
  h = await startHarness();
  page = await h.newPage('/demo.html?view=back&hair=brown&clusters=200&dist=32', { width: W, height: H });
  await page.waitForFunction(() => (window as any).demo?.ready === true, null, { timeout: 900_000 });
}, 1_000_000);
afterAll(async () => {
  await h?.close();
});

/** Hair pixels far darker than all but one of their 8 neighbours (a dot of one or two pixels). */
async function blackDots(mode: 'oit' | 'msaa'): Promise<{ dots: number[][]; hair: number }> {
  return await page.evaluate((mode) => {
    const view = (window as any).demo.view;
    view.setTransparency(mode);
    const { width: w, height: h, data: d } = view.readPixels();
    const lum = (i: number): number => 0.2126 * d[i * 4] + 0.7152 * d[i * 4 + 1] + 0.0722 * d[i * 4 + 2];
    const bg = lum(0);
    const dots: number[][] = [];
    let hair = 0;
    for (let y = 1; y < h - 1; y++)
      for (let x = 1; x < w - 1; x++) {
        const i = y * w + x;
        const nb: number[] = [];
        for (let dy = -1; dy <= 1; dy++) for (let dx = -1; dx <= 1; dx++) if (dx || dy) nb.push(lum(i + dy * w + dx));
        if (nb.some((v) => Math.abs(v - bg) < 3)) continue; // at the silhouette
        hair++;
        nb.sort((a, b) => a - b);
        if (lum(i) < 15 && nb[1]! > 60) dots.push([x, y, Math.round(lum(i)), Math.round(nb[1]!)]);
      }
    return { dots, hair };
  }, mode);
}

it('dense shadowed hair has no isolated black pixels, as in the opaque reference render', async () => {
  const ref = await blackDots('msaa');
  const oit = await blackDots('oit');
  console.log(`speckles: ${oit.dots.length} black dots in ${oit.hair} hair pixels (reference ${ref.dots.length})`);
  expect(oit.hair).toBeGreaterThan(0.5 * W * H); // the view is filled with hair
  expect(ref.dots).toEqual([]);
  expect(oit.dots).toEqual([]);
}, 900_000);
