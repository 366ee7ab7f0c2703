// The page does not make input wait for a 3D frame: with about 50,000 strands on SwiftShader (a
// frame takes seconds, tens of seconds on a busy machine), a 2-second pen stroke of 200 samples
// reaches the engine whole and in order within 1 s of its last sample, while a 3D frame is
// being drawn, and a key press shows in the status line before the next 3D frame.
import { afterAll, beforeAll, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { startHarness, type Harness } from './harness.ts';
import { pen, type Pen } from './sketch-pen.ts';
import { NEW_HEAD } from '../src/core/hair/hairstyle.ts';
import { sampleHairstyle } from '../src/core/hair/sample-style.ts';
import { stringifySessionLog } from '../src/core/formats/session-log.ts';
import { defaultSurface } from '../src/core/surface/default-heads.ts';
import { defaultCamera } from '../src/core/view/camera.ts';
import { testEngine } from '../test/support/engine.ts';

const VIEW = { width: 800, height: 600 };
let h: Harness;
let page: Page;
let p: Pen;

beforeAll(async () => {
  h = await startHarness();
  page = await h.newPage('/', VIEW);
  await page.waitForFunction(() => (window as any).hairsketch?.ready === true, null, { timeout: 150_000 });
  p = await pen(page);
  // 98 full clusters of 10 control points: 50,176 strands on the mannequin
  const scene = defaultSurface('mannequin');
  const style = { ...sampleHairstyle(scene.surface, scene.field, 98, { points: 10 }), surface: NEW_HEAD };
  const log = testEngine({ ...scene, camera: defaultCamera(VIEW.width, VIEW.height), style }).sessionLog();
  await page.evaluate((text) => (window as any).hairsketch.load(text), stringifySessionLog(log));
  // wait for the hair's first full frame
  await page.waitForFunction(
    () => {
      const hs = (window as any).hairsketch;
      return hs.strands().strands >= 50_000 && hs.frames() > 0;
    },
    null,
    { timeout: 300_000, polling: 500 },
  );
  // the full hair on screen (then nothing changes, so no frame follows until the pen comes down)
  await page.evaluate(() => (window as any).hairsketch.drawn());
}, 900_000);
afterAll(async () => {
  await h?.close();
});

it('takes a 2 s pen stroke of 200 samples whole and in order within 1 s of its last sample', async () => {
  const start = (await page.evaluate(() => {
    const hs = (window as any).hairsketch;
    return hs.pixelOf(hs.surfaceHit([3, 60, 1], [0, -1, 0]));
  })) as [number, number];
  // the page notes when the engine has seen the stroke's 200th move
  await page.evaluate(() => {
    const hs = (window as any).hairsketch;
    const w = window as any;
    w.__moves = 0;
    w.__allAt = 0;
    w.__framesAtDown = -1;
    w.__whileBusy = 0;
    w.__arrivals = [];
    let base = -1;
    hs.engine.subscribe(() => {
      const ev = hs.engine.sessionLog().events;
      if (base < 0 && ev[ev.length - 1]?.phase === 'down') {
        base = ev.length;
        w.__framesAtDown = hs.frames();
      }
      if (base < 0) return;
      w.__moves = ev.length - base;
      if (hs.view.busy) w.__whileBusy++;
      w.__arrivals.push(Math.round(performance.now()));
      if (w.__moves >= 200 && !w.__allAt) w.__allAt = Date.now();
    });
  });
  const send = (type: string, x: number, y: number, extra: Record<string, unknown>) =>
    p.cdp.send('Input.dispatchMouseEvent', { type, x, y, pointerType: 'pen', ...extra } as never);
  const sent: [number, number][] = [];
  await send('mouseMoved', start[0], start[1], { force: 0, buttons: 0 });
  const acks: Promise<unknown>[] = [
    send('mousePressed', start[0], start[1], { button: 'left', buttons: 1, clickCount: 1, force: 0.85 }),
  ];
  // 200 samples over 2 s, sent on time whether or not the page has answered the earlier ones
  const t0 = Date.now();
  for (let i = 1; i <= 200; i++) {
    const x = start[0] + i * 1.5,
      y = start[1] + i * 1.2;
    sent.push([x, y]);
    const due = t0 + i * 10;
    if (due > Date.now()) await new Promise((r) => setTimeout(r, due - Date.now()));
    acks.push(send('mouseMoved', x, y, { button: 'left', buttons: 1, force: 0.85 }));
  }
  const lastSent = Date.now();
  await page.waitForFunction(() => (window as any).__allAt > 0, null, { timeout: 300_000, polling: 100 });
  const allAt = (await page.evaluate(() => (window as any).__allAt)) as number;
  const [xe, ye] = sent[sent.length - 1]!;
  acks.push(send('mouseReleased', xe, ye, { button: 'left', buttons: 0, clickCount: 1, force: 0 }));
  await Promise.all(acks);
  const { moves, framesDuring } = await page.evaluate(() => {
    const hs = (window as any).hairsketch;
    const ev = hs.sessionLog().events;
    const down = ev.map((e: any) => e.phase).lastIndexOf('down');
    const moves = ev
      .slice(down + 1)
      .filter((e: any) => e.phase === 'move')
      .map((e: any) => [e.x, e.y]);
    return { moves, framesDuring: hs.frames() - (window as any).__framesAtDown };
  });
  // how the samples reached the engine: in how many batches (one per task that fed it)
  const [batches, whileBusy] = await page.evaluate(() => [
    new Set((window as any).__arrivals).size,
    (window as any).__whileBusy,
  ]);
  console.log(
    `no-wait: 200 samples in ${lastSent - t0} ms; all in the engine ${allAt - lastSent} ms after the last; ` +
      `${framesDuring} 3D frames since pen down; the samples came in ${batches} batches, ` +
      `${whileBusy} of them while a 3D frame was being drawn`,
  );
  // same samples in as out, in order
  expect(moves.length).toBe(200);
  for (let i = 0; i < 200; i++) {
    expect(moves[i][0]).toBeCloseTo(sent[i]![0], 0);
    expect(moves[i][1]).toBeCloseTo(sent[i]![1], 0);
  }
  // the target, asserted: the page never makes input wait for the GPU, so the margin is
  // wide (a few ms a sample on the main thread against seconds a frame on the GPU)
  expect(allAt - lastSent).toBeLessThan(1000);
  // and they did not wait for the 3D frames drawn meanwhile
  expect(whileBusy).toBeGreaterThan(100);
  await page.waitForFunction(() => (window as any).hairsketch.state().lastStroke?.tool === 'implant', null, {
    timeout: 120_000,
  });
}, 600_000);

it('shows a key press in the status line before the next 3D frame', async () => {
  // a mouse hovering over the scalp at level 3: the hair is faded and the footprint shown, so
  // going to level 2 changes the 3D view too (and the old page drew the status line after it)
  await page.evaluate(() =>
    (window as any).hairsketch.engine.handle({ type: 'command', name: 'level', level: 3, t: 1e7 }),
  );
  const at = (await page.evaluate(() => {
    const hs = (window as any).hairsketch;
    return hs.pixelOf(hs.surfaceHit([-3, 60, 1], [0, -1, 0]));
  })) as [number, number];
  await p.cdp.send('Input.dispatchMouseEvent', {
    type: 'mouseMoved',
    x: at[0],
    y: at[1],
    pointerType: 'mouse',
  } as never);
  await page.waitForFunction(() => (window as any).hairsketch.state().feedback.hairOpacity < 1, null, {
    timeout: 240_000,
  });
  await page.evaluate(() => {
    const w = window as any;
    const status = document.getElementById('status')!;
    w.__key = null;
    addEventListener(
      'keydown',
      () => {
        w.__key = { frames: w.hairsketch.frames(), t: performance.now() };
      },
      { capture: true, once: true },
    );
    new MutationObserver((_, obs) => {
      if (status.dataset.level !== '2') return;
      w.__status = { frames: w.hairsketch.frames(), t: performance.now() };
      obs.disconnect();
    }).observe(status, { attributes: true, childList: true, subtree: true, characterData: true });
  });
  await p.cdp.send('Input.dispatchKeyEvent', { type: 'keyDown', key: '2', code: 'Digit2', text: '2' } as never);
  await p.cdp.send('Input.dispatchKeyEvent', { type: 'keyUp', key: '2', code: 'Digit2' } as never);
  await page.waitForFunction(() => (window as any).__status, null, { timeout: 240_000 });
  const { key, status, opacity } = await page.evaluate(() => ({
    key: (window as any).__key,
    status: (window as any).__status,
    opacity: (window as any).hairsketch.state().feedback.hairOpacity,
  }));
  console.log(`no-wait: key to status line ${(status.t - key.t).toFixed(1)} ms`);
  expect(opacity).toBe(1); // the 3D view has something new to show
  expect(status.frames).toBe(key.frames);
  await page.waitForFunction((f) => (window as any).hairsketch.frames() > f, key.frames, { timeout: 120_000 });
}, 300_000);
