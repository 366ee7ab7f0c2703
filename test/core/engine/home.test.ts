// The Home key: back to the view the session started with, whatever turned, panned or zoomed the
// camera before; recorded like any key, so a replayed log ends at the same camera.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  parseSessionLog,
  stringifySessionLog,
  type PointerInput,
  type SessionEvent,
} from '../../../src/core/formats/session-log.ts';
import { defaultCamera } from '../../../src/core/view/camera.ts';
import { sphereScene } from '../../support/sketch-fixtures.ts';
import { replay } from '../../../src/core/open/replay.ts';
import { testEngine } from '../../support/engine.ts';

const scene = sphereScene();
let t = 0;
const drag = (buttons: number, x0: number, y0: number, x1: number, y1: number): PointerInput[] =>
  (['down', 'move', 'up'] as const).map((phase, i) => ({
    type: 'pointer',
    phase,
    x: i === 0 ? x0 : x1,
    y: i === 0 ? y0 : y1,
    pressure: null,
    pointerType: 'mouse',
    eraser: false,
    barrel: false,
    buttons: phase === 'up' ? 0 : buttons,
    t: (t += 5),
  }));
const home: SessionEvent = { type: 'key', key: 'Home', ctrl: false, shift: false, alt: false, t: 0 };

describe('the Home key', () => {
  it('returns the camera to the start view at the current viewport size', () => {
    const start = defaultCamera(1024, 768);
    const e = testEngine({ ...scene, camera: start });
    for (const ev of drag(2, 500, 400, 640, 420)) e.handle(ev);
    e.handle({ type: 'wheel', x: 500, y: 400, deltaY: -300, t: (t += 5) });
    e.handle({ type: 'resize', width: 800, height: 600, t: (t += 5) });
    expect(e.camera.eye).not.toEqual(start.eye);
    e.handle({ ...home, t: (t += 5) });
    expect(e.camera).toEqual({ ...start, width: 800, height: 600 });
    // Home with a modifier is not Home
    for (const ev of drag(2, 500, 400, 520, 480)) e.handle(ev);
    const turned = e.camera;
    e.handle({ ...home, ctrl: true, t: (t += 5) });
    expect(e.camera).toBe(turned);
  });

  it('after any turns, pans and zooms, returns to the start view, and replays to it', () => {
    const move = fc.record({
      buttons: fc.constantFrom(2, 4),
      x0: fc.integer({ min: 0, max: 1023 }),
      y0: fc.integer({ min: 0, max: 767 }),
      x1: fc.integer({ min: -100, max: 1100 }),
      y1: fc.integer({ min: -100, max: 900 }),
      wheel: fc.integer({ min: -800, max: 800 }),
    });
    fc.assert(
      fc.property(fc.array(move, { minLength: 1, maxLength: 8 }), (moves) => {
        const start = defaultCamera(1024, 768);
        const e = testEngine({ ...scene, camera: start });
        for (const m of moves) {
          for (const ev of drag(m.buttons, m.x0, m.y0, m.x1, m.y1)) e.handle(ev);
          e.handle({ type: 'wheel', x: m.x0, y: m.y0, deltaY: m.wheel, t: (t += 5) });
        }
        e.handle({ ...home, t: (t += 5) });
        expect(e.camera).toEqual(start);
        const again = replay(parseSessionLog(stringifySessionLog(e.sessionLog())), scene);
        expect(again.camera).toEqual(e.camera);
      }),
      { numRuns: Number(process.env.FC_RUNS ?? 40) },
    );
  });

  it('leaves a stroke being drawn alone', () => {
    const e = testEngine({ ...scene, camera: defaultCamera(1024, 768), level: 3 });
    e.handle({ ...drag(1, 512, 300, 512, 300)[0]!, pressure: 0.9, pointerType: 'pen' });
    e.handle({ ...home, t: (t += 5) });
    expect(e.feedback.ink.length).toBe(1);
  });
});
