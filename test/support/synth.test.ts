import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Stroke } from '../../src/core/sketch/sample.ts';
import type { Gesture } from '../../src/core/sketch/gestures/recognize.ts';
import { recognize } from '../../src/core/sketch/gestures/recognize.ts';
import { circles, scribbleAmplitude, selfIntersections, turning } from '../../src/core/sketch/gestures/analysis.ts';
import { pointsOf, pathLength } from '../../src/core/sketch/gestures/geometry.ts';
import { synthStroke, synthStrokes } from './synth.ts';
import { createRandom } from '../../src/core/math/random.ts';
import { FIXTURE_PARAMS, type FixtureStroke } from './stroke-fixtures.ts';
import { FIXTURES } from './paths.ts';

const KINDS: readonly Gesture[] = ['tap', 'straight', 'smooth', 'circle', 'twirl', 'scribble'];

describe('synthetic strokes', () => {
  it('are the same for the same seed and differ for another', () => {
    for (const kind of KINDS) {
      expect(synthStrokes(kind, 3, 5)).toEqual(synthStrokes(kind, 3, 5));
      expect(synthStrokes(kind, 3, 5)).not.toEqual(synthStrokes(kind, 3, 6));
    }
  });

  it('look like pen input: finite samples, rising time, pressure in (0, 1], one pen end', () => {
    for (const kind of KINDS) {
      for (const s of synthStrokes(kind, 30, 11)) {
        expect(s.samples.length).toBeGreaterThan(0);
        for (let k = 0; k < s.samples.length; k++) {
          const p = s.samples[k];
          expect(Number.isFinite(p.x) && Number.isFinite(p.y)).toBe(true);
          expect(p.pressure).toBeGreaterThan(0);
          expect(p.pressure).toBeLessThanOrEqual(1);
          expect(p.eraser).toBe(s.eraser);
          if (k > 0) expect(p.t).toBeGreaterThan(s.samples[k - 1].t);
        }
      }
    }
  });

  it('pressure sits in the third of the range of the stroke level after the landing ramp', () => {
    for (const s of synthStrokes('straight', 30, 12)) {
      const mid = s.samples[Math.floor(s.samples.length / 2)];
      expect(mid.pressure).toBeGreaterThan((s.level - 1) / 3 - 0.12);
      expect(mid.pressure).toBeLessThan(s.level / 3 + 0.12);
    }
  });

  it('speed is uneven: the start is slower than the middle for most strokes', () => {
    let slowStarts = 0;
    const all = synthStrokes('straight', 50, 13);
    for (const s of all) {
      const pts = pointsOf(s);
      if (pts.length < 12) continue;
      const n = pts.length;
      const first = pathLength(pts.slice(0, Math.ceil(n / 6))) / Math.ceil(n / 6);
      const mid = pathLength(pts.slice(Math.floor(n / 2), Math.floor(n / 2) + Math.ceil(n / 6))) / Math.ceil(n / 6);
      if (first < mid) slowStarts++;
    }
    expect(slowStarts).toBeGreaterThan(all.length * 0.6);
  });

  it('circles and twirls carry the loops and direction asked for', () => {
    for (const direction of [1, -1] as const) {
      for (const s of synthStrokes('circle', 10, 14, { direction, loops: 2, noise: 0 })) {
        const c = circles(pointsOf(s));
        expect(c.count).toBe(2);
        expect(c.direction).toBe(direction);
      }
      for (const s of synthStrokes('twirl', 10, 15, { direction, loops: 3, noise: 0 })) {
        expect(Math.sign(turning(pointsOf(s)))).toBe(direction);
        expect(selfIntersections(pointsOf(s)).length).toBeGreaterThanOrEqual(2);
      }
    }
  });
});

describe('density circles counted while drawing (realistic noise)', () => {
  it('end with the drawn number of loops and almost never count down on the way', () => {
    const r = createRandom(606);
    const N = 200;
    let rightFinal = 0;
    let monotone = 0;
    for (let i = 0; i < N; i++) {
      const loops = 1 + (i % 4);
      const direction = i % 2 ? 1 : -1;
      const pts = pointsOf(synthStroke('circle', r, { loops, direction }));
      let best = 0;
      let ok = true;
      for (let k = 2; k <= pts.length; k++) {
        const c = circles(pts.slice(0, k)).count;
        if (c < best) ok = false;
        best = Math.max(best, c);
      }
      const c = circles(pts);
      if (c.count === loops && c.direction === direction) rightFinal++;
      if (ok) monotone++;
    }
    // Measured on this seed: 195/200 right at the end, 193/200 never counting down.
    expect(rightFinal / N).toBeGreaterThanOrEqual(0.96);
    expect(monotone / N).toBeGreaterThanOrEqual(0.95);
  });
});

const fixtureDir = resolve(FIXTURES, 'strokes');
const load = (kind: Gesture): FixtureStroke[] => JSON.parse(readFileSync(resolve(fixtureDir, `${kind}.json`), 'utf8'));
const toStroke = (f: FixtureStroke): Stroke => ({
  eraser: f.stroke.eraser,
  level: f.stroke.level,
  samples: f.stroke.samples.map((p) => ({ ...p, pointerType: 'pen' as const, eraser: f.stroke.eraser })),
});

describe('fixture strokes (test/fixtures/strokes)', () => {
  it('hold ten strokes of each kind, one per parameter set', () => {
    for (const kind of KINDS) expect(load(kind).map((f) => f.params)).toEqual(FIXTURE_PARAMS[kind]);
  });

  it('are each recognized as the kind they were drawn as', () => {
    for (const kind of KINDS) {
      for (const [k, f] of load(kind).entries())
        expect(recognize(toStroke(f), 'hooks-off'), `${kind} #${k} ${JSON.stringify(f.params)}`).toBe(kind);
    }
  });

  it('circles count their loops in the drawn direction', () => {
    for (const f of load('circle')) {
      const c = circles(pointsOf(toStroke(f)));
      expect(c.direction, JSON.stringify(f.params)).toBe(f.params.direction);
      expect(c.count, JSON.stringify(f.params)).toBe(f.params.loops);
    }
  });

  it('twirls overlap themselves and turn the drawn way', () => {
    for (const f of load('twirl')) {
      const pts = pointsOf(toStroke(f));
      expect(selfIntersections(pts).length, JSON.stringify(f.params)).toBeGreaterThanOrEqual(1);
      expect(Math.sign(turning(pts))).toBe(f.params.direction);
    }
  });

  it('scribble amplitude is about half the drawn leg', () => {
    for (const f of load('scribble')) {
      const amp = scribbleAmplitude(pointsOf(toStroke(f)));
      expect(amp, JSON.stringify(f.params)).toBeGreaterThan(0.35 * f.params.size!);
      expect(amp, JSON.stringify(f.params)).toBeLessThan(0.65 * f.params.size!);
    }
  });
});
