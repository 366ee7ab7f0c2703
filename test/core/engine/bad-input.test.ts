// Bad input to the interpreter: each gives a clear message or a sensible no-op, and the
// hairstyle stays valid.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Engine } from '../../../src/core/engine/engine.ts';
import { validStyle } from '../../../src/core/hair/cluster-schema.ts';
import { defaultCamera, project } from '../../../src/core/view/camera.ts';
import {
  parseSessionLog,
  stringifySessionLog,
  type PointerInput,
  type SessionEvent,
} from '../../../src/core/formats/session-log.ts';
import type { Hairstyle } from '../../../src/core/hair/hairstyle.ts';
import type { Vec3 } from '../../../src/core/math/vec3.ts';
import { sphereScene } from '../../support/sketch-fixtures.ts';
import { runs } from '../../support/fc-runs.ts';
import { replay } from '../../../src/core/open/replay.ts';
import { MAX_STROKE_SAMPLES } from '../../../src/core/engine/stroke-controller.ts';
import { testEngine } from '../../support/engine.ts';

const scene = sphereScene();
const newEngine = (level: 1 | 2 | 3 = 3) => testEngine({ ...scene, camera: defaultCamera(1024, 768), level });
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
const at = (e: Engine, p: Vec3): [number, number] => {
  const q = project(e.camera, p);
  return [q.x, q.y];
};

/** Valid: the engine's check, plus roots on the sphere and no control point inside it. */
function expectValid(style: Hairstyle): void {
  expect(validStyle(style)).toBe(true);
  for (const c of style.clusters) {
    expect(Math.abs(scene.field.distance(...c.points[0]!))).toBeLessThan(0.1);
    for (const p of c.points.slice(1)) expect(scene.field.distance(...p)).toBeGreaterThan(0);
  }
}

function line(
  e: Engine,
  from: [number, number],
  to: [number, number],
  n: number,
  pressure: number | null,
  extra: Partial<PointerInput> = {},
): void {
  e.handle(ptr('down', from[0], from[1], pressure, extra));
  for (let k = 1; k <= n; k++)
    e.handle(
      ptr('move', from[0] + ((to[0] - from[0]) * k) / n, from[1] + ((to[1] - from[1]) * k) / n, pressure, extra),
    );
  e.handle(ptr('up', to[0], to[1], pressure, extra));
}

describe('bad input', () => {
  it('one-point strokes do nothing, with the tip or the eraser, at every level', () => {
    for (const pressure of [0.1, 0.5, 0.9])
      for (const eraser of [false, true]) {
        const e = newEngine();
        const top = at(e, [0, 13, 6]);
        e.handle(ptr('down', top[0], top[1], pressure, { eraser }));
        e.handle(ptr('up', top[0], top[1], pressure, { eraser }));
        expect(e.state.history.canUndo).toBe(false);
        expect(e.style.clusters).toHaveLength(0);
      }
  });

  it('a level-3 stroke that starts off the head says where to start', () => {
    const e = newEngine();
    const beside = at(e, [10, 6, 0]);
    line(e, beside, [beside[0] - 150, beside[1] + 20], 30, 0.9);
    expect(e.style.clusters).toHaveLength(0);
    expect(e.feedback.message).toMatch(/start the stroke on the head/);
  });

  it('NaN or missing pen pressure uses the chosen level', () => {
    for (const pressure of [Number.NaN, null]) {
      const e = newEngine(3);
      const top = at(e, [0, 13, 6]);
      line(e, top, [top[0] + 10, top[1] + 120], 30, pressure as number | null);
      expect(e.lastStroke?.level).toBe(3);
      expect(e.style.clusters).toHaveLength(1);
      expectValid(e.style);
    }
  });

  it('samples outside the canvas and NaN positions leave a valid hairstyle', () => {
    const e = newEngine();
    const top = at(e, [0, 13, 6]);
    const evs: SessionEvent[] = [
      ptr('down', top[0], top[1], 0.9),
      ptr('move', Number.NaN, 5, 0.9),
      ptr('move', top[0], top[1] + 60, Number.NaN),
      ptr('move', -5000, 9000, 0.9),
      ptr('move', 1e7, -1e7, 0.9),
      ptr('up', -5000, 9000, 0.9),
    ];
    for (const ev of evs) e.handle(ev);
    expectValid(e.style);
    // a stroke that starts outside the canvas altogether
    line(e, [-300, -300], [-100, 900], 20, 0.9);
    expectValid(e.style);
    // a down with a NaN position starts nothing
    e.handle(ptr('down', Number.NaN, Number.NaN, 0.9));
    e.handle(ptr('up', 10, 10, 0.9));
    expectValid(e.style);
  });

  it('a 100,000-sample stroke is cut to its first samples, with a message', () => {
    const e = newEngine();
    const top = at(e, [0, 13, 6]);
    e.handle(ptr('down', top[0], top[1], 0.9));
    for (let i = 0; i < 100_000; i++) e.handle(ptr('move', top[0] + Math.sin(i / 500) * 40, top[1] + i * 0.002, 0.9));
    e.handle(ptr('up', top[0], top[1] + 200, 0.9));
    expect(e.feedback.message).toMatch(new RegExp(`longer than ${MAX_STROKE_SAMPLES}`));
    expectValid(e.style);
  });

  it('random input never breaks the engine, and its log replays to the same hairstyle (property)', () => {
    const event = fc.record({
      phase: fc.constantFrom('down', 'move', 'move', 'move', 'up', 'cancel') as fc.Arbitrary<PointerInput['phase']>,
      x: fc.double({ min: -200, max: 1200, noNaN: true }),
      y: fc.double({ min: -200, max: 1000, noNaN: true }),
      pressure: fc.option(fc.double({ min: 0, max: 1, noNaN: true }), { nil: null }),
      buttons: fc.constantFrom(0, 1, 1, 1, 2, 4, 32),
      pointerType: fc.constantFrom('pen', 'pen', 'mouse', 'touch') as fc.Arbitrary<PointerInput['pointerType']>,
    });
    const keyEv = fc.constantFrom('1', '2', '3', 'e', 'z');
    fc.assert(
      fc.property(
        fc.array(fc.oneof({ weight: 9, arbitrary: event }, { weight: 1, arbitrary: keyEv }), { maxLength: 60 }),
        (items) => {
          const e = newEngine();
          for (const it of items) {
            if (typeof it === 'string')
              e.handle({ type: 'key', key: it, ctrl: it === 'z', shift: false, alt: false, t: (clock += 5) });
            else
              e.handle(
                ptr(it.phase, it.x, it.y, it.pressure, {
                  buttons: it.buttons,
                  pointerType: it.pointerType,
                  eraser: (it.buttons & 32) !== 0,
                }),
              );
            expect(validStyle(e.style)).toBe(true);
          }
          const again = replay(parseSessionLog(stringifySessionLog(e.sessionLog())), scene);
          expect(JSON.stringify(again.committed)).toBe(JSON.stringify(e.committed));
        },
      ),
      { numRuns: runs(40) },
    );
  });
});
