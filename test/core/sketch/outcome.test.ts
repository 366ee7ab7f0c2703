import { describe, expect, it } from 'vitest';
import { outcomeText } from '../../../src/core/sketch/outcome.ts';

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

  it('a colour pick says so, and pins placed read apart from pins taken away (issue 29, item 7)', () => {
    expect(
      outcomeText({ gesture: 'smooth', tool: 'colour', level: 2, clusters: 0, changed: false, colour: true }),
    ).toBe('smooth -> colour, level 2, colour chosen');
    const tap = { gesture: 'tap', tool: 'hairpin', level: 1, clusters: 1, changed: true } as const;
    expect(outcomeText({ ...tap, pins: 1 })).toBe('tap -> hairpin, level 1, 1 cluster, 1 pinned');
    expect(outcomeText({ ...tap, pins: -1 })).toBe('tap -> hairpin, level 1, 1 cluster, 1 unpinned');
    expect(outcomeText({ gesture: 'straight', tool: 'cut', level: 2, clusters: 3, changed: true, pins: -2 })).toBe(
      'straight -> cut, level 2, 3 clusters, 2 unpinned',
    );
  });
});
