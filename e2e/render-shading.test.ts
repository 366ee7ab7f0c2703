// Pixels of the rendered canvas: self-shadowing darkens hair under other hair, the Kajiya-Kay
// highlight is brighter and whiter than the diffuse colour, and ribbons cover every pixel that
// a reference rendering of the same curves as plain lines covers.
import { afterAll, beforeAll, expect, it } from 'vitest';
import { startHarness, type Harness } from './harness.ts';
import {
  camera,
  coveredMask,
  frame,
  meanLum,
  renderScene,
  savePng,
  sheet,
  luminance,
  type PlainStrands,
} from './render-helpers.ts';
import { basis, project, type Camera } from '../src/core/view/camera.ts';
import type { Vec3 } from '../src/core/math/vec3.ts';
import { tessellateStrands, tessellatedCount } from '../src/core/strands/tessellate.ts';

let h: Harness;
beforeAll(async () => {
  h = await startHarness();
});
afterAll(async () => {
  await h?.close();
});

/** The renderer's key light: above, left and in front of the viewer (see hair-view.ts). */
function keyLight(cam: Camera): Vec3 {
  const b = basis(cam);
  const v = [0, 1, 2].map((i) => -0.45 * b.right[i]! + 0.75 * b.up[i]! - 0.55 * b.forward[i]!);
  const l = Math.hypot(v[0]!, v[1]!, v[2]!);
  return [v[0]! / l, v[1]! / l, v[2]! / l];
}

function screenBox(cam: Camera, c: PlainStrands, shrink = 2): [number, number, number, number] {
  let x0 = Infinity,
    y0 = Infinity,
    x1 = -Infinity,
    y1 = -Infinity;
  for (let i = 0; i < c.positions.length; i += 3) {
    const p = project(cam, [c.positions[i]!, c.positions[i + 1]!, c.positions[i + 2]!]);
    x0 = Math.min(x0, p.x);
    y0 = Math.min(y0, p.y);
    x1 = Math.max(x1, p.x);
    y1 = Math.max(y1, p.y);
  }
  return [Math.ceil(x0 + shrink), Math.ceil(y0 + shrink), Math.floor(x1 - shrink), Math.floor(y1 - shrink)];
}

it('hair under other hair (towards the light) is darker than hair on top, and only with shadows on', async () => {
  const W = 240,
    H = 240;
  // Above the renderer's default head centre (0, 6, 0), so that both sheets face the light.
  const cam = camera([0, 35, 35], [0, 10, 0], W, H);
  const L = keyLight(cam);
  const lower = sheet(1, 8, -1.5, 1.5, 256);
  const upper: PlainStrands = { ...sheet(2, 8, -1.5, 1.5, 256, -4, 5, 7), clusterId: 2 };
  upper.positions = upper.positions.map((v, i) => v + 5 * L[i % 3]!);
  const page = await h.newPage('/bench.html', { width: W, height: H });
  const spec = {
    width: W,
    height: H,
    camera: cam,
    clusters: [lower, upper],
    colours: { 1: [0.5, 0.35, 0.2] as [number, number, number], 2: [0.5, 0.35, 0.2] as [number, number, number] },
  };
  const on = await renderScene(page, { ...spec, shadows: true });
  await savePng(page, '/tmp/shots/render-test-shadow-on.png');
  await page.evaluate(() =>
    (window as unknown as { __view: { setShadows(b: boolean): void } }).__view.setShadows(false),
  );
  const off = await frame(page);
  const bl = screenBox(cam, lower),
    bu = screenBox(cam, upper);
  // The two sheets must not overlap on screen, so each box reads one sheet.
  expect(bl[1] > bu[3] || bu[1] > bl[3] || bl[0] > bu[2] || bu[0] > bl[2]).toBe(true);
  const mOn = coveredMask(on),
    mOff = coveredMask(off);
  const lowOn = meanLum(on, mOn, ...bl),
    lowOff = meanLum(off, mOff, ...bl);
  const upOn = meanLum(on, mOn, ...bu),
    upOff = meanLum(off, mOff, ...bu);
  expect(lowOn.n).toBeGreaterThan(200);
  expect(upOn.n).toBeGreaterThan(200);
  // Under the upper sheet: clearly darker than the same strands unshadowed, and than the upper sheet.
  expect(lowOn.mean).toBeLessThan(0.7 * lowOff.mean);
  expect(lowOn.mean).toBeLessThan(0.7 * upOn.mean);
  // On top: nearly as bright as without shadows.
  expect(upOn.mean).toBeGreaterThan(0.85 * upOff.mean);
  await page.close();
});

it('the highlight is brighter and whiter than the diffuse colour', async () => {
  const W = 200,
    H = 200;
  const cam = camera([0, 0, 40], [0, 0, 0], W, H);
  // An arch of strands in the view plane: its tangents turn through every direction, so the
  // highlight (tangent perpendicular to the shifted half vector) lies somewhere on it.
  const n = 200,
    P = 9;
  const positions: number[] = [];
  for (let s = 0; s < n; s++) {
    const r = 5 + (s / n) * 1.5,
      z = Math.sin(s * 3.1) * 0.5;
    for (let k = 0; k < P; k++) {
      const a = Math.PI * (k / (P - 1));
      positions.push(-r * Math.cos(a), r * Math.sin(a) - 2, z);
    }
  }
  const page = await h.newPage('/bench.html', { width: W, height: H });
  const f = await renderScene(page, {
    width: W,
    height: H,
    camera: cam,
    shadows: false,
    clusters: [{ clusterId: 1, strandCount: n, pointsPerStrand: P, positions }],
    colours: { 1: [0.35, 0.12, 0.04] },
  });
  await savePng(page, '/tmp/shots/render-test-highlight.png');
  const m = coveredMask(f);
  const hair: { l: number; sat: number }[] = [];
  for (let i = 0; i < m.length; i++) {
    if (!m[i]) continue;
    const r = f.data[i * 4]!,
      g = f.data[i * 4 + 1]!,
      b = f.data[i * 4 + 2]!;
    const mx = Math.max(r, g, b),
      mn = Math.min(r, g, b);
    hair.push({ l: luminance(f.data, i), sat: mx > 0 ? (mx - mn) / mx : 0 });
  }
  expect(hair.length).toBeGreaterThan(1000);
  hair.sort((a, b) => a.l - b.l);
  const med = hair[hair.length >> 1]!;
  const top = hair.slice(Math.floor(hair.length * 0.99));
  const topL = top.reduce((s, p) => s + p.l, 0) / top.length;
  const topSat = top.reduce((s, p) => s + p.sat, 0) / top.length;
  // Clearly brighter, though no longer washed out (e2e/render-colour.test.ts keeps its hue).
  expect(topL).toBeGreaterThan(1.3 * med.l);
  // Whiter (the R lobe is nearly colourless), yet not washed out: render-colour checks its chroma.
  expect(topSat).toBeLessThan(med.sat - 0.05);
  await page.close();
});

/** The reference curves: the core's display tessellation, one line strip per strand. */
function tessellate(c: PlainStrands, sub: number): number[][] {
  const flat = tessellateStrands({ ...c, positions: Float32Array.from(c.positions) }, sub);
  const per = tessellatedCount(c.pointsPerStrand, sub) * 3;
  const out: number[][] = [];
  for (let s = 0; s < c.strandCount; s++) out.push(Array.from(flat.subarray(s * per, (s + 1) * per)));
  return out;
}

it('no hair is missing: ribbons cover every pixel a reference line rendering of the same curves covers', async () => {
  const W = 240,
    H = 240;
  const cam = camera([0, 6, 45], [0, 4, 0], W, H);
  const page = await h.newPage('/bench.html', { width: W, height: H });
  await page.waitForFunction(() => !!window.hairRender);
  const clusters = await page.evaluate(() =>
    window
      .hairRender!.syntheticStrands(48, { perCluster: 12 })
      .map((c) => ({ ...c, positions: Array.from(c.positions) })),
  );
  const colours = Object.fromEntries(clusters.map((c) => [c.clusterId, [0.8, 0.7, 0.5] as [number, number, number]]));
  const ribbons = await renderScene(page, { width: W, height: H, camera: cam, clusters, colours, shadows: false });
  // Tips fade out over the last 18% of a strand by design: the reference stops before them.
  const lines = clusters.flatMap((c) => tessellate(c, 8)).map((l) => l.slice(0, 3 * Math.floor((l.length / 3) * 0.8)));
  const ref = await page.evaluate(
    ({ lines, cam, W, H }) => {
      const T = window.hairRender!.THREE;
      const canvas = document.createElement('canvas');
      const r = new T.WebGLRenderer({ canvas, antialias: false });
      r.setPixelRatio(1);
      r.setSize(W, H, false);
      r.setClearColor(0x000000, 1);
      const scene = new T.Scene();
      const seg: number[] = [];
      for (const l of lines)
        for (let i = 0; i + 5 < l.length; i += 3)
          seg.push(l[i]!, l[i + 1]!, l[i + 2]!, l[i + 3]!, l[i + 4]!, l[i + 5]!);
      const g = new T.BufferGeometry();
      g.setAttribute('position', new T.Float32BufferAttribute(seg, 3));
      scene.add(new T.LineSegments(g, new T.LineBasicMaterial({ color: 0xffffff })));
      const c = new T.PerspectiveCamera(cam.fovY, cam.width / cam.height, cam.near, cam.far);
      c.position.set(...cam.eye);
      c.up.set(...cam.up);
      c.lookAt(...cam.target);
      r.render(scene, c);
      const gl = r.getContext();
      const px = new Uint8Array(W * H * 4);
      gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, px);
      const mask: number[] = [];
      for (let y = H - 1; y >= 0; y--) for (let x = 0; x < W; x++) mask.push(px[(y * W + x) * 4]! > 128 ? 1 : 0);
      r.dispose();
      return mask;
    },
    { lines, cam, W, H },
  );
  const got = coveredMask(ribbons);
  let refCount = 0,
    missing = 0,
    gotCount = 0;
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      gotCount += got[y * W + x]!;
      if (!ref[y * W + x]) continue;
      refCount++;
      let near = false;
      for (let dy = -1; dy <= 1 && !near; dy++)
        for (let dx = -1; dx <= 1 && !near; dx++) {
          const xx = x + dx,
            yy = y + dy;
          if (xx >= 0 && yy >= 0 && xx < W && yy < H && got[yy * W + xx]) near = true;
        }
      if (!near) missing++;
    }
  }
  expect(refCount).toBeGreaterThan(1500);
  expect(missing / refCount).toBeLessThan(0.005);
  expect(gotCount).toBeGreaterThan(0.9 * refCount);
  await page.close();
});
