// Prints the recognizer's confusion table on synthetic strokes:
//   npx tsx scripts/confusion.ts [perKind=200] [seed=2026] [noise=1]
import { confusion, formatConfusion } from '../test/support/confusion.ts';
const perKind = Number(process.argv[2] ?? 200);
const seed = Number(process.argv[3] ?? 2026);
const noise = Number(process.argv[4] ?? 1);
console.log(`${perKind} strokes per kind, seed ${seed}, noise ${noise}\n`);
console.log(formatConfusion(confusion(perKind, seed, noise)));
