// Bad input to the renderer: no strands, one strand, 512 strands on top of each other, broken
// strand arrays, and drawing buffers of 1x1 and 8000x8000 pixels. Each must render without
// errors and without a blank frame.
import { afterAll, beforeAll, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { startHarness, type Harness } from './harness.ts';
import { camera, coveredMask, frame, renderScene, type PlainStrands } from './render-helpers.ts';

let h: Harness;
beforeAll(async () => {
  h = await startHarness();
});
afterAll(async () => {
  await h?.close();
});

const W = 160,
  H = 160;
const headCam = camera([0, 8, 62], [0, 6, 0], W, H);

/** Opens the test page and collects page errors and WebGL/three.js errors from the console. */
async function open(): Promise<{ page: Page; errors: string[] }> {
  const page = await h.newPage('/bench.html', { width: W, height: H });
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => {
    if (m.type() === 'error' || /GL_INVALID|THREE\.WebGL/.test(m.text())) errors.push(m.text());
  });
  return { page, errors };
}

const count = (m: Uint8Array): number => m.reduce((s, v) => s + v, 0);

function strand(id: number, n: number, P: number, f: (s: number, k: number) => [number, number, number]): PlainStrands {
  const positions: number[] = [];
  for (let s = 0; s < n; s++) for (let k = 0; k < P; k++) positions.push(...f(s, k));
  return { clusterId: id, strandCount: n, pointsPerStrand: P, positions };
}

it('zero strands: the head alone renders', async () => {
  const { page, errors } = await open();
  const f = await renderScene(page, {
    width: W,
    height: H,
    camera: headCam,
    head: true,
    clusters: [{ clusterId: 1, strandCount: 0, pointsPerStrand: 8, positions: [] }],
  });
  expect(f.glError).toBe(0);
  expect(count(coveredMask(f))).toBeGreaterThan(1000);
  expect(f.stats.clusters).toBe(1);
  expect(f.stats.strands).toBe(0);
  // And with no clusters at all.
  await page.evaluate(() => {
    const v = (window as unknown as { __view: { setHair(s: unknown, m: unknown): void } }).__view;
    v.setHair(window.hairRender!.emptyHairstyle(), { clusters: new Map(), fill: new Map() });
  });
  const g = await frame(page);
  expect(g.stats.clusters).toBe(0);
  expect(count(coveredMask(g))).toBeGreaterThan(1000);
  expect(errors).toEqual([]);
  await page.close();
});

it('one strand is drawn', async () => {
  const { page, errors } = await open();
  const cam = camera([0, 0, 30], [0, 0, 0], W, H);
  const f = await renderScene(page, {
    width: W,
    height: H,
    camera: cam,
    clusters: [strand(1, 1, 6, (_s, k) => [-5 + 2 * k, 0.3 * Math.sin(k), 0])],
    colours: { 1: [0.8, 0.7, 0.5] },
  });
  expect(f.glError).toBe(0);
  const m = coveredMask(f);
  // 10 cm at 30 cm with a 160 px tall 35 degree view: about 80 px of strand.
  expect(count(m)).toBeGreaterThan(60);
  expect(errors).toEqual([]);
  await page.close();
});

it('a cluster of 512 strands on exactly the same curve renders like one strand, without errors', async () => {
  const { page, errors } = await open();
  const cam = camera([0, 0, 30], [0, 0, 0], W, H);
  const f = await renderScene(page, {
    width: W,
    height: H,
    camera: cam,
    clusters: [strand(1, 512, 6, (_s, k) => [-5 + 2 * k, 0.3 * Math.sin(k), 0])],
    colours: { 1: [0.8, 0.7, 0.5] },
  });
  expect(f.glError).toBe(0);
  expect(count(coveredMask(f))).toBeGreaterThan(60);
  expect(f.stats.strands).toBe(512);
  expect(errors).toEqual([]);
  await page.close();
});

it('broken strand arrays (NaN points, fewer points than the header says, one point per strand) are skipped', async () => {
  const { page, errors } = await open();
  const ok = strand(3, 4, 6, (s, k) => [-5 + 2 * k, s * 0.5, 0]);
  const nan = strand(1, 8, 6, (s, k) => [k === 2 ? NaN : -5 + 2 * k, -3 + s * 0.1, 0]);
  const short: PlainStrands = { clusterId: 2, strandCount: 100, pointsPerStrand: 6, positions: [0, 0, 0, 1, 1, 1] };
  const single = strand(4, 10, 1, (s) => [s, 2, 0]);
  const f = await renderScene(page, {
    width: W,
    height: H,
    camera: camera([0, 0, 30], [0, 0, 0], W, H),
    clusters: [nan, short, ok, single],
    colours: { 3: [0.8, 0.7, 0.5] },
  });
  expect(f.glError).toBe(0);
  expect(count(coveredMask(f))).toBeGreaterThan(100);
  expect(errors).toEqual([]);
  await page.close();
});

it('a 1x1 and an 8000x8000 view render; the big one is clamped to what the GPU allows', async () => {
  const { page, errors } = await open();
  const clusters = await page.evaluate(() =>
    window.hairRender!.syntheticStrands(2048).map((c) => ({ ...c, positions: Array.from(c.positions) })),
  );
  await renderScene(page, { width: W, height: H, camera: headCam, head: true, clusters });
  const probe = (w: number, h: number) =>
    page.evaluate(
      ({ w, h }) => {
        const v = (window as unknown as { __view: ReturnType<NonNullable<typeof window.hairRender>['createHairView']> })
          .__view;
        v.resize(w, h, 1);
        v.setCamera({ ...window.hairRender!.defaultCamera(w, h), eye: [0, 8, 62], target: [0, 6, 0] });
        const px = v.readPixels();
        const gl = v.renderer.getContext();
        const bg = [px.data[0]!, px.data[1]!, px.data[2]!];
        let covered = 0,
          seen = 0;
        const cx = (px.height >> 1) * px.width + (px.width >> 1);
        const centre = [px.data[cx * 4]!, px.data[cx * 4 + 1]!, px.data[cx * 4 + 2]!];
        // Every 7th pixel is enough to tell a blank frame from a drawn one.
        for (let i = 0; i < px.width * px.height; i += 7) {
          seen++;
          const d =
            Math.abs(px.data[i * 4]! - bg[0]!) +
            Math.abs(px.data[i * 4 + 1]! - bg[1]!) +
            Math.abs(px.data[i * 4 + 2]! - bg[2]!);
          if (d > 12) covered++;
        }
        const vp = gl.getParameter(gl.MAX_VIEWPORT_DIMS) as Int32Array;
        return {
          width: px.width,
          height: px.height,
          covered: covered / seen,
          centre,
          glError: gl.getError(),
          canvas: [v.renderer.domElement.width, v.renderer.domElement.height],
          maxSide: Math.min(vp[0]!, vp[1]!, gl.getParameter(gl.MAX_RENDERBUFFER_SIZE) as number),
        };
      },
      { w, h },
    );
  const tiny = await probe(1, 1);
  expect(tiny).toMatchObject({ width: 1, height: 1, glError: 0 });
  // The one pixel looks at the head, not at the background colour (about 51, 54, 59).
  expect(
    Math.abs(tiny.centre[0]! - 51) + Math.abs(tiny.centre[1]! - 54) + Math.abs(tiny.centre[2]! - 59),
  ).toBeGreaterThan(12);
  const big = await probe(8000, 8000);
  expect(big.glError).toBe(0);
  expect(big.width).toBeLessThanOrEqual(big.maxSide);
  expect(big.width * big.height).toBeLessThanOrEqual(3840 * 2160);
  expect(big.canvas).toEqual([big.width, big.height]);
  expect(big.covered).toBeGreaterThan(0.05);
  // Back to a normal size.
  const back = await probe(W, H);
  expect(back.width).toBe(W);
  expect(back.covered).toBeGreaterThan(0.05);
  expect(errors).toEqual([]);
  await page.close();
});
