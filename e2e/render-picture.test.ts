// Pictures for export: clean (hair opaque, no overlays whatever the editing state), at the
// size asked for (tiled past 1024 px), with a transparent background on request, and a
// front/side/back/three-quarter contact sheet; a size out of range is refused and changes nothing.
import { afterAll, beforeAll, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { startHarness, type Harness } from './harness.ts';
import { camera, frame, renderScene } from './render-helpers.ts';
import { SYNTH_CENTRE, SYNTH_RADII } from '../src/render/synthetic.ts';

let h: Harness;
beforeAll(async () => {
  h = await startHarness();
});
afterAll(async () => {
  await h?.close();
});

interface Picture {
  width: number;
  height: number;
  data: number[];
}

/** view.picture(options), decoded back to RGBA in the page. */
const picture = (page: Page, options: object): Promise<Picture | string> =>
  page.evaluate(async (o) => {
    const view = (window as unknown as { __view: { picture(o: object): Promise<Blob> } }).__view;
    try {
      const bmp = await createImageBitmap(await view.picture(o));
      const c = new OffscreenCanvas(bmp.width, bmp.height);
      const ctx = c.getContext('2d')!;
      ctx.drawImage(bmp, 0, 0);
      return {
        width: bmp.width,
        height: bmp.height,
        data: Array.from(ctx.getImageData(0, 0, bmp.width, bmp.height).data),
      };
    } catch (e) {
      return String(e);
    }
  }, options);

const W = 160,
  H = 120;
const top: [number, number, number] = [SYNTH_CENTRE[0], SYNTH_CENTRE[1] + SYNTH_RADII[1], SYNTH_CENTRE[2]];

async function scene(page: Page): Promise<void> {
  await page.waitForFunction(() => !!window.hairRender);
  const clusters = await page.evaluate(() =>
    window
      .hairRender!.syntheticStrands(512, { perCluster: 128 })
      .map((c) => ({ ...c, positions: Array.from(c.positions) })),
  );
  await renderScene(page, { width: W, height: H, camera: camera([0, 12, 55], [0, 6, 0], W, H), head: true, clusters });
}

it('a picture leaves out every overlay and shows the hair opaque, at the size asked for', async () => {
  const page = await h.newPage('/bench.html', { width: W, height: H });
  await scene(page);
  const plain = (await picture(page, { size: 200 })) as Picture;
  expect(plain.width).toBe(200);
  expect(plain.height).toBe(150);
  await page.evaluate(
    (top) =>
      (window as unknown as { __view: { setOverlay(o: object): void } }).__view.setOverlay({
        hairOpacity: 0.25,
        highlightIds: [1, 2],
        showScalp: true,
        footprint: { centre: top, normal: [0, 1, 0], radius: 2 },
        pins: [top],
      }),
    top,
  );
  const editing = await frame(page);
  const clean = (await picture(page, { size: 200 })) as Picture;
  expect(clean.data).toEqual(plain.data);
  // The view itself keeps its overlays.
  expect(Array.from((await frame(page)).data)).toEqual(Array.from(editing.data));
  await page.close();
});

it('a transparent picture has alpha 0 around the head and 255 on it; past 1024 px it is tiled without seams', async () => {
  const page = await h.newPage('/bench.html', { width: W, height: H });
  await scene(page);
  const p = (await picture(page, { size: 1100, transparent: true })) as Picture;
  expect([p.width, p.height]).toEqual([1100, 825]);
  const alpha = (x: number, y: number): number => p.data[(y * p.width + x) * 4 + 3]!;
  expect(alpha(2, 2)).toBe(0);
  expect(alpha(p.width - 3, p.height - 3)).toBe(0);
  expect(alpha(550, 412)).toBe(255);
  // Across the tile edge at x = 1024 neighbouring columns differ no more than columns inside a tile.
  let seam = 0,
    inside = 0;
  for (let y = 0; y < p.height; y++) {
    const d = (x: number): number =>
      Math.abs(p.data[(y * p.width + x) * 4 + 3]! - p.data[(y * p.width + x + 1) * 4 + 3]!);
    seam += d(1023);
    inside += d(1020);
  }
  expect(seam).toBeLessThanOrEqual(inside + 255 * 4);
  await page.close();
});

it('a contact sheet holds four different views of the head; a size out of range is refused and changes nothing', async () => {
  const page = await h.newPage('/bench.html', { width: W, height: H });
  await scene(page);
  const before = await frame(page);
  const s = (await picture(page, { size: 320, sheet: true })) as Picture;
  expect([s.width, s.height]).toEqual([320, 240]);
  const quadrant = (q: number): number[] => {
    const out: number[] = [];
    for (let y = 0; y < 120; y++)
      for (let x = 0; x < 160; x++) {
        const i = ((y + (q >> 1) * 120) * 320 + x + (q % 2) * 160) * 4;
        out.push(s.data[i]!, s.data[i + 1]!, s.data[i + 2]!);
      }
    return out;
  };
  const qs = [0, 1, 2, 3].map(quadrant);
  const bg = qs[0]!.slice(0, 3);
  for (const q of qs) {
    let covered = 0;
    for (let i = 0; i < q.length; i += 3)
      if (Math.abs(q[i]! - bg[0]!) + Math.abs(q[i + 1]! - bg[1]!) + Math.abs(q[i + 2]! - bg[2]!) > 30) covered++;
    expect(covered).toBeGreaterThan(1500);
  }
  for (let a = 0; a < 4; a++) for (let b = a + 1; b < 4; b++) expect(qs[a]).not.toEqual(qs[b]);
  for (const size of [5000, 8, 100.5]) {
    const r = await picture(page, { size });
    expect(r).toMatch(/RangeError: picture size must be a whole number of pixels from 16 to 4096/);
  }
  expect(Array.from((await frame(page)).data)).toEqual(Array.from(before.data));
  await page.close();
});
