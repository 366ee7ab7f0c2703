import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Sample, Stroke } from '../../../../src/core/sketch/sample.ts';
import {
  type P2,
  cleanPath,
  decimate,
  dist,
  pathLength,
  pointsOf,
  resample2d,
  smooth2d,
} from '../../../../src/core/sketch/gestures/geometry.ts';

const sample = (x: number, y: number, t = 0): Sample => ({ x, y, t, pressure: 0.5, pointerType: 'pen', eraser: false });
const stroke = (samples: Sample[]): Stroke => ({ samples, eraser: false, level: 1 });

const pointArb = fc.tuple(
  fc.double({ min: -1000, max: 1000, noNaN: true }),
  fc.double({ min: -1000, max: 1000, noNaN: true }),
);

describe('pointsOf', () => {
  it('drops non-finite samples and exact repeats, keeps order', () => {
    const s = stroke([sample(0, 0), sample(0, 0), sample(NaN, 1), sample(1, Infinity), sample(2, 3), sample(0, 0)]);
    expect(pointsOf(s)).toEqual([
      [0, 0],
      [2, 3],
      [0, 0],
    ]);
  });

  it('gives nothing for an empty or missing stroke', () => {
    expect(pointsOf(stroke([]))).toEqual([]);
    expect(pointsOf(undefined)).toEqual([]);
  });
});

describe('pathLength', () => {
  it('sums segment lengths', () => {
    expect(
      pathLength([
        [0, 0],
        [3, 4],
        [3, 10],
      ]),
    ).toBeCloseTo(11);
    expect(pathLength([])).toBe(0);
    expect(pathLength([[5, 5]])).toBe(0);
  });
});

describe('resample2d', () => {
  it('puts points at equal spacing along the path, starting at the first point', () => {
    const out = resample2d(
      [
        [0, 0],
        [10, 0],
        [10, 10],
      ],
      3,
    );
    expect(out[0]).toEqual([0, 0]);
    expect(out.length).toBe(7); // arc lengths 0, 3, ..., 18
    expect(out[3][0]).toBeCloseTo(9);
    expect(out[4][0]).toBeCloseTo(10);
    expect(out[4][1]).toBeCloseTo(2);
  });

  it('appends the end point with keepEnd', () => {
    const out = resample2d(
      [
        [0, 0],
        [10, 0],
      ],
      3,
      true,
    );
    expect(out[out.length - 1]).toEqual([10, 0]);
    expect(out.length).toBe(5);
  });

  it('returns a copy for a bad spacing', () => {
    const pts: P2[] = [
      [0, 0],
      [1, 1],
    ];
    expect(resample2d(pts, 0)).toEqual(pts);
    expect(resample2d(pts, NaN)).toEqual(pts);
    expect(resample2d([], 2)).toEqual([]);
  });

  it('spacing along a straight path is exact (property)', () => {
    fc.assert(
      fc.property(pointArb, pointArb, fc.double({ min: 0.5, max: 50, noNaN: true }), (a, b, s) => {
        const out = resample2d([a, b], s);
        const steps = dist(a, b) / s;
        expect(out.length).toBeGreaterThanOrEqual(Math.floor(steps - 1e-6) + 1);
        expect(out.length).toBeLessThanOrEqual(Math.floor(steps + 1e-6) + 1);
        for (let k = 1; k < out.length; k++) expect(dist(out[k - 1], out[k])).toBeCloseTo(s, 6);
      }),
    );
  });
});

describe('smooth2d', () => {
  it('keeps the count and both ends, and leaves a straight evenly spaced line alone', () => {
    const line: P2[] = Array.from({ length: 20 }, (_, k) => [k * 2, k]);
    const out = smooth2d(line, 3);
    expect(out.length).toBe(20);
    out.forEach((p, k) => {
      expect(p[0]).toBeCloseTo(line[k][0]);
      expect(p[1]).toBeCloseTo(line[k][1]);
    });
  });

  it('pulls a zigzag towards its centre line', () => {
    const zz: P2[] = Array.from({ length: 21 }, (_, k) => [k, k % 2 ? 1 : -1]);
    const out = smooth2d(zz, 1);
    expect(out[0]).toEqual(zz[0]);
    expect(out[20]).toEqual(zz[20]);
    for (let k = 1; k < 20; k++) expect(Math.abs(out[k][1])).toBeCloseTo(1 / 3);
  });

  it('k = 0 is the identity', () => {
    const pts: P2[] = [
      [0, 0],
      [5, 1],
      [2, 2],
    ];
    expect(smooth2d(pts, 0)).toEqual(pts);
  });
});

describe('decimate and cleanPath', () => {
  it('collapses a resting pen into one point', () => {
    const rest: P2[] = [
      [0, 0],
      [0.5, 0.3],
      [-0.4, 0.2],
      [0.1, -0.5],
      [10, 0],
      [20, 0],
    ];
    expect(decimate(rest, 2)).toEqual([
      [0, 0],
      [10, 0],
      [20, 0],
    ]);
  });

  it('cleanPath keeps the ends and the shape of a clean curve', () => {
    const arc: P2[] = Array.from({ length: 50 }, (_, k) => [
      100 * Math.cos((k / 49) * Math.PI),
      100 * Math.sin((k / 49) * Math.PI),
    ]);
    const out = cleanPath(arc);
    expect(dist(out[0], arc[0])).toBeLessThan(1e-9);
    expect(dist(out[out.length - 1], arc[49])).toBeLessThan(1e-9);
    for (const p of out) expect(Math.abs(Math.hypot(p[0], p[1]) - 100)).toBeLessThan(0.5);
  });
});
