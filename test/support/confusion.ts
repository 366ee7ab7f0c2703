// The confusion table of the recognizer on synthetic, realistically noised strokes
// (printed by scripts/confusion.ts).
import { type Gesture, recognize } from '../../src/core/sketch/gestures/recognize.ts';
import { NEWEST_PROFILE, type RecognizerRules } from '../../src/core/profile/profile.ts';
import { COMB_SHAPES, type CombShape, SPEEDS, type Speed, type SynthKind, synthStrokes } from './synth.ts';

export const GESTURES: readonly Gesture[] = ['tap', 'straight', 'smooth', 'circle', 'twirl', 'scribble'];
/** Rows of the table: each gesture drawn as itself, then the combing family (braces, hooked S and waves). */
export const DRAWN: readonly SynthKind[] = [...GESTURES, 'comb'];
/** What each drawn kind should be read as. */
export const EXPECTED: Record<SynthKind, Gesture> = {
  tap: 'tap',
  straight: 'straight',
  smooth: 'smooth',
  circle: 'circle',
  twirl: 'twirl',
  scribble: 'scribble',
  comb: 'smooth',
};

export interface Confusion {
  readonly counts: Record<SynthKind, Record<Gesture, number>>;
  readonly accuracy: Record<SynthKind, number>;
  readonly perKind: number;
}

const emptyRow = (): Record<Gesture, number> =>
  Object.fromEntries(GESTURES.map((g) => [g, 0])) as Record<Gesture, number>;

/** Recognize perKind strokes of each drawn kind (seeds seed, seed+1, ... per kind). */
export function confusion(
  perKind: number,
  seed: number,
  noise = 1,
  rules: RecognizerRules = NEWEST_PROFILE.recognizer,
  drawn: readonly SynthKind[] = DRAWN,
): Confusion {
  const counts = {} as Record<SynthKind, Record<Gesture, number>>;
  const accuracy = {} as Record<SynthKind, number>;
  drawn.forEach((kind, k) => {
    const row = emptyRow();
    for (const s of synthStrokes(kind, perKind, seed + k, { noise })) row[recognize(s, rules)]++;
    counts[kind] = row;
    accuracy[kind] = row[EXPECTED[kind]] / perKind;
  });
  return { counts, accuracy, perKind };
}

export interface CombCell {
  readonly shape: CombShape;
  readonly speed: Speed;
  readonly row: Record<Gesture, number>;
}

/** The combing family by shape and speed: perCell strokes in each, all sizes. */
export function combConfusion(
  perCell: number,
  seed: number,
  noise = 1,
  rules: RecognizerRules = NEWEST_PROFILE.recognizer,
): CombCell[] {
  const cells: CombCell[] = [];
  for (const [i, shape] of COMB_SHAPES.entries())
    for (const [j, speed] of SPEEDS.entries()) {
      const row = emptyRow();
      for (const s of synthStrokes('comb', perCell, seed + 10 * i + j, { noise, comb: shape, speed }))
        row[recognize(s, rules)]++;
      cells.push({ shape, speed, row });
    }
  return cells;
}

const cell = (n: number, of: number): string => (n === 0 ? '.' : `${n} (${((100 * n) / of).toFixed(1)}%)`);

/** A Markdown table: rows = drawn kind, columns = recognized gesture, "count (percent)". */
export function formatConfusion(c: Confusion): string {
  const head = `| drawn \\ recognized | ${GESTURES.join(' | ')} | accuracy |`;
  const rule = `|---|${GESTURES.map(() => '---:').join('|')}|---:|`;
  const rows = (Object.keys(c.counts) as SynthKind[]).map((d) => {
    const name = d === EXPECTED[d] ? d : `${d} (as ${EXPECTED[d]})`;
    const cells = GESTURES.map((g) => cell(c.counts[d][g], c.perKind));
    return `| ${name} | ${cells.join(' | ')} | ${(100 * c.accuracy[d]).toFixed(1)}% |`;
  });
  return [head, rule, ...rows].join('\n');
}

/** The combing family's table: one row per shape and speed, and the share read as smooth. */
export function formatComb(cells: readonly CombCell[]): string {
  const head = `| shape | speed | ${GESTURES.join(' | ')} | smooth |`;
  const rule = `|---|---|${GESTURES.map(() => '---:').join('|')}|---:|`;
  const rows = cells.map((c) => {
    const n = Object.values(c.row).reduce((a, b) => a + b, 0);
    const cells = GESTURES.map((g) => cell(c.row[g], n));
    return `| ${c.shape} | ${c.speed} | ${cells.join(' | ')} | ${((100 * c.row.smooth) / n).toFixed(1)}% |`;
  });
  return [head, rule, ...rows].join('\n');
}
