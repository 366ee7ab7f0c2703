// THE stroke grammar: which tool a finished stroke asks for, from what the stroke is (gesture),
// which end of the pen drew it, its pressure level, what lies under its start, and whether it
// is the second tap of a double tap. One table, read top to bottom, first match wins; the README
// and the help overlay list the same rows (their `says` text).
import type { ToolName } from '../tools/tool.ts';
import type { Gesture } from './gestures/recognize.ts';
import type { Level } from './pressure.ts';

export type PenEnd = 'tip' | 'eraser';

/**
 * What lies under a stroke's start (several can hold at once):
 * 'cluster-end' within LENGTHEN_RADIUS_PX of a cluster's projected end, 'cluster' on a cluster
 * (level-1 pick), 'surface' on the model, 'nothing' when no hair or model is within
 * COLOUR_WHEEL_RADIUS_PX (30 px).
 */
export type Under = 'cluster-end' | 'cluster' | 'surface' | 'nothing';

export interface StrokeFacts {
  readonly gesture: Gesture;
  readonly end: PenEnd;
  readonly level: Level;
  readonly under: ReadonlySet<Under>;
  /** This stroke is a tap that follows another tap closely (a double tap). */
  readonly doubleTap: boolean;
}

export interface GrammarRow {
  readonly tool: ToolName;
  /** Gestures this row takes; 'any' takes every one. */
  readonly gestures: readonly Gesture[] | 'any';
  readonly end: PenEnd | 'any';
  readonly levels: readonly Level[];
  /** When set, this must be among what lies under the start. */
  readonly under?: Under;
  /** When set, the stroke must (true) or must not (false) be a double tap. */
  readonly doubleTap?: boolean;
  /** The row in words, for the README and the help overlay. */
  readonly says: string;
}

const ALL: readonly Level[] = [1, 2, 3];
const DRAW: readonly Gesture[] = ['smooth', 'straight'];

export const GRAMMAR: readonly GrammarRow[] = [
  {
    tool: 'colour',
    gestures: 'any',
    end: 'any',
    levels: ALL,
    under: 'nothing',
    says: 'any stroke with no hair or head within 30 px of its start: colour wheel (level 1 follows the cursor, 2-3 holds it still)',
  },
  {
    tool: 'hairpin',
    gestures: ['tap'],
    end: 'tip',
    levels: ALL,
    doubleTap: true,
    says: 'double tap with the tip on a cluster: pin its closest control point (on a pin: remove it)',
  },
  // an eraser stroke that bends a little still reads as a cut; the cut tool itself requires
  // that it crosses a cluster
  {
    tool: 'cut',
    gestures: ['straight', 'smooth'],
    end: 'eraser',
    levels: ALL,
    says: 'eraser, straight or smooth stroke across a cluster: cut (1 closest, 2 all down to the scalp, 3 remove clusters rooted under it)',
  },
  // a drifting circle can read as a twirl: with the eraser only circles mean something
  {
    tool: 'density',
    gestures: ['circle', 'twirl'],
    end: 'eraser',
    levels: ALL,
    says: 'eraser, circles (or a twirl): density +-0.05 per full circle (clockwise thickens)',
  },
  // and with the tip only twirls: a twirl that hardly advances reads as a circle
  // level 3 acts on the surface, as density's does: the clusters rooted under the start
  {
    tool: 'twist',
    gestures: ['twirl', 'circle'],
    end: 'tip',
    levels: ALL,
    says: 'tip, twirl (self-overlapping loops, or a circle): twist 15 degrees per overlap (1 closest, 2 all on the ray, 3 clusters rooted under the start)',
  },
  {
    tool: 'frizz',
    gestures: ['scribble'],
    end: 'tip',
    levels: ALL,
    says: 'tip, scribble: frizz by the scribble amplitude (1 closest, 2 all on the ray, 3 clusters rooted under the start)',
  },
  {
    tool: 'lengthen',
    gestures: DRAW,
    end: 'tip',
    levels: [1],
    under: 'cluster-end',
    says: "tip, level 1, smooth stroke from near a cluster's end: lengthen it along the stroke",
  },
  {
    tool: 'comb',
    gestures: DRAW,
    end: 'tip',
    levels: [1, 2],
    says: 'tip, level 1-2, smooth stroke: comb or curl (1 the closest cluster, 2 all on the ray)',
  },
  // not limited to strokes starting on the surface: implant itself says where to start instead
  {
    tool: 'implant',
    gestures: DRAW,
    end: 'tip',
    levels: [3],
    says: 'tip, level 3, smooth stroke from the head: implant a new cluster along it',
  },
];

export function rowMatches(row: GrammarRow, f: StrokeFacts): boolean {
  if (row.gestures !== 'any' && !row.gestures.includes(f.gesture)) return false;
  if (row.end !== 'any' && row.end !== f.end) return false;
  if (!row.levels.includes(f.level)) return false;
  if (row.under !== undefined && !f.under.has(row.under)) return false;
  if (row.doubleTap !== undefined && row.doubleTap !== f.doubleTap) return false;
  return true;
}

/** The first row that matches the stroke, or null (the stroke does nothing). */
export function chooseRow(f: StrokeFacts, table: readonly GrammarRow[] = GRAMMAR): GrammarRow | null {
  for (const row of table) if (rowMatches(row, f)) return row;
  return null;
}
