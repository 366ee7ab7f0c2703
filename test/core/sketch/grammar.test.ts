import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { chooseRow, grammarOf, rowMatches, type StrokeFacts } from '../../../src/core/sketch/grammar.ts';
import type { Under } from '../../../src/core/sketch/targets.ts';
import { GRAMMAR, TOOLS } from '../../../src/core/tools/index.ts';
import type { Gesture } from '../../../src/core/sketch/gestures/recognize.ts';

const facts = (f: Partial<Omit<StrokeFacts, 'under'>> & { under?: Under[] }): StrokeFacts => ({
  gesture: 'smooth',
  end: 'tip',
  level: 1,
  doubleTap: false,
  ...f,
  under: new Set(f.under ?? ['cluster', 'surface']),
});
const tool = (f: Parameters<typeof facts>[0]) => chooseRow(facts(f), GRAMMAR)?.tool ?? null;

describe('the stroke grammar', () => {
  it('has every row of the paper', () => {
    expect(tool({ end: 'eraser', gesture: 'straight' })).toBe('cut');
    expect(tool({ end: 'eraser', gesture: 'straight', level: 3, under: ['surface'] })).toBe('cut');
    expect(tool({ end: 'eraser', gesture: 'circle', level: 2 })).toBe('density');
    expect(tool({ gesture: 'twirl' })).toBe('twist');
    // level 3 twirls and scribbles act on the surface: the clusters rooted under the start
    expect(tool({ gesture: 'twirl', level: 3, under: ['surface'] })).toBe('twist');
    expect(tool({ gesture: 'scribble', level: 3, under: ['surface'] })).toBe('frizz');
    expect(tool({ gesture: 'scribble', level: 2 })).toBe('frizz');
    expect(tool({ gesture: 'smooth', level: 1 })).toBe('comb');
    expect(tool({ gesture: 'smooth', level: 2 })).toBe('comb');
    expect(tool({ gesture: 'smooth', level: 3, under: ['surface'] })).toBe('implant');
    expect(tool({ gesture: 'straight', level: 3, under: ['surface', 'cluster'] })).toBe('implant');
    expect(tool({ gesture: 'smooth', level: 1, under: ['cluster-end', 'cluster', 'surface'] })).toBe('lengthen');
    expect(tool({ gesture: 'tap', doubleTap: true })).toBe('hairpin');
    expect(tool({ gesture: 'smooth', under: ['nothing'] })).toBe('colour');
    expect(tool({ gesture: 'tap', level: 3, under: ['nothing'] })).toBe('colour');
  });

  it('the pen end settles what the recognizer cannot: circle or twirl, straight or smooth cut', () => {
    // eraser: a smooth stroke is a cut (the cut tool still requires crossing a cluster), a twirl is density
    expect(tool({ end: 'eraser', gesture: 'smooth' })).toBe('cut');
    expect(tool({ end: 'eraser', gesture: 'smooth', level: 3, under: ['surface'] })).toBe('cut');
    expect(tool({ end: 'eraser', gesture: 'twirl', level: 1 })).toBe('density');
    expect(tool({ end: 'eraser', gesture: 'twirl', level: 3, under: ['surface'] })).toBe('density');
    // tip: a circle is a twist
    expect(tool({ gesture: 'circle', level: 1 })).toBe('twist');
    expect(tool({ gesture: 'circle', level: 2 })).toBe('twist');
    expect(tool({ gesture: 'circle', level: 3, under: ['surface'] })).toBe('twist');
  });

  it('leaves strokes with no meaning alone', () => {
    expect(tool({ gesture: 'tap' })).toBeNull(); // a single tap
    expect(tool({ end: 'eraser', gesture: 'scribble' })).toBe('clump'); // an eraser scribble clumps
    expect(tool({ end: 'eraser', gesture: 'tap' })).toBeNull();
    expect(tool({ gesture: 'smooth', level: 2, under: ['cluster-end'] })).toBe('comb'); // lengthen is level 1 only
  });

  it('every combination chooses one tool: the first by precedence, never a tie between tools (property)', () => {
    const gestures: Gesture[] = ['tap', 'straight', 'circle', 'twirl', 'scribble', 'smooth'];
    const unders: Under[] = ['cluster-end', 'cluster', 'surface', 'nothing'];
    fc.assert(
      fc.property(
        fc.constantFrom(...gestures),
        fc.constantFrom('tip' as const, 'eraser' as const),
        fc.constantFrom(1 as const, 2 as const, 3 as const),
        fc.subarray(unders),
        fc.boolean(),
        (gesture, end, level, under, doubleTap) => {
          const f = facts({ gesture, end, level, under, doubleTap });
          const matching = GRAMMAR.filter((r) => rowMatches(r, f));
          const row = chooseRow(f, GRAMMAR);
          expect(row).toBe(matching[0] ?? null);
          // where two tools' triggers match, their precedences differ: the order of the tool list never decides
          const tools = new Set(matching.map((r) => r.tool));
          const top = matching.filter((r) => r.precedence === row?.precedence);
          expect(new Set(top.map((r) => r.tool)).size).toBeLessThanOrEqual(1);
          if (under.includes('nothing')) expect(row?.tool).toBe('colour');
          // colour owns empty space; elsewhere no stroke reaches it
          if (!under.includes('nothing')) expect(tools.has('colour')).toBe(false);
        },
      ),
    );
  });

  it("is the tools' own triggers, by precedence", () => {
    expect(GRAMMAR).toEqual(grammarOf(TOOLS));
    expect(GRAMMAR.map((r) => r.tool)).toEqual([
      'colour',
      'hairpin',
      'copy',
      'cut',
      'density',
      'twist',
      'frizz',
      'clump',
      'lengthen',
      'comb',
      'implant',
    ]);
    for (let i = 1; i < GRAMMAR.length; i++)
      expect(GRAMMAR[i]!.precedence).toBeGreaterThanOrEqual(GRAMMAR[i - 1]!.precedence);
    expect(new Set(TOOLS.map((t) => t.precedence)).size).toBe(TOOLS.length);
  });
});
