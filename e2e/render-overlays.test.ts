// The editing overlays, read from the canvas: green tint of highlighted clusters, level-3
// semi-transparent hair, the scalp outline, the footprint circle and hairpin markers.
import { afterAll, beforeAll, expect, it } from 'vitest';
import { startHarness, type Harness } from './harness.ts';
import { camera, frame, renderScene, savePng, type Frame } from './render-helpers.ts';
import { project } from '../src/core/view/camera.ts';
import { SYNTH_CENTRE, SYNTH_RADII } from '../src/render/synthetic.ts';

let h: Harness;
beforeAll(async () => {
  h = await startHarness();
});
afterAll(async () => {
  await h?.close();
});

const W = 200,
  H = 200;

/** Pixels matching a colour test. */
function countWhere(f: Frame, test: (r: number, g: number, b: number) => boolean): number {
  let n = 0;
  for (let i = 0; i < f.width * f.height; i++) if (test(f.data[i * 4]!, f.data[i * 4 + 1]!, f.data[i * 4 + 2]!)) n++;
  return n;
}

const setOverlay = (page: import('playwright-core').Page, o: object): Promise<void> =>
  page.evaluate((o) => (window as unknown as { __view: { setOverlay(o: object): void } }).__view.setOverlay(o), o);

it('overlays change the pixels they should', async () => {
  const cam = camera([0, 30, 50], [0, 6, 0], W, H);
  const page = await h.newPage('/bench.html', { width: W, height: H });
  await page.waitForFunction(() => !!window.hairRender);
  const clusters = await page.evaluate(() =>
    window
      .hairRender!.syntheticStrands(1024, { perCluster: 256 })
      .map((c) => ({ ...c, positions: Array.from(c.positions) })),
  );
  const dark: [number, number, number] = [0.04, 0.03, 0.02];
  const base = await renderScene(page, {
    width: W,
    height: H,
    camera: cam,
    head: true,
    clusters,
    colours: Object.fromEntries(clusters.map((c) => [c.clusterId, dark])),
  });
  const greenish = (r: number, g: number, b: number): boolean => g > r + 40 && g > b + 40;
  expect(countWhere(base, greenish)).toBe(0);

  // Lengthening target: the cluster turns green.
  await setOverlay(page, { highlightIds: [1, 2] });
  const tinted = await frame(page);
  expect(countWhere(tinted, greenish)).toBeGreaterThan(300);
  await setOverlay(page, { highlightIds: [] });

  // Level 3: hair at 25% lets the skin through, so the image gets brighter and redder overall.
  await setOverlay(page, { hairOpacity: 0.25 });
  const seeThrough = await frame(page);
  await savePng(page, '/tmp/shots/render-test-level3.png');
  // The head alone (hair fully transparent) says where the skin is.
  await setOverlay(page, { hairOpacity: 0 });
  const bare = await frame(page);
  await setOverlay(page, { hairOpacity: 0.25 });
  // Where the opaque render shows dark hair over the head, red rises towards skin.
  let before = 0,
    after = 0,
    n = 0;
  for (let i = 0; i < W * H; i++) {
    // (thin hair is partly transparent even at full opacity: take the pixels it darkens clearly)
    const r = base.data[i * 4]!;
    if (bare.data[i * 4]! < 120 || r > bare.data[i * 4]! - 50) continue;
    before += r;
    after += seeThrough.data[i * 4]!;
    n++;
  }
  expect(n).toBeGreaterThan(500);
  expect(after / n).toBeGreaterThan(before / n + 30);

  // Scalp outline (blue line) and the footprint circle (white ring) on the surface.
  const top: [number, number, number] = [SYNTH_CENTRE[0], SYNTH_CENTRE[1] + SYNTH_RADII[1], SYNTH_CENTRE[2]];
  await setOverlay(page, { showScalp: true, footprint: { centre: top, normal: [0, 1, 0], radius: 2 } });
  const outlined = await frame(page);
  await savePng(page, '/tmp/shots/render-test-overlays.png');
  expect(countWhere(outlined, (r, g, b) => b > r + 60 && b > g + 30)).toBeGreaterThan(50);
  expect(countWhere(outlined, (r, g, b) => r > 235 && g > 235 && b > 235)).toBeGreaterThan(20);

  // Hairpins: green markers at the pin positions, drawn over the hair.
  await setOverlay(page, { hairOpacity: 1, showScalp: false, footprint: null, pins: [top, [0, 12, -9]] });
  const pinned = await frame(page);
  const p = project(cam, top);
  const i = Math.round(p.y) * W + Math.round(p.x);
  const [r, g, b] = [pinned.data[i * 4]!, pinned.data[i * 4 + 1]!, pinned.data[i * 4 + 2]!];
  expect(g).toBeGreaterThan(r + 60);
  expect(g).toBeGreaterThan(b + 40);
  expect(pinned.glError).toBe(0);
  await page.close();
});
