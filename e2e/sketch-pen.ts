// Pen input for the browser tests: real pointer events with pressure through CDP
// (Input.dispatchMouseEvent with pointerType 'pen', force, and tilt on every event).
import { mkdirSync } from 'node:fs';
import type { CDPSession, Page } from 'playwright-core';
import { type Harness, startHarness } from './harness.ts';

export interface Pen {
  /** A pen stroke through the points (CSS px), one event every `step` px, at one pressure. */
  stroke(points: readonly (readonly [number, number])[], force: number, step?: number): Promise<void>;
  /** Right-button drag (stands in for the barrel button, which CDP cannot press). */
  rightDrag(from: readonly [number, number], to: readonly [number, number], steps?: number): Promise<void>;
  hover(x: number, y: number): Promise<void>;
  cdp: CDPSession;
}

export async function pen(page: Page): Promise<Pen> {
  const cdp = await page.context().newCDPSession(page);
  const send = (type: string, x: number, y: number, extra: Record<string, unknown>) =>
    cdp.send('Input.dispatchMouseEvent', { type, x, y, pointerType: 'pen', tiltX: 5, tiltY: -8, ...extra } as never);
  return {
    cdp,
    async stroke(points, force, step = 6) {
      const [x0, y0] = points[0]!;
      await send('mouseMoved', x0, y0, { force: 0, buttons: 0 });
      await send('mousePressed', x0, y0, { button: 'left', buttons: 1, clickCount: 1, force });
      for (let i = 1; i < points.length; i++) {
        const [ax, ay] = points[i - 1]!,
          [bx, by] = points[i]!;
        const n = Math.max(1, Math.ceil(Math.hypot(bx - ax, by - ay) / step));
        for (let k = 1; k <= n; k++)
          await send('mouseMoved', ax + ((bx - ax) * k) / n, ay + ((by - ay) * k) / n, {
            button: 'left',
            buttons: 1,
            force,
          });
      }
      const [xe, ye] = points[points.length - 1]!;
      await send('mouseReleased', xe, ye, { button: 'left', buttons: 0, clickCount: 1, force: 0 });
    },
    async rightDrag(from, to, steps = 5) {
      const mouse = (type: string, x: number, y: number, extra: Record<string, unknown>) =>
        cdp.send('Input.dispatchMouseEvent', { type, x, y, pointerType: 'mouse', ...extra } as never);
      await mouse('mouseMoved', from[0], from[1], { buttons: 0 });
      await mouse('mousePressed', from[0], from[1], { button: 'right', buttons: 2, clickCount: 1 });
      for (let k = 1; k <= steps; k++) {
        await mouse(
          'mouseMoved',
          from[0] + ((to[0] - from[0]) * k) / steps,
          from[1] + ((to[1] - from[1]) * k) / steps,
          { button: 'right', buttons: 2 },
        );
      }
      await mouse('mouseReleased', to[0], to[1], { button: 'right', buttons: 0, clickCount: 1 });
    },
    async hover(x, y) {
      await send('mouseMoved', x, y, { force: 0, buttons: 0 });
    },
  };
}

/** The sketching page at 960 x 720, ready to draw on, with a pen; close `h` when done. */
export async function openSketchPage(): Promise<{ h: Harness; page: Page; p: Pen }> {
  mkdirSync('/tmp/shots', { recursive: true });
  const h = await startHarness();
  const page = await h.newPage('/', { width: 960, height: 720 });
  await page.waitForFunction(() => (window as any).hairsketch?.ready === true, null, { timeout: 150_000 });
  return { h, page, p: await pen(page) };
}

/** Waits until the page has drawn what the engine holds. */
export const settle = (page: Page): Promise<unknown> =>
  page.evaluate(async () => {
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    // frames are drawn in the background and a full fill is built on a worker: wait until the
    // view shows what the engine holds
    const h = (window as unknown as { hairsketch: { drawn?: () => Promise<void>; fillPending?: () => boolean } })
      .hairsketch;
    for (;;) {
      await h.drawn?.();
      if (!h.fillPending?.()) break;
      while (h.fillPending()) await new Promise((r) => setTimeout(r, 50));
    }
  });

/** Implants a cluster with a level-3 pen stroke starting where a downward ray from `above` meets the surface. */
export async function implantAt(page: Page, above: [number, number, number], drag: [number, number]): Promise<void> {
  const p = await pen(page);
  const xy = await page.evaluate((o) => {
    const hs = (window as any).hairsketch;
    const hit = hs.surfaceHit(o, [0, -1, 0]);
    return hit ? hs.pixelOf(hit) : null;
  }, above);
  if (!xy) throw new Error(`no surface below ${above}`);
  const [x, y] = xy as [number, number];
  await p.stroke(
    [
      [x, y],
      [x + drag[0] * 0.3, y + drag[1] * 0.4],
      [x + drag[0], y + drag[1]],
    ],
    0.9,
  );
}
