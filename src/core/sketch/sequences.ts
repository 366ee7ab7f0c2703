// Sequences of strokes (paper, 4.6: a double tap pins): remembers a finished tap so that the next
// stroke can be told apart as its second half: a second tap (a double tap) or a drag begun at
// once where the tap ended (a tap then drag: copying). Which drags count is the grammar's: the
// pen ends some trigger takes a drag after a tap with (copy: the eraser).
import { followsTap, isDoubleTap } from './gestures/analysis.ts';
import type { Gesture } from './gestures/recognize.ts';
import type { GrammarRow, PenEnd } from './grammar.ts';
import type { Stroke } from './sample.ts';

/** The pen ends whose drags may follow a tap as one sequence, from the grammar's triggers. */
export function dragAfterTapEnds(table: readonly GrammarRow[]): ReadonlySet<PenEnd> {
  const ends = new Set<PenEnd>();
  for (const r of table) {
    if (r.after !== 'tap' || (r.gestures !== 'any' && r.gestures.every((g) => g === 'tap'))) continue;
    if (r.end === 'any') {
      ends.add('tip');
      ends.add('eraser');
    } else ends.add(r.end);
  }
  return ends;
}

export class SequenceTracker {
  private prev: { stroke: Stroke; end: number } | null = null;

  /**
   * `dragEnds`: pen ends whose drags continue a tap (dragAfterTapEnds); none when the session's
   * profile has no tap-then-drag (logs made before copying).
   */
  constructor(private readonly dragEnds: ReadonlySet<PenEnd>) {}

  /**
   * Whether this finished stroke is the second half of a sequence begun by the tap before it;
   * a first tap is remembered. Other drags after a tap stay plain strokes.
   */
  next(gesture: Gesture, stroke: Stroke): boolean {
    const last = stroke.samples[stroke.samples.length - 1];
    const follows =
      this.prev !== null &&
      (gesture === 'tap'
        ? isDoubleTap(this.prev.stroke, this.prev.end, stroke)
        : this.dragEnds.has(stroke.eraser ? 'eraser' : 'tip') && followsTap(this.prev.stroke, this.prev.end, stroke));
    this.prev = gesture === 'tap' && !follows && last ? { stroke, end: last.t } : null;
    return follows;
  }
}
