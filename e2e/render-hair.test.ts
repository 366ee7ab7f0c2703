// What makes strands read as hair, pixel by pixel: the TT lobe's glow with the light behind,
// order-independent blending where strands overlap (against the opaque MSAA ribbons), width
// taper and tip fade against the widths the ribbon should have, and the level of detail.
import { afterAll, beforeAll, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { startHarness, type Harness } from './harness.ts';
import {
  camera,
  coveredMask,
  frame,
  lock,
  renderScene,
  savePng,
  type Frame,
  type PlainStrands,
} from './render-helpers.ts';
import { project } from '../src/core/view/camera.ts';

let h: Harness;
beforeAll(async () => {
  h = await startHarness();
});
afterAll(async () => {
  await h?.close();
});

/** Calls on the page's window.__view (a HairViewDebug), written as an expression. */
const on = (page: Page, call: string): Promise<unknown> => page.evaluate(`window.__view.${call}`);

const W = 200,
  H = 200;
const cam = camera([0, 6, 48], [0, 6, 0], W, H);

function sum(f: Frame, m: Uint8Array, c: number): number {
  let s = 0;
  // In linear light, where the lobes add.
  for (let i = 0; i < m.length; i++) if (m[i]) s += ((f.data[i * 4 + c]! / 255 + 0.055) / 1.055) ** 2.4;
  return s;
}

it('lit from behind, thin hair glows in its own colour (TT); lit from the front, TT adds next to nothing', async () => {
  const page = await h.newPage('/bench.html', { width: W, height: H });
  const red: [number, number, number] = [0.42, 0.09, 0.035];
  const spec = { width: W, height: H, camera: cam, clusters: [lock(1, 300)], colours: { 1: red } };
  await renderScene(page, spec);
  // Behind the lock (which hangs at z = 8, seen from z = 48), a little above it.
  await on(page, 'setKeyLight([0, 0.1, -1])');
  const glow = await frame(page);
  await savePng(page, '/tmp/shots/render-test-backlit.png');
  await on(page, 'setLobes(0.75, 0, 1)');
  const noTT = await frame(page);
  const m = coveredMask(noTT, 6);
  const dR = sum(glow, m, 0) - sum(noTT, m, 0),
    dG = sum(glow, m, 1) - sum(noTT, m, 1);
  expect(sum(glow, m, 0)).toBeGreaterThan(1.15 * sum(noTT, m, 0));
  // Light through red hair comes out red.
  expect(dR).toBeGreaterThan(1.5 * dG);
  // From the front the same lobe barely shows.
  await on(page, 'setKeyLight(null)');
  await on(page, 'setLobes(0.75, 1.2, 1)');
  const front = await frame(page);
  await on(page, 'setLobes(0.75, 0, 1)');
  const frontNoTT = await frame(page);
  const mf = coveredMask(front);
  expect(sum(front, mf, 0)).toBeLessThan(1.03 * sum(frontNoTT, mf, 0));
  await page.close();
});

/**
 * Red strands along x a millimetre in front of blue strands along y, crossing in a grid (drawn
 * 0.25 cm wide): OIT blends the hair within its few millimetres behind the nearest strand.
 */
function grid(): PlainStrands[] {
  const line = (id: number, n: number, along: 'x' | 'y', z: number): PlainStrands => {
    const positions: number[] = [];
    for (let s = 0; s < n; s++) {
      const o = -4 + (8 * (s + 0.5)) / n;
      for (let k = 0; k < 6; k++) {
        const t = -5 + 2 * k;
        positions.push(along === 'x' ? t : o, along === 'x' ? 6 + o : 6 + t, z);
      }
    }
    return { clusterId: id, strandCount: n, pointsPerStrand: 6, positions };
  };
  return [line(1, 8, 'x', 0.1), line(2, 8, 'y', 0)];
}

it('where strands cross, OIT lets the strand behind show through; opaque MSAA does not; the draw order does not matter', async () => {
  const close = camera([0, 6, 14], [0, 6, 0], W, H);
  const colours = {
    1: [0.5, 0.03, 0.03] as [number, number, number],
    2: [0.03, 0.05, 0.5] as [number, number, number],
  };
  const page = await h.newPage('/bench.html', { width: W, height: H });
  const scene = { width: W, height: H, camera: close, shadows: false, colours };
  await renderScene(page, { ...scene, clusters: grid() });
  await on(page, 'setStrandWidth(0.25)');
  const oit = await frame(page);
  await savePng(page, '/tmp/shots/render-test-oit-grid.png');
  await on(page, 'setTransparency("msaa")');
  const msaa = await frame(page);
  await savePng(page, '/tmp/shots/render-test-msaa-grid.png');
  // The same scene with the clusters handed over in the other order.
  await renderScene(page, { ...scene, clusters: grid().reverse() });
  await on(page, 'setStrandWidth(0.25)');
  const swapped = await frame(page);
  // Crossings: pixels each grid alone covers (opaque renders of one cluster at a time).
  const alone = async (c: PlainStrands): Promise<Uint8Array> => {
    await renderScene(page, { ...scene, clusters: [c] });
    await on(page, 'setStrandWidth(0.25)');
    await on(page, 'setTransparency("msaa")');
    return coveredMask(await frame(page), 40);
  };
  const [red, blue] = [await alone(grid()[0]!), await alone(grid()[1]!)];
  const blueAt = (f: Frame): number => {
    let b = 0,
      n = 0;
    for (let i = 0; i < W * H; i++) {
      if (!red[i] || !blue[i]) continue;
      b += f.data[i * 4 + 2]!;
      n++;
    }
    expect(n).toBeGreaterThan(300);
    return b / n;
  };
  // Where they cross, the blue strand behind shows through the red one with OIT, not with MSAA.
  expect(blueAt(oit)).toBeGreaterThan(blueAt(msaa) + 20);
  let diff = 0;
  for (let i = 0; i < oit.data.length; i++) diff = Math.max(diff, Math.abs(oit.data[i]! - swapped.data[i]!));
  // Weighted blending adds up the same whatever the order the clusters are drawn in.
  expect(diff).toBeLessThanOrEqual(2);
  await page.close();
});

it('strands taper towards the tip and their tips fade', async () => {
  // Five strands along x, far apart, drawn 0.12 cm wide: over 6 px at the root.
  const close = camera([0, 0, 6], [0, 0, 0], W, H);
  const positions: number[] = [];
  const n = 5,
    P = 6;
  for (let s = 0; s < n; s++) for (let k = 0; k < P; k++) positions.push(-1.6 + (3.2 * k) / (P - 1), -1 + s * 0.5, 0);
  const page = await h.newPage('/bench.html', { width: W, height: H });
  await renderScene(page, {
    width: W,
    height: H,
    camera: close,
    shadows: false,
    clusters: [{ clusterId: 1, strandCount: n, pointsPerStrand: P, positions }],
    colours: { 1: [0.8, 0.7, 0.5] },
  });
  await on(page, 'setStrandWidth(0.12)');
  const f = await frame(page);
  await savePng(page, '/tmp/shots/render-test-taper.png');
  const bg = f.data[0]!;
  // Width (sum of coverage over a pixel column, in pixels) and peak contrast at a point along the strand.
  const at = (u: number, s: number): { width: number; peak: number } => {
    const p = project(close, [-1.6 + 3.2 * u, -1 + s * 0.5, 0]);
    const x = Math.round(p.x);
    let width = 0,
      peak = 0;
    for (let y = Math.round(p.y) - 20; y <= Math.round(p.y) + 20; y++) {
      const c = Math.max(0, f.data[(y * W + x) * 4]! - bg) / (204 - bg);
      width += Math.min(1, c);
      peak = Math.max(peak, c);
    }
    // Width in pixels of the column's own peak: the shading along the strand does not count.
    return { width: width / Math.max(peak, 1e-6), peak };
  };
  const pxPerCm = (0.5 * H) / (6 * Math.tan((17.5 * Math.PI) / 180));
  for (let s = 0; s < n; s++) {
    const root = at(0.1, s),
      mid = at(0.6, s),
      tip = at(0.97, s);
    // At the root the ribbon is its true width (0.12 cm), within a pixel and a half.
    expect(Math.abs(root.width - 0.12 * pxPerCm)).toBeLessThan(1.5);
    expect(mid.width).toBeLessThan(0.95 * root.width);
    expect(tip.width).toBeLessThan(0.5 * root.width);
    // The tip fades: fainter than the same strand further up, where it is shaded alike.
    expect(tip.peak).toBeLessThan(0.6 * mid.peak);
  }
  await page.close();
});

it('while moving, a quarter of the strands is drawn, widened so the hair covers about as much; full hair once idle', async () => {
  const page = await h.newPage('/bench.html', { width: W, height: H });
  const full = await renderScene(page, { width: W, height: H, camera: cam, clusters: [lock(1, 800)], shadows: false });
  await on(page, 'setMoving(true)');
  const moving = await frame(page);
  const m1 = (await on(page, 'mode')) as { fraction: number };
  await on(page, 'setMoving(false)');
  const idle = await frame(page);
  const m2 = (await on(page, 'mode')) as { fraction: number };
  expect(m1.fraction).toBe(0.25);
  expect(m2.fraction).toBe(1);
  expect(moving.stats.frames).toBeGreaterThan(full.stats.frames);
  const cover = (f: Frame): number => coveredMask(f).reduce((s, v) => s + v, 0);
  expect(Math.abs(cover(moving) - cover(full)) / cover(full)).toBeLessThan(0.15);
  expect(Array.from(idle.data)).toEqual(Array.from(full.data));
  expect(moving.data).not.toEqual(full.data);
  await page.close();
});
