// A cluster's strand cuts (Cluster.strandLengths) and the layout of its strand roots on its
// footprint: which strand is where round the root, so a cut edge can be carried to a copy or a
// mirror twin (the same hair, cut the same way) and fill can follow the cut beside it.
// Only + - * / and sqrt: the same bytes in every engine.
import { strandCount } from './cluster.ts';
import { MAX_STRANDS } from './constants.ts';
import { createRandom } from '../math/random.ts';

/** The fraction strand s keeps (1 past the end of the list or with no list). */
export const lengthOf = (lengths: readonly number[] | undefined, s: number): number =>
  lengths !== undefined && s < lengths.length ? lengths[s]! : 1;

/** The root plane's axes generation spreads roots in (generate.ts): u any unit vector across n, v = n x u. */
export function rootAxes(normal: readonly [number, number, number]): Float64Array {
  let nx = normal[0],
    ny = normal[1],
    nz = normal[2];
  let nl = Math.sqrt(nx * nx + ny * ny + nz * nz);
  if (!(nl > 1e-12)) {
    nx = 0;
    ny = 1;
    nz = 0;
    nl = 1;
  }
  nx /= nl;
  ny /= nl;
  nz /= nl;
  let ux: number, uy: number, uz: number;
  if (Math.abs(nx) < 0.9) {
    ux = 0;
    uy = nz;
    uz = -ny;
  } else {
    ux = -nz;
    uy = 0;
    uz = nx;
  }
  const ul = Math.sqrt(ux * ux + uy * uy + uz * uz);
  ux /= ul;
  uy /= ul;
  uz /= ul;
  return Float64Array.of(ux, uy, uz, ny * uz - nz * uy, nz * ux - nx * uz, nx * uy - ny * ux);
}

/** Where generation puts the roots of the first `count` strands in the unit disc (a along u, b along v). */
export function rootDisc(seed: number, count: number): Float64Array {
  const rng = createRandom(seed >>> 0);
  const out = new Float64Array(count * 2);
  for (let s = 0; s < count; s++) {
    let a: number, b: number;
    do {
      a = 2 * rng.next() - 1;
      b = 2 * rng.next() - 1;
    } while (a * a + b * b > 1);
    out[2 * s] = a;
    out[2 * s + 1] = b;
  }
  return out;
}

/** Sectors round a cluster's root in which its edge lengths are kept for fill strands. */
export const RIM_SECTORS = 16;

/** A monotone stand-in for the angle of (a, b), 0..4 (no trigonometry: the same in every engine). */
export function diamondAngle(a: number, b: number): number {
  const s = Math.abs(a) + Math.abs(b);
  if (!(s > 0)) return 0;
  if (b >= 0) return a >= 0 ? b / s : 1 - a / s;
  return a < 0 ? 2 - b / s : 3 + a / s;
}

export const sectorOf = (a: number, b: number): number =>
  Math.min(RIM_SECTORS - 1, Math.floor((diamondAngle(a, b) * RIM_SECTORS) / 4));

/**
 * The length a fill strand beside the cluster takes, per sector round its root: the mean
 * fraction of the cluster's strands rooted in the outer half of the disc in that sector (the
 * whole cluster's mean where a sector has none). Null when the cluster has no cut strands.
 */
export function rimLengths(c: {
  readonly seed: number;
  readonly strandLengths?: readonly number[];
  readonly density: number;
}): Float64Array | null {
  const L = c.strandLengths;
  if (!L || L.length === 0) return null;
  const count = Math.max(1, strandCount(c.density));
  const disc = rootDisc(c.seed, count);
  const sum = new Float64Array(RIM_SECTORS),
    num = new Float64Array(RIM_SECTORS);
  let all = 0;
  for (let s = 0; s < count; s++) {
    const a = disc[2 * s]!,
      b = disc[2 * s + 1]!;
    const f = lengthOf(L, s);
    all += f;
    if (a * a + b * b < 0.25) continue;
    const k = sectorOf(a, b);
    sum[k]! += f;
    num[k]!++;
  }
  const mean = all / count;
  const out = new Float64Array(RIM_SECTORS);
  for (let k = 0; k < RIM_SECTORS; k++) out[k] = num[k]! > 0 ? sum[k]! / num[k]! : mean;
  return out;
}

/**
 * Strand lengths for a cluster made from `src` with another seed or frame (a copy, a mirror
 * image): each of dst's strands takes the length of src's strand rooted nearest it once src's
 * root offsets are carried into dst's frame by `turn` (a direction map), so the cut edge keeps
 * its shape. Undefined when src has no cut strands.
 */
export function carriedLengths(
  src: {
    readonly seed: number;
    readonly rootNormal: readonly [number, number, number];
    readonly strandLengths?: readonly number[];
  },
  dst: { readonly seed: number; readonly rootNormal: readonly [number, number, number] },
  turn: (v: readonly [number, number, number]) => readonly [number, number, number],
): number[] | undefined {
  const L = src.strandLengths;
  if (!L || L.length === 0) return undefined;
  const from = rootDisc(src.seed, MAX_STRANDS),
    to = rootDisc(dst.seed, MAX_STRANDS);
  const su = rootAxes(src.rootNormal),
    du = rootAxes(dst.rootNormal);
  const mapped = new Float64Array(MAX_STRANDS * 2);
  for (let s = 0; s < MAX_STRANDS; s++) {
    const a = from[2 * s]!,
      b = from[2 * s + 1]!;
    const w = turn([a * su[0]! + b * su[3]!, a * su[1]! + b * su[4]!, a * su[2]! + b * su[5]!]);
    mapped[2 * s] = w[0] * du[0]! + w[1] * du[1]! + w[2] * du[2]!;
    mapped[2 * s + 1] = w[0] * du[3]! + w[1] * du[4]! + w[2] * du[5]!;
  }
  const out = new Array<number>(MAX_STRANDS);
  for (let s = 0; s < MAX_STRANDS; s++) {
    const a = to[2 * s]!,
      b = to[2 * s + 1]!;
    let best = 0,
      bestD = Infinity;
    for (let t = 0; t < MAX_STRANDS; t++) {
      const dx = mapped[2 * t]! - a,
        dy = mapped[2 * t + 1]! - b;
      const d = dx * dx + dy * dy;
      if (d < bestD) {
        bestD = d;
        best = t;
      }
    }
    out[s] = lengthOf(L, best);
  }
  return out;
}
