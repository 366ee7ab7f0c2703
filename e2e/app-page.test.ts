// The page's small things: the first-visit hint, the help overlay at 800 px tall, the reset view
// (Home, the Front button, New), no focus outline, no favicon 404, the note for an implant outside
// the scalp, and pictures of the mannequin head from the front, the side, the back and close up.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { mkdirSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { startHarness, type Harness } from './harness.ts';
import { pen, type Pen, settle } from './sketch-pen.ts';
import { parseSessionLog } from '../src/core/formats/session-log.ts';
import { defaultSurface } from '../src/core/surface/default-heads.ts';
import { headOf } from '../src/core/profile/profile.ts';
import { replay } from '../src/core/open/replay.ts';

const SHOTS = '/tmp/shots/i14h';
let h: Harness;
let page: Page;
let p: Pen;
const missing: string[] = [];
type XY = [number, number];

beforeAll(async () => {
  mkdirSync(SHOTS, { recursive: true });
  h = await startHarness();
  // small, so that SwiftShader frames stay short; the help is checked at 1280 x 800
  const ctx = await h.browser.newContext({ viewport: { width: 720, height: 540 } });
  page = await ctx.newPage();
  page.on('response', (r) => {
    if (r.status() >= 400) missing.push(`${r.status()} ${r.url()}`);
  });
  await page.goto(h.baseUrl + '/', { timeout: 120_000 });
  await page.waitForFunction(() => (window as any).hairsketch?.ready === true, null, { timeout: 150_000 });
  p = await pen(page);
});
afterAll(async () => {
  await h?.close();
});

const hs = <T>(f: string): Promise<T> => page.evaluate(`(() => { const hs = window.hairsketch; return ${f}; })()`);
const camera = () => hs<{ eye: number[]; target: number[]; up: number[] }>('hs.state().camera');
/** Where a point of the head, hit from (o) along (d), shows on screen. */
const on = (o: number[], d: number[]): Promise<XY> =>
  hs<XY>(`hs.pixelOf(hs.surfaceHit(${JSON.stringify(o)}, ${JSON.stringify(d)}))`);
const status = () => page.evaluate(() => document.getElementById('status')!.textContent ?? '');
const idle = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

describe('the page', () => {
  it('loads without a 404 (favicon included) and shows no focus outline on the view', async () => {
    expect(await page.locator('link[rel="icon"]').count()).toBe(1);
    await page.locator('#view').focus();
    const outline = await page.evaluate(() => {
      const s = getComputedStyle(document.getElementById('view')!);
      return { style: s.outlineStyle, width: s.outlineWidth, focused: document.activeElement?.id };
    });
    expect(outline.focused).toBe('view');
    expect(outline.style === 'none' || outline.width === '0px').toBe(true);
    expect(missing).toEqual([]);
  });

  it('grows on the mannequin head, and shows it front, side, back and close up', async () => {
    expect(await hs('hs.state().style.surface')).toEqual({ kind: 'default-head', version: 2 });
    // the first head too, for comparison: an old log (no style) replays on it
    const mannequinLog = await page.evaluate(() => JSON.stringify((window as any).hairsketch.sessionLog()));
    const firstHeadLog = JSON.stringify({ ...JSON.parse(mannequinLog), style: undefined });
    for (const [prefix, log] of [
      ['first-head', firstHeadLog],
      ['mannequin', mannequinLog],
    ] as const) {
      await page.evaluate((l) => (window as any).hairsketch.load(l), log);
      await idle();
      await shoot(prefix);
    }
    expect(await hs('hs.state().style.surface')).toEqual({ kind: 'default-head', version: 2 });
  }, 900_000);

  async function shoot(prefix: string): Promise<void> {
    const cam = await camera();
    const views: [string, number, number][] = [
      ['front', 0, 1],
      ['side', 90, 1],
      ['back', 180, 1],
      ['three-quarter', 35, 1],
      ['close-up', 20, 0.4],
    ];
    for (const [name, yaw, zoom] of views) {
      const covered = await page.evaluate(
        ([c, yawDeg, z]) => {
          const w = window as any;
          const a = ((yawDeg as number) * Math.PI) / 180;
          const cc = c as { eye: number[]; target: number[] };
          const t = (z as number) < 1 ? [2, 4, 6] : cc.target;
          const dx = cc.eye[0]! - cc.target[0]!,
            dy = cc.eye[1]! - cc.target[1]!,
            dz = cc.eye[2]! - cc.target[2]!;
          const k = z as number;
          const eye = [
            t[0]! + k * (Math.cos(a) * dx + Math.sin(a) * dz),
            t[1]! + k * dy,
            t[2]! + k * (-Math.sin(a) * dx + Math.cos(a) * dz),
          ];
          w.hairsketch.view.setCamera({ ...w.hairsketch.state().camera, eye, target: t });
          w.hairsketch.view.render();
          const { width, height, data } = w.hairsketch.view.readPixels();
          // the head's pixels: brighter than the dark background
          let n = 0,
            mirrored = 0;
          for (let y = 0; y < height; y++)
            for (let x = 0; x < width; x++) {
              const i = (y * width + x) * 4;
              const on = data[i] + data[i + 1] + data[i + 2] > 150;
              if (!on) continue;
              n++;
              const j = (y * width + (width - 1 - x)) * 4;
              if (data[j] + data[j + 1] + data[j + 2] > 150) mirrored++;
            }
          return { fraction: n / (width * height), mirrored: mirrored / Math.max(1, n) };
        },
        [cam, yaw, zoom] as const,
      );
      await page.screenshot({ path: `${SHOTS}/${prefix}-${name}.png` });
      expect(covered.fraction).toBeGreaterThan(0.03);
      if (name === 'front' || name === 'back') expect(covered.mirrored).toBeGreaterThan(0.9); // symmetric
    }
    // the page's own view again
    await page.evaluate(() => {
      const w = window as any;
      w.hairsketch.view.setCamera(w.hairsketch.state().camera);
      w.hairsketch.view.render();
    });
  }

  it('shows the hint over the view on a first visit, until the first stroke', async () => {
    const hint = page.locator('#hint');
    expect(await hint.isVisible()).toBe(true);
    expect(await hint.textContent()).toMatch(/scalp down to grow hair.*\? for help/);
    const [x, y] = await on([2, 60, 3], [0, -1, 0]);
    await p.stroke(
      [
        [x, y],
        [x + 10, y + 60],
        [x + 30, y + 150],
      ],
      0.9,
    );
    // the first fill of new work builds its roots (seconds on a busy machine): poll, not per frame
    await page.waitForFunction(() => (window as any).hairsketch.state().lastStroke?.tool === 'implant', null, {
      polling: 250,
      timeout: 120_000,
    });
    expect(await hint.isVisible()).toBe(false);
    expect(await status()).not.toMatch(/outside the scalp/);
    // and stays gone on the next visit
    await page.reload();
    await page.waitForFunction(() => (window as any).hairsketch?.ready === true, null, { timeout: 150_000 });
    expect(await page.locator('#hint').isVisible()).toBe(false);
  }, 600_000);

  it('says "outside the scalp" after an implant below the hairline, and still implants', async () => {
    const before = (await hs<unknown[]>('hs.state().style.clusters')).length;
    const [x, y] = await on([4.2, 1.5, 40], [0, 0, -1]); // the cheek
    await p.stroke(
      [
        [x, y],
        [x + 4, y + 40],
        [x + 8, y + 90],
      ],
      0.9,
    );
    await page.waitForFunction(() => (window as any).hairsketch.state().lastStroke !== null, null, {
      polling: 250,
      timeout: 120_000,
    });
    expect(await hs('hs.state().lastStroke.tool')).toBe('implant');
    expect((await hs<unknown[]>('hs.state().style.clusters')).length).toBe(before + 1);
    expect(await status()).toMatch(/outside the scalp/);
  }, 600_000);

  it('fits the help in an 800 px tall window: a how-to first, then the reference with every button', async () => {
    await page.setViewportSize({ width: 1280, height: 800 });
    await page.keyboard.press('?');
    const card = page.locator('#help .card');
    expect(await card.isVisible()).toBe(true);
    const box = await page.evaluate(() => {
      const c = document.querySelector('#help .card') as HTMLElement;
      const r = c.getBoundingClientRect();
      return { top: r.top, bottom: r.bottom, scroll: c.scrollHeight, client: c.clientHeight };
    });
    expect(box.top).toBeGreaterThanOrEqual(0);
    expect(box.bottom).toBeLessThanOrEqual(800);
    expect(box.scroll).toBeLessThanOrEqual(box.client + 1); // nothing hidden below a scroll
    const first = await page.evaluate(() => document.querySelector('#help .card h2')!.nextElementSibling!.className);
    expect(first).toBe('howto');
    const text = (await card.textContent()) ?? '';
    expect(text).not.toMatch(/until project files arrive/);
    expect(text).toMatch(/Save.*project/);
    for (const b of ['USD guides', 'OBJ', 'PNG', 'Front', 'Home']) expect(text).toContain(b);
    // every button on the page is named in the help (by its name: "Comb: tips more" is Comb)
    const labels = await page.evaluate(() =>
      [...document.querySelectorAll('#hud button')].map((b) => (b as HTMLElement).textContent!.split(':')[0]!.trim()),
    );
    for (const l of labels) if (!/^[123?]$/.test(l)) expect(text).toContain(l);
    await page.screenshot({ path: `${SHOTS}/help-1280x800.png` });
    await page.keyboard.press('Escape');
    expect(await card.isVisible()).toBe(false);
    await page.setViewportSize({ width: 720, height: 540 });
  }, 600_000);

  it("shows its frames on the view's grey, not on black", async () => {
    // a loaded log's frames go through the page's own target (drawn apart, shown when done):
    // its clear colour must come out as the same grey as a frame drawn on the canvas itself
    await page.evaluate(() => (window as any).hairsketch.load(JSON.stringify((window as any).hairsketch.sessionLog())));
    await settle(page);
    const png = await page.screenshot();
    const px = await page.evaluate(async (b64) => {
      const img = await createImageBitmap(await (await fetch(`data:image/png;base64,${b64}`)).blob());
      const c = new OffscreenCanvas(img.width, img.height);
      const g = c.getContext('2d')!;
      g.drawImage(img, 0, 0);
      return Array.from(g.getImageData(img.width - 12, Math.round(img.height / 2), 1, 1).data);
    }, png.toString('base64'));
    // sRGB (0.2, 0.21, 0.23): 51, 54, 59
    expect(Math.abs(px[0]! - 51) + Math.abs(px[1]! - 54) + Math.abs(px[2]! - 59)).toBeLessThanOrEqual(6);
  }, 300_000);

  it('goes back to the front view with Home, the Front button and New, recorded in the log', async () => {
    // fill off (F): this test turns the view, and with the fill of the locks drawn above every
    // software frame takes seconds (New starts its hairstyle with fill on again)
    await page.locator('#view').focus();
    if (await hs('hs.state().feedback.fill')) await page.keyboard.press('f');
    expect(await hs('hs.state().feedback.fill')).toBe(false);
    const front = await camera();
    await p.rightDrag([360, 270], [460, 290]);
    expect((await camera()).eye).not.toEqual(front.eye);
    await page.locator('#view').focus();
    await page.keyboard.press('Home');
    expect(await camera()).toMatchObject({ eye: front.eye, target: front.target, up: front.up });
    await p.rightDrag([360, 270], [260, 250]);
    await page.locator('#btn-home').click();
    expect(await camera()).toMatchObject({ eye: front.eye, target: front.target, up: front.up });
    await p.rightDrag([360, 270], [420, 200]);
    // New asks before it replaces clusters: say yes
    page.once('dialog', (d) => void d.accept());
    await page.locator('#btn-new').click();
    expect(await hs<unknown[]>('hs.state().style.clusters')).toEqual([]);
    expect(await camera()).toMatchObject({ eye: front.eye, target: front.target, up: front.up });
    // the log holds the Home keys and replays to the same camera and hairstyle
    const log = parseSessionLog(await page.evaluate(() => JSON.stringify((window as any).hairsketch.sessionLog())));
    expect(log.events.filter((e) => e.type === 'key' && e.key === 'Home').length).toBe(3);
    const e = replay(log, defaultSurface(headOf(log.style?.surface)));
    expect(e.camera.eye).toEqual(front.eye);
    expect(JSON.stringify(e.committed)).toBe(JSON.stringify(await hs('hs.state().style')));
  }, 600_000);
});
