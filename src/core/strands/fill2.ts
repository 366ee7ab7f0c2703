// Fill version 2 (issue 21): what a fill strand is when the hairstyle's fill says `version: 2`.
//
// A fill strand follows the clusters rooted near it (up to FILL_NEIGHBOURS within `reach`), each
// neighbour's control curve rebuilt in the fill root's frame: the steps the curve takes while it
// lies on the head are turned from the cluster's root normal to the fill root's (hair wraps with
// the head), the steps after it has left the head are only carried across (hanging hair hangs the
// same way). The strand is built step by step from its root, so a point pushed out of the head
// carries the rest of the strand with it: it slides over the head instead of jumping through it.
//
// - Partings: only neighbours whose curves leave their roots roughly the way the nearest one's does
//   are blended; the others drop out, so two locks parting to either side give fill that parts.
// - Length: each neighbour's end (its tip, or with strand cuts the cut edge on the fill root's side)
//   is a plane across its tip tangent; the strand ends where it meets the blended plane, looking
//   forward from the neighbours' mean length (reaching on along their tips by at most EXTEND_CM)
//   or back towards the root. Fill rooted below a cut line so ends at it, not a lock length below.
// - Pins: near a pinned cluster, a strand's offset from that cluster's curve shrinks linearly from
//   the root to within the cluster's radius at the pin and stays there: it goes into the tail.
// - Fade: a root outside the clusters around it (its distance outside the hull of their footprints
//   in its tangent plane) keeps less of its length, nothing at `fade` cm out; between clusters fill
//   is full. Pinned hair does not fade (it is gathered).
// - Sampling: a group's strands have points every 2 cm or closer along the longest of them.
//
// Only + - * / sqrt on data paths: the same bytes in every engine and on every thread.
import { DEFAULT_DENSITY } from '../hair/constants.ts';
import type { FillSetting, Hairstyle } from '../hair/hairstyle.ts';
import { fillShapingOf, NEW_FILL } from '../profile/profile.ts';
import { candidateCells, FILL_NEIGHBOURS, type FillLayout, type FillSource } from './fill.ts';
import type { FillRoots } from './fill-roots.ts';
import { FILL2_SPACING_CM, PIN_SHARE, pointsFor } from './fill2-shape.ts';
import { curveLength, extensionOf } from './fill2-sample.ts';

/** Defaults of the version 2 settings (cm). */
export const FILL2_REACH_CM = 7;
export const FILL2_FADE_CM = 3;
/** Fill with the version 2 shaping and its defaults: what new work starts with (the profile's). */
export const DEFAULT_FILL2: FillSetting = NEW_FILL;

/**
 * A neighbour's weight less this share of the nearest one's (version 1's cutoff, higher): at 0.15 a
 * third neighbour weighed 5% of a strand on average and cost a third of its shaping; the weights
 * still fall smoothly to nothing. Lengths come from end planes, so a far neighbour no longer holds
 * a strand up.
 */
export const FILL2_CUTOFF = 0.35;
/** Within this share of the reach a cluster counts fully in the hull; beyond, it fades out to the reach. */
const HULL_FULL = 0.7;
/** Most clusters within reach a root's hull looks at. */
const HULL_MAX = 64;

export interface Fill2Options {
  readonly reach: number;
  readonly fade: number;
}

const finiteIn = (v: number | undefined, lo: number, hi: number, dflt: number): number =>
  v === undefined || !Number.isFinite(v) ? dflt : Math.min(hi, Math.max(lo, v));

/** The version 2 settings of a hairstyle's fill, or null for the first shaping. */
export function fill2Of(style: Hairstyle): Fill2Options | null {
  const f = style.fill;
  if (!f || fillShapingOf(f) !== 'head-space') return null;
  return { reach: finiteIn(f.reach, 1, 20, FILL2_REACH_CM), fade: finiteIn(f.fade, 0, 50, FILL2_FADE_CM) };
}

/**
 * The numbers a version 2 layout depends on: fill density and settings, then id, root, radius,
 * density and whether it is pinned (pinned hair does not fade) of each cluster.
 */
export function layoutKey2(style: Hairstyle, opt: Fill2Options): Float64Array {
  const cs = style.clusters;
  const k = new Float64Array(4 + cs.length * 7);
  k.set([style.fill?.density ?? 0, 2, opt.reach, opt.fade]);
  cs.forEach((c, i) => {
    const p = c.points[0]!;
    k.set([c.id, p[0], p[1], p[2], c.radius, c.density, c.pins.length > 0 ? 1 : 0], 4 + 7 * i);
  });
  return k;
}

/**
 * At most how many points per strand a group needs: its strands are no longer than its longest
 * cluster and that one's extension, and one gathered into a tail is drawn out by at most the
 * reach and a point on the pin (fill2-shape.ts endsFill2). What a build's share is planned by,
 * before the strands' own lengths set the count (groupPointsOf).
 */
export function groupPoints2(
  lengths: ArrayLike<number>,
  pinned: ArrayLike<number>,
  deps: Int32Array,
  reach: number,
): number {
  let L = 0,
    pins = false;
  for (let j = 0; j < deps.length; j++) {
    L = Math.max(L, lengths[deps[j]!]!);
    if (pinned[deps[j]!]) pins = true;
  }
  return pointsFor(L + extensionOf(L) + (pins ? reach + FILL2_SPACING_CM : 0));
}

/** Every cluster's control-curve length, in style order. */
export const clusterLengths = (cs: readonly Pick<FillSource, 'points'>[]): Float64Array =>
  Float64Array.from(cs, (c) => curveLength(c.points));

// ---- layout -----------------------------------------------------------------------------

/**
 * What the version 2 layout reads of a hairstyle, as plain data (what a worker is sent for its
 * share): per cluster its root, radius, density and whether it is pinned; the fill's density and
 * settings.
 */
export interface LayoutInput2 {
  /** x, y, z, radius, density, pinned (1 or 0) per cluster. */
  readonly clusters: Float64Array;
  readonly density: number;
  readonly reach: number;
  readonly fade: number;
}

export function layoutInput2(style: Hairstyle, opt: Fill2Options): LayoutInput2 {
  const cs = style.clusters;
  const clusters = new Float64Array(6 * cs.length);
  cs.forEach((c, i) => {
    const p = c.points[0]!;
    clusters.set([p[0], p[1], p[2], c.radius, c.density, c.pins.length > 0 ? 1 : 0], 6 * i);
  });
  return { clusters, density: Math.min(1, Math.max(0, style.fill?.density ?? 0)), reach: opt.reach, fade: opt.fade };
}

/** The roots of a range of the pool that grow, with their clusters, weights and fades, in pool order. */
export interface KeptRoots {
  readonly root: Int32Array;
  readonly nb: Int32Array;
  readonly w: Float64Array;
  readonly fade: Float64Array;
}

/** What the layout of any range of the pool reads: per cluster its root, radius, density and pin, and the candidate cells. */
export interface Prepared2 {
  readonly cl: {
    cx: Float64Array;
    cy: Float64Array;
    cz: Float64Array;
    rad: Float64Array;
    cd: Float64Array;
    pinned: Uint8Array;
  };
  readonly cells: ReturnType<typeof candidateCells> | null;
  /** Roots ranked at or above this grow nowhere (too sparse beside the densest cluster). */
  readonly limit: number;
}

export function prepare2(input: LayoutInput2, pool: FillRoots): Prepared2 {
  const C = input.clusters;
  const nc = C.length / 6;
  const cx = new Float64Array(nc),
    cy = new Float64Array(nc),
    cz = new Float64Array(nc),
    rad = new Float64Array(nc),
    cd = new Float64Array(nc),
    pinned = new Uint8Array(nc);
  let maxDensity = 0;
  const roots: { points: [number, number, number][] }[] = [];
  for (let i = 0; i < nc; i++) {
    cx[i] = C[6 * i]!;
    cy[i] = C[6 * i + 1]!;
    cz[i] = C[6 * i + 2]!;
    rad[i] = C[6 * i + 3]!;
    cd[i] = C[6 * i + 4]!;
    pinned[i] = C[6 * i + 5]!;
    maxDensity = Math.max(maxDensity, cd[i]!);
    roots.push({ points: [[cx[i]!, cy[i]!, cz[i]!]] });
  }
  // the candidate cells read only cluster roots: the same from these plain roots as from the style
  const cells =
    pool.count === 0 || nc === 0
      ? null
      : candidateCells({ clusters: roots } as unknown as Hairstyle, pool, input.reach);
  return { cl: { cx, cy, cz, rad, cd, pinned }, cells, limit: (input.density * maxDensity) / DEFAULT_DENSITY };
}

/**
 * Where to split the pool so that [0, split) and [split, count) take about the same time to lay
 * out: a root that may grow costs about as much as it has clusters within reach, one too sparse
 * to grow next to nothing (the pool's order is spatial, so its halves by count can differ
 * twofold). Read from every few roots, before any cell is made, so that a worker can start at
 * once. Any split gives the same layout.
 */
export function splitRoots2(input: LayoutInput2, pool: FillRoots): number {
  const C = input.clusters;
  const nc = C.length / 6;
  if (pool.count === 0 || nc === 0) return pool.count >> 1;
  let maxDensity = 0;
  for (let i = 0; i < nc; i++) maxDensity = Math.max(maxDensity, C[6 * i + 4]!);
  const limit = (input.density * maxDensity) / DEFAULT_DENSITY;
  const R2 = input.reach * input.reach;
  // about 200,000 root-to-cluster tests at most, every 16th root at least
  const step = Math.max(16, Math.ceil((pool.count * nc) / 200_000));
  const P = pool.positions,
    ranks = pool.rank;
  const work = new Float64Array(Math.ceil(pool.count / step));
  let total = 0;
  for (let t = 0, s = 0; t < pool.count; t += step, s++) {
    let w = 0.2;
    if (ranks[t]! < limit) {
      w = 6;
      const x = P[3 * t]!,
        y = P[3 * t + 1]!,
        z = P[3 * t + 2]!;
      for (let i = 0; i < nc; i++) {
        const ax = C[6 * i]! - x,
          ay = C[6 * i + 1]! - y,
          az = C[6 * i + 2]! - z;
        if (ax * ax + ay * ay + az * az < R2) w++;
      }
    }
    work[s] = w;
    total += w;
  }
  let acc = 0;
  for (let s = 0; s < work.length; s++) {
    acc += work[s]!;
    if (acc >= total / 2) return Math.min(pool.count, (s + 1) * step);
  }
  return pool.count >> 1;
}

/** Keeps the growing roots of pool[from, to) (any thread gives the same: the same pool and input). */
export function keepRoots2(
  input: LayoutInput2,
  pool: FillRoots,
  from: number,
  to: number,
  prep: Prepared2 = prepare2(input, pool),
): KeptRoots {
  const K = FILL_NEIGHBOURS;
  if (!prep.cells || !(to > from))
    return { root: new Int32Array(0), nb: new Int32Array(0), w: new Float64Array(0), fade: new Float64Array(0) };
  const kept = scratch2(to - from);
  const n = assignRoots2(pool, from, to, prep.cells, prep.cl, input, prep.limit, kept);
  return {
    root: kept.root.slice(0, n),
    nb: kept.nb.slice(0, n * K),
    w: kept.w.slice(0, n * K),
    fade: kept.fade.slice(0, n),
  };
}

/** Assigns each pool root its clusters, its fade and keeps the roots that grow (version 2). */
export function fillLayout2(style: Hairstyle, pool: FillRoots, opt: Fill2Options): FillLayout {
  return groupRoots2([keepRoots2(layoutInput2(style, opt), pool, 0, pool.count)], style.clusters.length);
}

/**
 * The layout from kept roots (ranges of the pool in order): grouped by nearest cluster with a
 * counting sort, each group's roots in the pool's (space-filling) order, and each group's
 * clusters.
 */
export function groupRoots2(parts: readonly KeptRoots[], nc: number): FillLayout {
  const K = FILL_NEIGHBOURS;
  let n = 0;
  for (const p of parts) n += p.root.length;
  const counts = new Int32Array(nc + 1);
  for (const p of parts) for (let r = 0; r < p.root.length; r++) counts[p.nb[r * K]! + 1]!++;
  const starts = new Int32Array(nc + 1);
  for (let i = 1; i <= nc; i++) starts[i] = starts[i - 1]! + counts[i - 1]!;
  const at = starts.slice();
  const roots = new Int32Array(n),
    nb = new Int32Array(n * K),
    ww = new Float64Array(n * K),
    fade = new Float64Array(n);
  for (const p of parts)
    for (let r = 0; r < p.root.length; r++) {
      const o = at[p.nb[r * K]! + 1]!++;
      roots[o] = p.root[r]!;
      fade[o] = p.fade[r]!;
      for (let j = 0; j < K; j++) {
        nb[o * K + j] = p.nb[r * K + j]!;
        ww[o * K + j] = p.w[r * K + j]!;
      }
    }
  const groups: FillLayout['groups'][number][] = [];
  const seen = new Int32Array(nc).fill(-1);
  for (let i = 0; i < nc; i++) {
    const start = starts[i + 1]!,
      end = start + counts[i + 1]!;
    if (end <= start) continue;
    const deps: number[] = [];
    for (let q = start * K; q < end * K; q++) {
      const c = nb[q]!;
      if (c >= 0 && seen[c] !== i) {
        seen[c] = i;
        deps.push(c);
      }
    }
    deps.sort((a, b) => a - b);
    groups.push({ cluster: i, start, end, deps: Int32Array.from(deps) });
  }
  return { roots, nb, w: ww, fade, groups };
}

let kept2: { root: Int32Array; nb: Int32Array; w: Float64Array; fade: Float64Array } | null = null;
/** The layout's per-root scratch, kept between builds (as version 1's). */
function scratch2(n: number) {
  if (!kept2 || kept2.root.length < n)
    kept2 = {
      root: new Int32Array(n),
      nb: new Int32Array(n * FILL_NEIGHBOURS),
      w: new Float64Array(n * FILL_NEIGHBOURS),
      fade: new Float64Array(n),
    };
  return kept2;
}

// directions round the tangent plane the hull's support is taken in (cos, sin of k * 45 degrees):
// a distance outside is read at least cos 22.5 = 92% of what it is
const HULL_DIRECTIONS = 8;
const H = Math.SQRT1_2;
const HULL_DIRS = Float64Array.of(1, 0, H, H, 0, 1, -H, H, -1, 0, -H, -H, 0, -1, H, -H);
const hullA = new Float64Array(HULL_MAX),
  hullB = new Float64Array(HULL_MAX),
  hullC = new Float64Array(HULL_MAX);

/**
 * The hot loop of the layout: per pool root its three nearest clusters and weights (as version
 * 1, within the reach), and its fade: how far it lies outside the hull of the footprints of the
 * clusters within reach, in its tangent plane. That distance is max over directions u of
 * min over clusters of (p.u - radius), p the cluster's root seen from the fill root (its
 * tangent-plane direction at its 3D distance, which on a round head is about the distance over
 * the head). A cluster near the edge of reach counts as if farther out, fading in smoothly, so a
 * cluster coming into reach never makes the fade jump. Returns how many roots grow.
 */
function assignRoots2(
  pool: FillRoots,
  from: number,
  to: number,
  cells: ReturnType<typeof candidateCells>,
  cl: {
    cx: Float64Array;
    cy: Float64Array;
    cz: Float64Array;
    rad: Float64Array;
    cd: Float64Array;
    pinned: Uint8Array;
  },
  opt: Pick<LayoutInput2, 'density' | 'reach' | 'fade'>,
  limit: number,
  out: { root: Int32Array; nb: Int32Array; w: Float64Array; fade: Float64Array },
): number {
  const density = opt.density;
  const K = FILL_NEIGHBOURS;
  const { lx, ly, lz, dx, dy, dz, start, list } = cells;
  const { cx, cy, cz, rad, cd, pinned } = cl;
  const h = 1.5; // the cells' side (fill.ts LAYOUT_CELL_CM)
  const R = opt.reach,
    R2 = R * R,
    full = HULL_FULL * R,
    fade = opt.fade;
  // a cluster on its way out of reach counts this much farther out at the edge: past any fade
  const away = fade + 2 * R;
  const P = pool.positions,
    N = pool.normals,
    ranks = pool.rank;
  const weightOf = (d: number): number => {
    const f = 1 - d / R;
    return (f * f) / (d + 0.5);
  };
  let kept = 0,
    bestK = 0;
  for (let t = from; t < to; t++) {
    const rank = ranks[t]!;
    if (!(rank < limit)) continue;
    const x = P[3 * t]!,
      y = P[3 * t + 1]!,
      z = P[3 * t + 2]!;
    const nx = N[3 * t]!,
      ny = N[3 * t + 1]!,
      nz = N[3 * t + 2]!;
    // the tangent plane's axes: any unit vector across the normal, and normal x it
    let ux: number, uy: number, uz: number;
    if (Math.abs(nx) < 0.9) {
      const l = Math.sqrt(nz * nz + ny * ny);
      ux = 0;
      uy = nz / l;
      uz = -ny / l;
    } else {
      const l = Math.sqrt(nz * nz + nx * nx);
      ux = -nz / l;
      uy = 0;
      uz = nx / l;
    }
    const vx = ny * uz - nz * uy,
      vy = nz * ux - nx * uz,
      vz = nx * uy - ny * ux;
    const cell =
      Math.min(dx - 1, Math.floor((x - lx) / h)) +
      dx * (Math.min(dy - 1, Math.floor((y - ly) / h)) + dy * Math.min(dz - 1, Math.floor((z - lz) / h)));
    let i0 = -1,
      i1 = -1,
      i2 = -1,
      d0 = Infinity,
      d1 = Infinity,
      d2 = Infinity;
    let inside = false,
      m = 0,
      quads = 0;
    for (let e = start[cell]!, end = start[cell + 1]!; e < end; e++) {
      const i = list[e]!;
      const ax = cx[i]! - x,
        ay = cy[i]! - y,
        az = cz[i]! - z;
      const dd = ax * ax + ay * ay + az * az;
      if (!(dd < R2)) continue;
      const d = Math.sqrt(dd);
      if (d < rad[i]!) {
        inside = true;
        break;
      }
      if (d < d2) {
        if (d < d0) {
          i2 = i1;
          d2 = d1;
          i1 = i0;
          d1 = d0;
          i0 = i;
          d0 = d;
        } else if (d < d1) {
          i2 = i1;
          d2 = d1;
          i1 = i;
          d1 = d;
        } else {
          i2 = i;
          d2 = d;
        }
      }
      const a = ax * ux + ay * uy + az * uz,
        b = ax * vx + ay * vy + az * vz;
      if (d <= full) quads |= a >= 0 ? (b >= 0 ? 1 : 2) : b >= 0 ? 4 : 8;
      if (m < HULL_MAX) {
        hullA[m] = a;
        hullB[m] = b;
        hullC[m] = -rad[i]! + (d > full ? ((d - full) / (R - full)) * away : 0);
        m++;
      }
    }
    if (inside || i0 < 0) continue;
    const raw0 = weightOf(d0);
    const cut = FILL2_CUTOFF * raw0;
    const w0 = raw0 - cut;
    let w1 = i1 >= 0 ? weightOf(d1) - cut : 0,
      w2 = i2 >= 0 ? weightOf(d2) - cut : 0;
    if (!(w1 > 0)) {
      i1 = i2 = -1;
      w1 = w2 = 0;
    } else if (!(w2 > 0)) {
      i2 = -1;
      w2 = 0;
    }
    const sw = w0 + w1 + w2;
    let rho = (w0 / sw) * cd[i0]!;
    if (i1 >= 0) rho += (w1 / sw) * cd[i1]!;
    if (i2 >= 0) rho += (w2 / sw) * cd[i2]!;
    if (!(rank < (density * rho) / DEFAULT_DENSITY)) continue;
    // pinned neighbours gather the strand into their tail, which does not fade
    let pin = 0;
    if (pinned[i0]) pin += w0 / sw;
    if (i1 >= 0 && pinned[i1]) pin += w1 / sw;
    if (i2 >= 0 && pinned[i2]) pin += w2 / sw;
    const g = Math.min(1, pin / PIN_SHARE);
    // clusters on all four sides of the root: inside the hull, full length (most roots)
    let keep = 1;
    if (fade > 0 && quads !== 15 && g < 1) {
      // only a distance outside counts: a direction's search stops at a cluster below the best so
      // far, and the previous root's best direction (its neighbour in the pool's order) goes first
      let out = 0;
      for (let e = 0; e < 2 * HULL_DIRECTIONS; e += 2) {
        const k = (bestK + e) & (2 * HULL_DIRECTIONS - 1);
        const dxk = HULL_DIRS[k]!,
          dyk = HULL_DIRS[k + 1]!;
        let lo = Infinity;
        for (let j = 0; j < m; j++) {
          const v = hullA[j]! * dxk + hullB[j]! * dyk + hullC[j]!;
          if (v < lo) {
            lo = v;
            if (lo <= out) break;
          }
        }
        if (lo > out) {
          out = lo;
          bestK = k;
        }
      }
      if (out > 0) keep = out >= fade ? 0 : 1 - out / fade;
    }
    keep += g * (1 - keep);
    if (!(keep > 0)) continue;
    out.root[kept] = t;
    out.fade[kept] = keep;
    const o = kept * K;
    out.nb[o] = i0;
    out.nb[o + 1] = i1;
    out.nb[o + 2] = i2;
    out.w[o] = w0 / sw;
    out.w[o + 1] = i1 >= 0 ? w1 / sw : 0;
    out.w[o + 2] = i2 >= 0 ? w2 / sw : 0;
    kept++;
  }
  return kept;
}
