// A table of 65,536 unit vectors spread evenly over the sphere (a Fibonacci spiral). A random
// index into it is a random unit vector to within about a degree, for one 16-bit draw and no
// rejection loop: what the strand noise needs for 100,000 strands at interactive rates.
// Built with + - * / sqrt and our own sine and cosine, so it is the same in every engine.
import { sincos } from './trig.ts';

export const DIRECTION_BITS = 16;
export const DIRECTION_COUNT = 1 << DIRECTION_BITS;

let table: Float64Array | null = null;

/** xyz of DIRECTION_COUNT unit vectors. */
export function unitDirections(): Float64Array {
  if (table) return table;
  const n = DIRECTION_COUNT;
  const t = new Float64Array(n * 3);
  const golden = Math.PI * (3 - Math.sqrt(5));
  const sc = new Float64Array(2);
  for (let i = 0; i < n; i++) {
    const z = 1 - (2 * i + 1) / n;
    const r = Math.sqrt(Math.max(0, 1 - z * z));
    // reduce the angle first so the table does not depend on sincos range reduction for huge arguments
    const a = golden * i - 2 * Math.PI * Math.floor((golden * i) / (2 * Math.PI));
    sincos(a, sc);
    t[i * 3] = r * sc[1]!;
    t[i * 3 + 1] = r * sc[0]!;
    t[i * 3 + 2] = z;
  }
  table = t;
  return t;
}
