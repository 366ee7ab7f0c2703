// math/exact.ts: acos, atan2, cbrt and exp from correctly rounded operations only, within a few
// units in the last place of the engine's own, with the same special values.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { exactAcos, exactAtan2, exactCbrt, exactExp } from '../../../src/core/math/exact.ts';
import { runs } from '../../support/fc-runs.ts';

const ulps = (a: number, b: number): number =>
  a === b ? 0 : Math.abs(a - b) / (Number.EPSILON * Math.max(Math.abs(b), 2 ** -1022));
const finite = fc.double({ noNaN: true, noDefaultInfinity: true });

describe('exact arithmetic stand-ins', () => {
  it('acos within 4 ulps of Math.acos on [-1, 1], NaN outside', () => {
    fc.assert(
      fc.property(fc.double({ min: -1, max: 1, noNaN: true }), (x) => {
        expect(ulps(exactAcos(x), Math.acos(x))).toBeLessThanOrEqual(4);
      }),
      { numRuns: runs(5000) },
    );
    expect([exactAcos(1), exactAcos(-1), exactAcos(0)]).toEqual([0, Math.PI, Math.PI / 2]);
    expect(exactAcos(1.0000001)).toBeNaN();
    expect(exactAcos(NaN)).toBeNaN();
  });

  it('atan2 within 4 ulps of Math.atan2, same quadrants, zeros and infinities', () => {
    fc.assert(
      fc.property(finite, finite, (y, x) => {
        const want = Math.atan2(y, x);
        expect(ulps(exactAtan2(y, x), want)).toBeLessThanOrEqual(4);
        expect(Object.is(Math.sign(exactAtan2(y, x)), Math.sign(want))).toBe(true);
      }),
      { numRuns: runs(5000) },
    );
    for (const y of [0, -0, 1, -1, Infinity, -Infinity])
      for (const x of [0, -0, 1, -1, Infinity, -Infinity])
        expect(exactAtan2(y, x), `${y}, ${x}`).toBe(Math.atan2(y, x));
  });

  it('cbrt within 2 ulps of Math.cbrt over the whole range', () => {
    fc.assert(
      fc.property(finite, (x) => {
        expect(ulps(exactCbrt(x), Math.cbrt(x))).toBeLessThanOrEqual(2);
      }),
      { numRuns: runs(5000) },
    );
    for (const x of [0, -0, Infinity, -Infinity, 8, -27, 1e-300, 5e-324]) expect(exactCbrt(x)).toBe(Math.cbrt(x));
    expect(exactCbrt(NaN)).toBeNaN();
  });

  it('exp within 2 ulps of Math.exp on [-1, 1] (the wheel zoom), within 4 on [-700, 700]', () => {
    fc.assert(
      fc.property(fc.double({ min: -1, max: 1, noNaN: true }), (x) => {
        expect(ulps(exactExp(x), Math.exp(x))).toBeLessThanOrEqual(2);
      }),
      { numRuns: runs(5000) },
    );
    fc.assert(
      fc.property(fc.double({ min: -700, max: 700, noNaN: true }), (x) => {
        expect(ulps(exactExp(x), Math.exp(x))).toBeLessThanOrEqual(4);
      }),
      { numRuns: runs(2000) },
    );
    expect([exactExp(0), exactExp(-0), exactExp(Infinity), exactExp(-Infinity)]).toEqual([1, 1, Infinity, 0]);
    expect(exactExp(NaN)).toBeNaN();
  });
});
