// No black specks in dense transparent hair. A single fragment whose colour is NaN (or negative)
// poisons its pixel's weighted blended sum, and the pixel comes out black amid lit hair. The
// back close-up of the demo's 200 clusters, lit from behind by the rim light, showed 9 such
// pixels in about 160,000 hair pixels before the Marschner azimuth cosine was clamped.
import { afterAll, beforeAll, expect, it } from 'vitest';
import { startHarness, type Harness } from './harness.ts';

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
  mode: string;
}

/**
 * Pixels inside the hair (it and all 8 neighbours differ from the background) that are nearly
 * black next to every one of their neighbours: at most half the darkest neighbour's luminance
 * and at least 25 levels under it. A gap between strands is darker than the strands beside it,
 * not than those along it, so hair's own texture does not count.
 */
function specks(p: Picture): { x: number; y: number; lum: number; darkestNeighbour: number }[] {
  const { width: W, height: H, data: d } = p;
  const lum = (i: number): number => 0.2126 * d[i * 4]! + 0.7152 * d[i * 4 + 1]! + 0.0722 * d[i * 4 + 2]!;
  const bg = (i: number): boolean =>
    Math.abs(d[i * 4]! - d[0]!) + Math.abs(d[i * 4 + 1]! - d[1]!) + Math.abs(d[i * 4 + 2]! - d[2]!) <= 12;
  const out: { x: number; y: number; lum: number; darkestNeighbour: number }[] = [];
  for (let y = 1; y < H - 1; y++)
    for (let x = 1; x < W - 1; x++) {
      const i = y * W + x;
      let darkest = Infinity,
        inside = !bg(i);
      for (let dy = -1; dy <= 1; dy++)
        for (let dx = -1; dx <= 1; dx++) {
          if (!dx && !dy) continue;
          const n = i + dy * W + dx;
          if (bg(n)) inside = false;
          darkest = Math.min(darkest, lum(n));
        }
      const l = lum(i);
      if (inside && l <= 0.5 * darkest && darkest - l >= 25) out.push({ x, y, lum: l, darkestNeighbour: darkest });
    }
  return out;
}

it('dense hair lit from behind has no isolated black pixels in the transparent render', async () => {
  const page = await h.newPage('/demo.html?view=back&clusters=200&dist=32', { width: 480, height: 360 });
  await page.waitForFunction(() => (window as unknown as { demo?: { ready: boolean } }).demo?.ready, null, {
    timeout: 600_000,
  });
  const p: Picture = await page.evaluate(() => {
    const view = (
      window as unknown as {
        demo: {
          view: { readPixels(): { width: number; height: number; data: Uint8Array }; mode: { transparency: string } };
        };
      }
    ).demo.view;
    const px = view.readPixels();
    return { width: px.width, height: px.height, data: Array.from(px.data), mode: view.mode.transparency };
  });
  // SwiftShader blends half floats, so this is the weighted blended path, not the MSAA fallback.
  expect(p.mode).toBe('oit');
  let hair = 0;
  for (let i = 0; i < p.width * p.height; i++)
    if (Math.abs(p.data[i * 4]! - p.data[0]!) + Math.abs(p.data[i * 4 + 1]! - p.data[1]!) > 12) hair++;
  expect(hair).toBeGreaterThan(100_000);
  const found = specks(p);
  expect(found.slice(0, 5), `${found.length} black specks in ${hair} hair pixels`).toEqual([]);
}, 900_000);
