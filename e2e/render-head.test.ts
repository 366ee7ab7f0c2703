// The bald default head in the app, lit by the key light: its self-shadow must look like a soft
// studio light, not a shadow map's texel grid. Jagged (aliased) shadow edges and grazing-angle
// acne show up as short, steep reversals of brightness along pixel rows and columns; a smoothly
// shaded head has few, only where its shape has creases (eyes, nostrils, lips, ears). The hair's
// shadow on the head must survive the filtering.
import { afterAll, beforeAll, expect, it } from 'vitest';
import { startHarness, type Harness } from './harness.ts';
import type { Page } from 'playwright-core';
import { basis, project, type Camera } from '../src/core/view/camera.ts';
import type { Vec3 } from '../src/core/math/vec3.ts';
import { camera, frame, luminance, renderScene, savePng, type Frame } from './render-helpers.ts';
import { SYNTH_CENTRE, SYNTH_RADII } from '../src/render/synthetic.ts';

let h: Harness;
beforeAll(async () => {
  h = await startHarness();
});
afterAll(async () => {
  await h?.close();
});

interface Shot {
  width: number;
  height: number;
  lum: Float32Array;
  mask: Uint8Array;
}

/** Renders the app's view from the default camera turned by `turnDeg` about the head's up axis. */
async function shoot(page: Page, turnDeg: number, shadows: boolean): Promise<Shot> {
  const r = await page.evaluate(
    ([deg, shadows]) => {
      const hs = (
        window as unknown as {
          hairsketch: {
            engine: { camera: Camera };
            view: {
              setCamera(c: Camera): void;
              setShadows(on: boolean): void;
              setOverlay(o: object): void;
              readPixels(): { width: number; height: number; data: Uint8Array };
            };
          };
        }
      ).hairsketch;
      const c = hs.engine.camera;
      const a = (deg * Math.PI) / 180;
      const dx = c.eye[0] - c.target[0],
        dz = c.eye[2] - c.target[2];
      hs.view.setShadows(shadows);
      hs.view.setOverlay({ showScalp: false, footprint: null, pins: [], highlightIds: [] });
      hs.view.setCamera({
        ...c,
        eye: [
          c.target[0] + dx * Math.cos(a) + dz * Math.sin(a),
          c.eye[1],
          c.target[2] - dx * Math.sin(a) + dz * Math.cos(a),
        ],
      });
      const px = hs.view.readPixels();
      let s = '';
      for (let i = 0; i < px.data.length; i++) s += String.fromCharCode(px.data[i]!);
      return { width: px.width, height: px.height, b64: btoa(s) };
    },
    [turnDeg, shadows] as const,
  );
  const d = new Uint8Array(Buffer.from(r.b64, 'base64'));
  const n = r.width * r.height;
  const lum = new Float32Array(n),
    mask = new Uint8Array(n);
  for (let i = 0; i < n; i++) {
    lum[i] = 0.2126 * d[i * 4]! + 0.7152 * d[i * 4 + 1]! + 0.0722 * d[i * 4 + 2]!;
    mask[i] =
      Math.abs(d[i * 4]! - d[0]!) + Math.abs(d[i * 4 + 1]! - d[1]!) + Math.abs(d[i * 4 + 2]! - d[2]!) > 30 ? 1 : 0;
  }
  return { width: r.width, height: r.height, lum, mask };
}

/**
 * Steep reversals: along every row and column of head pixels (3 px clear of the silhouette),
 * places where the brightness rises by more than `step` per pixel and, within `span` pixels,
 * falls by more than `step` (or the other way round): the teeth of an aliased edge or acne.
 * Returns the pixel index of each.
 */
function steepReversals(s: Shot, step = 6, span = 6): number[] {
  const { width: W, height: H, lum, mask } = s;
  const inside = (x: number, y: number): boolean => {
    for (let dy = -3; dy <= 3; dy++)
      for (let dx = -3; dx <= 3; dx++) {
        const xx = x + dx,
          yy = y + dy;
        if (xx < 0 || yy < 0 || xx >= W || yy >= H || !mask[yy * W + xx]) return false;
      }
    return true;
  };
  const ok = new Uint8Array(W * H);
  for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) ok[y * W + x] = inside(x, y) ? 1 : 0;
  const hits: number[] = [];
  const line = (at: (k: number) => number, n: number): void => {
    let lastSign = 0,
      lastK = -1e9;
    for (let k = 0; k + 1 < n; k++) {
      const i = at(k),
        j = at(k + 1);
      if (!ok[i] || !ok[j]) {
        lastSign = 0;
        continue;
      }
      const d = lum[j]! - lum[i]!;
      if (Math.abs(d) <= step) continue;
      const sg = Math.sign(d);
      if (lastSign !== 0 && sg !== lastSign && k - lastK <= span) hits.push(i);
      lastSign = sg;
      lastK = k;
    }
  };
  for (let y = 0; y < H; y++) line((k) => y * W + k, W);
  for (let x = 0; x < W; x++) line((k) => k * W + x, H);
  return hits;
}

it('the bald head is shaded softly: no jagged shadow edges or acne from the key light, front or side', async () => {
  const page = await h.newPage('/', { width: 900, height: 700 });
  await page.waitForFunction(() => (window as unknown as { hairsketch?: { ready: boolean } }).hairsketch?.ready, null, {
    timeout: 120_000,
  });
  for (const turn of [0, 80]) {
    // The head's creases give steep reversals without any shadow: only those the shadow adds count.
    const off = await shoot(page, turn, false);
    const crease = new Set<number>();
    for (const i of steepReversals(off))
      for (let dy = -2; dy <= 2; dy++) for (let dx = -2; dx <= 2; dx++) crease.add(i + dy * off.width + dx);
    const on = await shoot(page, turn, true);
    let n = 0;
    for (const m of on.mask) n += m;
    expect(n).toBeGreaterThan(50_000); // the head fills a good part of the view
    const added = steepReversals(on).filter((i) => !crease.has(i)).length;
    // Measured (SwiftShader, 900x700): hard shadow-map edges added 1603 (front) and 3646 (side)
    // here, about 136 and 243 per 10,000 head pixels; the filtered shadow adds about 14 and 0.
    expect((added / n) * 10_000, `turn ${turn}: ${added} added over ${n} head pixels`).toBeLessThan(40);
  }
  await page.close();
});

/** The renderer's key light: above, left and in front of the viewer (see hair-view.ts). */
function keyLight(cam: Camera): Vec3 {
  const b = basis(cam);
  const v = [0, 1, 2].map((i) => -0.45 * b.right[i]! + 0.75 * b.up[i]! - 0.55 * b.forward[i]!);
  const l = Math.hypot(v[0]!, v[1]!, v[2]!);
  return [v[0]! / l, v[1]! / l, v[2]! / l];
}

it('the head shows the shadow of hair between it and the light, and the soft filter keeps it dark', async () => {
  const W = 320,
    H = 320;
  const cam = camera([0, 7, 55], [0, 7, 0], W, H);
  const L = keyLight(cam);
  // The point of the synthetic ellipsoid head in the light's direction, and a 3 x 3 cm patch of
  // 200 strands 5 cm towards the light from it, spanning two axes across the light.
  const P: Vec3 = [
    SYNTH_CENTRE[0] + SYNTH_RADII[0] * L[0],
    SYNTH_CENTRE[1] + SYNTH_RADII[1] * L[1],
    SYNTH_CENTRE[2] + SYNTH_RADII[2] * L[2],
  ];
  const ax = norm(cross(L, [0, 0, 1])),
    ay = cross(L, ax);
  const positions: number[] = [];
  const strands = 200;
  for (let s = 0; s < strands; s++) {
    const b = -1.5 + (3 * (s + 0.5)) / strands;
    for (let k = 0; k < 3; k++) {
      const a = -1.5 + 1.5 * k;
      for (let i = 0; i < 3; i++) positions.push(P[i]! + 5 * L[i]! + a * ax[i]! + b * ay[i]!);
    }
  }
  const page = await h.newPage('/bench.html', { width: W, height: H });
  const spec = {
    width: W,
    height: H,
    camera: cam,
    head: true,
    clusters: [{ clusterId: 1, strandCount: strands, pointsPerStrand: 3, positions }],
  };
  const on = await renderScene(page, { ...spec, shadows: true });
  await savePng(page, '/tmp/shots/render-test-head-hair-shadow.png');
  await page.evaluate(() =>
    (window as unknown as { __view: { setShadows(b: boolean): void } }).__view.setShadows(false),
  );
  const off = await frame(page);
  const at = (f: Frame, p: Vec3): number => {
    const q = project(cam, p);
    let sum = 0;
    for (let dy = -2; dy <= 2; dy++)
      for (let dx = -2; dx <= 2; dx++)
        sum += luminance(f.data, (Math.round(q.y) + dy) * f.width + Math.round(q.x) + dx);
    return sum / 25;
  };
  // On screen the patch lies away from its shadow: P itself shows the head, not the hair.
  const hairOnScreen = project(cam, [P[0] + 5 * L[0], P[1] + 5 * L[1], P[2] + 5 * L[2]]),
    pOnScreen = project(cam, P);
  expect(Math.hypot(hairOnScreen.x - pOnScreen.x, hairOnScreen.y - pOnScreen.y)).toBeGreaterThan(30);
  expect(at(on, P)).toBeLessThan(0.75 * at(off, P));
  // Head the patch does not shade (the lower front) looks the same either way.
  const Q: Vec3 = [SYNTH_CENTRE[0], SYNTH_CENTRE[1] - 0.3 * SYNTH_RADII[1], SYNTH_CENTRE[2] + 0.95 * SYNTH_RADII[2]];
  expect(at(on, Q)).toBeGreaterThan(0.93 * at(off, Q));
  await page.close();
});

const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const norm = (a: Vec3): Vec3 => {
  const l = Math.hypot(a[0], a[1], a[2]);
  return [a[0] / l, a[1] / l, a[2] / l];
};
