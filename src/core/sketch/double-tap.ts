// Double taps (paper, 4.6: a double tap pins): remembers a finished tap so the next one can be
// told apart as the second tap of a double tap.
import { followsTap, isDoubleTap } from './gestures/analysis.ts';
import type { Gesture } from './gestures/recognize.ts';
import type { Stroke } from './sample.ts';

export class TapTracker {
  private prev: { stroke: Stroke; end: number } | null = null;

  /** tapThenDrag: an eraser drag right after an eraser tap counts too (off for logs made before copying). */
  constructor(private readonly tapThenDrag = true) {}

  /**
   * Whether this finished stroke is the second tap of a double tap, or an eraser drag begun at
   * once where an eraser tap ended (copying); a first tap is remembered. Tip drags after a tap
   * stay plain strokes, as they always were.
   */
  next(gesture: Gesture, stroke: Stroke): boolean {
    const last = stroke.samples[stroke.samples.length - 1];
    const double =
      this.prev !== null &&
      (gesture === 'tap'
        ? isDoubleTap(this.prev.stroke, this.prev.end, stroke)
        : this.tapThenDrag && stroke.eraser && followsTap(this.prev.stroke, this.prev.end, stroke));
    this.prev = gesture === 'tap' && !double && last ? { stroke, end: last.t } : null;
    return double;
  }
}
