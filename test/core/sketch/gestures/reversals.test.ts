import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { recognize } from '../../../../src/core/sketch/gestures/recognize.ts';
import { runs } from '../../../support/fc-runs.ts';
import { type LegStroke, legStroke } from '../../../support/legs.ts';

/** One to three legs (at most two reversals), any corners, hooks up to a third of the shortest leg. */
const fewLegs = (maxLegs: number): fc.Arbitrary<LegStroke> =>
  fc.record({
    legs: fc.array(
      fc.record({
        across: fc.double({ min: 0.3, max: 1, noNaN: true }),
        advance: fc.double({ min: 0, max: 1, noNaN: true }),
        bow: fc.double({ min: -0.25, max: 0.25, noNaN: true }),
      }),
      { minLength: 1, maxLength: maxLegs },
    ),
    size: fc.double({ min: 20, max: 600, noNaN: true }),
    rotation: fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }),
    round: fc.double({ min: 0, max: 6, noNaN: true }),
    hooks: fc.tuple(
      fc.double({ min: 0, max: 0.33, noNaN: true }),
      fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
      fc.double({ min: 0, max: 0.33, noNaN: true }),
      fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
    ),
    step: fc.double({ min: 1, max: 20, noNaN: true }),
    jitter: fc.double({ min: 0, max: 1.5, noNaN: true }),
    seed: fc.integer({ min: 1, max: 1_000_000 }),
  });

describe('direction reversals and scribbles', () => {
  it('a stroke with at most two direction reversals is never a scribble, however sharp its corners (property)', () => {
    fc.assert(
      fc.property(fewLegs(3), (s) => {
        expect(recognize(legStroke(s), 'hooks-off')).not.toBe('scribble');
      }),
      { numRuns: runs(300) },
    );
  });

  it('the same legs repeated, six or more alike and in place, are a scribble', () => {
    // The other side of the rule: it is the number of alike legs that makes a scribble.
    const legs = Array.from({ length: 8 }, () => ({ across: 1, advance: 0.15, bow: 0 }));
    for (const size of [20, 60, 200])
      for (const rotation of [0, 1, 2.5])
        expect(
          recognize(
            legStroke({ legs, size, rotation, round: 1, hooks: [0, 0, 0, 0], step: 2, jitter: 0.5, seed: 1 }),
            'hooks-off',
          ),
        ).toBe('scribble');
  });
});
