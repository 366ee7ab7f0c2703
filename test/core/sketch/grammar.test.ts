import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  checkGrammar,
  chooseRow,
  grammarOf,
  grammarOrder,
  heldBack,
  rowMatches,
  type StrokeFacts,
} from '../../../src/core/sketch/grammar.ts';
import type { Under } from '../../../src/core/sketch/targets.ts';
import { GRAMMAR, TOOLS } from '../../../src/core/tools/index.ts';
import type { Gesture } from '../../../src/core/sketch/gestures/recognize.ts';

const facts = (f: Partial<Omit<StrokeFacts, 'under'>> & { under?: Under[] }): StrokeFacts => ({
  gesture: 'smooth',
  end: 'tip',
  level: 1,
  afterTap: false,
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
    expect(tool({ gesture: 'tap', afterTap: true })).toBe('hairpin');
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

  it('every combination chooses one tool: the first in grammar order (property)', () => {
    const gestures: Gesture[] = ['tap', 'straight', 'circle', 'twirl', 'scribble', 'smooth'];
    const unders: Under[] = ['cluster-end', 'cluster', 'surface', 'nothing'];
    fc.assert(
      fc.property(
        fc.constantFrom(...gestures),
        fc.constantFrom('tip' as const, 'eraser' as const),
        fc.constantFrom(1 as const, 2 as const, 3 as const),
        fc.subarray(unders),
        fc.boolean(),
        (gesture, end, level, under, afterTap) => {
          const f = facts({ gesture, end, level, under, afterTap });
          const matching = GRAMMAR.filter((r) => rowMatches(r, f));
          const row = chooseRow(f, GRAMMAR);
          // the first match, unless the stroke is a tap held back for a sequence it may begin
          if (heldBack(f, GRAMMAR)) expect(row).toBeNull();
          else expect(row).toBe(matching[0] ?? null);
          const tools = new Set(matching.map((r) => r.tool));
          if (under.includes('nothing')) expect(row?.tool).toBe('colour');
          // colour owns empty space; elsewhere no stroke reaches it
          if (!under.includes('nothing')) expect(tools.has('colour')).toBe(false);
        },
      ),
    );
  });

  it("is the tools' own triggers in the list's order, and no trigger takes another tool's first tap", () => {
    expect(GRAMMAR).toEqual(TOOLS.flatMap((t) => t.when.map((w) => ({ ...w, tool: t.name }))));
    expect(checkGrammar(GRAMMAR)).toEqual([]);
    // a tool's rows lie together
    const order = GRAMMAR.map((r) => r.tool).filter((t, i, a) => a.indexOf(t) === i);
    expect(order).toEqual(TOOLS.map((t) => t.name));
  });

  it('holds back a tap that may begin a sequence: the first tap of a copy or of a pin', () => {
    // an eraser tap on hair: copy's first half; a tip tap on hair: a pin's
    expect(heldBack(facts({ gesture: 'tap', end: 'eraser', level: 1 }), GRAMMAR)).toBe(true);
    expect(heldBack(facts({ gesture: 'tap', level: 2 }), GRAMMAR)).toBe(true);
    // in empty space the colour wheel takes it; an eraser tap at level 3 begins nothing
    expect(heldBack(facts({ gesture: 'tap', under: ['nothing'] }), GRAMMAR)).toBe(false);
    expect(heldBack(facts({ gesture: 'tap', end: 'eraser', level: 3 }), GRAMMAR)).toBe(false);
  });

  it("refuses a trigger that takes the first tap of another tool's sequence, whichever goes first", () => {
    const shorten = (after?: 'tap', before?: string) => ({
      name: 'shorten',
      ...(before ? { before } : {}),
      when: [
        {
          gestures: ['tap'] as Gesture[],
          end: 'eraser' as const,
          levels: [1, 2] as const,
          ...(after ? { after } : {}),
          startsOn: 'hair' as const,
          says: 'eraser tap on a cluster: 1 cm shorter',
        },
      ],
    });
    const after = checkGrammar(grammarOf([...TOOLS, shorten()]));
    expect(after).toHaveLength(1);
    expect(after[0]).toMatch(/shorten: .* first half of copy's tap then drag/);
    expect(checkGrammar(grammarOf([...TOOLS, shorten(undefined, 'copy')]))[0]).toMatch(/first half of copy/);
    // as a double tap of its own it shares copy's first tap, which is fine
    expect(checkGrammar(grammarOf([...TOOLS, shorten('tap')]))).toEqual([]);
    // the tool list itself refuses such a list at start-up (tools/index.ts): here, the same check
    expect(() => grammarOrder([...TOOLS, { ...shorten(), before: 'nothing-like-it' }])).toThrow(/not in the list/);
    expect(() => grammarOrder([...TOOLS, TOOLS[0]!])).toThrow(/listed twice/);
  });

  it('puts a tool that goes before another right in front of it', () => {
    const early = { name: 'early', before: 'cut', when: [] };
    expect(
      grammarOrder([...TOOLS, early])
        .map((t) => t.name)
        .indexOf('early'),
    ).toBe(TOOLS.findIndex((t) => t.name === 'cut'));
  });
});
