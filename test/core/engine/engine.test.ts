import { describe, expect, it } from 'vitest';
import type { Engine } from '../../../src/core/engine/engine.ts';
import { defaultCamera, project } from '../../../src/core/view/camera.ts';
import type { PointerInput } from '../../../src/core/formats/session-log.ts';
import { parseSessionLog, stringifySessionLog } from '../../../src/core/formats/session-log.ts';
import type { Vec3 } from '../../../src/core/math/vec3.ts';
import { sphereScene } from '../../support/sketch-fixtures.ts';
import { replay } from '../../../src/core/open/replay.ts';
import { testEngine } from '../../support/engine.ts';

const scene = sphereScene();
const newEngine = () => testEngine({ ...scene, camera: defaultCamera(1024, 768), level: 1 });
let clock = 0;
const ptr = (
  phase: PointerInput['phase'],
  x: number,
  y: number,
  pressure: number | null,
  extra: Partial<PointerInput> = {},
): PointerInput => ({
  type: 'pointer',
  phase,
  x,
  y,
  pressure,
  pointerType: 'pen',
  eraser: false,
  barrel: false,
  buttons: phase === 'up' ? 0 : 1,
  t: (clock += 8),
  ...extra,
});
/** A pen stroke through the points, a sample every 3 px. */
function penStroke(
  e: Engine,
  pts: [number, number][],
  pressure: number | null,
  extra: Partial<PointerInput> = {},
): void {
  e.handle(ptr('down', pts[0]![0], pts[0]![1], pressure, extra));
  for (let i = 1; i < pts.length; i++) {
    const [x0, y0] = pts[i - 1]!,
      [x1, y1] = pts[i]!;
    const n = Math.max(1, Math.ceil(Math.hypot(x1 - x0, y1 - y0) / 3));
    for (let k = 1; k <= n; k++)
      e.handle(ptr('move', x0 + ((x1 - x0) * k) / n, y0 + ((y1 - y0) * k) / n, pressure, extra));
  }
  const [x, y] = pts[pts.length - 1]!;
  e.handle(ptr('up', x, y, pressure, extra));
}
const at = (e: Engine, p: Vec3): [number, number] => {
  const q = project(e.camera, p);
  return [q.x, q.y];
};

describe('engine', () => {
  it('a quick pen double tap at level-2 pressure is a level-2 tap: the zero-pressure release does not count', () => {
    const e = newEngine();
    const top = at(e, [0, 13, 6]);
    penStroke(e, [top, [top[0] + 20, top[1] + 40], [top[0] + 90, top[1] + 110]], 0.9);
    const c = e.style.clusters[0]!;
    const [x, y] = at(e, c.points[2]!);
    for (let k = 0; k < 2; k++) {
      // as a browser sends a pen tap: down and a move at the hand's pressure, then pointerup at 0
      e.handle(ptr('down', x, y, 0.45));
      e.handle(ptr('move', x + 0.4, y + 0.2, 0.47));
      e.handle(ptr('up', x + 0.4, y + 0.2, 0));
      expect(e.lastStroke).toMatchObject({ gesture: 'tap', level: 2 });
    }
    expect(e.lastStroke?.tool).toBe('hairpin');
    // the outcome says a pin went on; the same double tap on the pin takes it off, and says so
    expect(e.lastStroke).toMatchObject({ changed: true, pins: 1 });
    for (let k = 0; k < 2; k++) {
      e.handle(ptr('down', x, y, 0.45));
      e.handle(ptr('move', x + 0.4, y + 0.2, 0.47));
      e.handle(ptr('up', x + 0.4, y + 0.2, 0));
    }
    expect(e.lastStroke).toMatchObject({ tool: 'hairpin', changed: true, pins: -1 });
    expect(e.style.clusters[0]!.pins).toEqual([]);
  });

  it('a heavy pen stroke from the head implants; a light one from its end lengthens it', () => {
    const e = newEngine();
    const top = at(e, [0, 13, 6]);
    penStroke(e, [top, [top[0] + 20, top[1] + 40], [top[0] + 90, top[1] + 110]], 0.9);
    expect(e.lastStroke?.tool).toBe('implant');
    expect(e.style.clusters).toHaveLength(1);
    const c = e.style.clusters[0]!;
    const end = at(e, c.points[c.points.length - 1]!);
    penStroke(
      e,
      [
        [end[0] + 3, end[1] + 2],
        [end[0] + 40, end[1] + 80],
        [end[0] + 50, end[1] + 150],
      ],
      0.15,
    );
    expect(e.lastStroke?.tool).toBe('lengthen');
    expect(e.style.clusters[0]!.points.length).toBeGreaterThan(c.points.length);
    expect(e.style.clusters[0]!.id).toBe(c.id);
  });

  it('undo and redo step through every change', () => {
    const e = newEngine();
    const s0 = e.style;
    const top = at(e, [0, 13, 6]);
    penStroke(e, [top, [top[0] + 10, top[1] + 120]], 0.9);
    const s1 = e.style;
    const side = at(e, [-5, 11, 6]);
    penStroke(e, [side, [side[0] - 10, side[1] + 120]], 0.9);
    const s2 = e.style;
    expect(s2.clusters).toHaveLength(2);
    e.handle({ type: 'key', key: 'z', ctrl: true, shift: false, alt: false, t: (clock += 10) });
    expect(e.style).toBe(s1);
    e.handle({ type: 'key', key: 'z', ctrl: true, shift: false, alt: false, t: (clock += 10) });
    expect(e.style).toBe(s0);
    e.handle({ type: 'key', key: 'Z', ctrl: true, shift: true, alt: false, t: (clock += 10) });
    expect(e.style).toBe(s1);
    e.handle({ type: 'key', key: 'y', ctrl: true, shift: false, alt: false, t: (clock += 10) });
    expect(e.style).toBe(s2);
    e.handle({ type: 'command', name: 'undo', t: (clock += 10) });
    expect(e.style).toBe(s1);
    e.handle({ type: 'command', name: 'new', t: (clock += 10) });
    expect(e.style.clusters).toHaveLength(0);
    e.handle({ type: 'command', name: 'undo', t: (clock += 10) });
    expect(e.style).toBe(s1);
  });

  it('the barrel button (or right button) rotates, the middle button pans, the wheel zooms; no hair changes', () => {
    const e = newEngine();
    const cam0 = e.camera;
    e.handle(ptr('down', 500, 400, 0.2, { buttons: 2, barrel: true }));
    for (let x = 505; x <= 600; x += 5) e.handle(ptr('move', x, 400, 0.2, { buttons: 2, barrel: true }));
    e.handle(ptr('up', 600, 400, 0.2, { buttons: 0, barrel: true }));
    expect(e.camera.eye[0]).toBeLessThan(cam0.eye[0] - 1);
    expect(e.style.clusters).toHaveLength(0);
    expect(e.state.history.canUndo).toBe(false);
    const cam1 = e.camera;
    e.handle(ptr('down', 500, 400, 0.5, { buttons: 4, pointerType: 'mouse' }));
    e.handle(ptr('move', 540, 400, 0.5, { buttons: 4, pointerType: 'mouse' }));
    e.handle(ptr('up', 540, 400, 0.5, { buttons: 0, pointerType: 'mouse' }));
    expect(e.camera.target).not.toEqual(cam1.target);
    const d0 = Math.hypot(...(e.camera.eye.map((v, i) => v - e.camera.target[i]!) as [number, number, number]));
    e.handle({ type: 'wheel', x: 500, y: 400, deltaY: 200, t: (clock += 10) });
    const d1 = Math.hypot(...(e.camera.eye.map((v, i) => v - e.camera.target[i]!) as [number, number, number]));
    expect(d1).toBeGreaterThan(d0);
  });

  it('mouse strokes take the level chosen with the keys; the level shows in the feedback', () => {
    const e = newEngine();
    const top = at(e, [0, 13, 6]);
    const mouse = { pointerType: 'mouse' as const };
    e.handle({ type: 'key', key: '1', ctrl: false, shift: false, alt: false, t: (clock += 10) });
    penStroke(e, [top, [top[0] + 10, top[1] + 120]], 0.5, mouse);
    expect(e.lastStroke?.level).toBe(1);
    expect(e.style.clusters).toHaveLength(0); // level 1 on a bald head: comb has nothing to do
    e.handle({ type: 'key', key: '3', ctrl: false, shift: false, alt: false, t: (clock += 10) });
    expect(e.feedback.level).toBe(3);
    e.handle(ptr('move', top[0], top[1], 0.5, { ...mouse, buttons: 0 }));
    expect(e.feedback.cursor).toBe('implant');
    expect(e.feedback.footprint).not.toBeNull();
    expect(e.feedback.hairOpacity).toBeLessThan(1);
    penStroke(e, [top, [top[0] + 10, top[1] + 120]], 0.5, mouse);
    expect(e.lastStroke?.level).toBe(3);
    expect(e.style.clusters).toHaveLength(1);
    e.handle({ type: 'key', key: 'e', ctrl: false, shift: false, alt: false, t: (clock += 10) });
    expect(e.feedback.eraser).toBe(true);
    e.handle(ptr('move', 10, 10, 0.5, { ...mouse, buttons: 0 }));
    // in empty space the eraser's stroke would still cut (picking 4): no colour wheel for it
    expect(e.feedback.cursor).toBe('cut');
    e.handle({ type: 'key', key: 'e', ctrl: false, shift: false, alt: false, t: (clock += 10) });
    e.handle(ptr('move', 12, 10, 0.5, { ...mouse, buttons: 0 }));
    expect(e.feedback.cursor).toBe('colour');
  });

  it('tints the lengthening target green as soon as the pen presses at level 1', () => {
    const e = newEngine();
    const top = at(e, [0, 13, 6]);
    penStroke(e, [top, [top[0] + 10, top[1] + 120]], 0.9);
    const c = e.style.clusters[0]!;
    const end = at(e, c.points[c.points.length - 1]!);
    e.handle(ptr('down', end[0] + 2, end[1], 0.1));
    expect(e.feedback.highlightIds).toEqual([c.id]);
    e.handle(ptr('cancel', end[0] + 2, end[1], 0.1));
    expect(e.feedback.highlightIds).toEqual([]);
    e.handle(ptr('down', end[0] + 2, end[1], 0.9));
    expect(e.feedback.highlightIds).toEqual([]);
  });

  it('an engine resumed with a hairstyle and undo steps records them, so undo replays too', () => {
    const a = newEngine();
    const top = at(a, [0, 13, 6]);
    penStroke(a, [top, [top[0] + 10, top[1] + 120]], 0.9);
    const side = at(a, [-5, 11, 6]);
    penStroke(a, [side, [side[0] - 10, side[1] + 120]], 0.9);
    const snap = a.historySnapshot();
    const b = testEngine({
      ...scene,
      camera: a.camera,
      style: snap.present,
      history: { past: snap.past, future: snap.future },
      level: 1,
    });
    b.handle({ type: 'command', name: 'undo', t: (clock += 10) });
    b.handle({ type: 'command', name: 'undo', t: (clock += 10) });
    expect(b.committed.clusters).toHaveLength(0);
    const again = replay(parseSessionLog(stringifySessionLog(b.sessionLog())), scene);
    expect(JSON.stringify(again.committed)).toBe(JSON.stringify(b.committed));
    again.handle({ type: 'command', name: 'redo', t: (clock += 10) });
    expect(again.committed.clusters).toHaveLength(1);
  });

  it('a session log replays to the identical hairstyle, through JSON', () => {
    const e = newEngine();
    const top = at(e, [0, 13, 6]);
    penStroke(e, [top, [top[0] + 20, top[1] + 40], [top[0] + 90, top[1] + 110]], 0.9);
    e.handle(ptr('down', 500, 400, 0.2, { buttons: 2, barrel: true }));
    e.handle(ptr('move', 560, 380, 0.2, { buttons: 2, barrel: true }));
    e.handle(ptr('up', 560, 380, 0.2, { buttons: 0, barrel: true }));
    const side = at(e, [-4, 12, 6]);
    penStroke(e, [side, [side[0] - 30, side[1] + 60], [side[0] - 40, side[1] + 150]], null); // no pressure: sticky level
    e.handle({ type: 'key', key: '3', ctrl: false, shift: false, alt: false, t: (clock += 10) });
    penStroke(e, [side, [side[0] - 30, side[1] + 60], [side[0] - 40, side[1] + 150]], null);
    expect(e.style.clusters.length).toBe(2);
    const log = parseSessionLog(stringifySessionLog(e.sessionLog()));
    const again = replay(log, scene);
    expect(JSON.stringify(again.style)).toBe(JSON.stringify(e.style));
    expect(again.camera).toEqual(e.camera);
  });
});
