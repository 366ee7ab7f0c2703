// Browser-test helpers for the styling tools: open the page with a starting hairstyle, pen strokes
// with real pressure over CDP, eraser strokes as synthesized PointerEvents (buttons 32, which CDP
// cannot send), and reading the model back through window.hairsketch.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import type { Harness } from './harness.ts';
import { pen, type Pen } from './sketch-pen.ts';
import type { Hairstyle } from '../src/core/hair/hairstyle.ts';
import type { SessionLog } from '../src/core/formats/session-log.ts';
import { startingLog, VIEW } from './tools-scene.ts';
import type { Vec3 } from '../src/core/math/vec3.ts';
import { type Camera, project } from '../src/core/view/camera.ts';

export const FORCE = { 1: 0.2, 2: 0.5, 3: 0.85 } as const;

export interface ToolPage {
  readonly page: Page;
  readonly pen: Pen;
  style(): Promise<Hairstyle>;
  /** The hairstyle being shown (differs from style() while a live tool previews). */
  shown(): Promise<Hairstyle>;
  log(): Promise<SessionLog>;
  lastStroke(): Promise<{
    gesture: string;
    level: number;
    tool: string | null;
    changed: boolean;
    message: string | null;
  } | null>;
  activeColour(): Promise<[number, number, number]>;
  load(log: SessionLog): Promise<void>;
  undo(): Promise<void>;
  /**
   * An eraser stroke: PointerEvents with buttons 32 dispatched on the view. `down: false` goes on
   * with a stroke already started, `up: false` keeps the pen down at the end.
   */
  eraser(
    points: readonly (readonly [number, number])[],
    pressure: number,
    opts?: { down?: boolean; up?: boolean },
  ): Promise<void>;
  /** A double tap with the pen tip (in-page events: CDP round trips are too slow for the 350 ms window). */
  doubleTap(x: number, y: number, force: number, moves?: number): Promise<void>;
  /**
   * Draw the current state once and take a screenshot. Between screenshots the page's WebGL
   * frames are skipped: SwiftShader takes a quarter of a second a frame here, and every pen
   * event would wait for one; the model the tests check does not depend on drawing.
   */
  shot(path: string): Promise<void>;
}

export async function openToolPage(
  h: Harness,
  log: SessionLog = startingLog(),
  view: { readonly width: number; readonly height: number } = VIEW,
): Promise<ToolPage> {
  const page = await h.newPage('/', view);
  await page.waitForFunction(() => (window as any).hairsketch?.ready === true, null, { timeout: 120_000 });
  const p = await pen(page);
  const tp: ToolPage = {
    page,
    pen: p,
    style: () => page.evaluate(() => (window as any).hairsketch.state().style),
    shown: () => page.evaluate(() => (window as any).hairsketch.state().shown),
    log: () => page.evaluate(() => JSON.parse(JSON.stringify((window as any).hairsketch.sessionLog()))),
    lastStroke: () => page.evaluate(() => (window as any).hairsketch.state().lastStroke),
    activeColour: () =>
      page.evaluate(() => [...(window as any).hairsketch.state().activeColour] as [number, number, number]),
    load: (l) => page.evaluate((x) => (window as any).hairsketch.load(x), JSON.parse(JSON.stringify(l))),
    undo: async () => {
      await page.keyboard.press('Control+z');
    },
    async eraser(points, pressure, opts = {}) {
      await page.evaluate(
        async ({ points, pressure, down, up }) => {
          const view = document.getElementById('view')!;
          const fire = (type: string, x: number, y: number, buttons: number, button: number) =>
            view.dispatchEvent(
              new PointerEvent(type, {
                pointerId: 9,
                pointerType: 'pen',
                isPrimary: true,
                clientX: x,
                clientY: y,
                buttons,
                button,
                pressure: buttons ? pressure : 0,
                tiltX: 5,
                tiltY: -8,
                bubbles: true,
                cancelable: true,
                composed: true,
              }),
            );
          const [x0, y0] = points[0]!;
          if (down) fire('pointerdown', x0, y0, 32, 5);
          else fire('pointermove', x0, y0, 32, -1);
          for (let i = 1; i < points.length; i++) {
            fire('pointermove', points[i]![0], points[i]![1], 32, -1);
            // spread the samples in time as a hand would (a few ms apart)
            if (i % 4 === 0) await new Promise((r) => setTimeout(r, 4));
          }
          const [xe, ye] = points[points.length - 1]!;
          if (up) fire('pointerup', xe, ye, 0, 5);
        },
        {
          points: points.map((q) => [q[0], q[1]] as [number, number]),
          pressure,
          down: opts.down ?? true,
          up: opts.up ?? true,
        },
      );
    },
    async doubleTap(x, y, force, moves = 0) {
      await page.evaluate(
        async ({ x, y, force, moves }) => {
          const view = document.getElementById('view')!;
          const fire = (type: string, buttons: number) =>
            view.dispatchEvent(
              new PointerEvent(type, {
                pointerId: 10,
                pointerType: 'pen',
                isPrimary: true,
                clientX: x,
                clientY: y,
                buttons,
                button: 0,
                pressure: buttons ? force : 0,
                tiltX: 5,
                tiltY: -8,
                bubbles: true,
                cancelable: true,
              }),
            );
          for (let k = 0; k < 2; k++) {
            fire('pointerdown', 1);
            // a pen held down reports a few samples in place before it lifts
            for (let m = 0; m < moves; m++) {
              await new Promise((r) => setTimeout(r, 10));
              fire('pointermove', 1);
            }
            await new Promise((r) => setTimeout(r, 40));
            fire('pointerup', 0);
            await new Promise((r) => setTimeout(r, 80));
          }
        },
        { x, y, force, moves },
      );
    },
    async shot(path) {
      // an animation frame first: the page hands a loaded log's camera to the view in its frame
      // callback, and a render before it showed the previous view
      await page.evaluate(
        () => new Promise<void>((ok) => requestAnimationFrame(() => requestAnimationFrame(() => ok()))),
      );
      await page.evaluate(() => {
        const hs = (window as any).hairsketch;
        hs.view.render = hs.realRender;
        hs.view.render();
      });
      // a software frame of tens of thousands of strands can take long on a busy machine
      await page.screenshot({ path, timeout: 180_000 });
      await page.evaluate(() => {
        (window as any).hairsketch.view.render = () => {};
      });
    },
  };
  await page.evaluate(() => {
    const hs = (window as any).hairsketch;
    hs.realRender = hs.view.render.bind(hs.view);
    hs.view.render = () => {};
    // the page's own frames too: shot() draws the one it needs
    hs.view.renderSoon = () => false;
  });
  await tp.load(log);
  return tp;
}

/**
 * Where the head lies under `p` as the eye sees it: the ray from the eye towards p, nudged towards
 * the head's middle (0, 6, 0) where p lies just outside its outline; null if none hits it.
 */
export function headUnder(
  page: Page,
  p: readonly [number, number, number],
  eye: readonly [number, number, number],
): Promise<[number, number, number] | null> {
  return page.evaluate(
    ([p, eye]) => {
      const hs = (window as any).hairsketch;
      for (let t = 0; t < 1; t += 0.05) {
        const q = p.map((v: number, i: number) => v + ([0, 6, 0][i]! - v) * t);
        const hit = hs.surfaceHit(eye, [q[0]! - eye[0], q[1]! - eye[1], q[2]! - eye[2]]);
        if (hit) return hit;
      }
      return null;
    },
    [p, eye] as const,
  );
}

type P2 = readonly [number, number];

/** The view's camera as the page has it now. */
export const cameraOf = (page: Page): Promise<Camera> => page.evaluate(() => (window as any).hairsketch.state().camera);

/** Where a point (cm) shows in the view (px). */
const onScreen = (cam: Camera, p: Vec3): [number, number] => {
  const q = project(cam, p);
  return [q.x, q.y];
};

/**
 * Turns the view by `degrees` about the vertical, as a person would: right-button drags through
 * the middle (a drag of 2 asin(s) trackball radii turns by that), at most 40 degrees each.
 */
export async function turnView(
  tp: ToolPage,
  degrees: number,
  view: { readonly width: number; readonly height: number },
): Promise<void> {
  const r = Math.min(view.width, view.height) / 2;
  for (let left = degrees; Math.abs(left) > 1e-6; ) {
    const by = Math.sign(left) * Math.min(40, Math.abs(left));
    const s = Math.sin(((by / 2) * Math.PI) / 180) * r;
    await tp.pen.rightDrag([view.width / 2 - s, view.height / 2], [view.width / 2 + s, view.height / 2], 8);
    left -= by;
  }
}

/** A level-3 pen stroke through the points (cm), started on the head under the first: one implanted lock. */
export async function implantLock(tp: ToolPage, cam: Camera, points: readonly Vec3[]): Promise<void> {
  const [first, ...rest] = points;
  const root = await headUnder(tp.page, first!, cam.eye);
  expect(root, `the head under ${first}`).not.toBeNull();
  await tp.pen.stroke([onScreen(cam, root!), ...rest.map((p) => onScreen(cam, p))], 0.85, 6);
  expect(await tp.lastStroke()).toMatchObject({ tool: 'implant', level: 3, changed: true });
}

/**
 * A level-2 eraser stroke across every drawn lock at height y (cm): along the row where y shows
 * on the hair beside the head (8 cm towards the eye), one cut.
 */
export async function cutAtHeight(tp: ToolPage, cam: Camera, y: number, leftToRight: boolean): Promise<void> {
  const style = await tp.style();
  const curves = style.clusters.map((c) => c.points.map((p) => onScreen(cam, p)));
  const toEye = [cam.eye[0] - cam.target[0], cam.eye[2] - cam.target[2]];
  const k = 8 / Math.hypot(toEye[0]!, toEye[1]!);
  const row = project(cam, [toEye[0]! * k, y, toEye[1]! * k]).y;
  const line = cutStroke(curves, row, leftToRight);
  expect(line).not.toBeNull();
  await tp.page.keyboard.press('e');
  await tp.pen.stroke(line!, 0.5, 6);
  await tp.page.keyboard.press('e');
  expect(await tp.lastStroke()).toMatchObject({ tool: 'cut', level: 2, changed: true });
}

/**
 * The cut stroke across the row: from 14 px beyond the outermost control curve on one side to
 * 14 px beyond it on the other (an eraser stroke starts off the hair but within reach of it).
 */
export function cutStroke(curves: readonly (readonly P2[])[], row: number, leftToRight: boolean): [P2, P2] | null {
  let lo = Infinity,
    hi = -Infinity;
  for (const c of curves)
    for (let i = 1; i < c.length; i++) {
      const [ax, ay] = c[i - 1]!,
        [bx, by] = c[i]!;
      if ((ay - row) * (by - row) > 0 || ay === by) continue;
      const x = ax + ((bx - ax) * (row - ay)) / (by - ay);
      lo = Math.min(lo, x);
      hi = Math.max(hi, x);
    }
  if (!(lo <= hi)) return null;
  const a: P2 = [lo - 14, row],
    b: P2 = [hi + 14, row];
  return leftToRight ? [a, b] : [b, a];
}
