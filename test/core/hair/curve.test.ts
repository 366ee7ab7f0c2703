import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { chainOutside, keepOutside, relax, resample } from '../../../src/core/hair/curve.ts';
import type { Vec3 } from '../../../src/core/math/vec3.ts';
import type { DistanceField } from '../../../src/core/surface/distance-field.ts';

const coord = fc.double({ min: -30, max: 30, noNaN: true });
const point = fc.tuple(coord, coord, coord) as fc.Arbitrary<Vec3>;
const polyline = fc.array(point, { minLength: 2, maxLength: 25 });

const len = (a: Vec3, b: Vec3): number => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const angleDeg = (a: Vec3, b: Vec3, c: Vec3): number => {
  const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
    v = [c[0] - b[0], c[1] - b[1], c[2] - b[2]];
  const cos = (u[0]! * v[0]! + u[1]! * v[1]! + u[2]! * v[2]!) / (Math.hypot(...u) * Math.hypot(...v));
  return (Math.acos(Math.min(1, Math.max(-1, cos))) * 180) / Math.PI;
};

/** A sphere of radius 8 at the origin, as an exact field. */
const sphere: DistanceField = {
  distance: (x, y, z) => Math.hypot(x, y, z) - 8,
  gradient: (x, y, z, out) => {
    const l = Math.hypot(x, y, z);
    if (l < 1e-9) {
      out[0] = 0;
      out[1] = 1;
      out[2] = 0;
    } else {
      out[0] = x / l;
      out[1] = y / l;
      out[2] = z / l;
    }
    return l - 8;
  },
};

describe('resample', () => {
  it('keeps the start and makes every segment exactly the segment length', () => {
    fc.assert(
      fc.property(polyline, fc.double({ min: 0.5, max: 4, noNaN: true }), (pts, seg) => {
        const out = resample(pts, seg);
        expect(out[0]).toEqual(pts[0]);
        // 1e-7 cm: the sphere-segment intersection loses a few digits when nearly tangent
        for (let i = 1; i < out.length; i++) expect(Math.abs(len(out[i - 1]!, out[i]!) - seg)).toBeLessThan(1e-7);
      }),
    );
  });

  it('follows the input: every new point lies on the input polyline except a final extension', () => {
    fc.assert(
      fc.property(polyline, (pts) => {
        const out = resample(pts);
        const onLine = (p: Vec3): boolean =>
          pts.slice(1).some((b, i) => {
            const a = pts[i]!;
            const e = [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
              w = [p[0] - a[0], p[1] - a[1], p[2] - a[2]];
            const ee = e[0]! ** 2 + e[1]! ** 2 + e[2]! ** 2;
            const t = ee > 0 ? Math.min(1, Math.max(0, (e[0]! * w[0]! + e[1]! * w[1]! + e[2]! * w[2]!) / ee)) : 0;
            return Math.hypot(w[0]! - e[0]! * t, w[1]! - e[1]! * t, w[2]! - e[2]! * t) < 1e-6;
          });
        for (let i = 1; i < out.length - 1; i++) expect(onLine(out[i]!)).toBe(true);
      }),
    );
  });

  it('gives a straight line its length rounded to whole segments', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 60, noNaN: true }), (L) => {
        fc.pre(Math.abs(((L / 2) % 1) - 0.5) > 1e-9); // exactly half a segment left over is a rounding tie
        const out = resample([
          [0, 0, 0],
          [L * 0.3, 0, 0],
          [L, 0, 0],
        ]);
        expect(out.length - 1).toBe(L / 2 - Math.floor(L / 2) >= 0.5 ? Math.ceil(L / 2) : Math.floor(L / 2));
      }),
    );
  });

  it('skips non-finite points and never returns NaN', () => {
    const out = resample([
      [0, 0, 0],
      [NaN, 1, 1],
      [0, -10, 0],
    ]);
    expect(out.length).toBe(6);
    expect(out.flat().every(Number.isFinite)).toBe(true);
    expect(resample([])).toEqual([]);
  });
});

describe('relax', () => {
  it('holds the root and the held points exactly, and keeps the point count', () => {
    fc.assert(
      fc.property(polyline, fc.array(fc.nat(30)), (pts, held) => {
        const out = relax(pts, held);
        expect(out.length).toBe(pts.length);
        expect(out[0]).toEqual(pts[0]);
        for (const h of held) if (h < pts.length) expect(out[h]).toEqual(pts[h]);
        expect(out.flat().every(Number.isFinite)).toBe(true);
      }),
    );
  });

  it('with the root to the last pin held, free segments are 2 cm and free bends within the limit', () => {
    fc.assert(
      fc.property(
        polyline,
        fc.array(fc.nat(30), { maxLength: 3 }),
        fc.integer({ min: 20, max: 90 }),
        (pts, pins, maxAngleDeg) => {
          // pins hold the root and every point up to the last pin (paper 4.6)
          const last = Math.max(0, ...pins.filter((i) => i < pts.length));
          const held = Array.from({ length: last + 1 }, (_, i) => i);
          const out = relax(pts, held, { maxAngleDeg });
          const lastHeld = held.length - 1;
          for (let i = lastHeld + 1; i < out.length; i++) expect(len(out[i - 1]!, out[i]!)).toBeCloseTo(2, 6);
          for (let i = Math.max(1, lastHeld); i < out.length - 1; i++)
            if (len(out[i - 1]!, out[i]!) > 1e-9)
              expect(angleDeg(out[i - 1]!, out[i]!, out[i + 1]!)).toBeLessThanOrEqual(maxAngleDeg + 1e-6);
        },
      ),
    );
  });

  it('takes out a sharp zigzag and leaves an already smooth curve nearly alone', () => {
    const zig: Vec3[] = Array.from({ length: 8 }, (_, i) => [i % 2 ? 1.9 : 0, -i * 0.6, 0]);
    const out = relax(zig);
    for (let i = 1; i < out.length - 1; i++)
      expect(angleDeg(out[i - 1]!, out[i]!, out[i + 1]!)).toBeLessThanOrEqual(45 + 1e-6);
    const straight: Vec3[] = Array.from({ length: 6 }, (_, i) => [0, -2 * i, 0]);
    const again = relax(straight);
    for (let i = 0; i < 6; i++) expect(len(again[i]!, straight[i]!)).toBeLessThan(1e-9);
  });

  it('with a field, keeps free points out of the surface', () => {
    fc.assert(
      fc.property(fc.array(point, { minLength: 3, maxLength: 12 }), (pts) => {
        const root: Vec3 = [0, 8, 0];
        const out = relax([root, ...pts], [], sphere, { iterations: 4 });
        for (let i = 1; i < out.length; i++) expect(sphere.distance(...out[i]!)).toBeGreaterThan(0);
      }),
    );
  });
});

describe('keepOutside', () => {
  it('moves every point but the root out of the surface, by at most its depth plus margin', () => {
    fc.assert(
      fc.property(fc.array(point, { minLength: 2, maxLength: 15 }), (pts) => {
        const out = keepOutside(pts, sphere, 0.1);
        expect(out[0]).toEqual(pts[0]);
        for (let i = 1; i < out.length; i++) {
          const d = sphere.distance(...pts[i]!);
          expect(sphere.distance(...out[i]!)).toBeGreaterThanOrEqual(0.1 - 1e-9);
          expect(len(out[i]!, pts[i]!)).toBeLessThanOrEqual(Math.max(0, 0.1 - d) + 1e-3);
        }
      }),
    );
  });

  it('returns the same array when nothing is inside', () => {
    const pts: Vec3[] = [
      [0, 8, 0],
      [0, 11, 0],
      [0, 13, 0],
    ];
    expect(keepOutside(pts, sphere)).toBe(pts);
  });
});

describe('chainOutside', () => {
  it('exact segments from the root, every other point outside by the margin, even for curves through the surface (property)', () => {
    // roots on the sphere, curves going anywhere (into it, through it, straight at its centre)
    const dir = fc.tuple(coord, coord, coord).filter((v) => Math.hypot(...v) > 1e-3);
    fc.assert(
      fc.property(dir, fc.array(point, { minLength: 1, maxLength: 15 }), (n, rest) => {
        const l = Math.hypot(...n);
        const root: Vec3 = [(8 * n[0]) / l, (8 * n[1]) / l, (8 * n[2]) / l];
        const out = chainOutside([root, ...rest], sphere, 2, 0.2);
        expect(out).toHaveLength(rest.length + 1);
        expect(out[0]).toEqual(root);
        for (let i = 1; i < out.length; i++) {
          expect(Math.abs(len(out[i]!, out[i - 1]!) - 2)).toBeLessThan(1e-9);
          expect(sphere.distance(...out[i]!)).toBeGreaterThanOrEqual(0.2 - 1e-6);
        }
      }),
    );
  });

  it('leaves a curve that is already outside with 2 cm segments where it was', () => {
    const pts: Vec3[] = [
      [0, 8, 0],
      [0, 10, 0],
      [2, 10, 0],
      [2, 10, 2],
    ];
    const out = chainOutside(pts, sphere, 2, 0.2);
    for (const [i, p] of out.entries()) for (const [k, x] of p.entries()) expect(x).toBeCloseTo(pts[i]![k]!, 12);
  });
});
