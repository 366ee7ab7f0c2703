// Curly braces on a grid of proportions, sizes and sample spacings, read by both versions of the
// recognizer (a stress test beside the random draws of the confusion table):
//   npx tsx scripts/brace-grid.ts
import { type Gesture, recognize } from '../src/core/sketch/gestures/recognize.ts';
import { bracePath, sampled } from '../test/support/legs.ts';

const counts: Record<1 | 2, Partial<Record<Gesture, number>>> = { 1: {}, 2: {} };
const failing = new Map<string, number>();
let n = 0;
for (const width of [0.15, 0.25, 0.35])
  for (const overshoot of [0, 0.5, 1])
    for (const bulge of [0, 0.35, 0.7])
      for (const cusp of [0.06, 0.2])
        for (const size of [40, 150, 500])
          for (const step of [2, 8, 20]) {
            const h = { width, overshoot, serif: 0.12, bulge, shoulder: 0.2, cusp, round: 8 };
            const stroke = sampled(bracePath(h, size, 0.3 * n), step, 0.7, n + 1);
            n++;
            for (const v of [1, 2] as const) {
              const g = recognize(stroke, v === 1 ? 'hooks-counted' : 'hooks-off');
              counts[v][g] = (counts[v][g] ?? 0) + 1;
              if (v === 2 && g === 'scribble') {
                const key = `bulge ${bulge}`;
                failing.set(key, (failing.get(key) ?? 0) + 1);
              }
            }
          }
console.log(`${n} braces`);
for (const v of [1, 2] as const) console.log(`version ${v}: ${JSON.stringify(counts[v])}`);
console.log(`version 2 scribbles by limb bulge: ${JSON.stringify(Object.fromEntries(failing))}`);
