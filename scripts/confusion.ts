// Prints the recognizer's confusion table on synthetic strokes, and the combing family by shape and speed:
//   npx tsx scripts/confusion.ts [perKind=200] [seed=2026] [noise=1] [recognizer version=2]
import { combConfusion, confusion, formatComb, formatConfusion } from '../test/support/confusion.ts';
import { profileOf } from '../src/core/profile/profile.ts';
const perKind = Number(process.argv[2] ?? 200);
const seed = Number(process.argv[3] ?? 2026);
const noise = Number(process.argv[4] ?? 1);
const version = Number(process.argv[5] ?? 2) as 1 | 2;
// the recognizer a log naming this version reads strokes with
const rules = profileOf({ level: 1, eraser: false, activeColour: [0, 0, 0], recognizer: version }).recognizer;
console.log(`${perKind} strokes per kind, seed ${seed}, noise ${noise}, recognizer version ${version}\n`);
console.log(formatConfusion(confusion(perKind, seed, noise, rules)));
console.log(`\nCombing family, ${Math.round(perKind / 3)} strokes per shape and speed\n`);
console.log(formatComb(combConfusion(Math.round(perKind / 3), seed + 100, noise, rules)));
