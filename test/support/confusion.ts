// The confusion table of the recognizer on synthetic, realistically noised strokes
// (printed by scripts/confusion.ts).
import { recognize, type Gesture } from '../../src/core/sketch/gestures/recognize.ts';
import { synthStrokes } from './synth.ts';

export const GESTURES: readonly Gesture[] = ['tap', 'straight', 'smooth', 'circle', 'twirl', 'scribble'];

export interface Confusion {
  readonly counts: Record<Gesture, Record<Gesture, number>>;
  readonly accuracy: Record<Gesture, number>;
  readonly perKind: number;
}

/** Recognize perKind strokes of each kind (seeds seed, seed+1, ... per kind). */
export function confusion(perKind: number, seed: number, noise = 1): Confusion {
  const counts = {} as Record<Gesture, Record<Gesture, number>>;
  const accuracy = {} as Record<Gesture, number>;
  GESTURES.forEach((drawn, k) => {
    const row = Object.fromEntries(GESTURES.map((g) => [g, 0])) as Record<Gesture, number>;
    for (const s of synthStrokes(drawn, perKind, seed + k, { noise })) row[recognize(s)]++;
    counts[drawn] = row;
    accuracy[drawn] = row[drawn] / perKind;
  });
  return { counts, accuracy, perKind };
}

/** A Markdown table: rows = drawn kind, columns = recognized gesture, "count (percent)". */
export function formatConfusion(c: Confusion): string {
  const head = `| drawn \\ recognized | ${GESTURES.join(' | ')} | accuracy |`;
  const rule = `|---|${GESTURES.map(() => '---:').join('|')}|---:|`;
  const rows = GESTURES.map((d) => {
    const cells = GESTURES.map((g) => {
      const n = c.counts[d][g];
      return n === 0 ? '.' : `${n} (${((100 * n) / c.perKind).toFixed(1)}%)`;
    });
    return `| ${d} | ${cells.join(' | ')} | ${(100 * c.accuracy[d]).toFixed(1)}% |`;
  });
  return [head, rule, ...rows].join('\n');
}
