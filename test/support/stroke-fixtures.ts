// The stroke fixtures (test/fixtures/strokes/<kind>.json, written by scripts/stroke-fixtures.ts): ten strokes of each kind from hand-picked
// parameter sets (size, loops, direction, rotation, pen end, level), realistic noise, fixed
// seeds. They pin the recognizer's behaviour on known strokes even if the generator changes.
import { createRandom } from '../../src/core/math/random.ts';
import type { Gesture } from '../../src/core/sketch/gestures/recognize.ts';
import { type SynthOptions, synthStroke } from './synth.ts';

type Params = Omit<SynthOptions, 'origin' | 't0'>;

/** Per kind: the parameter sets (each gives one stroke, seeded by its position). */
export const FIXTURE_PARAMS: Record<Gesture, Params[]> = {
  tap: [
    { level: 1 },
    { level: 2 },
    { level: 3 },
    { level: 1, eraser: true },
    { level: 2 },
    { level: 3 },
    { level: 1 },
    { level: 2, eraser: true },
    { level: 1 },
    { level: 3 },
  ],
  straight: [
    { size: 25, rotation: 0 },
    { size: 60, rotation: 0.8 },
    { size: 120, rotation: 1.57 },
    { size: 200, rotation: 2.4 },
    { size: 300, rotation: 3.1 },
    { size: 450, rotation: 4.0 },
    { size: 600, rotation: 5.5 },
    { size: 80, rotation: 0.3, eraser: true },
    { size: 150, rotation: 1.2, eraser: true },
    { size: 40, rotation: 2.9, eraser: true },
  ],
  smooth: [
    { size: 45 },
    { size: 80 },
    { size: 120 },
    { size: 160 },
    { size: 220 },
    { size: 300 },
    { size: 380 },
    { size: 450 },
    { size: 520 },
    { size: 600 },
  ],
  circle: [
    { size: 24, loops: 1, direction: 1 },
    { size: 60, loops: 1, direction: -1 },
    { size: 120, loops: 2, direction: 1 },
    { size: 200, loops: 2, direction: -1 },
    { size: 300, loops: 3, direction: 1 },
    { size: 450, loops: 1, direction: 1 },
    { size: 600, loops: 2, direction: -1 },
    { size: 90, loops: 4, direction: 1 },
    { size: 40, loops: 3, direction: -1 },
    { size: 160, loops: 1, direction: -1 },
  ],
  twirl: [
    { size: 16, loops: 3, direction: 1 },
    { size: 25, loops: 4, direction: -1 },
    { size: 40, loops: 2, direction: 1 },
    { size: 60, loops: 5, direction: -1 },
    { size: 80, loops: 3, direction: 1 },
    { size: 100, loops: 6, direction: 1 },
    { size: 140, loops: 2, direction: -1 },
    { size: 30, loops: 6, direction: -1 },
    { size: 50, loops: 4, direction: 1 },
    { size: 70, loops: 3, direction: -1 },
  ],
  scribble: [
    { size: 15, loops: 6 },
    { size: 25, loops: 8 },
    { size: 40, loops: 5 },
    { size: 60, loops: 10 },
    { size: 80, loops: 7 },
    { size: 110, loops: 12 },
    { size: 150, loops: 6 },
    { size: 200, loops: 9 },
    { size: 30, loops: 14 },
    { size: 50, loops: 5 },
  ],
};

export interface FixtureStroke {
  readonly params: Params;
  readonly stroke: {
    eraser: boolean;
    level: 1 | 2 | 3;
    samples: { x: number; y: number; pressure: number; t: number }[];
  };
}

export function fixtureStrokes(kind: Gesture): FixtureStroke[] {
  return FIXTURE_PARAMS[kind].map((params, k) => {
    const s = synthStroke(kind, createRandom(7000 + 100 * k + kind.length), { ...params, origin: [800, 500] });
    const round = (v: number, d: number): number => Math.round(v * d) / d;
    return {
      params,
      stroke: {
        eraser: s.eraser,
        level: s.level,
        samples: s.samples.map((p) => ({
          x: round(p.x, 100),
          y: round(p.y, 100),
          pressure: round(p.pressure, 1000),
          t: round(p.t, 10),
        })),
      },
    };
  });
}
