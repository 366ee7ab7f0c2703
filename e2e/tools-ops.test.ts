// Every styling operation in the page, at each level the paper defines, with real pen pressure
// (CDP) and synthesized eraser events; the model is read back through window.hairsketch, each
// operation is one undo step, and the page's session log replays in Node to the same hairstyle.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { mkdirSync } from 'node:fs';
import { startHarness, type Harness } from './harness.ts';
import { FORCE, openToolPage, type ToolPage } from './tools-page.ts';
import { camera, startingStyle } from './tools-scene.ts';
import { parseSessionLog } from '../src/core/formats/session-log.ts';
import { defaultSurface } from '../src/core/surface/default-heads.ts';
import { project } from '../src/core/view/camera.ts';
import type { Hairstyle, Cluster } from '../src/core/hair/hairstyle.ts';
import type { Vec3 } from '../src/core/math/vec3.ts';
import { distance } from '../src/core/math/vec3.ts';
import { circle, line, twirl, zigzag } from '../test/support/tools-fixtures.ts';
import { colourAt } from '../src/core/sketch/colour-wheel.ts';
import { selfIntersections, scribbleAmplitude } from '../src/core/sketch/gestures/analysis.ts';
import { pointsOf } from '../src/core/sketch/gestures/geometry.ts';
import { frizzFor, projectedDiameter } from '../src/core/tools/frizz.ts';
import { viewOf } from '../src/core/sketch/screen.ts';
import type { Stroke } from '../src/core/sketch/sample.ts';
import { replay } from '../src/core/open/replay.ts';

let h: Harness;
let tp: ToolPage;
const start = startingStyle();
beforeAll(async () => {
  h = await startHarness();
  mkdirSync('/tmp/shots', { recursive: true });
  tp = await openToolPage(h);
});
afterAll(async () => {
  await h?.close();
});

const byId = (s: Hairstyle, id: number): Cluster | undefined => s.clusters.find((c) => c.id === id);
const px = (p: Vec3): [number, number] => {
  const q = project(camera, p);
  return [q.x, q.y];
};
const P = (id: number, i: number): [number, number] => px(byId(start, id)!.points[i]!);
const lengths = (c: Cluster) => c.points.slice(1).map((p, i) => distance(p, c.points[i]!));

/** The page's log replayed in Node gives exactly the page's hairstyle. */
async function replaysExactly(): Promise<void> {
  const log = parseSessionLog(await tp.log());
  const node = replay(log, defaultSurface('first'));
  expect(JSON.parse(JSON.stringify(node.committed))).toEqual(await tp.style());
  expect(node.activeColour).toEqual(await tp.activeColour());
}

/** The last stroke the page recorded, as the engine saw it. */
async function lastLoggedStroke(): Promise<Stroke> {
  const evs = (await tp.log()).events.filter((e) => e.type === 'pointer');
  let i = evs.length - 1;
  while (i > 0 && (evs[i] as { phase: string }).phase !== 'down') i--;
  const s = evs.slice(i).filter((e) => Number.isFinite((e as { x: number }).x)) as {
    x: number;
    y: number;
    pressure: number | null;
    t: number;
  }[];
  return {
    samples: s.map((e) => ({ x: e.x, y: e.y, pressure: e.pressure ?? NaN, pointerType: 'pen', eraser: false, t: e.t })),
    eraser: false,
    level: 1,
  };
}

async function fresh(): Promise<void> {
  await tp.load((await import('./tools-scene.ts')).startingLog());
  expect((await tp.style()).clusters.length).toBe(4);
}

describe('styling tools in the page', () => {
  it('cut: level 1 the front cluster, level 2 both, level 3 removes by the root; one undo step each', async () => {
    await fresh();
    const [x, y] = P(1, 8);
    const cutLine = line([x - 70, y], [x + 60, y + 4], 30);
    await tp.eraser(cutLine, FORCE[1]);
    expect(await tp.lastStroke()).toMatchObject({ tool: 'cut', level: 1, changed: true });
    let s = await tp.style();
    const c1 = byId(s, 1)!;
    expect(c1.points.length).toBeLessThan(13);
    expect(byId(s, 2)).toEqual(byId(start, 2));
    // The new tip lies on the stroke (the line from (x-70, y) to (x+60, y+4)) in the image.
    const [tx, ty] = px(c1.points[c1.points.length - 1]!);
    expect(Math.abs(ty - (y + (4 * (tx - (x - 70))) / 130))).toBeLessThan(0.5);
    await replaysExactly();
    await tp.undo();
    expect(byId(await tp.style(), 1)).toEqual(byId(start, 1));

    await tp.eraser(cutLine, FORCE[2]);
    s = await tp.style();
    expect(await tp.lastStroke()).toMatchObject({ tool: 'cut', level: 2 });
    expect(byId(s, 1)!.points.length).toBeLessThan(13);
    expect(byId(s, 2)!.points.length).toBeLessThan(13);
    expect(byId(s, 3)).toEqual(byId(start, 3));

    const [rx, ry] = P(3, 0);
    await tp.eraser(line([rx - 30, ry - 30], [rx + 30, ry + 30], 30), FORCE[3]);
    expect(await tp.lastStroke()).toMatchObject({ tool: 'cut', level: 3 });
    expect((await tp.style()).clusters.map((c) => c.id)).toEqual([1, 2, 4]);
    await replaysExactly();
    await tp.shot('/tmp/shots/tools-cut.png');
  });

  it('density: +0.05 per full circle while the stroke goes on, at each level; one undo step', async () => {
    await fresh();
    const [x, y] = P(3, 6);
    const pts = circle(x, y, 25, 2, 1);
    // One circle and a bit drawn, pen still down: the view already shows +0.05, nothing committed.
    await tp.eraser(pts.slice(0, 60), FORCE[1], { up: false });
    expect(byId(await tp.shown(), 3)!.density).toBe(0.55);
    expect(byId(await tp.style(), 3)!.density).toBe(0.5);
    await tp.eraser(pts.slice(60), FORCE[1], { down: false });
    expect(await tp.lastStroke()).toMatchObject({ tool: 'density', level: 1 });
    expect(byId(await tp.style(), 3)!.density).toBe(0.6);
    await tp.undo();
    expect(byId(await tp.style(), 3)!.density).toBe(0.5);

    // Level 2: the two clusters on the right side inside the circle, counter-clockwise: -0.05 each.
    const [x1, y1] = P(1, 6);
    await tp.eraser(circle(x1, y1, 28, 1, -1), FORCE[2]);
    let s = await tp.style();
    expect(await tp.lastStroke()).toMatchObject({ tool: 'density', level: 2 });
    expect([1, 2, 3, 4].map((id) => byId(s, id)!.density)).toEqual([0.45, 0.45, 0.5, 0.5]);

    // Level 3: the fringe rooted inside the circle on the scalp, three circles up.
    const [fx, fy] = P(4, 0);
    await tp.eraser(circle(fx, fy, 25, 3, 1), FORCE[3]);
    s = await tp.style();
    expect(await tp.lastStroke()).toMatchObject({ tool: 'density', level: 3 });
    expect([1, 2, 3, 4].map((id) => byId(s, id)!.density)).toEqual([0.45, 0.45, 0.5, 0.65]);
    await replaysExactly();
  });

  it('twist: 15 degrees per overlap of the twirl, clockwise up; level 1 one cluster, level 2 all on the ray', async () => {
    await fresh();
    const [x, y] = P(3, 6);
    await tp.pen.stroke(twirl(x, y, 9, 4, 1), FORCE[1], 2);
    expect(await tp.lastStroke()).toMatchObject({ tool: 'twist', level: 1, changed: true });
    const overlaps = selfIntersections(pointsOf(await lastLoggedStroke())).length;
    let s = await tp.style();
    const sum = (c: Cluster) => c.twist.reduce((a, b) => a + b, 0);
    expect(overlaps).toBeGreaterThanOrEqual(3);
    expect(sum(byId(s, 3)!)).toBe(15 * overlaps);
    expect(byId(s, 1)).toEqual(byId(start, 1));

    const [x1, y1] = P(1, 6);
    await tp.pen.stroke(twirl(x1, y1, 9, 3, -1), FORCE[2], 2);
    expect(await tp.lastStroke()).toMatchObject({ tool: 'twist', level: 2 });
    s = await tp.style();
    expect(sum(byId(s, 1)!)).toBeLessThan(0);
    expect(sum(byId(s, 2)!)).toBeLessThan(0);
    expect(sum(byId(s, 1)!) % 15).toBe(-0);
    await replaysExactly();
  });

  it('frizz: the scribble amplitude against the projected diameter; level 1 and level 2', async () => {
    await fresh();
    const [x, y] = P(3, 6);
    await tp.pen.stroke(zigzag(x, y, 30), FORCE[1], 2);
    expect(await tp.lastStroke()).toMatchObject({ tool: 'frizz', level: 1, changed: true });
    const stroke = await lastLoggedStroke();
    const first = stroke.samples[0]!;
    const want = frizzFor(
      scribbleAmplitude(pointsOf(stroke)),
      projectedDiameter(viewOf(camera), byId(start, 3)!, first.x, first.y),
    );
    expect(byId(await tp.style(), 3)!.frizz).toBe(want);
    expect(want).toBeGreaterThan(0);
    const [x1, y1] = P(1, 6);
    await tp.pen.stroke(zigzag(x1, y1, 60), FORCE[2], 2);
    expect(await tp.lastStroke()).toMatchObject({ tool: 'frizz', level: 2 });
    const s = await tp.style();
    expect(byId(s, 1)!.frizz).toBe(1);
    expect(byId(s, 2)!.frizz).toBe(1);
    await replaysExactly();
    await tp.shot('/tmp/shots/tools-frizz.png');
  });

  it('comb: level 1 moves the closest cluster, level 2 every cluster on the ray; roots stay, 2 cm segments', async () => {
    await fresh();
    const [x, y] = P(3, 6);
    await tp.pen.stroke(line([x, y], [x - 150, y + 60], 40), FORCE[1], 3);
    expect(await tp.lastStroke()).toMatchObject({ tool: 'comb', level: 1, changed: true });
    let s = await tp.style();
    const c3 = byId(s, 3)!;
    expect(c3.points[0]).toEqual(byId(start, 3)!.points[0]);
    expect(px(c3.points[12]!)[0]).toBeLessThan(P(3, 12)[0] - 30);
    for (const l of lengths(c3)) expect(Math.abs(l - 2)).toBeLessThan(0.1);
    expect(byId(s, 1)).toEqual(byId(start, 1));
    const [x1, y1] = P(1, 6);
    await tp.pen.stroke(line([x1, y1], [x1 + 150, y1 + 60], 40), FORCE[2], 3);
    expect(await tp.lastStroke()).toMatchObject({ tool: 'comb', level: 2 });
    s = await tp.style();
    for (const id of [1, 2]) {
      const c = byId(s, id)!;
      expect(c.points[0]).toEqual(byId(start, id)!.points[0]);
      expect(px(c.points[12]!)[0]).toBeGreaterThan(P(id, 12)[0] + 15);
    }
    await replaysExactly();
    await tp.shot('/tmp/shots/tools-comb.png');
  });

  it('hairpins: a double tap pins, combing leaves the pinned part, another double tap unpins', async () => {
    await fresh();
    const [x, y] = P(3, 7);
    await tp.doubleTap(x, y, FORCE[1]);
    expect(await tp.lastStroke()).toMatchObject({ tool: 'hairpin', changed: true });
    let s = await tp.style();
    expect(byId(s, 3)!.pins).toEqual([7]);
    const [cx, cy] = P(3, 5);
    await tp.pen.stroke(line([cx, cy], [cx - 160, cy + 140], 40), FORCE[1], 3);
    s = await tp.style();
    expect(byId(s, 3)!.points.slice(0, 8)).toEqual(byId(start, 3)!.points.slice(0, 8));
    // combing below the pin moves the tail
    const [bx, by] = P(3, 9);
    await tp.pen.stroke(line([bx, by], [bx - 160, by + 60], 40), FORCE[1], 3);
    s = await tp.style();
    expect(byId(s, 3)!.points.slice(0, 8)).toEqual(byId(start, 3)!.points.slice(0, 8));
    expect(byId(s, 3)!.points[12]).not.toEqual(byId(start, 3)!.points[12]);
    await tp.doubleTap(x, y, FORCE[1]);
    expect(byId(await tp.style(), 3)!.pins).toEqual([]);
    // level 2 (a firmer tap, a few samples in place): every cluster on the ray, here 1 and 2
    const [x1, y1] = P(1, 7);
    await tp.doubleTap(x1, y1, FORCE[2], 3);
    expect(await tp.lastStroke()).toMatchObject({ tool: 'hairpin', level: 2, changed: true });
    s = await tp.style();
    expect(byId(s, 1)!.pins.length).toBe(1);
    expect(byId(s, 2)!.pins.length).toBe(1);
    // a double tap on nothing does nothing
    const before = await tp.style();
    await tp.doubleTap(120, 650, FORCE[1]);
    expect(await tp.style()).toEqual(before);
    await replaysExactly();
  });

  it('colour wheel: level 2 or 3 away from geometry chooses the colour under the pen, level 1 nothing; the next cluster takes it', async () => {
    await fresh();
    await tp.pen.stroke(line([60, 220], [100, 200], 10), FORCE[2], 2);
    expect(await tp.lastStroke()).toMatchObject({ tool: 'colour', level: 2 });
    const stroke = await lastLoggedStroke();
    const a = stroke.samples[0]!,
      b = stroke.samples[stroke.samples.length - 1]!;
    const chosen = colourAt(b.x - a.x, b.y - a.y)!;
    expect(await tp.activeColour()).toEqual([...chosen]);
    // level 1 (the wheel follows the pen) chooses nothing
    await tp.pen.stroke(line([60, 220], [100, 200], 10), FORCE[1], 2);
    expect(await tp.lastStroke()).toMatchObject({ tool: 'colour', level: 1 });
    expect(await tp.activeColour()).toEqual([...chosen]);
    // level 3 chooses like level 2
    await tp.pen.stroke(line([60, 220], [40, 250], 10), FORCE[3], 2);
    expect(await tp.lastStroke()).toMatchObject({ tool: 'colour', level: 3 });
    const s3 = await lastLoggedStroke();
    const third = colourAt(
      s3.samples[s3.samples.length - 1]!.x - s3.samples[0]!.x,
      s3.samples[s3.samples.length - 1]!.y - s3.samples[0]!.y,
    )!;
    expect(await tp.activeColour()).toEqual([...third]);
    // implant on the crown: the new cluster has the chosen colour
    const [x, y] = px(defaultSurface('first').surface.raycast([3, 60, 2], [0, -1, 0])!.point);
    await tp.pen.stroke(
      [
        [x, y],
        [x + 20, y + 60],
        [x + 60, y + 150],
      ],
      FORCE[3],
      3,
    );
    const s = await tp.style();
    expect(s.clusters.length).toBe(5);
    expect(s.clusters[4]!.colour).toEqual([...third]);
    await replaysExactly();
  });

  it('colour wheel overlay: semi-transparent and following away from geometry, opaque and fixed at level 2', async () => {
    await fresh();
    const wheel = () =>
      tp.page.evaluate(() => {
        const el = document.querySelector('canvas.colour-wheel') as HTMLCanvasElement;
        const r = el.getBoundingClientRect();
        return {
          display: el.style.display,
          opacity: el.style.opacity,
          fixed: el.dataset.fixed,
          cx: r.left + r.width / 2,
          cy: r.top + r.height / 2,
        };
      });
    const send = (type: string, x: number, y: number, force: number, buttons: number) =>
      tp.pen.cdp.send('Input.dispatchMouseEvent', {
        type,
        x,
        y,
        pointerType: 'pen',
        tiltX: 5,
        tiltY: -8,
        force,
        buttons,
        button: 'left',
        clickCount: 1,
      } as never);
    await tp.pen.hover(90, 240);
    expect(await wheel()).toMatchObject({ display: 'block', opacity: '0.5', fixed: 'false', cx: 90, cy: 240 });
    await tp.pen.hover(100, 250);
    expect(await wheel()).toMatchObject({ cx: 100, cy: 250 });
    // over the head: no wheel
    const [hx, hy] = px(byId(start, 4)!.points[0]!);
    await tp.pen.hover(hx, hy + 40);
    expect((await wheel()).display).toBe('none');
    // press hard away from geometry and move: the wheel stays where the pen went down, opaque
    await tp.pen.hover(100, 250);
    await send('mousePressed', 100, 250, FORCE[2], 1);
    for (let k = 1; k <= 8; k++) await send('mouseMoved', 100 + 5 * k, 250 - 2 * k, FORCE[2], 1);
    expect(await wheel()).toMatchObject({ display: 'block', opacity: '1', fixed: 'true', cx: 100, cy: 250 });
    await tp.shot('/tmp/shots/tools-colour-wheel.png');
    await send('mouseReleased', 140, 234, 0, 0);
    expect(await tp.lastStroke()).toMatchObject({ tool: 'colour', level: 2 });
    expect(await tp.activeColour()).toEqual([...colourAt(40, -16)!]);
    await tp.shot('/tmp/shots/tools-colour-chosen.png');
    await replaysExactly();
  });
});
