// The page against Blender (issue 21, "a preview that is the export"): a hairstyle replayed from
// its session log in the page, exported there by the USD button as a user exports it, rendered by
// Blender's Cycles (test/support/blender_render.py) from the page's camera under the page's
// lights, then the two pictures compared: the hair masks (intersection over union) and the hair's
// mean colour (CIEDE2000, and CIE76 beside it). A scene is one call of compareWithBlender.
import type { Page } from 'playwright-core';
import { spawn, spawnSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import type { Harness } from './harness.ts';
import { settle } from './sketch-pen.ts';
import { decodePng, encodePng, type Rgba } from './png.ts';
import { deltaE2000, linearToLab, type Lab } from '../test/support/colour.ts';
import type { SessionLog } from '../src/core/formats/session-log.ts';
import type { LightRig } from '../src/render/hair-view.ts';
import { type Camera, defaultCamera } from '../src/core/view/camera.ts';
import type { Vec3 } from '../src/core/math/vec3.ts';

const ROOT = resolve(import.meta.dirname, '..');
export const PY = resolve(ROOT, '.venv', 'bin', 'python');
const SCRIPT = resolve(ROOT, 'test', 'support', 'blender_render.py');
export const SHOTS = '/tmp/shots/blender';

/** Why Blender cannot run here, or null when `import bpy` works. */
export const bpyMissing: string | null = !existsSync(PY)
  ? `no Python at ${PY} (python3.11 -m venv .venv)`
  : spawnSync(PY, ['-c', 'import bpy'], { stdio: 'ignore' }).status !== 0
    ? `bpy cannot be imported by ${PY} (.venv/bin/pip install bpy==5.0.1)`
    : null;

export type ViewName = 'front' | 'side' | 'back';
/** Round the head at the page's distance and height, looking at its default target. */
const EYES: Record<ViewName, Vec3> = { front: [0, 8, 62], side: [-62, 8, 0], back: [0, 8, -62] };

export interface CompareOptions {
  width?: number;
  height?: number;
  views?: readonly ViewName[];
  /** Cycles samples per pixel. */
  samples?: number;
  /** Blender draws the file's widths (what a user gets) or [root, tip] cm, tapering evenly. */
  widths?: 'file' | readonly [number, number];
  /** Material overrides handed to the Blender script (its HAIR and SKIN). */
  hair?: Record<string, number>;
  skin?: Record<string, number | number[]>;
}

export interface Side {
  /** Pixels where hair covers more than half the pixel. */
  hairPixels: number;
  /** Mean over those pixels (linear light averaged, shown as 8-bit sRGB) and its CIELAB. */
  srgb: Vec3;
  lab: Lab;
}

export interface ViewComparison {
  view: ViewName;
  iou: number;
  deltaE2000: number;
  deltaE76: number;
  page: Side;
  blender: Side;
  /** The head apart from the hair, each side's mean (not held to a bound: the hair is compared). */
  head: { page: Side; blender: Side; deltaE2000: number };
}

export interface Comparison {
  name: string;
  strands: number;
  /** Opening the log in the page and exporting; the page's pictures; Blender's. */
  seconds: { open: number; page: number; blender: number };
  views: ViewComparison[];
}

const BACKGROUND: Vec3 = [0.2, 0.21, 0.23]; // the page's grey, sRGB-encoded (src/render/hair-view.ts)
const decode = (v: number): number => {
  const c = v / 255;
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
};
const encode = (c: number): number => 255 * (c <= 0.0031308 ? 12.92 * c : 1.055 * c ** (1 / 2.4) - 0.055);

/** Straight-alpha RGBA over the page's grey, as the page composites (in encoded values). */
function overGrey(img: Rgba): Rgba {
  const data = new Uint8Array(img.data.length);
  for (let i = 0; i < data.length; i += 4) {
    const a = img.data[i + 3]! / 255;
    for (let k = 0; k < 3; k++) data[i + k] = Math.round(img.data[i + k]! * a + 255 * BACKGROUND[k]! * (1 - a));
    data[i + 3] = 255;
  }
  return { ...img, data };
}

const maskOf = (hairOnly: Rgba): Uint8Array => {
  const m = new Uint8Array(hairOnly.width * hairOnly.height);
  for (let i = 0; i < m.length; i++) m[i] = hairOnly.data[i * 4 + 3]! > 127 ? 1 : 0;
  return m;
};

function side(picture: Rgba, mask: Uint8Array): Side {
  const sum = [0, 0, 0];
  let n = 0;
  for (let i = 0; i < mask.length; i++) {
    if (!mask[i]) continue;
    for (let k = 0; k < 3; k++) sum[k]! += decode(picture.data[i * 4 + k]!);
    n++;
  }
  const k = 1 / Math.max(1, n);
  const lin: Vec3 = [sum[0]! * k, sum[1]! * k, sum[2]! * k];
  return {
    hairPixels: n,
    srgb: [Math.round(encode(lin[0])), Math.round(encode(lin[1])), Math.round(encode(lin[2]))],
    lab: linearToLab(lin[0], lin[1], lin[2]),
  };
}

/** Both masks in one picture: white both, orange the page's only, blue Blender's only. */
function maskPicture(a: Uint8Array, b: Uint8Array, width: number, height: number): Rgba {
  const data = new Uint8Array(width * height * 4);
  for (let i = 0; i < a.length; i++) {
    const c = a[i] && b[i] ? [235, 235, 235] : a[i] ? [255, 140, 0] : b[i] ? [40, 120, 255] : [25, 25, 25];
    data.set([...c, 255], i * 4);
  }
  return { width, height, data };
}

/** The page's picture and Blender's side by side, for looking at. */
function sideBySide(a: Rgba, b: Rgba): Rgba {
  const width = a.width + b.width;
  const data = new Uint8Array(width * a.height * 4);
  for (let y = 0; y < a.height; y++) {
    data.set(a.data.subarray(y * a.width * 4, (y + 1) * a.width * 4), y * width * 4);
    data.set(b.data.subarray(y * b.width * 4, (y + 1) * b.width * 4), (y * width + a.width) * 4);
  }
  return { width, height: a.height, data };
}

const fromB64 = (s: string): Uint8Array => new Uint8Array(Buffer.from(s, 'base64'));

/** Runs the Blender script without blocking the test's event loop (a render takes a minute or two). */
function runBlender(spec: string): Promise<{ status: number | null; stdout: string; stderr: string }> {
  return new Promise((done, fail) => {
    const child = spawn(PY, [SCRIPT, spec], { stdio: ['ignore', 'pipe', 'pipe'] });
    let stdout = '',
      stderr = '';
    child.stdout.on('data', (d) => (stdout += d));
    child.stderr.on('data', (d) => (stderr += d));
    const timer = setTimeout(() => child.kill('SIGKILL'), 600_000);
    child.on('error', fail);
    child.on('close', (status) => {
      clearTimeout(timer);
      done({ status, stdout, stderr });
    });
  });
}

/** The page with the log replayed and the finished hair (the full fill) in its view. */
async function openScene(h: Harness, log: SessionLog, width: number, height: number): Promise<Page> {
  const page = await h.newPage('/', { width, height });
  await page.waitForFunction(() => (window as any).hairsketch?.ready === true, null, { timeout: 120_000 });
  await page.evaluate(() => {
    const hs = (window as any).hairsketch;
    // the page's own frames are skipped (seconds each on SwiftShader): readFrame draws what is compared
    hs.view.render = () => {};
    hs.view.renderSoon = () => false;
  });
  await page.evaluate((l) => (window as any).hairsketch.load(l), JSON.parse(JSON.stringify(log)));
  await settle(page);
  return page;
}

/** Renders `log`'s hairstyle in the page and in Blender from the same views and compares them. */
export async function compareWithBlender(
  h: Harness,
  log: SessionLog,
  name: string,
  options: CompareOptions = {},
): Promise<Comparison> {
  if (bpyMissing) throw new Error(bpyMissing);
  const { width = 480, height = 360, views = ['front', 'side', 'back'], samples = 16, widths = 'file' } = options;
  mkdirSync(SHOTS, { recursive: true });
  const dir = mkdtempSync(join(tmpdir(), `hairsketch-blender-${name}-`));
  const tag = widths === 'file' ? name : `${name}-widths-${widths.join('-')}`;
  try {
    const t0 = performance.now();
    const page = await openScene(h, log, width, height);
    // the view shows exactly what the export writes: the same strands
    const counts = await page.evaluate(() => {
      const hs = (window as any).hairsketch;
      const e = hs.engine;
      const all = e.hair.of(e.committed);
      let n = 0;
      for (const s of all.clusters.values()) n += s.strandCount;
      for (const g of all.fill.values()) n += g.strandCount;
      return { shown: hs.strands().strands as number, exported: n };
    });
    if (counts.shown !== counts.exported)
      throw new Error(`the view shows ${counts.shown} strands, the export writes ${counts.exported}`);

    // the file a user downloads: the page's USD button
    const download = page.waitForEvent('download', { timeout: 120_000 });
    await page.evaluate(() => document.getElementById('btn-export-usd-strands')!.click());
    const usd = join(dir, `${name}.usda`);
    await (await download).saveAs(usd);
    const tOpen = performance.now();

    const pagePictures: Record<string, { full: Rgba; hair: Rgba; lights: LightRig; camera: Camera }> = {};
    for (const view of views) {
      const camera: Camera = { ...defaultCamera(width, height), eye: EYES[view] };
      const r = await page.evaluate((cam) => {
        const v = (window as any).hairsketch.view;
        v.setCamera(cam);
        const b64 = (d: Uint8Array): string => {
          let s = '';
          for (let i = 0; i < d.length; i += 8192) s += String.fromCharCode(...d.subarray(i, i + 8192));
          return btoa(s);
        };
        const full = v.readFrame();
        const hair = v.readFrame({ hairOnly: true });
        return { w: full.width, h: full.height, full: b64(full.data), hair: b64(hair.data), lights: v.lights() };
      }, camera);
      if (r.w !== width || r.h !== height) throw new Error(`the page drew ${r.w}x${r.h}, not ${width}x${height}`);
      pagePictures[view] = {
        full: { width, height, data: fromB64(r.full) },
        hair: { width, height, data: fromB64(r.hair) },
        lights: r.lights,
        camera,
      };
    }
    await page.close();
    const tPage = performance.now();

    const spec = {
      usd,
      out: dir,
      width,
      height,
      samples,
      widths,
      hair: options.hair,
      skin: options.skin,
      views: views.map((view) => {
        const { camera: c, lights: l } = pagePictures[view]!;
        return {
          name: view,
          camera: { eye: c.eye, target: c.target, up: c.up, fovY: c.fovY, near: c.near, far: c.far },
          // the page's key casts shadows and its ambient occlusion darkens fill, rim and ambient:
          // in Cycles every sun casts shadows and the sky is occluded, which stands in for both
          lights: [
            { name: 'key', towards: l.key, colour: l.keyColour, shadow: true },
            { name: 'fill', towards: l.fill, colour: l.fillColour, shadow: true },
            { name: 'rim', towards: l.rim, colour: l.rimColour, shadow: true },
          ],
          ambient: l.ambient,
        };
      }),
    };
    writeFileSync(join(dir, 'spec.json'), JSON.stringify(spec));
    if (process.env.BLENDER_KEEP)
      for (const f of [`${name}.usda`, 'spec.json']) copyFileSync(join(dir, f), join(SHOTS, `${tag}-${f}`));
    const run = await runBlender(join(dir, 'spec.json'));
    const line = run.stdout.trim().split('\n').pop() ?? '';
    if (run.status !== 0 || !line.startsWith('{'))
      throw new Error(`blender_render.py failed (${run.status}): ${run.stderr.slice(-2000)}`);
    const tBlender = performance.now();

    const out: ViewComparison[] = [];
    for (const view of views) {
      const p = pagePictures[view]!;
      const bFull = overGrey(decodePng(readFileSync(join(dir, `${view}.png`))));
      const bHair = decodePng(readFileSync(join(dir, `${view}-hair.png`)));
      const pm = maskOf(p.hair),
        bm = maskOf(bHair);
      let both = 0,
        either = 0;
      for (let i = 0; i < pm.length; i++) {
        both += pm[i]! & bm[i]!;
        either += pm[i]! | bm[i]!;
      }
      const ps = side(p.full, pm),
        bs = side(bFull, bm);
      // the head: opaque in Blender's picture, hair in neither
      const bAlpha = decodePng(readFileSync(join(dir, `${view}.png`))).data;
      const head = new Uint8Array(pm.length);
      for (let i = 0; i < head.length; i++) head[i] = !pm[i] && !bm[i] && bAlpha[i * 4 + 3]! === 255 ? 1 : 0;
      const ph = side(p.full, head),
        bh = side(bFull, head);
      const de76 = Math.hypot(ps.lab[0] - bs.lab[0], ps.lab[1] - bs.lab[1], ps.lab[2] - bs.lab[2]);
      out.push({
        view,
        iou: both / Math.max(1, either),
        deltaE2000: deltaE2000(ps.lab, bs.lab),
        deltaE76: de76,
        page: ps,
        blender: bs,
        head: { page: ph, blender: bh, deltaE2000: deltaE2000(ph.lab, bh.lab) },
      });
      const save = (suffix: string, img: Rgba): void =>
        writeFileSync(join(SHOTS, `${tag}-${view}-${suffix}.png`), encodePng(img));
      save('both', sideBySide(p.full, bFull));
      save('page', p.full);
      save('blender', bFull);
      save('page-hair', p.hair);
      save('blender-hair', bHair);
      save('masks', maskPicture(pm, bm, width, height));
    }
    return {
      name,
      strands: counts.exported,
      seconds: { open: (tOpen - t0) / 1000, page: (tPage - tOpen) / 1000, blender: (tBlender - tPage) / 1000 },
      views: out,
    };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** One line per view, for the test's log and the report. */
export const describeComparison = (c: Comparison): string =>
  c.views
    .map(
      (v) =>
        `${c.name} ${v.view}: IoU ${v.iou.toFixed(3)} (page ${v.page.hairPixels} px, Blender ${v.blender.hairPixels} px); ` +
        `mean hair colour page sRGB ${v.page.srgb.join(',')} Blender ${v.blender.srgb.join(',')}: ` +
        `CIEDE2000 ${v.deltaE2000.toFixed(2)}, CIE76 ${v.deltaE76.toFixed(2)}; head sRGB ${v.head.page.srgb.join(',')} and ${v.head.blender.srgb.join(',')}: CIEDE2000 ${v.head.deltaE2000.toFixed(2)}`,
    )
    .join('\n');
