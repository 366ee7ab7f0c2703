// The stroke grammar: which tool a finished stroke asks for, from what the stroke is (gesture),
// which end of the pen drew it, its pressure level, what lies under its start, and whether it is
// the second half of a sequence begun by a tap (a double tap, or a drag begun where a tap ended).
// Each tool states its own triggers (tools/*.ts); the table is those triggers in the order of the
// tool list (a tool may ask to go before another), read top to bottom, first match wins.
//
// Sequences are visible here: a tap that may be the first half of one is held back (it chooses no
// tool of its own), and checkGrammar refuses a trigger that would take such a tap itself: a tool
// acting on every first tap of another tool's double tap or tap-then-drag.
import type { Gesture } from './gestures/recognize.ts';
import type { Level } from './pressure.ts';
import type { Under } from './targets.ts';

export type PenEnd = 'tip' | 'eraser';

export interface StrokeFacts {
  readonly gesture: Gesture;
  readonly end: PenEnd;
  readonly level: Level;
  readonly under: ReadonlySet<Under>;
  /** The stroke closely follows a tap (sketch/sequences.ts): the second half of a sequence. */
  readonly afterTap: boolean;
}

/** Where a stroke meant for a trigger starts: on hair, on the scalp, at a cluster's end, in empty space. */
export type StartsOn = 'hair' | 'scalp' | 'cluster-end' | 'empty';

/** One way of choosing a tool. */
export interface Trigger {
  /** Gestures this trigger takes; 'any' takes every one. */
  readonly gestures: readonly Gesture[] | 'any';
  readonly end: PenEnd | 'any';
  readonly levels: readonly Level[];
  /** When set, this must be among what lies under the start. */
  readonly under?: Under;
  /**
   * 'tap': the stroke is the second half of a sequence begun by a tap of the same pen end just
   * before it, where it starts: a double tap when this trigger takes taps, a tap then drag when
   * it takes drags. The first tap is held back for it.
   */
  readonly after?: 'tap';
  /** Where such a stroke is meant to start (the help text says it; tests draw strokes there; a sequence's first tap lands there). */
  readonly startsOn: StartsOn;
  /** The trigger in words, for the README and the help overlay. */
  readonly says: string;
}

export interface GrammarRow<N extends string = string> extends Trigger {
  readonly tool: N;
}

/** What the grammar needs of a tool. */
export interface Triggered<N extends string = string> {
  readonly name: N;
  readonly when: readonly Trigger[];
  /** Where triggers overlap, this tool's go before the named tool's (otherwise the list's order decides). */
  readonly before?: string;
}

/** The tools in grammar order: the list's order, each tool with `before` moved in front of that tool. */
export function grammarOrder<T extends Triggered>(tools: readonly T[]): T[] {
  const names = new Set<string>();
  for (const t of tools) {
    if (names.has(t.name)) throw new Error(`tool ${t.name} is listed twice`);
    names.add(t.name);
  }
  const out = tools.filter((t) => t.before === undefined);
  for (const t of tools) {
    if (t.before === undefined) continue;
    const at = out.findIndex((o) => o.name === t.before);
    if (at < 0) throw new Error(`tool ${t.name} goes before ${t.before}, which is not in the list`);
    out.splice(at, 0, t);
  }
  return out;
}

/** The table: every trigger of every tool, in grammar order. */
export function grammarOf<N extends string>(tools: readonly Triggered<N>[]): GrammarRow<N>[] {
  return grammarOrder(tools).flatMap((t) => t.when.map((w) => ({ ...w, tool: t.name })));
}

export function rowMatches(row: Trigger, f: StrokeFacts): boolean {
  if (row.gestures !== 'any' && !row.gestures.includes(f.gesture)) return false;
  if (row.end !== 'any' && row.end !== f.end) return false;
  if (!row.levels.includes(f.level)) return false;
  if (row.under !== undefined && !f.under.has(row.under)) return false;
  if (row.after === 'tap' && !f.afterTap) return false;
  return true;
}

/** Whether what lies under a start fits where a trigger's strokes start (a sequence's first tap). */
const startsWhere = (startsOn: StartsOn, under: ReadonlySet<Under>): boolean =>
  startsOn === 'empty' ? under.has('nothing') : !under.has('nothing');

/** The sequence rows a tap with these facts may be the first half of. */
function sequencesStartedBy(f: StrokeFacts, table: readonly GrammarRow[]): GrammarRow[] {
  if (f.gesture !== 'tap') return [];
  return table.filter(
    (r) =>
      r.after === 'tap' &&
      (r.end === 'any' || r.end === f.end) &&
      r.levels.includes(f.level) &&
      startsWhere(r.startsOn, f.under),
  );
}

/**
 * The first row that matches the stroke, or null (the stroke does nothing). A tap that may begin
 * a sequence is held back: no plain row below that sequence's takes it (the next stroke may
 * complete it); a row that completes a sequence still does.
 */
export function chooseRow<N extends string>(f: StrokeFacts, table: readonly GrammarRow<N>[]): GrammarRow<N> | null {
  const held = sequencesStartedBy(f, table);
  let heldAbove = false;
  for (const row of table) {
    if (rowMatches(row, f)) return heldAbove && row.after !== 'tap' ? null : row;
    if (held.includes(row)) heldAbove = true;
  }
  return null;
}

/** Whether a tap with these facts is held back as the first half of a sequence. */
export const heldBack = (f: StrokeFacts, table: readonly GrammarRow[]): boolean =>
  chooseRow(f, table) === null && sequencesStartedBy(f, table).length > 0;

const overlap = <T>(a: readonly T[] | 'any', b: readonly T[] | 'any'): boolean =>
  a === 'any' || b === 'any' || a.some((x) => b.includes(x));

/**
 * What is wrong with a table, in words (empty: nothing): a trigger that takes a plain tap which
 * another tool's sequence begins with. Ranked above the sequence it would act on every first tap
 * of it (an eraser tap tool would shorten every copy's source); ranked below it would never see
 * the tap. Either way the person meant a sequence of its own: `after: 'tap'`.
 */
export function checkGrammar(table: readonly GrammarRow[]): string[] {
  const out: string[] = [];
  for (const seq of table) {
    if (seq.after !== 'tap') continue;
    for (const r of table) {
      if (r === seq || r.after === 'tap' || !overlap(r.gestures, ['tap'])) continue;
      if (!(r.end === 'any' || seq.end === 'any' || r.end === seq.end)) continue;
      if (!r.levels.some((l) => seq.levels.includes(l))) continue;
      if (r.under !== undefined && !startsWhere(seq.startsOn, new Set([r.under]))) continue;
      if (r.tool === seq.tool) continue;
      out.push(
        `${r.tool}: its trigger (${r.end} tap at level ${r.levels.join('/')}${r.under ? ` on ${r.under}` : ''}) is the first half of ${seq.tool}'s ${seq.gestures === 'any' || seq.gestures.includes('tap') ? 'double tap' : 'tap then drag'}; make it a sequence of its own (after: 'tap') or another gesture`,
      );
    }
  }
  return out;
}
