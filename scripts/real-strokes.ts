// Reads recorded pen strokes (JSON from scripts/lasa-strokes.py) and prints, per shape, what each
// version of the recognizer reads them as. Kept apart from the synthetic strokes the thresholds
// were set on: run it to report, never to tune.
//   npx tsx scripts/real-strokes.ts [out/lasa-strokes.json]
import { readFileSync } from 'node:fs';
import { type Gesture, recognize } from '../src/core/sketch/gestures/recognize.ts';
import { profileOf } from '../src/core/profile/profile.ts';

type RecognizerVersion = 1 | 2;
const rulesOf = (recognizer: RecognizerVersion) =>
  profileOf({ level: 1, eraser: false, activeColour: [0, 0, 0], recognizer }).recognizer;
import type { Stroke } from '../src/core/sketch/sample.ts';
import { GESTURES } from '../test/support/confusion.ts';

interface Recorded {
  readonly shape: string;
  readonly demo: number;
  readonly samples: readonly { x: number; y: number; t: number }[];
}

const file = process.argv[2] ?? 'out/lasa-strokes.json';
const recorded: Recorded[] = JSON.parse(readFileSync(file, 'utf8'));
const toStroke = (r: Recorded): Stroke => ({
  eraser: false,
  level: 2,
  samples: r.samples.map((p) => ({ ...p, pressure: 0.5, pointerType: 'pen' as const, eraser: false })),
});

const shapes = [...new Set(recorded.map((r) => r.shape))];
const table = (version: RecognizerVersion): string[] => {
  const total = Object.fromEntries(GESTURES.map((g) => [g, 0])) as Record<Gesture, number>;
  const rows = shapes.map((shape) => {
    const row = Object.fromEntries(GESTURES.map((g) => [g, 0])) as Record<Gesture, number>;
    const of = recorded.filter((r) => r.shape === shape);
    for (const r of of) {
      const g = recognize(toStroke(r), rulesOf(version));
      row[g]++;
      total[g]++;
    }
    return `| ${shape} | ${of.length} | ${GESTURES.map((g) => row[g] || '.').join(' | ')} |`;
  });
  return [
    `| shape | strokes | ${GESTURES.join(' | ')} |`,
    `|---|---:|${GESTURES.map(() => '---:').join('|')}|`,
    ...rows,
    `| all | ${recorded.length} | ${GESTURES.map((g) => total[g] || '.').join(' | ')} |`,
  ];
};
for (const v of [1, 2] as const)
  console.log(`\nRecognizer version ${v}, ${recorded.length} strokes from ${file}\n\n${table(v).join('\n')}`);
