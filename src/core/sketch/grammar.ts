// The stroke grammar: which tool a finished stroke asks for, from what the stroke is (gesture),
// which end of the pen drew it, its pressure level, what lies under its start, and whether it
// is the second tap of a double tap. Each tool states its own triggers (tools/*.ts); the table
// is those triggers ordered by the tools' precedence, read top to bottom, first match wins.
import type { Gesture } from './gestures/recognize.ts';
import type { Level } from './pressure.ts';
import type { Under } from './targets.ts';

export type PenEnd = 'tip' | 'eraser';

export interface StrokeFacts {
  readonly gesture: Gesture;
  readonly end: PenEnd;
  readonly level: Level;
  readonly under: ReadonlySet<Under>;
  /** This stroke is a tap that follows another tap closely (a double tap). */
  readonly doubleTap: boolean;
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
  /** When set, the stroke must (true) or must not (false) be a double tap. */
  readonly doubleTap?: boolean;
  /** Where such a stroke is meant to start (the help text says it; tests draw strokes there). */
  readonly startsOn: StartsOn;
  /** The trigger in words, for the README and the help overlay. */
  readonly says: string;
}

export interface GrammarRow<N extends string = string> extends Trigger {
  readonly tool: N;
  readonly precedence: number;
}

/** What the grammar needs of a tool. */
export interface Triggered<N extends string = string> {
  readonly name: N;
  /** Lower goes first where triggers overlap. */
  readonly precedence: number;
  readonly when: readonly Trigger[];
}

/** The table: every trigger of every tool, by precedence (ties keep the list's order). */
export function grammarOf<N extends string>(tools: readonly Triggered<N>[]): GrammarRow<N>[] {
  const rows = tools.flatMap((t) => t.when.map((w) => ({ ...w, tool: t.name, precedence: t.precedence })));
  return rows.sort((a, b) => a.precedence - b.precedence);
}

export function rowMatches(row: Trigger, f: StrokeFacts): boolean {
  if (row.gestures !== 'any' && !row.gestures.includes(f.gesture)) return false;
  if (row.end !== 'any' && row.end !== f.end) return false;
  if (!row.levels.includes(f.level)) return false;
  if (row.under !== undefined && !f.under.has(row.under)) return false;
  if (row.doubleTap !== undefined && row.doubleTap !== f.doubleTap) return false;
  return true;
}

/** The first row that matches the stroke, or null (the stroke does nothing). */
export function chooseRow<N extends string>(f: StrokeFacts, table: readonly GrammarRow<N>[]): GrammarRow<N> | null {
  for (const row of table) if (rowMatches(row, f)) return row;
  return null;
}
