// What an artist trips on (issue 29), each repro of the issue in a new page session at 1280 x 800:
// the view draws every strand the status line counts (a few-stroke fill makes groups larger than
// the GPU's largest texture); an implant started within 1 cm of a root adds a lock, never replaces
// it; Home, Front and New frame a mesh that sits far from the origin. Pictures in /tmp/shots/trips.
import { mkdirSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { newWorkSettings } from '../src/core/engine/new-work.ts';
import { DEFAULT_COLOUR } from '../src/core/hair/cluster.ts';
import { NEW_HEAD } from '../src/core/hair/hairstyle.ts';
import { NEW_FILL } from '../src/core/profile/profile.ts';
import { SESSION_FORMAT, SESSION_VERSION, type SessionLog } from '../src/core/formats/session-log.ts';
import { createDefaultHead } from '../src/core/surface/first-head.ts';
import { type Camera, defaultCamera, project } from '../src/core/view/camera.ts';
import { SWEEP_LEFT, SWEEP_RIGHT } from '../test/support/pen-events.ts';
import { startHarness, type Harness } from './harness.ts';
import { settle } from './sketch-pen.ts';
import { cameraOf, openToolPage, type ToolPage, turnView } from './tools-page.ts';

const SHOTS = '/tmp/shots/trips';
const VIEW = { width: 1280, height: 800 };

let h: Harness;
beforeAll(async () => {
  h = await startHarness();
  mkdirSync(SHOTS, { recursive: true });
});
afterAll(async () => {
  await h?.close();
});

/** A new page session: new work's settings on the bald mannequin, fill on or off. */
function newSession(fill: boolean): SessionLog {
  return {
    format: SESSION_FORMAT,
    version: SESSION_VERSION,
    viewport: VIEW,
    camera: defaultCamera(VIEW.width, VIEW.height),
    settings: newWorkSettings({ activeColour: [...DEFAULT_COLOUR] as [number, number, number] }),
    style: { surface: NEW_HEAD, clusters: [], nextId: 1, ...(fill ? { fill: NEW_FILL } : {}) },
    events: [],
  };
}

/** Whether two elements' boxes on screen overlap (the index-th match of the second selector). */
const overlap = (tp: ToolPage, a: string, b: string, index = 0): Promise<boolean> =>
  tp.page.evaluate(
    ([a, b, index]) => {
      const r = document.querySelector(a as string)!.getBoundingClientRect();
      const q = document.querySelectorAll(b as string)[index as number]!.getBoundingClientRect();
      return r.left < q.right && q.left < r.right && r.top < q.bottom && q.top < r.bottom;
    },
    [a, b, index] as const,
  );

/** A level-3 pen stroke (an implant where it starts on the head). */
const implant = (tp: ToolPage, pts: readonly (readonly [number, number])[]) => tp.pen.stroke(pts, 0.85, 6);

describe('what an artist trips on', () => {
  it('the view draws every strand the status line counts (two strokes, mirror and fill on, from the back)', async () => {
    const tp = await openToolPage(h, newSession(true), VIEW);
    await tp.page.keyboard.press('m');
    await turnView(tp, 180, VIEW);
    await implant(tp, [
      [640, 220],
      [640, 370],
      [640, 520],
    ]);
    await implant(tp, [
      [560, 230],
      [552, 380],
      [545, 520],
    ]);
    const read = () =>
      tp.page.evaluate(() => {
        const hs = (window as any).hairsketch;
        const { strands, fill } = hs.strands();
        let biggest = 0;
        for (const g of fill.values()) biggest = Math.max(biggest, g.strandCount);
        return {
          counted: strands as number,
          drawn: hs.view.stats().strands as number,
          biggest,
          clusters: hs.state().style.clusters.length,
          pending: hs.fillPending() as boolean,
        };
      });
    // the full fill is built on a worker: once it is in, one frame (what a frame draws is what
    // the view counts), read before the picture is taken
    await settle(tp.page);
    await tp.page.evaluate(() => (window as any).hairsketch.realRender());
    const counts = await read();
    console.log('status and view:', counts);
    expect(counts.pending).toBe(false);
    expect(counts.clusters).toBe(3); // the middle lock is its own twin
    // the case that dropped strands: fill groups larger than the GPU's largest texture (8192 here)
    const maxTexture = await tp.page.evaluate(() => {
      const gl = document.createElement('canvas').getContext('webgl2')!;
      return gl.getParameter(gl.MAX_TEXTURE_SIZE) as number;
    });
    expect(counts.biggest).toBeGreaterThan(maxTexture);
    expect(counts.drawn).toBe(counts.counted);
    await tp.shot(`${SHOTS}/all-strands-back.png`);
    await tp.page.close();
  }, 600_000);

  it('an implant started within 1 cm of a root adds the other side of a parting', async () => {
    const tp = await openToolPage(h, newSession(false), VIEW);
    await implant(tp, SWEEP_RIGHT);
    await implant(tp, SWEEP_LEFT);
    const style = await tp.style();
    expect(style.clusters.length).toBe(2);
    const [a, b] = style.clusters;
    const gap = Math.hypot(...([0, 1, 2] as const).map((k) => a!.points[0]![k] - b!.points[0]![k]));
    expect(gap).toBeLessThan(a!.radius);
    expect(await tp.lastStroke()).toMatchObject({ tool: 'implant', changed: true });
    expect(await tp.page.textContent('#status')).toMatch(/2 clusters/);
    // a hard stroke begun on the left lock beside the head: told where to start, clear of the status line
    await implant(tp, [
      [425, 405],
      [430, 520],
      [440, 640],
    ]);
    expect(await tp.lastStroke()).toMatchObject({ tool: 'implant', changed: false });
    expect(await tp.page.textContent('#message')).toMatch(/start the stroke on the head/);
    expect(await overlap(tp, '#message', '#status')).toBe(false);
    await tp.shot(`${SHOTS}/parting-front.png`);
    // undo takes the outcome of the last stroke off the status line with it
    expect(await tp.page.textContent('#status')).toMatch(/->/);
    await tp.undo();
    await expect.poll(async () => (await tp.style()).clusters.length).toBe(1);
    await expect.poll(() => tp.page.textContent('#status')).not.toMatch(/->/);
    await tp.page.close();
  }, 300_000);

  it('an eraser line begun 90 px off the hair cuts the lock it crosses; the mouse shows no wheel passing by', async () => {
    const tp = await openToolPage(h, newSession(false), VIEW);
    await implant(tp, SWEEP_RIGHT);
    expect((await tp.style()).clusters[0]!.strandLengths).toBeUndefined();
    const line: [number, number][] = [];
    for (let x = 850; x >= 600; x -= 6) line.push([x, 330]);
    await tp.eraser(line, 0.5);
    expect(await tp.lastStroke()).toMatchObject({ tool: 'cut', level: 2, changed: true });
    // new work cuts strands where the line crosses them: some are shorter now
    const lengths: readonly number[] = (await tp.style()).clusters[0]!.strandLengths ?? [];
    expect(lengths.some((l) => l < 1)).toBe(true);
    // a mouse passing over empty space: the colour cursor, no wheel following it
    await tp.page.mouse.move(120, 500);
    await tp.page.mouse.move(130, 505);
    const fb = await tp.page.evaluate(() => (window as any).hairsketch.state().feedback);
    expect(fb.cursor).toBe('colour');
    expect(fb.wheel.visible).toBe(false);
    await tp.shot(`${SHOTS}/eraser-from-outside.png`);
    // the level the status line leads with: a hovering pen's is its pressure's, the mouse's the buttons'
    await tp.pen.hover(300, 400);
    await expect.poll(() => tp.page.textContent('#status')).toMatch(/^Level by pressure/);
    await tp.page.mouse.move(310, 400);
    await expect.poll(() => tp.page.textContent('#status')).toMatch(/^Level 3/);
    await tp.page.close();
  }, 300_000);

  it('a light stroke begun 25 px below the tip of a lock lengthens it', async () => {
    const tp = await openToolPage(h, newSession(false), VIEW);
    await implant(tp, SWEEP_RIGHT);
    const lock = (await tp.style()).clusters[0]!;
    const tip = project(await cameraOf(tp.page), lock.points.at(-1)!);
    await tp.pen.stroke(
      [
        [tip.x, tip.y + 25],
        [tip.x + 10, tip.y + 105],
        [tip.x + 20, tip.y + 185],
      ],
      0.2,
      6,
    );
    expect(await tp.lastStroke()).toMatchObject({ tool: 'lengthen', level: 1, changed: true });
    expect((await tp.style()).clusters[0]!.points.length).toBeGreaterThan(lock.points.length);
    await tp.shot(`${SHOTS}/lengthen-past-tip.png`);
    await tp.page.close();
  }, 300_000);

  it('Home, Front and New frame a mesh that sits 70 cm up, as a full-body model has it', async () => {
    const tp = await openToolPage(h, newSession(false), VIEW);
    const mesh = createDefaultHead();
    const P = mesh.positions,
      I = mesh.indices;
    const lines: string[] = [];
    for (let i = 0; i < P.length; i += 3) lines.push(`v ${P[i]} ${P[i + 1]! + 70} ${P[i + 2]}`);
    for (let i = 0; i < I.length; i += 3) lines.push(`f ${I[i]! + 1} ${I[i + 1]! + 1} ${I[i + 2]! + 1}`);
    const chooser = tp.page.waitForEvent('filechooser');
    await tp.page.click('#btn-load');
    await (await chooser).setFiles({
      name: 'up-high.obj',
      mimeType: 'text/plain',
      buffer: Buffer.from(lines.join('\n')),
    });
    await tp.page.waitForFunction(() => (window as any).hairsketch.state().style.surface.kind === 'mesh', null, {
      timeout: 120_000,
    });
    /** Whether the head's middle (y 76) is in front of the camera and well inside the picture. */
    const frames = (cam: Camera): boolean => {
      const q = project(cam, [0, 76, 0]);
      return q.depth > 0 && q.x > 200 && q.x < VIEW.width - 200 && q.y > 150 && q.y < VIEW.height - 150;
    };
    expect(frames(await cameraOf(tp.page))).toBe(true);
    const framed = await cameraOf(tp.page);
    // the mesh's message sits below every button, however the toolbar wraps
    await tp.page.waitForSelector('#io-message:not([hidden])');
    const buttons = await tp.page.$$eval('#hud button, #hud select', (els) => els.length);
    for (let i = 0; i < buttons; i++)
      expect(await overlap(tp, '#io-message', '#hud button, #hud select', i)).toBe(false);
    // look away: turn, pan and zoom out, then each way back
    const away = async () => {
      await turnView(tp, 90, VIEW);
      await tp.page.mouse.wheel(0, 800);
      await tp.page.waitForFunction((e) => (window as any).hairsketch.state().camera.eye[0] !== e, framed.eye[0]);
    };
    await away();
    await tp.page.keyboard.press('Home');
    await expect.poll(async () => (await cameraOf(tp.page)).eye).toEqual(framed.eye);
    await tp.shot(`${SHOTS}/home-mesh.png`);
    await away();
    await tp.page.click('#btn-home');
    await expect.poll(async () => (await cameraOf(tp.page)).eye).toEqual(framed.eye);
    await away();
    await tp.page.click('#btn-new');
    await expect.poll(async () => (await cameraOf(tp.page)).eye).toEqual(framed.eye);
    expect(frames(await cameraOf(tp.page))).toBe(true);
    await tp.page.close();
  }, 300_000);
});
