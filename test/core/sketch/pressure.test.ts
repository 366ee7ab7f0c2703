import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { levelIsFixed, levelOf, levelOfPressure, startRunLength } from '../../../src/core/sketch/pressure.ts';
import type { Sample } from '../../../src/core/sketch/sample.ts';

const pen = (x: number, y: number, pressure: number, t = 0): Sample => ({
  x,
  y,
  pressure,
  pointerType: 'pen',
  eraser: false,
  t,
});

describe('pressure levels', () => {
  it('splits [0, 1] into three equal levels', () => {
    expect(levelOfPressure(0)).toBe(1);
    expect(levelOfPressure(0.33)).toBe(1);
    expect(levelOfPressure(0.34)).toBe(2);
    expect(levelOfPressure(0.66)).toBe(2);
    expect(levelOfPressure(0.67)).toBe(3);
    expect(levelOfPressure(1)).toBe(3);
    expect(levelOfPressure(7)).toBe(3);
    expect(levelOfPressure(Number.NaN)).toBeNull();
  });

  it('a start that wobbles across a level boundary takes the mean of the start', () => {
    // pressure swings 0.30 / 0.40 (levels 1 and 2) within 2 px of the start: mean 0.35 -> level 2
    const s = [pen(100, 100, 0.3), pen(100.5, 100, 0.4), pen(101, 100.5, 0.3), pen(100.5, 101, 0.4)];
    const stroke = [...s, pen(110, 100, 0.05), pen(130, 100, 0.05), pen(160, 100, 0.05)];
    expect(levelOf(stroke)).toBe(2);
    // the same wobble biased the other way: mean 0.31 -> level 1
    const low = [pen(100, 100, 0.3), pen(100.5, 100, 0.34), pen(101, 100, 0.28), pen(120, 100, 0.9)];
    expect(levelOf(low)).toBe(1);
  });

  it('later pressure never changes the level, even back at the start', () => {
    const start = [pen(0, 0, 0.9), pen(1, 0, 0.85)];
    const away = [pen(10, 0, 0.1), pen(20, 0, 0.1), pen(0.5, 0, 0.0), pen(0, 0, 0.0)];
    expect(levelOf(start)).toBe(3);
    expect(levelOf([...start, ...away])).toBe(3);
    expect(startRunLength([...start, ...away])).toBe(2);
    expect(levelIsFixed(start)).toBe(false);
    expect(levelIsFixed([...start, ...away])).toBe(true);
  });

  it('NaN or missing pressure falls back to the chosen level; mouse and touch use it too', () => {
    expect(levelOf([pen(0, 0, Number.NaN), pen(50, 0, Number.NaN)], 3)).toBe(3);
    expect(levelOf([pen(0, 0, undefined as unknown as number)], 2)).toBe(2);
    // NaN samples are skipped, the finite ones count
    expect(levelOf([pen(0, 0, Number.NaN), pen(1, 0, 0.9)], 1)).toBe(3);
    const mouse: Sample = { x: 0, y: 0, pressure: 0.5, pointerType: 'mouse', eraser: false, t: 0 };
    expect(levelOf([mouse], 3)).toBe(3);
    expect(levelOf([{ ...mouse, pointerType: 'touch' }], 1)).toBe(1);
    expect(levelOf([], 2)).toBe(2);
  });

  it('a quick tap at level-2 pressure stays level 2: its zero-pressure release does not count', () => {
    // a pen tap as the browser delivers it: down, two moves within 1 px, then pointerup at pressure 0
    const tap = [
      pen(200, 150, 0.5, 0),
      pen(200.4, 150.2, 0.52, 16),
      pen(200.5, 150.3, 0.5, 33),
      pen(200.5, 150.3, 0, 50),
    ];
    expect(levelOf(tap)).toBe(2);
    // the shortest tap: one down sample and the release
    expect(levelOf([pen(10, 10, 0.55, 0), pen(10, 10, 0, 40)])).toBe(2);
    // a zero-pressure touch-down before the pressure arrives does not count either
    expect(levelOf([pen(10, 10, 0, 0), pen(10.3, 10, 0.8, 8), pen(10.3, 10, 0.8, 16), pen(10.3, 10, 0, 30)])).toBe(3);
    // only zeros (a pen that never pressed): level 1, whatever level was chosen
    expect(levelOf([pen(10, 10, 0, 0), pen(10, 10, 0, 30)], 3)).toBe(1);
  });

  it('the level depends only on the start run (property)', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 1, maxLength: 8 }),
        fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { maxLength: 20 }),
        (startP, restP) => {
          const start = startP.map((p, i) => pen(50 + (i % 2) * 0.5, 50, p));
          const rest = restP.map((p, i) => pen(60 + i * 5, 50, p));
          // zeros (release, touch-down) count only when nothing else was pressed
          const pressed = startP.filter((p) => p > 0);
          const mean = pressed.length ? pressed.reduce((a, b) => a + b, 0) / pressed.length : 0;
          expect(levelOf([...start, ...rest])).toBe(levelOfPressure(mean));
        },
      ),
    );
  });
});
