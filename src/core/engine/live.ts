// Live tools (density, paper Figure 12) act while the stroke is drawn, always against the style
// from before the stroke. The stroke is not recognized on every sample (that would cost the
// recognizer's time per sample): the one live tool whose trigger allows this pen end, level and
// start is applied to the stroke so far, and it decides itself whether there is anything to do
// (density counts full circles). At pen up the finished stroke goes through the grammar like any other.
import { chooseRow, type GrammarRow, type PenEnd } from '../sketch/grammar.ts';
import type { Gesture } from '../sketch/gestures/recognize.ts';
import type { Level } from '../sketch/pressure.ts';
import type { Under } from '../sketch/targets.ts';

/** Live tools follow every sample up to this many, then every LIVE_STRIDE-th (the result at pen up is exact). */
const LIVE_EVERY_SAMPLE = 2_000;
const LIVE_STRIDE = 32;

/** Whether a stroke of n samples gets a live preview at this sample. */
export const previewDue = (n: number): boolean => n <= LIVE_EVERY_SAMPLE || n % LIVE_STRIDE === 0;

/** The grammar row of the live tool this stroke would choose, or null when it could be another tool. */
export function liveRow<N extends string>(
  grammar: readonly GrammarRow<N>[],
  isLive: (tool: N) => boolean,
  end: PenEnd,
  level: Level,
  under: ReadonlySet<Under>,
): GrammarRow<N> | null {
  const rows = grammar.filter(
    (r) =>
      isLive(r.tool) &&
      r.gestures !== 'any' &&
      (r.end === 'any' || r.end === end) &&
      r.levels.includes(level) &&
      (r.under === undefined || under.has(r.under)),
  );
  if (rows.length !== 1) return null;
  const row = rows[0]!;
  // the colour row takes every stroke starting in empty space: then nothing is live
  const gesture = (row.gestures as readonly Gesture[])[0]!;
  return chooseRow({ gesture, end, level, under, afterTap: false }, grammar) === row ? row : null;
}
