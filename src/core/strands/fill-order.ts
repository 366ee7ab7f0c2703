// The fill roots in space-filling (Morton) order. Dart throwing leaves the pool in random order over
// the head; sorted, the layout reads the roots one after another, each group's strands lie side
// by side and read the same few cells of the distance field and its near mask from cache, instead
// of a random cell of a field several times the cache's size.
import type { FillRoots } from './fill-pool-roots.ts';

/** The same roots, positions, normals and ranks, sorted by the Morton code of their position (ties by index). */
export function inSpatialOrder(pool: FillRoots): FillRoots {
  const order = mortonOrder(pool);
  const n = order.length,
    positions = new Float64Array(3 * n),
    normals = new Float64Array(3 * n),
    rank = new Float64Array(n);
  for (let t = 0; t < n; t++) {
    const r = order[t]!;
    for (let j = 0; j < 3; j++) {
      positions[3 * t + j] = pool.positions[3 * r + j]!;
      normals[3 * t + j] = pool.normals[3 * r + j]!;
    }
    rank[t] = pool.rank[r]!;
  }
  return { count: n, positions, normals, rank };
}

/** Spreads the low 10 bits of v to every third bit. */
function spread(v: number): number {
  let x = v & 0x3ff;
  x = (x | (x << 16)) & 0x030000ff;
  x = (x | (x << 8)) & 0x0300f00f;
  x = (x | (x << 4)) & 0x030c30c3;
  x = (x | (x << 2)) & 0x09249249;
  return x;
}

function mortonOrder(pool: FillRoots): Int32Array {
  const n = pool.count,
    P = pool.positions;
  let lx = Infinity,
    ly = Infinity,
    lz = Infinity,
    hx = -Infinity,
    hy = -Infinity,
    hz = -Infinity;
  for (let r = 0; r < n; r++) {
    lx = Math.min(lx, P[3 * r]!);
    ly = Math.min(ly, P[3 * r + 1]!);
    lz = Math.min(lz, P[3 * r + 2]!);
    hx = Math.max(hx, P[3 * r]!);
    hy = Math.max(hy, P[3 * r + 1]!);
    hz = Math.max(hz, P[3 * r + 2]!);
  }
  const s = 1023 / Math.max(hx - lx, hy - ly, hz - lz, 1e-9);
  // key = code * 2^20 + index: 30 + 20 bits, exact in a double, so one numeric sort orders both
  const SHIFT = 2 ** 20;
  if (n > SHIFT) throw new Error(`fill order: ${n} roots is more than ${SHIFT}`);
  const keys = new Float64Array(n);
  for (let r = 0; r < n; r++) {
    const code =
      spread(Math.floor((P[3 * r]! - lx) * s)) |
      (spread(Math.floor((P[3 * r + 1]! - ly) * s)) << 1) |
      (spread(Math.floor((P[3 * r + 2]! - lz) * s)) << 2);
    keys[r] = (code >>> 0) * SHIFT + r;
  }
  keys.sort();
  const order = new Int32Array(n);
  for (let i = 0; i < n; i++) order[i] = keys[i]! % SHIFT;
  return order;
}
