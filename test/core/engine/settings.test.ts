// The engine's issue-10 settings: level-3 see-through only over the head, the fill toggle, and
// what a session log records of them (an old log, without them, replays as before).
import { describe, expect, it } from 'vitest';
import type { Engine } from '../../../src/core/engine/engine.ts';
import { parseSessionLog } from '../../../src/core/formats/session-log.ts';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { defaultCamera, project, trackball, zoom } from '../../../src/core/view/camera.ts';
import { exactExp } from '../../../src/core/math/exact.ts';
import { makeCluster } from '../../../src/core/hair/cluster.ts';
import type { Hairstyle } from '../../../src/core/hair/hairstyle.ts';
import { addScaled, distance, normalize, sub, type Vec3 } from '../../../src/core/math/vec3.ts';
import { COMB_FALLOFFS, combFalloffName, nextCombFalloff } from '../../../src/core/engine/commands.ts';
import { feed } from '../../support/sessions.ts';
import { line, stroke } from '../../support/tools-fixtures.ts';
import { replay } from '../../../src/core/open/replay.ts';
import { testEngine } from '../../support/engine.ts';
import { NEW_FILL } from '../../../src/core/profile/profile.ts';

const { surface, field } = defaultSurface('first');
const cam = defaultCamera(800, 600);
const key = (k: string, t = 0) => ({ type: 'key' as const, key: k, ctrl: false, shift: false, alt: false, t });
const hover = (x: number, y: number, t = 0) => ({
  type: 'pointer' as const,
  phase: 'move' as const,
  x,
  y,
  pressure: 0,
  pointerType: 'mouse' as const,
  eraser: false,
  barrel: false,
  buttons: 0,
  t,
});

describe('level-3 see-through hair', () => {
  it('shows only while the mouse is over the head at level 3, not after a reload or off the head', () => {
    const e = testEngine({ surface, field, camera: cam, level: 3 });
    expect(e.feedback.hairOpacity).toBe(1); // nothing hovered yet (a reload)
    const top = project(cam, [0, 13, 6]);
    e.handle(hover(top.x, top.y));
    expect(e.feedback.hairOpacity).toBe(0.15);
    e.handle(hover(10, 10, 1));
    expect(e.feedback.hairOpacity).toBe(1);
    e.handle(key('1', 2));
    e.handle(hover(top.x, top.y, 3));
    expect(e.feedback.hairOpacity).toBe(1);
  });
});

describe('fill setting', () => {
  it('is on for new hairstyles when asked, toggled by F as one undo step, and recorded in the log', () => {
    const e = testEngine({ surface, field, camera: cam, fill: true, followHead: true });
    // new work's fill is version 2's; a log without the setting starts with the first shaping
    expect(e.style.fill).toEqual(NEW_FILL);
    expect(testEngine({ surface, field, camera: cam, fill: true, newFill: 1 }).style.fill).toEqual({
      on: true,
      density: 0.5,
    });
    expect(e.feedback.fill).toBe(true);
    e.handle(key('f'));
    expect(e.style.fill?.on).toBe(false);
    e.handle({ type: 'command', name: 'undo', t: 1 });
    expect(e.style.fill?.on).toBe(true);
    const log = parseSessionLog(JSON.stringify(e.sessionLog()));
    expect(log.settings).toMatchObject({ fill: true, followHead: true });
    expect(replay(log, { surface, field }).style).toEqual(e.style);
  });

  it('is absent from an engine without it (an old log): the hairstyle has no fill field', () => {
    const e = testEngine({ surface, field, camera: cam });
    expect('fill' in e.style).toBe(false);
    const settings = e.sessionLog().settings;
    for (const k of ['followHead', 'fill', 'mirror', 'mirrorPlane']) expect(k in settings, k).toBe(false);
  });
});

describe('the 3D comb and strand cuts (issue 11)', () => {
  it('are recorded in the log when on, absent otherwise, and a log with them replays with them', () => {
    const e = testEngine({ surface, field, camera: cam, comb: { falloff: 0.5 }, strandCuts: true });
    const log = parseSessionLog(JSON.stringify(e.sessionLog()));
    expect(log.settings).toMatchObject({ comb: { falloff: 0.5 }, strandCuts: true });
    expect(replay(log, { surface, field }).sessionLog().settings).toMatchObject({
      comb: { falloff: 0.5 },
      strandCuts: true,
    });
    const old = testEngine({ surface, field, camera: cam }).sessionLog().settings;
    expect('comb' in old || 'strandCuts' in old).toBe(false);
  });

  it('refuses a falloff outside 0..1 in a log', () => {
    const log = testEngine({ surface, field, camera: cam, comb: { falloff: 0.5 } }).sessionLog();
    const bad = { ...log, settings: { ...log.settings, comb: { falloff: 2 } } };
    expect(() => parseSessionLog(JSON.stringify(bad))).toThrow(/settings\.comb\.falloff/);
  });
});

describe('view turns', () => {
  /** A right-button drag from (x0, y) to (x1, y) in 8 moves. */
  const drag = (x0: number, x1: number, y: number, t0: number) =>
    Array.from({ length: 10 }, (_, i) => ({
      type: 'pointer' as const,
      phase: i === 0 ? ('down' as const) : i === 9 ? ('up' as const) : ('move' as const),
      x: i === 0 ? x0 : x0 + ((x1 - x0) * Math.min(i, 8)) / 8,
      y,
      pressure: 0.5,
      pointerType: 'mouse' as const,
      eraser: false,
      barrel: false,
      buttons: i === 9 ? 0 : 2,
      t: t0 + i * 16,
    }));
  const turned = (version: 1 | 2) => {
    let c = cam;
    for (let i = 1; i <= 8; i++)
      c = trackball(c, 250 + (300 * (i - 1)) / 8, 280, 250 + (300 * i) / 8, 280, version !== 1);
    return c;
  };

  it('new logs record version 3 (the same bits in every engine); a log without it replays version 1', () => {
    const e = testEngine({ surface, field, camera: cam });
    for (const ev of drag(250, 550, 280, 0)) e.handle(ev);
    expect(e.sessionLog().settings.trackball).toBe(3);
    expect(e.camera).toEqual(turned(2)); // version 3 turns as 2 does
    const again = replay(parseSessionLog(JSON.parse(JSON.stringify(e.sessionLog()))), { surface, field });
    expect(again.camera).toEqual(e.camera);
    const old = { ...e.sessionLog(), settings: { ...e.sessionLog().settings, trackball: undefined } };
    expect(replay(parseSessionLog(JSON.parse(JSON.stringify(old))), { surface, field }).camera).toEqual(turned(1));
  });
});

describe("the comb's falloff, chosen during a session (issue 11)", () => {
  // a lock on the crown lying over the head to one side, 0.5 cm above it
  const hit = surface.raycast([0, 60, 2], [0, -1, 0])!;
  const pts: Vec3[] = [hit.point];
  for (let k = 0; k < 7; k++) {
    let q = addScaled(pts[k]!, [1, 0, 0.3], 2);
    for (let i = 0; i < 4; i++) {
      const g = [0, 0, 0];
      const d = field.gradient(q[0], q[1], q[2], g);
      q = addScaled(q, [g[0]!, g[1]!, g[2]!], 0.5 - d);
      q = addScaled(pts[k]!, normalize(sub(q, pts[k]!)), 2);
    }
    pts.push(q);
  }
  const style: Hairstyle = {
    surface: { kind: 'default-head' },
    clusters: [makeCluster({ id: 1, points: pts, rootNormal: hit.normal, density: 0.3 })],
    nextId: 2,
  };
  /** A level-1 stroke from the lock's third point down the view. */
  const comb = (e: Engine) => {
    const a = project(cam, pts[2]!);
    feed(e, stroke(line([a.x, a.y], [a.x + 40, a.y + 120]), 1));
  };
  const combedWith = (falloff: number) => {
    const e = testEngine({ surface, field, camera: cam, style, comb: { falloff: 0.5 } });
    e.handle({ type: 'command', name: 'comb', falloff, t: 1 });
    expect(e.feedback.comb).toBe(falloff);
    comb(e);
    expect(e.lastStroke).toMatchObject({ tool: 'comb', changed: true });
    return e;
  };

  it('steps even -> tips more -> tips only -> even, the paper comb to even first', () => {
    expect(COMB_FALLOFFS.map((c) => c.name)).toEqual(['even', 'tips more', 'tips only']);
    expect(nextCombFalloff(undefined)).toBe(0);
    expect(nextCombFalloff(0)).toBe(0.5);
    expect(nextCombFalloff(0.5)).toBe(1);
    expect(nextCombFalloff(1)).toBe(0);
    expect(nextCombFalloff(0.3)).toBe(1); // nearest is tips more
    expect(combFalloffName(0.5)).toBe('tips more');
    expect(combFalloffName(0.25)).toBe('falloff 0.25');
  });

  it('moves the tip ever more than the rest from even to tips only, and replays from the log', () => {
    const moved = [0, 0.5, 1].map((f) => {
      const e = combedWith(f);
      const log = parseSessionLog(JSON.stringify(e.sessionLog()));
      expect(log.events[0]).toMatchObject({ type: 'command', name: 'comb', falloff: f });
      expect(replay(log, { surface, field }).style).toEqual(e.style);
      const out = e.style.clusters[0]!.points;
      // how far the tip moves against the first points the comb reached (2 and 3)
      const near = (distance(out[2]!, pts[2]!) + distance(out[3]!, pts[3]!)) / 2;
      expect(near).toBeGreaterThan(0.1);
      return distance(out[7]!, pts[7]!) / near;
    });
    // even: the lock moves as a piece; tips more, then tips only: the tip ever more than the rest
    expect(moved[0]!).toBeLessThan(1.5);
    expect(moved[1]!).toBeGreaterThan(moved[0]! + 1);
    expect(moved[2]!).toBeGreaterThan(moved[1]!);
    // the setting is no undo step: undo takes back the comb, not the choice
    const e = combedWith(1);
    e.handle({ type: 'command', name: 'undo', t: 9_000 });
    expect(e.style).toEqual(style);
    expect(e.feedback.comb).toBe(1);
  });

  it('refuses a falloff outside 0..1 in a comb command', () => {
    const log = testEngine({ surface, field, camera: cam }).sessionLog();
    const bad = { ...log, events: [{ type: 'command', name: 'comb', falloff: 1.5, t: 0 }] };
    expect(() => parseSessionLog(JSON.stringify(bad))).toThrow(/events\[0\]\.falloff/);
  });
});

describe('wheel zoom', () => {
  const wheel = (deltaY: number, t: number) => ({ type: 'wheel' as const, x: 400, y: 300, deltaY, t });
  const zoomed = (version: 1 | 2 | 3) => {
    const e = testEngine({ surface, field, camera: cam, trackball: version });
    for (const [i, d] of [120, -360, 53, 900].entries()) e.handle(wheel(d, i));
    return e;
  };
  it('from version 3 takes its factor from + - * / only; logs with 1 or 2 zoom with Math.exp as before', () => {
    const expect3 = [120, -360, 53, 500].reduce((c, d) => zoom(c, exactExp(d * 0.0015)), cam);
    const expect2 = [120, -360, 53, 500].reduce((c, d) => zoom(c, Math.exp(d * 0.0015)), cam);
    expect(zoomed(3).camera).toEqual(expect3);
    expect(zoomed(2).camera).toEqual(expect2);
    expect(zoomed(1).camera).toEqual(expect2);
    const e = zoomed(3);
    expect(replay(parseSessionLog(JSON.stringify(e.sessionLog())), { surface, field }).camera).toEqual(e.camera);
  });
});
