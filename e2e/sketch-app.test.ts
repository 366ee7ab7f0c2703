// The sketching page with real pen events (pressure through CDP): implant, lengthen, rotate,
// undo, implanting feedback, and the recorded session log replayed in Node.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import type { Harness } from './harness.ts';
import { openSketchPage, settle as settled, type Pen } from './sketch-pen.ts';
import { parseSessionLog } from '../src/core/formats/session-log.ts';
import { defaultSurface } from '../src/core/surface/default-heads.ts';
import { headOf } from '../src/core/profile/profile.ts';
import { replay } from '../src/core/open/replay.ts';

let h: Harness;
let page: Page;
let p: Pen;
type XY = [number, number];

beforeAll(async () => {
  ({ h, page, p } = await openSketchPage());
  // fill off (F): these tests count and picture the clusters' own strands; fill has its own
  // (tools-bob, fill-page), and its strands make every software frame take seconds
  await page.locator('#view').focus();
  await page.keyboard.press('f');
  expect(await page.evaluate(() => (window as any).hairsketch.state().feedback.fill)).toBe(false);
});
afterAll(async () => {
  await h?.close();
});

const state = () =>
  page.evaluate(() => {
    const s = (window as any).hairsketch.state();
    return {
      style: JSON.stringify(s.style),
      clusters: s.style.clusters,
      camera: s.camera,
      feedback: s.feedback,
      lastStroke: s.lastStroke,
    };
  });
/** The screen position of a scalp point: straight down onto the head at (side, forward). */
const scalp = (side: number, forward: number): Promise<XY> =>
  page.evaluate(
    ([sd, fw]) => {
      const hs = (window as any).hairsketch;
      return hs.pixelOf(hs.surfaceHit([sd, 60, fw], [0, -1, 0]));
    },
    [side, forward] as const,
  );
/** Waits until the page has drawn what the engine holds. */
const settle = () => settled(page);
/** How many pixels of the WebGL view differ from a snapshot taken by `snap`. */
const snap = () =>
  page.evaluate(() => {
    const px = (window as any).hairsketch.view.readPixels();
    (window as any).__snap = px.data;
    return px.data.length;
  });
const changedPixels = () =>
  page.evaluate(() => {
    const a: Uint8Array = (window as any).__snap,
      b: Uint8Array = (window as any).hairsketch.view.readPixels().data;
    let n = 0;
    for (let i = 0; i < a.length; i += 4)
      if (Math.abs(a[i]! - b[i]!) + Math.abs(a[i + 1]! - b[i + 1]!) + Math.abs(a[i + 2]! - b[i + 2]!) > 24) n++;
    return n;
  });

describe('the sketching page', () => {
  it('a level-3 pen stroke implants a cluster whose strands are drawn', async () => {
    await page.screenshot({ path: '/tmp/shots/sketch-bald.png' });
    await snap();
    const [x, y] = await scalp(0, 6);
    await p.stroke(
      [
        [x, y],
        [x + 8, y + 50],
        [x + 30, y + 140],
      ],
      0.9,
    );
    await settle();
    const s = await state();
    expect(s.lastStroke).toMatchObject({ tool: 'implant', level: 3, changed: true });
    expect(s.clusters).toHaveLength(1);
    const strands = await page.evaluate(() => (window as any).hairsketch.strands());
    expect(strands.clusters).toBe(1);
    expect(strands.strands).toBeGreaterThan(100); // density 0.5: 256 strands
    const rs = await page.evaluate(() => (window as any).hairsketch.view.stats());
    expect(rs.strands).toBe(strands.strands);
    expect(await changedPixels()).toBeGreaterThan(300);
  });

  it('a level-1 stroke from near its end lengthens it', async () => {
    const before = (await state()).clusters[0];
    const end: XY = await page.evaluate(
      (pt) => (window as any).hairsketch.pixelOf(pt),
      before.points[before.points.length - 1],
    );
    const [x, y] = [end[0] + 4, end[1] + 2];
    // as soon as the pen presses lightly near the end, that cluster is tinted green
    const ev = (type: string, px: number, py: number, force: number, buttons: number) =>
      p.cdp.send('Input.dispatchMouseEvent', {
        type,
        x: px,
        y: py,
        pointerType: 'pen',
        force,
        tiltX: 5,
        tiltY: -8,
        button: 'left',
        buttons,
        clickCount: type === 'mouseMoved' ? 0 : 1,
      } as never);
    await ev('mousePressed', x, y, 0.15, 1);
    await settle();
    expect((await state()).feedback.highlightIds).toEqual([before.id]);
    await page.screenshot({ path: '/tmp/shots/sketch-lengthen-target.png' });
    for (let k = 1; k <= 12; k++) await ev('mouseMoved', x + (20 * k) / 12, y + (110 * k) / 12, 0.15, 1);
    await ev('mouseReleased', x + 20, y + 110, 0, 0);
    const s = await state();
    expect(s.lastStroke).toMatchObject({ tool: 'lengthen', level: 1, changed: true });
    expect(s.clusters[0].id).toBe(before.id);
    expect(s.clusters[0].points.length).toBeGreaterThan(before.points.length + 1);
  });

  it('undo restores the previous state, redo brings it back', async () => {
    const lengthened = (await state()).style;
    await page.keyboard.press('Control+z');
    const undone = await state();
    expect(undone.clusters).toHaveLength(1);
    expect(undone.clusters[0].points.length).toBeLessThan(JSON.parse(lengthened).clusters[0].points.length);
    await page.keyboard.press('Control+Shift+z');
    expect((await state()).style).toBe(lengthened);
  });

  it('several clusters around the head', async () => {
    const spots: [number, number, number, number][] = [
      [-4, 5, -40, 130],
      [4, 5, 40, 130],
      [-7, 0, -50, 150],
      [7, 0, 50, 150],
      [-2, 7, -15, 120],
      [2, 7, 15, 120],
      [-6, -3, -45, 170],
      [6, -3, 45, 170],
    ];
    for (const [side, fw, dx, dy] of spots) {
      const [x, y] = await scalp(side, fw);
      await p.stroke(
        [
          [x, y],
          [x + dx * 0.3, y + dy * 0.4],
          [x + dx, y + dy],
        ],
        0.95,
        12,
      );
    }
    await settle();
    const s = await state();
    expect(s.clusters.length).toBeGreaterThanOrEqual(7);
    await page.screenshot({ path: '/tmp/shots/sketch-several.png' });
  });

  it('implanting feedback: hair turns semi-transparent and the footprint shows before the stroke', async () => {
    const [x, y] = await scalp(-4.5, 6.5);
    // pen down at level 3, not moved yet: the stroke has not begun
    await p.cdp.send('Input.dispatchMouseEvent', {
      type: 'mouseMoved',
      x,
      y,
      pointerType: 'pen',
      force: 0,
      tiltX: 5,
      tiltY: -8,
      buttons: 0,
    } as never);
    await p.cdp.send('Input.dispatchMouseEvent', {
      type: 'mousePressed',
      x,
      y,
      pointerType: 'pen',
      force: 0.9,
      tiltX: 5,
      tiltY: -8,
      button: 'left',
      buttons: 1,
      clickCount: 1,
    } as never);
    await settle();
    const fb = (await state()).feedback;
    expect(fb.hairOpacity).toBeLessThan(1);
    expect(fb.footprint).not.toBeNull();
    expect(fb.cursor).toBe('implant');
    await page.screenshot({ path: '/tmp/shots/sketch-implant-feedback.png' });
    await p.cdp.send('Input.dispatchMouseEvent', {
      type: 'mouseReleased',
      x,
      y,
      pointerType: 'pen',
      force: 0,
      tiltX: 5,
      tiltY: -8,
      button: 'left',
      buttons: 0,
      clickCount: 1,
    } as never);
    await settle();
    expect((await state()).feedback.hairOpacity).toBe(1);
  });

  it('the help overlay lists every control and the cursors; the cursor shows what a stroke will do', async () => {
    await page.keyboard.press('?');
    const text = await page.evaluate(() =>
      document.getElementById('help')!.hidden
        ? ''
        : // biome-ignore lint/performance/useDomNodeTextContent: the text as shown, hidden parts left out
          document.getElementById('help')!.innerText,
    );
    for (const want of [
      'Ctrl+Z',
      'Ctrl+Shift+Z',
      'barrel',
      'Wheel',
      '1 / 2 / 3',
      'Alt',
      'implant',
      'lengthen',
      'cut',
      'density',
      'twist',
      'frizz',
      'comb',
      'hairpin',
      'colour',
    ])
      expect(text).toContain(want);
    await page.screenshot({ path: '/tmp/shots/sketch-help.png' });
    await page.keyboard.press('?');
    // the mouse at level 3 over the scalp: implanting cursor and the footprint, before any stroke
    const [x, y] = await scalp(4, 6);
    await page.mouse.move(x, y);
    await settle();
    const fb = (await state()).feedback;
    expect(fb.cursor).toBe('implant');
    expect(fb.footprint).not.toBeNull();
    expect(await page.evaluate(() => document.getElementById('view')!.dataset.cursor)).toBe('implant');
    await page.keyboard.press('1');
    await page.mouse.move(20, 600);
    await settle();
    expect(await page.evaluate(() => document.getElementById('view')!.dataset.cursor)).toBe('colour');
    expect(await page.evaluate(() => document.getElementById('status')!.textContent)).toContain('Level 1');
    await page.keyboard.press('3');
  });

  it('the right button and a pen with its barrel button (buttons = 2) rotate the view', async () => {
    const before = await state();
    await p.rightDrag([480, 360], [600, 360]);
    const after = await state();
    expect(after.camera.eye[0]).toBeLessThan(before.camera.eye[0] - 1);
    expect(after.style).toBe(before.style);
    // the barrel button cannot be pressed over CDP: synthesize the pen's PointerEvents in the page
    const eye = await page.evaluate(() => {
      const c = document.getElementById('view')!;
      const ev = (type: string, x: number, buttons: number) =>
        c.dispatchEvent(
          new PointerEvent(type, {
            pointerId: 9,
            pointerType: 'pen',
            isPrimary: true,
            clientX: x,
            clientY: 300,
            buttons,
            button: type === 'pointermove' ? -1 : 2,
            pressure: 0.3,
            bubbles: true,
          }),
        );
      ev('pointerdown', 480, 2);
      for (let x = 510; x <= 580; x += 35) ev('pointermove', x, 2);
      ev('pointerup', 580, 0);
      return (window as any).hairsketch.state().camera.eye;
    });
    expect(eye[0]).toBeLessThan(after.camera.eye[0] - 1);
    await settle();
    await page.screenshot({ path: '/tmp/shots/sketch-rotated.png' });
  });

  it('the recorded session log replays in Node to the identical hairstyle', async () => {
    // one more stroke from the turned view, then compare
    const [x, y] = await scalp(5, -2);
    await p.stroke(
      [
        [x, y],
        [x + 30, y + 60],
        [x + 50, y + 150],
      ],
      0.9,
    );
    const { log, style } = await page.evaluate(() => {
      const hs = (window as any).hairsketch;
      return { log: JSON.stringify(hs.sessionLog()), style: JSON.stringify(hs.state().style) };
    });
    const parsed = parseSessionLog(log);
    expect(parsed.events.some((e) => e.type === 'pointer' && e.pointerType === 'pen')).toBe(true);
    const engine = replay(parsed, defaultSurface(headOf(parsed.style?.surface)));
    expect(JSON.stringify(engine.committed)).toBe(style);
  });
});
