// The status line names the gesture read and the tool that acted, until the next stroke.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import type { Harness } from './harness.ts';
import { openSketchPage, type Pen, settle as settled } from './sketch-pen.ts';
import { parseSessionLog } from '../src/core/formats/session-log.ts';
import { replaySession } from '../src/core/open/replay.ts';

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

  it('new work has fill on; Shift+M and the axis button choose the mirror plane, shown and recorded', async () => {
    const status = () => page.evaluate(() => document.getElementById('status')!.textContent ?? '');
    const axisButton = page.locator('#btn-mirror-axis');
    // fill is on for new work: the button, the status line, and strands beyond the cluster's own
    expect(await page.locator('#btn-fill').getAttribute('class')).toContain('on');
    expect(await status()).toMatch(/· fill/);
    // (a full fill build runs on a worker: wait until it is in and drawn)
    await page.waitForFunction(() => !(window as any).hairsketch.fillPending?.(), null, { timeout: 120_000 });
    await settle();
    const shown = await page.evaluate(() => (window as any).hairsketch.strands());
    expect(shown.strands).toBeGreaterThan(shown.clusters * 512);
    expect(await axisButton.textContent()).toBe('x');
    expect(await status()).not.toMatch(/mirror/);
    await page.locator('#view').focus();
    await page.keyboard.press('Shift+M');
    expect(await status()).toMatch(/mirror y = -?\d+\.\d/);
    expect(await axisButton.textContent()).toBe('y');
    await axisButton.click();
    expect(await axisButton.textContent()).toBe('z');
    const z = await page.evaluate(() => (window as any).hairsketch.state().feedback.mirror);
    expect(z.axis).toBe('z');
    expect(await status()).toContain(`mirror z = ${z.at.toFixed(1)}`);
    // M switches mirror off and on again across the same plane
    await page.locator('#view').focus();
    await page.keyboard.press('m');
    expect(await status()).not.toMatch(/mirror/);
    expect(await axisButton.textContent()).toBe('z');
    await page.keyboard.press('m');
    expect(await status()).toContain(`mirror z = ${z.at.toFixed(1)}`);
    await page.keyboard.press('Shift+M');
    expect(await status()).toContain('mirror x = 0.0');
    // the log holds each plane as a mirror command, and replays to the same plane
    const log = parseSessionLog(await page.evaluate(() => JSON.stringify((window as any).hairsketch.sessionLog())));
    const planes = log.events.filter((e) => e.type === 'command' && e.name === 'mirror' && e.axis);
    expect(planes.map((e) => (e.type === 'command' ? [e.axis, e.on] : null))).toEqual([
      ['y', true],
      ['z', true],
      ['x', true],
    ]);
    expect(planes[1]).toMatchObject({ at: z.at });
    expect(replaySession(log).feedback.mirror).toEqual({ axis: 'x', at: 0 });
    await page.screenshot({ path: '/tmp/shots/status-mirror.png' });
  }, 300_000);
});
