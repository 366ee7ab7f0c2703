// The status line names the gesture read and the tool that acted, until the next stroke.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import type { Harness } from './harness.ts';
import { openSketchPage, type Pen, settle as settled } from './sketch-pen.ts';

let h: Harness;
let page: Page;
let p: Pen;
type XY = [number, number];

beforeAll(async () => {
  ({ h, page, p } = await openSketchPage());
});
afterAll(async () => {
  await h?.close();
});

const settle = () => settled(page);
const outcome = () => page.evaluate(() => document.getElementById('outcome')?.textContent ?? null);
const lastStroke = () => page.evaluate(() => (window as any).hairsketch.state().lastStroke);

describe('the status line after a stroke', () => {
  it('says what each stroke was read as and what it did, and keeps saying it until the next', async () => {
    expect(await outcome()).toBeNull();
    const [x, y]: XY = await page.evaluate(() => {
      const hs = (window as any).hairsketch;
      return hs.pixelOf(hs.surfaceHit([0, 60, 6], [0, -1, 0]));
    });
    await p.stroke(
      [
        [x, y],
        [x + 8, y + 50],
        [x + 30, y + 140],
      ],
      0.9,
    );
    await settle();
    const implant = await lastStroke();
    expect(implant).toMatchObject({ tool: 'implant', level: 3, changed: true });
    expect(await outcome()).toBe(`${implant.gesture} -> implant, level 3, 1 cluster`);
    // moving the pen, rotating or waiting does not clear it
    await p.hover(200, 200);
    await settle();
    expect(await outcome()).toBe(`${implant.gesture} -> implant, level 3, 1 cluster`);

    // a quick back-and-forth over the cluster at level 2 frizzes it
    const mid: XY = await page.evaluate(() => {
      const hs = (window as any).hairsketch;
      const c = hs.state().style.clusters[0];
      return hs.pixelOf(c.points[Math.floor(c.points.length / 2)]);
    });
    const zig: XY[] = [];
    for (let k = 0; k <= 8; k++) zig.push([mid[0] + (k % 2 ? 18 : -18), mid[1] + k * 3]);
    await p.stroke(zig, 0.5, 3);
    await settle();
    expect(await lastStroke()).toMatchObject({ gesture: 'scribble', tool: 'frizz', level: 2, changed: true });
    expect(await outcome()).toBe('scribble -> frizz, level 2, 1 cluster');
    await page.screenshot({ path: '/tmp/shots/status-frizz.png' });
  });
});
