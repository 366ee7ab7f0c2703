import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { changedClusters, outcomeText } from '../../../src/core/sketch/outcome.ts';

describe('outcomeText', () => {
  it('names the gesture, the tool, the level and how many clusters changed', () => {
    expect(outcomeText({ gesture: 'scribble', tool: 'frizz', level: 2, clusters: 3 })).toBe(
      'scribble -> frizz, level 2, 3 clusters',
    );
    expect(outcomeText({ gesture: 'smooth', tool: 'implant', level: 3, clusters: 1, changed: true })).toBe(
      'smooth -> implant, level 3, 1 cluster',
    );
    expect(outcomeText({ gesture: 'twirl', tool: 'twist', level: 1 })).toBe('twirl -> twist, level 1');
  });

  it('says when the tool changed nothing, or when no tool took the stroke, with the message', () => {
    expect(outcomeText({ gesture: 'smooth', tool: 'comb', level: 1, clusters: 0, changed: false })).toBe(
      'smooth -> comb, level 1, nothing changed',
    );
    expect(
      outcomeText({
        gesture: 'circle',
        tool: null,
        level: 2,
        changed: false,
        message: 'a tip circle stroke at level 2 does nothing here',
      }),
    ).toBe('circle -> no tool, level 2: a tip circle stroke at level 2 does nothing here');
  });
});

describe('changedClusters', () => {
  const c = (id: number) => ({ id });

  it('counts changed, new and removed clusters by object identity', () => {
    const a = c(1);
    const b = c(2);
    const before = { clusters: [a, b, c(3)] };
    expect(changedClusters(before, before)).toBe(0);
    expect(changedClusters(before, { clusters: [a, b, before.clusters[2]] })).toBe(0);
    // 2 changed (a new object with the same id), 3 removed, 4 added
    expect(changedClusters(before, { clusters: [a, c(2), c(4)] })).toBe(3);
  });

  it('is the size of the symmetric difference when every cluster is its own object (property)', () => {
    fc.assert(
      fc.property(
        fc.uniqueArray(fc.integer({ min: 1, max: 50 })),
        fc.uniqueArray(fc.integer({ min: 1, max: 50 })),
        (xs, ys) => {
          const pool = new Map(xs.map((id) => [id, c(id)]));
          const before = { clusters: xs.map((id) => pool.get(id)!) };
          // after keeps the objects of ids in both; every id only in ys is new
          const after = { clusters: ys.map((id) => pool.get(id) ?? c(id)) };
          const only = (p: number[], q: number[]) => p.filter((id) => !q.includes(id)).length;
          expect(changedClusters(before, after)).toBe(only(xs, ys) + only(ys, xs));
        },
      ),
    );
  });
});
