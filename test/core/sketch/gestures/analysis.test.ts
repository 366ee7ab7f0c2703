import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Sample, Stroke } from '../../../../src/core/sketch/sample.ts';
import type { P2 } from '../../../../src/core/sketch/gestures/geometry.ts';
import { createRandom } from '../../../../src/core/math/random.ts';
import {
  DOUBLE_TAP_MS,
  DOUBLE_TAP_PX,
  TAP_MAX_MS,
  TAP_RADIUS_PX,
  circles,
  isDoubleTap,
  isTap,
  scribble,
  scribbleAmplitude,
  selfIntersections,
  straightness,
  turning,
  winding,
} from '../../../../src/core/sketch/gestures/analysis.ts';

const TAU = 2 * Math.PI;

/** A circle on screen; dir 1 = clockwise as seen (y down). */
function circlePts(cx: number, cy: number, r: number, turns: number, dir: 1 | -1, perTurn = 90, start = 0): P2[] {
  const n = Math.round(turns * perTurn);
  return Array.from({ length: n + 1 }, (_, k) => {
    const a = start + (dir * TAU * k) / perTurn;
    return [cx + r * Math.cos(a), cy + r * Math.sin(a)] as P2;
  });
}

/** A loop-de-loop travelling along +x: loops of radius r, advancing `advance` px per loop. */
function twirlPts(loops: number, r: number, advance: number, dir: 1 | -1): P2[] {
  const n = loops * 90;
  return Array.from({ length: n + 1 }, (_, k) => {
    const a = (TAU * k) / 90;
    return [(advance * k) / 90 + r * Math.cos(dir * a - Math.PI / 2), r * Math.sin(dir * a - Math.PI / 2)] as P2;
  });
}

function zigzag(amplitude: number, legs: number, travelPerLeg: number): P2[] {
  return Array.from({ length: legs + 1 }, (_, k) => [k * travelPerLeg, k % 2 ? amplitude : -amplitude] as P2);
}

function jitter(pts: readonly P2[], sigma: number, seed: number): P2[] {
  const r = createRandom(seed);
  return pts.map((p) => [p[0] + sigma * (2 * r.next() - 1), p[1] + sigma * (2 * r.next() - 1)] as P2);
}

const rotate = (pts: readonly P2[], a: number): P2[] =>
  pts.map((p) => [p[0] * Math.cos(a) - p[1] * Math.sin(a), p[0] * Math.sin(a) + p[1] * Math.cos(a)] as P2);

describe('selfIntersections', () => {
  it('finds the five crossings of a pentagram in stroke order', () => {
    const star: P2[] = Array.from({ length: 6 }, (_, k) => {
      const a = -Math.PI / 2 + (k * 4 * Math.PI) / 5;
      return [100 + 80 * Math.cos(a), 100 + 80 * Math.sin(a)] as P2;
    });
    const hits = selfIntersections(star);
    expect(hits.map((h) => [h.i, h.j])).toEqual([
      [0, 2],
      [0, 3],
      [1, 3],
      [1, 4],
      [2, 4],
    ]);
    // Each crossing lies on the inner pentagon, at radius 80 * cos(72°) / cos(36°) from the centre.
    const inner = (80 * Math.cos((2 * Math.PI) / 5)) / Math.cos(Math.PI / 5);
    for (const h of hits) expect(Math.hypot(h.point[0] - 100, h.point[1] - 100)).toBeCloseTo(inner, 0);
  });

  it('finds the crossing of a bow tie at its centre', () => {
    const hits = selfIntersections([
      [0, 0],
      [40, 40],
      [40, 0],
      [0, 40],
    ]);
    expect(hits.length).toBe(1);
    expect(hits[0].i).toBe(0);
    expect(hits[0].j).toBe(2);
    expect(hits[0].point[0]).toBeCloseTo(20, 1);
    expect(hits[0].point[1]).toBeCloseTo(20, 1);
  });

  it('finds none on a line, an arc, or fewer than four points', () => {
    expect(
      selfIntersections([
        [0, 0],
        [100, 0],
      ]),
    ).toEqual([]);
    expect(selfIntersections(circlePts(0, 0, 50, 0.9, 1))).toEqual([]);
    expect(
      selfIntersections([
        [0, 0],
        [10, 10],
        [10, 0],
      ]),
    ).toEqual([]);
  });

  it('counts one overlap per loop of a clean twirl, and the same with jitter', () => {
    // Five loops starting at the top of the first: each loop closes over the stretch before it.
    const clean = twirlPts(5, 30, 70, 1);
    expect(selfIntersections(clean).length).toBe(5);
    for (let seed = 1; seed <= 10; seed++) expect(selfIntersections(jitter(clean, 1.5, seed)).length).toBe(5);
  });

  it('tight twirls, whose neighbouring loops overlap, have two more overlaps per neighbour', () => {
    expect(selfIntersections(twirlPts(5, 30, 30, 1)).length).toBe(5 + 2 * 4);
  });

  it('jitter on a straight back-and-forth-free line makes no crossings', () => {
    const line: P2[] = Array.from({ length: 200 }, (_, k) => [k * 1.5, 0]);
    for (let seed = 1; seed <= 10; seed++) expect(selfIntersections(jitter(line, 1.5, seed))).toEqual([]);
  });

  it('a pass that wiggles across an earlier one counts once', () => {
    const first: P2[] = [
      [0, 0],
      [100, 0],
    ];
    const back: P2[] = [
      [100, 50],
      [50, 50],
    ];
    // Cross y = 0 at x = 50 going down, with a wiggle: three crossings within 2 px.
    const wiggle: P2[] = [
      [50, 10],
      [50, -0.6],
      [50.5, 0.6],
      [51, -0.6],
      [51, -40],
    ];
    const hits = selfIntersections([...first, ...back, ...wiggle]);
    expect(hits.length).toBe(1);
  });
});

describe('turning and winding', () => {
  it('a square traced clockwise on screen turns +3/4 of a turn', () => {
    expect(
      turning([
        [0, 0],
        [10, 0],
        [10, 10],
        [0, 10],
        [0, 0],
      ]),
    ).toBeCloseTo((3 * Math.PI) / 2);
    expect(
      turning([
        [0, 0],
        [0, 10],
        [10, 10],
        [10, 0],
        [0, 0],
      ]),
    ).toBeCloseTo((-3 * Math.PI) / 2);
    expect(
      turning(
        [
          [0, 0],
          [0, 10],
          [10, 10],
          [10, 0],
          [0, 0],
        ],
        0,
      ),
    ).toBeCloseTo((-3 * Math.PI) / 2);
  });

  it('two clockwise loops turn by 4π, with or without a jitter baseline', () => {
    const pts = circlePts(0, 0, 50, 2, 1);
    expect(turning(pts, 0)).toBeCloseTo(2 * TAU - TAU / 90, 6);
    expect(turning(pts)).toBeCloseTo(2 * TAU, 0);
    expect(turning(jitter(pts, 2, 3))).toBeCloseTo(2 * TAU, 0);
  });

  it('a 2 px knot of jitter adds a whole turn to the exact sum, none with the baseline', () => {
    const knot: P2[] = [
      [0, 0],
      [10, 0],
      [11, 1],
      [10, 2],
      [9, 1],
      [10, 0.2],
      [20, 0],
    ];
    expect(Math.abs(turning(knot, 0))).toBeCloseTo(TAU, 0);
    expect(Math.abs(turning(knot))).toBeLessThan(0.5);
  });

  it('winding counts turns around a point', () => {
    expect(winding(circlePts(0, 0, 20, 3, -1), [0, 0])).toBeCloseTo(-3 * TAU);
    expect(winding(circlePts(0, 0, 20, 3, -1), [100, 0])).toBeCloseTo(0);
  });

  it('ignores repeated points and is invariant under rotation (property)', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: TAU, noNaN: true }), fc.integer({ min: 1, max: 4 }), (a, loops) => {
        const pts = circlePts(0, 0, 40, loops, 1);
        const doubled = pts.flatMap((p) => [p, p]);
        expect(turning(rotate(doubled, a), 0)).toBeCloseTo(turning(pts, 0), 6);
        expect(turning(rotate(doubled, a))).toBeCloseTo(turning(pts), 6);
      }),
    );
  });
});

describe('circles', () => {
  it('two clockwise loops: count 2, direction 1, centre and radius', () => {
    const c = circles(circlePts(300, 200, 80, 2, 1));
    expect(c.count).toBe(2);
    expect(c.direction).toBe(1);
    expect(c.centre[0]).toBeCloseTo(300, 0);
    expect(c.centre[1]).toBeCloseTo(200, 0);
    expect(c.radius).toBeCloseTo(80, 0);
  });

  it('counter-clockwise gives direction -1', () => {
    const c = circles(circlePts(0, 0, 60, 3, -1));
    expect(c.count).toBe(3);
    expect(c.direction).toBe(-1);
  });

  it('counts only completed turns while the stroke goes on', () => {
    const full = circlePts(0, 0, 50, 3.5, 1, 120, 1);
    const counts: number[] = [];
    for (let k = 2; k <= full.length; k += 6) counts.push(circles(full.slice(0, k)).count);
    // Never decreases, and changes from 0 to 1 only near the end of the first turn.
    for (let k = 1; k < counts.length; k++) expect(counts[k]).toBeGreaterThanOrEqual(counts[k - 1]);
    expect(circles(full.slice(0, 100)).count).toBe(0); // 300 degrees
    expect(circles(full.slice(0, 121)).count).toBe(1);
    expect(counts[counts.length - 1]).toBe(3);
  });

  it('a jittered, slightly elliptic circle still counts its loops', () => {
    const pts = circlePts(0, 0, 60, 2.05, 1).map(([x, y]) => [x * 1.2, y / 1.2] as P2);
    for (let seed = 1; seed <= 5; seed++) expect(circles(jitter(pts, 2, seed)).count).toBe(2);
  });

  it('degenerate input gives no circles', () => {
    expect(circles([]).count).toBe(0);
    expect(circles([[5, 5]]).count).toBe(0);
    expect(
      circles([
        [0, 0],
        [0, 0],
      ]).count,
    ).toBe(0);
  });
});

describe('scribble amplitude', () => {
  it('measures half the peak-to-peak of a travelling zigzag', () => {
    // Amplitude 20 (peak-to-peak 40), advancing 10 px per leg.
    expect(scribbleAmplitude(zigzag(20, 10, 10))).toBeGreaterThan(19);
    expect(scribbleAmplitude(zigzag(20, 10, 10))).toBeLessThanOrEqual(20);
    const s = scribble(zigzag(20, 10, 10));
    expect(s.reversals).toBe(9);
    expect(Math.abs(s.axis[1])).toBeCloseTo(1); // across the direction of travel
  });

  it('is the same rotated, and for a scribble in place', () => {
    for (const a of [0.3, 1.2, 2.5]) {
      const amp = scribbleAmplitude(rotate(zigzag(30, 8, 12), a));
      expect(amp).toBeGreaterThan(28.5);
      expect(amp).toBeLessThanOrEqual(30.01);
    }
    const inPlace: P2[] = Array.from({ length: 9 }, (_, k) => [k % 2 ? 50 : -50, k * 0.5] as P2);
    expect(scribbleAmplitude(inPlace)).toBeCloseTo(50, -0.5);
  });

  it('scales with the scribble (property)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 4, max: 150, noNaN: true }),
        fc.double({ min: 0, max: TAU, noNaN: true }),
        (amp, a) => {
          const got = scribbleAmplitude(rotate(zigzag(amp, 8, amp / 2), a));
          expect(got).toBeGreaterThan(amp * 0.9 - 0.5);
          expect(got).toBeLessThanOrEqual(amp * 1.001);
        },
      ),
    );
  });

  it('pen jitter moves it by little', () => {
    const clean = scribbleAmplitude(zigzag(25, 10, 8));
    for (let seed = 1; seed <= 5; seed++) {
      expect(Math.abs(scribbleAmplitude(jitter(zigzag(25, 10, 8), 1.5, seed)) - clean)).toBeLessThan(2);
    }
  });
});

describe('straightness', () => {
  it('is 1 for a line, 2/π for a half circle, 1 for no length', () => {
    expect(
      straightness([
        [0, 0],
        [50, 0],
        [100, 0],
      ]),
    ).toBeCloseTo(1);
    expect(straightness(circlePts(0, 0, 50, 0.5, 1, 720))).toBeCloseTo(2 / Math.PI, 3);
    expect(straightness([[3, 3]])).toBe(1);
  });
});

const s = (x: number, y: number, t: number, eraser = false): Sample => ({
  x,
  y,
  t,
  pressure: 0.3,
  pointerType: 'pen',
  eraser,
});
const tap = (x: number, y: number, t: number, dur = 60, eraser = false): Stroke => ({
  samples: [s(x, y, t, eraser), s(x + 1, y + 1, t + dur / 2, eraser), s(x + 1, y, t + dur, eraser)],
  eraser,
  level: 1,
});

describe('taps', () => {
  it('a short touch that stays put is a tap', () => {
    expect(isTap(tap(100, 100, 0))).toBe(true);
    expect(isTap({ samples: [s(5, 5, 0)], eraser: false, level: 1 })).toBe(true);
  });

  it('moving further than the radius, or holding too long, is not', () => {
    expect(isTap({ samples: [s(0, 0, 0), s(TAP_RADIUS_PX + 1, 0, 50)], eraser: false, level: 1 })).toBe(false);
    expect(isTap(tap(0, 0, 0, TAP_MAX_MS + 1))).toBe(false);
    expect(isTap({ samples: [], eraser: false, level: 1 })).toBe(false);
    expect(isTap({ samples: [s(NaN, 0, 0)], eraser: false, level: 1 })).toBe(false);
  });

  it('a double tap: close in time and place, same pen end', () => {
    const first = tap(200, 200, 1000);
    const end = 1060;
    expect(isDoubleTap(first, end, tap(204, 203, end + 200))).toBe(true);
    expect(isDoubleTap(first, NaN, tap(204, 203, end + 200))).toBe(true); // falls back to the last sample
    expect(isDoubleTap(first, end, tap(200, 200, end + DOUBLE_TAP_MS + 1))).toBe(false);
    expect(isDoubleTap(first, end, tap(200 + DOUBLE_TAP_PX + 1, 200, end + 100))).toBe(false);
    expect(isDoubleTap(first, end, tap(200, 200, end + 100, 60, true))).toBe(false);
    expect(isDoubleTap(undefined, end, tap(200, 200, end + 100))).toBe(false);
    expect(isDoubleTap(first, end, tap(200, 200, end - 50))).toBe(false);
  });
});
