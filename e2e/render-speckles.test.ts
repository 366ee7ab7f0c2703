// No black specks in transparent hair. A single fragment whose colour is NaN poisons its pixel's
// weighted blended sum, and the pixel comes out black amid lit hair. The Marschner azimuth cosine
// is exactly -1 when the strand, the eye and the rim light (behind the hair) share a plane, and
// rounding took it past -1, into a square root. The back close-up of the demo's 200 clusters
// showed 8 such pixels in 164,399 hair pixels; the scene here puts strands in exactly such planes
// over a lock (271 specks before the cosine was clamped, none after) and renders in seconds.
import { afterAll, beforeAll, expect, it } from 'vitest';
import { startHarness, type Harness } from './harness.ts';
import { camera, type Frame, renderScene, type PlainStrands } from './render-helpers.ts';

let h: Harness;
beforeAll(async () => {
  h = await startHarness();
});
afterAll(async () => {
  await h?.close();
});

type Picture = Pick<Frame, 'width' | 'height' | 'data'>;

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

const W = 240,
  H = 180,
  P = 9;

/** 900 vertical strands 3 to 3.5 cm behind the origin, 18 cm wide: the hair the specks sit in. */
function backLock(): PlainStrands {
  const positions: number[] = [];
  for (let i = 0; i < 900; i++) {
    const x = -9 + 18 * ((i * 0.618034) % 1),
      z = -3 - 0.5 * ((i * 0.4142) % 1);
    for (let k = 0; k < P; k++) positions.push(x, 9 - 2.25 * k, z);
  }
  return { clusterId: 1, strandCount: 900, pointsPerStrand: P, positions };
}

/**
 * 40 straight strands at z = -1, each in a plane through the eye (0, 0, 40) that holds the rim
 * light's direction (camera right 0.25, up 0.55, back -0.8, as lighting.ts rigs it): on screen a
 * fan of lines from where that direction meets the plane z = -1.
 */
function rimPlaneStrands(): PlainStrands {
  const n = Math.hypot(0.25, 0.55, 0.8);
  const rim = [0.25 / n, 0.55 / n, -0.8 / n] as const;
  const z = -1,
    s = (40 - z) / -rim[2],
    ax = s * rim[0],
    ay = s * rim[1];
  const positions: number[] = [];
  for (let j = 0; j < 40; j++) {
    const dx = -9 + (18 * j) / 39 - ax,
      dy = -8 - ay;
    const t0 = (8 - ay) / dy,
      t1 = (-8 - ay) / dy;
    for (let k = 0; k < P; k++) {
      const t = t0 + ((t1 - t0) * k) / (P - 1);
      positions.push(ax + t * dx, ay + t * dy, z);
    }
  }
  return { clusterId: 2, strandCount: 40, pointsPerStrand: P, positions };
}

it('strands in the plane of the eye and the rim light leave no isolated black pixels in the transparent render', async () => {
  const page = await h.newPage('/bench.html', { width: W, height: H });
  const f = await renderScene(page, {
    width: W,
    height: H,
    camera: camera([0, 0, 40], [0, 0, 0], W, H),
    clusters: [backLock(), rimPlaneStrands()],
  });
  expect(f.glError).toBe(0);
  const mode = await page.evaluate(
    () => (window as unknown as { __view: { mode: { transparency: string } } }).__view.mode.transparency,
  );
  // SwiftShader blends half floats, so this is the weighted blended path, not the MSAA fallback.
  expect(mode).toBe('oit');
  const p: Picture = f;
  let hair = 0;
  for (let i = 0; i < W * H; i++)
    if (Math.abs(p.data[i * 4]! - p.data[0]!) + Math.abs(p.data[i * 4 + 1]! - p.data[1]!) > 12) hair++;
  // The lock fills much of the frame.
  expect(hair).toBeGreaterThan(10_000);
  const found = specks(p);
  expect(
    found.length,
    `${found.length} black specks in ${hair} hair pixels: ${JSON.stringify(found.slice(0, 3))}`,
  ).toBeLessThan(3);
}, 300_000);
