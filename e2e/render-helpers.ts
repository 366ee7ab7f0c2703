// Helpers for the render browser tests: strand scenes built in Node, sent to /bench.html (which
// exposes the renderer as window.hairRender), rendered there, and pixels read back.
import type { Page } from 'playwright-core';
import type { Camera } from '../src/core/view/camera.ts';
import type { Overlay } from '../src/render/types.ts';
import type { RenderStats } from '../src/render/hair-view.ts';

export interface PlainStrands {
  clusterId: number;
  strandCount: number;
  pointsPerStrand: number;
  positions: number[];
}

export interface SceneSpec {
  width: number;
  height: number;
  camera: Camera;
  /** Adds the synthetic ellipsoid head. */
  head?: boolean;
  clusters: PlainStrands[];
  colours?: Record<number, [number, number, number]>;
  shadows?: boolean;
  overlay?: Partial<Overlay>;
}

export interface Frame {
  width: number;
  height: number;
  data: Uint8Array;
  stats: RenderStats;
  glError: number;
}

export const camera = (
  eye: [number, number, number],
  target: [number, number, number],
  width: number,
  height: number,
): Camera => ({
  eye,
  target,
  up: [0, 1, 0],
  fovY: 35,
  near: 1,
  far: 500,
  width,
  height,
});

/** Sets up window.__view on the page with the scene and returns its first frame. */
export async function renderScene(page: Page, spec: SceneSpec): Promise<Frame> {
  await page.waitForFunction(() => !!window.hairRender);
  const r = await page.evaluate((s) => {
    const R = window.hairRender!;
    const canvas = document.createElement('canvas');
    document.body.appendChild(canvas);
    const view = R.createHairView(canvas);
    (window as unknown as { __view: typeof view }).__view = view;
    view.resize(s.width, s.height, 1);
    if (s.head) view.setSurface(R.ellipsoidHead());
    view.setCamera(s.camera);
    const map = new Map(s.clusters.map((c) => [c.clusterId, { ...c, positions: new Float32Array(c.positions) }]));
    const clusters = s.clusters.map((c) => ({
      id: c.clusterId,
      colour: s.colours?.[c.clusterId] ?? [0.3, 0.2, 0.1],
      seed: c.clusterId,
    }));
    view.setHair({ ...R.emptyHairstyle(), clusters } as unknown as Parameters<typeof view.setHair>[0], {
      clusters: map,
      fill: new Map(),
    });
    view.setShadows(s.shadows ?? true);
    if (s.overlay) view.setOverlay(s.overlay);
    return null;
  }, spec);
  void r;
  return await frame(page);
}

/** A fresh render of window.__view. */
export async function frame(page: Page): Promise<Frame> {
  const r = await page.evaluate(() => {
    const view = (window as unknown as { __view: ReturnType<NonNullable<typeof window.hairRender>['createHairView']> })
      .__view;
    const px = view.readPixels();
    const gl = view.renderer.getContext();
    let s = '';
    for (let i = 0; i < px.data.length; i++) s += String.fromCharCode(px.data[i]!);
    return { width: px.width, height: px.height, b64: btoa(s), stats: view.stats(), glError: gl.getError() };
  });
  return {
    width: r.width,
    height: r.height,
    data: new Uint8Array(Buffer.from(r.b64, 'base64')),
    stats: r.stats,
    glError: r.glError,
  };
}

export const luminance = (d: Uint8Array, i: number): number =>
  0.2126 * d[i * 4]! + 0.7152 * d[i * 4 + 1]! + 0.0722 * d[i * 4 + 2]!;

/** Pixels that differ from the background colour (read at the corner) by more than `tol`. */
export function coveredMask(f: Frame, tol = 12): Uint8Array {
  const d = f.data;
  const br = d[0]!,
    bg = d[1]!,
    bb = d[2]!;
  const m = new Uint8Array(f.width * f.height);
  for (let i = 0; i < m.length; i++) {
    const dr = Math.abs(d[i * 4]! - br),
      dg = Math.abs(d[i * 4 + 1]! - bg),
      db = Math.abs(d[i * 4 + 2]! - bb);
    m[i] = dr + dg + db > tol ? 1 : 0;
  }
  return m;
}

/** Mean luminance of covered pixels inside the rectangle [x0, x1) x [y0, y1). */
export function meanLum(
  f: Frame,
  mask: Uint8Array,
  x0: number,
  y0: number,
  x1: number,
  y1: number,
): { mean: number; n: number } {
  let sum = 0,
    n = 0;
  for (let y = Math.max(0, y0); y < Math.min(f.height, y1); y++) {
    for (let x = Math.max(0, x0); x < Math.min(f.width, x1); x++) {
      const i = y * f.width + x;
      if (!mask[i]) continue;
      sum += luminance(f.data, i);
      n++;
    }
  }
  return { mean: n ? sum / n : 0, n };
}

/**
 * A sheet of `n` straight strands running along x at height y, spread over depth z0..z1;
 * `seed` shifts the jitter.
 */
export function sheet(
  id: number,
  y: number,
  z0: number,
  z1: number,
  n: number,
  x0 = -4,
  points = 5,
  seed = 1,
): PlainStrands {
  const positions: number[] = [];
  for (let s = 0; s < n; s++) {
    const f = (s + 0.5) / n;
    const jy = Math.sin((s + seed) * 12.9898) * 0.08;
    const z = z0 + (z1 - z0) * f;
    for (let k = 0; k < points; k++) positions.push(x0 + 2 * k, y + jy, z);
  }
  return { clusterId: id, strandCount: n, pointsPerStrand: points, positions };
}

/** Writes window.__view's current frame as a PNG (for looking at what a test saw). */
export async function savePng(page: Page, path: string): Promise<void> {
  const b64 = await page.evaluate(async () => {
    const view = (window as unknown as { __view: { toPNG(): Promise<Blob> } }).__view;
    const buf = new Uint8Array(await (await view.toPNG()).arrayBuffer());
    let s = '';
    for (let i = 0; i < buf.length; i++) s += String.fromCharCode(buf[i]!);
    return btoa(s);
  });
  const { writeFileSync, mkdirSync } = await import('node:fs');
  mkdirSync('/tmp/shots', { recursive: true });
  writeFileSync(path, Buffer.from(b64, 'base64'));
}

/** A lock hanging in front of the face: 6 cm wide, half a cm thick, 14 cm long, gently waved. */
export function lock(id: number, n = 1200, P = 8): PlainStrands {
  const positions: number[] = [];
  let s = 12345;
  const rnd = (): number => {
    s = (s * 1103515245 + 12345) % 2147483648;
    return s / 2147483648;
  };
  for (let i = 0; i < n; i++) {
    const x = -3 + 6 * rnd(),
      z = 7.75 + 0.5 * rnd(),
      ph = rnd() * 6;
    for (let k = 0; k < P; k++) positions.push(x + 0.25 * Math.sin(0.6 * k + ph), 12 - 2 * k, z);
  }
  return { clusterId: id, strandCount: n, pointsPerStrand: P, positions };
}
