// What the page shows besides the hair: the colour wheel appears where a hovering pen rests in
// empty space, or under a pressed pointer there, and "empty" is measured from the hair as drawn.
import { describe, expect, it } from 'vitest';
import { makeCluster } from '../../../src/core/hair/cluster.ts';
import type { Hairstyle } from '../../../src/core/hair/hairstyle.ts';
import type { PointerInput } from '../../../src/core/formats/session-log.ts';
import type { Vec3 } from '../../../src/core/math/vec3.ts';
import { Targets } from '../../../src/core/sketch/targets.ts';
import { defaultCamera, project, zoom } from '../../../src/core/view/camera.ts';
import { sphereScene } from '../../support/sketch-fixtures.ts';
import { replay } from '../../../src/core/open/replay.ts';
import { testEngine } from '../../support/engine.ts';

const scene = sphereScene();
const W = 1024,
  H = 768;
let clock = 0;
const ev = (phase: PointerInput['phase'], x: number, y: number, extra: Partial<PointerInput> = {}): PointerInput => ({
  type: 'pointer',
  phase,
  x,
  y,
  pressure: 0.5,
  pointerType: 'mouse',
  eraser: false,
  barrel: false,
  buttons: phase === 'up' || phase === 'move' ? 0 : 1,
  t: (clock += 8),
  ...extra,
});

describe('the colour wheel', () => {
  it('a mouse passing over empty space shows the colour cursor but no wheel, at any level; pressed, the wheel', () => {
    const e = testEngine({ ...scene, camera: defaultCamera(W, H), level: 3 });
    e.handle(ev('move', 20, 20));
    expect(e.feedback.cursor).toBe('colour');
    expect(e.feedback.wheel.visible).toBe(false);
    e.handle({ type: 'key', key: '1', ctrl: false, shift: false, alt: false, t: (clock += 8) });
    e.handle(ev('move', 22, 20));
    expect(e.feedback.wheel.visible).toBe(false);
    // pressed at level 1 it follows the drag; a drag that ends over the background leaves no wheel behind
    e.handle(ev('down', 22, 20));
    for (let k = 1; k <= 5; k++) e.handle(ev('move', 22 + 6 * k, 20, { buttons: 1 }));
    expect(e.feedback.wheel).toMatchObject({ visible: true, fixed: false, x: 52, y: 20 });
    e.handle(ev('up', 52, 20));
    expect(e.feedback.wheel.visible).toBe(false);
    e.handle(ev('move', 54, 21));
    expect(e.feedback.wheel.visible).toBe(false);
    // at level 2 a press holds it still where it began, to pick from
    e.handle({ type: 'key', key: '2', ctrl: false, shift: false, alt: false, t: (clock += 8) });
    e.handle(ev('down', 60, 30));
    for (let k = 1; k <= 4; k++) e.handle(ev('move', 60 + 5 * k, 34, { buttons: 1 }));
    expect(e.feedback.wheel).toMatchObject({ visible: true, fixed: true, x: 60, y: 30 });
  });

  it('shows for a hovering pen whatever the chosen level; pressed hard it holds still', () => {
    const e = testEngine({ ...scene, camera: defaultCamera(W, H), level: 3 });
    e.handle(ev('move', 20, 20, { pointerType: 'pen', pressure: 0 }));
    expect(e.feedback.wheel.visible).toBe(true);
    e.handle(ev('down', 20, 20, { pointerType: 'pen', pressure: 0.9 }));
    for (let k = 1; k <= 4; k++)
      e.handle(ev('move', 20 + 5 * k, 24, { pointerType: 'pen', pressure: 0.9, buttons: 1 }));
    expect(e.feedback.wheel).toMatchObject({ visible: true, fixed: true, x: 20, y: 20 });
  });
});

describe('empty space is measured from the hair as drawn', () => {
  // a lock seen from close by: its silhouette is far wider than 30 px around its control curve
  const cam = zoom(defaultCamera(W, H), 0.35);
  const points: Vec3[] = [];
  for (let i = 0; i < 6; i++) points.push([14, 8 - 2 * i, 6]);
  const lock = makeCluster({ id: 1, points, radius: 2 });
  const style: Hairstyle = { surface: { kind: 'default-head' }, clusters: [lock], nextId: 2 };
  const mid = project(cam, points[2]!);
  const half = (lock.radius * (H / 2 / Math.tan((cam.fovY * Math.PI) / 360))) / mid.depth;

  it('a start on the edge of a lock is on the lock (version 2), as it was in the control-curve test (version 1) only within 30 px', () => {
    expect(half).toBeGreaterThan(20);
    // beside the curve by 30 px plus most of the lock's half width: on the hair as drawn
    const x = mid.x + 30 + 0.8 * half;
    const now = new Targets(style, cam, scene.surface, x, mid.y, 1, { silhouettePicking: true, fillIsHair: false });
    const before = new Targets(style, cam, scene.surface, x, mid.y, 1, { silhouettePicking: false, fillIsHair: false });
    expect(before.under.has('nothing')).toBe(true);
    expect(now.under.has('nothing')).toBe(false);
    // far beyond the silhouette it is empty either way
    expect(
      new Targets(style, cam, scene.surface, mid.x + 40 + 2 * half, mid.y, 1, {
        silhouettePicking: true,
        fillIsHair: false,
      }).under.has('nothing'),
    ).toBe(true);
  });

  it('logs without the setting replay with the old measure; new logs record the new one', () => {
    const e = testEngine({ ...scene, camera: cam, style, level: 1, eraser: true });
    expect(e.sessionLog().settings.picking).toBe(4);
    const x = mid.x + 30 + 0.8 * half;
    e.handle(ev('down', x, mid.y, { buttons: 1 }));
    for (let k = 1; k <= 30; k++) e.handle(ev('move', x - 8 * k, mid.y + 1, { buttons: 1 }));
    e.handle(ev('up', x - 240, mid.y + 1));
    expect(e.lastStroke?.tool).toBe('cut');
    const old = { ...e.sessionLog(), settings: { ...e.sessionLog().settings, picking: undefined } };
    expect(replay(old, scene).lastStroke?.tool).toBe('colour');
    expect(replay(e.sessionLog(), scene).committed).toEqual(e.committed);
  });
});
