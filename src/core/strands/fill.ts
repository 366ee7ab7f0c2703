// Fill strands (issue 10, part 2): hair grown between the clusters. Every fill root (blue noise,
// fill-roots.ts) takes up to FILL_NEIGHBOURS clusters rooted within FILL_REACH_CM, weighted by
// distance, and follows their control curves in its own root frame: while a curve lies on the
// head it is turned from its root normal to the fill root's (so hair wraps with the head), once it
// has left the head it is only carried across (so hanging hair hangs). Length (cuts show), twist, frizz and colour are
// blended; the strand is kept out of the head with the distance field. Roots inside a cluster's
// footprint grow nothing: the cluster's own strands are there. On a sphere the turn is exact (a
// curve lying on the shell stays on it); the turn fades by the curve's distance from the head.
//
// Strands are grouped by their nearest cluster (the renderer draws a group like a cluster, in
// that cluster's colour); a group's strands all have that cluster's number of points.
import { DEFAULT_DENSITY } from '../hair/constants.ts';
import type { Cluster } from '../hair/cluster.ts';
import type { Hairstyle } from '../hair/hairstyle.ts';
import { unitDirections } from '../math/directions.ts';
import type { DistanceField } from '../surface/distance-field.ts';
import type { FillRoots } from './fill-roots.ts';
import type { Sampled } from './fill-sample.ts';
import { GridDistanceField } from '../surface/distance-field.ts';
import { STRAND_MARGIN_CM } from './generate.ts';
import { nearMask } from './near-mask.ts';
import { trimStrand } from './strand-length.ts';
import { sectorOf } from '../hair/strand-lengths.ts';

/** Clusters rooted farther than this from a fill root (cm) do not shape it. */
export const FILL_REACH_CM = 7;
/** At most this many clusters shape one fill strand (the nearest; fillLayout keeps them in three locals). */
export const FILL_NEIGHBOURS = 3;
/**
 * A neighbour's weight less this fraction of the nearest one's (never below zero): the third
 * nearest often weighs a tenth of the nearest, costs as much to shape and makes every edit reach
 * farther; with the cutoff it fades out smoothly instead. (0.25 let the bob's nape fill hang past
 * its 3 cm bound below the cut.)
 */
export const FILL_CUTOFF = 0.15;
export { FILL_BEND_CM, FILL_LIFT_CM } from './fill-bend.ts';
/** How far a frizzy fill strand may wander from its blended curve (cm), as a cluster's radius. */
const FRIZZ_RADIUS_CM = 1;

/** The strands of one group: a ClusterStrands (clusterId is minus the nearest cluster's id) with colours. */
export interface FillGroup {
  readonly clusterId: number;
  /** The cluster the group's roots are nearest to. */
  readonly sourceId: number;
  readonly strandCount: number;
  readonly pointsPerStrand: number;
  readonly positions: Float32Array;
  /** Linear RGB per strand, blended from its clusters. */
  readonly colours: Float32Array;
}

/** Which clusters shape which root: the part of a fill that changes only when roots or densities do. */
export interface FillLayout {
  /** Pool indices of the growing roots, grouped by nearest cluster. */
  readonly roots: Int32Array;
  /** FILL_NEIGHBOURS cluster indices (into style.clusters) per root, -1 for none; nearest first. */
  readonly nb: Int32Array;
  /** Normalized weights matching nb. */
  readonly w: Float64Array;
  /** Fill version 2: per root, the share of its length a strand keeps beyond the outermost clusters (fill2.ts). */
  readonly fade?: Float64Array;
  /** Per group: index of the nearest cluster, its range in roots and the clusters its strands depend on. */
  readonly groups: readonly {
    readonly cluster: number;
    readonly start: number;
    readonly end: number;
    readonly deps: Int32Array;
  }[];
}

/** The numbers the layout depends on: fill density, then id, root, radius and density of each cluster. */
export function layoutKey(style: Hairstyle): Float64Array {
  const cs = style.clusters;
  const k = new Float64Array(1 + cs.length * 6);
  k[0] = style.fill?.density ?? 0;
  cs.forEach((c, i) => {
    const p = c.points[0]!;
    k.set([c.id, p[0], p[1], p[2], c.radius, c.density], 1 + 6 * i);
  });
  return k;
}

const weightOf = (d: number): number => {
  const f = 1 - d / FILL_REACH_CM;
  return (f * f) / (d + 0.5);
};

/** Side of the cells the layout lists candidate clusters in (cm). */
const LAYOUT_CELL_CM = 1.5;

/**
 * Per cell of a grid over the pool roots: the clusters rooted within reach of some point of the
 * cell, in index order (CSR: list[start[c] .. start[c + 1])). A root then tests only those, about a
 * quarter of a full head's clusters, instead of every cluster in 2 x 2 x 2 cells of twice the reach.
 */
export function candidateCells(style: Hairstyle, pool: FillRoots, reach: number = FILL_REACH_CM) {
  const cs = style.clusters;
  const P = pool.positions;
  let lx = Infinity,
    ly = Infinity,
    lz = Infinity,
    hx = -Infinity,
    hy = -Infinity,
    hz = -Infinity;
  for (let r = 0; r < pool.count; r++) {
    const x = P[3 * r]!,
      y = P[3 * r + 1]!,
      z = P[3 * r + 2]!;
    if (x < lx) lx = x;
    if (y < ly) ly = y;
    if (z < lz) lz = z;
    if (x > hx) hx = x;
    if (y > hy) hy = y;
    if (z > hz) hz = z;
  }
  const h = LAYOUT_CELL_CM;
  const dx = Math.max(1, Math.floor((hx - lx) / h) + 1),
    dy = Math.max(1, Math.floor((hy - ly) / h) + 1),
    dz = Math.max(1, Math.floor((hz - lz) / h) + 1);
  const cells = dx * dy * dz;
  const count = new Int32Array(cells + 1);
  const reach2 = reach * reach;
  // each cluster visits the cells of its reach box; a cell takes it when its box is within reach
  const visit = (i: number, add: (cell: number) => void): void => {
    const p = cs[i]!.points[0]!;
    const x0 = Math.max(0, Math.floor((p[0] - reach - lx) / h)),
      x1 = Math.min(dx - 1, Math.floor((p[0] + reach - lx) / h));
    const y0 = Math.max(0, Math.floor((p[1] - reach - ly) / h)),
      y1 = Math.min(dy - 1, Math.floor((p[1] + reach - ly) / h));
    const z0 = Math.max(0, Math.floor((p[2] - reach - lz) / h)),
      z1 = Math.min(dz - 1, Math.floor((p[2] + reach - lz) / h));
    for (let ez = z0; ez <= z1; ez++) {
      const bz = lz + ez * h;
      const qz = p[2] < bz ? bz - p[2] : p[2] > bz + h ? p[2] - bz - h : 0;
      for (let ey = y0; ey <= y1; ey++) {
        const by = ly + ey * h;
        const qy = p[1] < by ? by - p[1] : p[1] > by + h ? p[1] - by - h : 0;
        for (let ex = x0; ex <= x1; ex++) {
          const bx = lx + ex * h;
          const qx = p[0] < bx ? bx - p[0] : p[0] > bx + h ? p[0] - bx - h : 0;
          // a little slack: rounding must never drop a cluster a root of the cell can reach
          if (qx * qx + qy * qy + qz * qz < reach2 + 1e-6) add(ex + dx * (ey + dy * ez));
        }
      }
    }
  };
  for (let i = 0; i < cs.length; i++) visit(i, (c) => count[c + 1]!++);
  const start = new Int32Array(cells + 1);
  for (let c = 0; c < cells; c++) start[c + 1] = start[c]! + count[c + 1]!;
  const list = new Int32Array(start[cells]!);
  const at = start.slice(0, cells);
  for (let i = 0; i < cs.length; i++) visit(i, (c) => (list[at[c]!++] = i));
  return { lx, ly, lz, dx, dy, dz, start, list };
}

/** Assigns each pool root its clusters and keeps the roots the local density lets grow. */
export function fillLayout(style: Hairstyle, pool: FillRoots): FillLayout {
  const cs = style.clusters;
  const K = FILL_NEIGHBOURS;
  const density = Math.min(1, Math.max(0, style.fill?.density ?? 0));
  let maxDensity = 0;
  const nc = cs.length;
  // cluster roots, radii and densities in flat arrays
  const cx = new Float64Array(nc),
    cy = new Float64Array(nc),
    cz = new Float64Array(nc),
    rad = new Float64Array(nc),
    cd = new Float64Array(nc);
  for (let i = 0; i < nc; i++) {
    const c = cs[i]!;
    const p = c.points[0]!;
    cx[i] = p[0];
    cy[i] = p[1];
    cz[i] = p[2];
    rad[i] = c.radius;
    cd[i] = c.density;
    maxDensity = Math.max(maxDensity, c.density);
  }
  if (pool.count === 0 || nc === 0)
    return { roots: new Int32Array(0), nb: new Int32Array(0), w: new Float64Array(0), groups: [] };
  const cells = candidateCells(style, pool);
  const limit = (density * maxDensity) / DEFAULT_DENSITY;
  const { keptRoot, keptNb, keptW } = keptScratch(pool.count);
  // the pool is in space-filling order, so each group's strands lie side by side (fill-order.ts)
  const kept = assignRoots(pool, cells, { cx, cy, cz, rad, cd }, density, limit, keptRoot, keptNb, keptW);
  // counting sort by nearest cluster
  const n = kept;
  const counts = new Int32Array(nc + 1);
  for (let r = 0; r < n; r++) counts[keptNb[r * K]! + 1]!++;
  const starts = new Int32Array(nc + 1);
  for (let i = 1; i <= nc; i++) starts[i] = starts[i - 1]! + counts[i - 1]!;
  const fillAt = starts.slice();
  const roots = new Int32Array(n),
    nb = new Int32Array(n * K),
    ww = new Float64Array(n * K);
  for (let r = 0; r < n; r++) {
    const g = keptNb[r * K]!;
    const o = fillAt[g + 1]!++;
    roots[o] = keptRoot[r]!;
    for (let j = 0; j < K; j++) {
      nb[o * K + j] = keptNb[r * K + j]!;
      ww[o * K + j] = keptW[r * K + j]!;
    }
  }
  const groups: FillLayout['groups'][number][] = [];
  const seen = new Int32Array(nc).fill(-1);
  for (let i = 0; i < nc; i++) {
    const start = starts[i + 1]!,
      end = start + counts[i + 1]!;
    if (end <= start) continue;
    // the clusters the group's strands depend on, in index order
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
  return { roots, nb, w: ww, groups };
}

// The layout's per-root scratch (5 MB for a full head), kept between builds: fresh buffers of that
// size cost more in page faults and zeroing than the loop that fills them.
let keptBuffers: { keptRoot: Int32Array; keptNb: Int32Array; keptW: Float64Array } | null = null;
function keptScratch(n: number) {
  if (!keptBuffers || keptBuffers.keptRoot.length < n)
    keptBuffers = {
      keptRoot: new Int32Array(n),
      keptNb: new Int32Array(n * FILL_NEIGHBOURS),
      keptW: new Float64Array(n * FILL_NEIGHBOURS),
    };
  return keptBuffers;
}

/**
 * The hot loop of fillLayout on its own (a function of its own is optimized whole, not entered
 * mid-loop and dropped at its end on every build): each root of the pool that its rank lets grow
 * gets its three nearest clusters and weights in keptRoot / keptNb / keptW; returns how many.
 */
function assignRoots(
  pool: FillRoots,
  cells: ReturnType<typeof candidateCells>,
  cl: { cx: Float64Array; cy: Float64Array; cz: Float64Array; rad: Float64Array; cd: Float64Array },
  density: number,
  limit: number,
  keptRoot: Int32Array,
  keptNb: Int32Array,
  keptW: Float64Array,
): number {
  const K = FILL_NEIGHBOURS;
  const { lx, ly, lz, dx, dy, dz, start, list } = cells;
  const { cx, cy, cz, rad, cd } = cl;
  const h = LAYOUT_CELL_CM;
  const reach2 = FILL_REACH_CM * FILL_REACH_CM;
  const P = pool.positions,
    ranks = pool.rank;
  let kept = 0;
  for (let t = 0; t < pool.count; t++) {
    const rank = ranks[t]!;
    if (!(rank < limit)) continue; // too sparse to grow even beside the densest cluster
    const x = P[3 * t]!,
      y = P[3 * t + 1]!,
      z = P[3 * t + 2]!;
    const cell =
      Math.min(dx - 1, Math.floor((x - lx) / h)) +
      dx * (Math.min(dy - 1, Math.floor((y - ly) / h)) + dy * Math.min(dz - 1, Math.floor((z - lz) / h)));
    // the three nearest, nearest first (in locals: this loop runs for every root)
    let i0 = -1,
      i1 = -1,
      i2 = -1,
      d0 = Infinity,
      d1 = Infinity,
      d2 = Infinity;
    let inside = false;
    for (let e = start[cell]!, end = start[cell + 1]!; e < end; e++) {
      const i = list[e]!;
      const ax = cx[i]! - x,
        ay = cy[i]! - y,
        az = cz[i]! - z;
      const dd = ax * ax + ay * ay + az * az;
      if (!(dd < reach2)) continue;
      const d = Math.sqrt(dd);
      if (d < rad[i]!) {
        inside = true;
        break;
      }
      // candidates come in index order, so a tie keeps the earlier (lower index) one first
      if (!(d < FILL_REACH_CM) || !(d < d2)) continue;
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
    if (inside || i0 < 0) continue;
    // less the cutoff's share of the nearest's weight: a far neighbour's weight falls smoothly to
    // zero before it counts, so a cluster shapes (and an edit of it reshapes) only fill near it
    const raw0 = weightOf(d0);
    const cut = FILL_CUTOFF * raw0;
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
    // the fill is as dense as its clusters: twice the default cluster density reaches every root
    if (!(rank < (density * rho) / DEFAULT_DENSITY)) continue;
    keptRoot[kept] = t;
    const o = kept * K;
    keptNb[o] = i0;
    keptNb[o + 1] = i1;
    keptNb[o + 2] = i2;
    keptW[o] = w0 / sw;
    keptW[o + 1] = i1 >= 0 ? w1 / sw : 0;
    keptW[o + 2] = i2 >= 0 ? w2 / sw : 0;
    kept++;
  }
  return kept;
}

/** A 32-bit hash of two integers (deterministic per root and point, no generator state to keep). */
export function hash2(a: number, b: number): number {
  let h = Math.imul(a ^ 0x27d4eb2d, 0x85ebca6b) ^ Math.imul(b + 0x165667b1, 0xc2b2ae35);
  h ^= h >>> 15;
  h = Math.imul(h, 0x2c1b3c6d);
  h ^= h >>> 12;
  h = Math.imul(h, 0x297a2d39);
  return (h ^ (h >>> 15)) >>> 0;
}

const grad = new Float64Array(3);
/** Read once: an imported binding read per point costs a getter call under some loaders. */
const MARGIN = STRAND_MARGIN_CM;
/** A push out of the head shorter than this (cm) is not checked again. */
const SHORT_STEP_CM = 0.05;

const flatOf = new WeakMap<readonly FillSource[], Float64Array>();
/** Root xyz, root normal xyz, frizz, colour rgb, radius (and a spare) per cluster, made once per cluster list. */
export function flatSources(cs: readonly FillSource[]): Float64Array {
  let f = flatOf.get(cs);
  if (f) return f;
  f = new Float64Array(12 * cs.length);
  for (let i = 0; i < cs.length; i++) {
    const c = cs[i]!;
    const p = c.points[0]!;
    f.set(
      [p[0], p[1], p[2], c.rootNormal[0], c.rootNormal[1], c.rootNormal[2], c.frizz, ...c.colour, c.radius],
      12 * i,
    );
  }
  flatOf.set(cs, f);
  return f;
}

/** What shaping reads of a cluster (a Cluster, or its plain copy in a worker). */
export type FillSource = Pick<
  Cluster,
  'points' | 'twist' | 'radius' | 'frizz' | 'colour' | 'rootNormal' | 'seed' | 'density' | 'strandLengths' | 'pins'
>;

/**
 * Writes the strands of layout roots [from, to) into out (pointsPerStrand n each, from float
 * `outAt` on) and their colours (from strand `colourAt` on). `sample(i)` gives cluster i sampled at n points, kept in `sampled`.
 */
export function shapeFill(
  cs: readonly FillSource[],
  pool: Pick<FillRoots, 'positions' | 'normals'>,
  layout: Pick<FillLayout, 'roots' | 'nb' | 'w'>,
  from: number,
  to: number,
  n: number,
  sampled: (Sampled | undefined)[],
  sample: (cluster: number) => Sampled,
  field: DistanceField,
  out: Float32Array,
  colours: Float32Array,
  outAt: number,
  colourAt: number,
): void {
  const K = FILL_NEIGHBOURS;
  const P = pool.positions,
    N = pool.normals,
    NB = layout.nb,
    WW = layout.w,
    ROOTS = layout.roots;
  const DIRS = unitDirections();
  const mask = nearMask(field, MARGIN).grid;
  const bits = mask?.bits;
  const [mox, moy, moz] = mask?.origin ?? [0, 0, 0];
  const minv = mask?.inv ?? 0;
  const [mcx, mcy, mcz] = mask?.cells ?? [0, 0, 0];
  // the field's grid read inline (the same arithmetic as GridDistanceField.distance), so a point
  // the mask cannot clear costs one trilinear lookup and a gradient only when it is too close
  const G = field instanceof GridDistanceField ? field.grid : null;
  const gv = G?.values;
  const [gox, goy, goz] = G?.origin ?? [0, 0, 0];
  const [gnx, gny, gnz] = G?.dims ?? [0, 0, 0];
  const ginv = G ? 1 / G.cell : 0;
  const gsz = gnx * gny;
  const box = field.bounds;
  const bx0 = box ? box.min[0] : -Infinity,
    by0 = box ? box.min[1] : -Infinity,
    bz0 = box ? box.min[2] : -Infinity,
    bx1 = box ? box.max[0] : Infinity,
    by1 = box ? box.max[1] : Infinity,
    bz1 = box ? box.max[2] : Infinity;
  const acc = scratchOf(3 * n);
  // per cluster, flat: root, root normal, frizz, colour (read once per strand and neighbour)
  const flat = flatSources(cs);
  for (let q = from; q < to; q++) {
    const root = ROOTS[q]!;
    const rx = P[3 * root]!,
      ry = P[3 * root + 1]!,
      rz = P[3 * root + 2]!;
    const nx = N[3 * root]!,
      ny = N[3 * root + 1]!,
      nz = N[3 * root + 2]!;
    for (let i = 0; i < 3 * n; i++) acc[i] = 0;
    let frizz = 0,
      keep = 0, // strand cuts: the fraction of its curve the strand keeps, blended
      cutNear = false,
      cr = 0,
      cg = 0,
      cb = 0;
    for (let j = 0; j < K; j++) {
      const ci = NB[q * K + j]!;
      if (ci < 0) break;
      const w = WW[q * K + j]!;
      const S = sampled[ci] ?? (sampled[ci] = sample(ci));
      const fo = 12 * ci;
      frizz += w * flat[fo + 6]!;
      cr += w * flat[fo + 7]!;
      cg += w * flat[fo + 8]!;
      cb += w * flat[fo + 9]!;
      // the minimal rotation from the cluster's root normal to the fill root's: Q = I + [v]x + [v]x^2 / (1 + c)
      const m0 = flat[fo + 3]!,
        m1 = flat[fo + 4]!,
        m2 = flat[fo + 5]!;
      const vx = m1 * nz - m2 * ny,
        vy = m2 * nx - m0 * nz,
        vz = m0 * ny - m1 * nx;
      const cosA = m0 * nx + m1 * ny + m2 * nz;
      const f = cosA > -0.99 ? 1 / (1 + cosA) : 0; // opposite normals: no turn at all
      const q00 = 1 - f * (vy * vy + vz * vz),
        q01 = -vz + f * vx * vy,
        q02 = vy + f * vx * vz;
      const q10 = vz + f * vx * vy,
        q11 = 1 - f * (vx * vx + vz * vz),
        q12 = -vx + f * vy * vz;
      const q20 = -vy + f * vx * vz,
        q21 = vx + f * vy * vz,
        q22 = 1 - f * (vx * vx + vy * vy);
      const ddx = rx - flat[fo]!,
        ddy = ry - flat[fo + 1]!,
        ddz = rz - flat[fo + 2]!;
      const rim = S.rim;
      if (rim) cutNear = true;
      keep += w * (rim ? rimAt(rim, ddx, ddy, ddz) : 1);
      const so = S.o,
        sb = S.bend,
        turned = S.turned;
      // turned into the root's frame while on the head, then only carried across (no test per point)
      for (let k = 0; k < turned; k++) {
        const ox = so[3 * k]!,
          oy = so[3 * k + 1]!,
          oz = so[3 * k + 2]!;
        const b = sb[k]!;
        acc[3 * k] += w * (ox + b * (q00 * ox + q01 * oy + q02 * oz - ox));
        acc[3 * k + 1] += w * (oy + b * (q10 * ox + q11 * oy + q12 * oz - oy));
        acc[3 * k + 2] += w * (oz + b * (q20 * ox + q21 * oy + q22 * oz - oz));
      }
      for (let k = turned; k < n; k++) {
        acc[3 * k] += w * so[3 * k]!;
        acc[3 * k + 1] += w * so[3 * k + 1]!;
        acc[3 * k + 2] += w * so[3 * k + 2]!;
      }
      const tw = S.twist;
      if (tw) {
        // twist turns the part of the root's offset within the cluster's radius about the curve
        const dl = Math.sqrt(ddx * ddx + ddy * ddy + ddz * ddz);
        const radius = flat[fo + 10]!;
        const clip = dl > radius ? radius / dl : 1;
        const ex = ddx * clip,
          ey = ddy * clip,
          ez = ddz * clip;
        const sin = tw.sin,
          cos = tw.cos,
          ax3 = tw.axis;
        for (let k = 1; k < n; k++) {
          const sn = sin[k]!,
            co = cos[k]!;
          if (sn === 0 && co === 1) continue;
          const ax = ax3[3 * k]!,
            ay = ax3[3 * k + 1]!,
            az = ax3[3 * k + 2]!;
          const ad = ax * ex + ay * ey + az * ez;
          // Rodrigues: e' = e cos + (a x e) sin + a (a.e)(1 - cos); add e' - e
          acc[3 * k] += w * (ex * (co - 1) + (ay * ez - az * ey) * sn + ax * ad * (1 - co));
          acc[3 * k + 1] += w * (ey * (co - 1) + (az * ex - ax * ez) * sn + ay * ad * (1 - co));
          acc[3 * k + 2] += w * (ez * (co - 1) + (ax * ey - ay * ex) * sn + az * ad * (1 - co));
        }
      }
    }
    // frizz: the paper's random walk within a radius, one hashed draw per point
    const step = frizz * FRIZZ_RADIUS_CM;
    let fx = 0,
      fy = 0,
      fz = 0;
    let o = outAt + (q - from) * n * 3;
    const o0 = o;
    for (let k = 0; k < n; k++) {
      if (k > 0 && step > 0) {
        const h = hash2(root, k);
        const di = (h >>> 16) * 3;
        const y = ((h & 0xffff) / 65536) * step;
        fx += y * DIRS[di]!;
        fy += y * DIRS[di + 1]!;
        fz += y * DIRS[di + 2]!;
        const d2 = fx * fx + fy * fy + fz * fz;
        if (d2 > FRIZZ_RADIUS_CM * FRIZZ_RADIUS_CM) {
          const s = FRIZZ_RADIUS_CM / Math.sqrt(d2);
          fx *= s;
          fy *= s;
          fz *= s;
        }
      }
      let x = rx + acc[3 * k]! + fx,
        y = ry + acc[3 * k + 1]! + fy,
        z = rz + acc[3 * k + 2]! + fz;
      // inside the field's box (inBox) and in a cell the mask cannot clear: most points are neither
      if (k > 0 && x >= bx0 && y >= by0 && z >= bz0 && x <= bx1 && y <= by1 && z <= bz1) {
        let look = true;
        if (bits) {
          const mx = (x - mox) * minv,
            my = (y - moy) * minv,
            mz = (z - moz) * minv;
          if (mx >= 0 && my >= 0 && mz >= 0 && mx < mcx && my < mcy && mz < mcz)
            look = bits[Math.floor(mx) + mcx * (Math.floor(my) + mcy * Math.floor(mz))] === 1;
        }
        if (look)
          for (let it = 0; it < 3; it++) {
            const ux = (x - gox) * ginv,
              uy = (y - goy) * ginv,
              uz = (z - goz) * ginv;
            let d: number;
            if (gv && ux >= 0 && uy >= 0 && uz >= 0 && ux <= gnx - 1 && uy <= gny - 1 && uz <= gnz - 1) {
              // one trilinear lookup gives the distance and, only where the point is too close, the
              // gradient from the same eight corners (GridDistanceField's arithmetic)
              const i = Math.min(Math.floor(ux), gnx - 2),
                jj = Math.min(Math.floor(uy), gny - 2),
                kk = Math.min(Math.floor(uz), gnz - 2);
              const tx = ux - i,
                ty = uy - jj,
                tz = uz - kk;
              const c = i + gnx * jj + gsz * kk;
              const v000 = gv[c]!,
                v100 = gv[c + 1]!,
                v010 = gv[c + gnx]!,
                v110 = gv[c + gnx + 1]!,
                v001 = gv[c + gsz]!,
                v101 = gv[c + gsz + 1]!,
                v011 = gv[c + gsz + gnx]!,
                v111 = gv[c + gsz + gnx + 1]!;
              const c00 = v000 + (v100 - v000) * tx,
                c10 = v010 + (v110 - v010) * tx,
                c01 = v001 + (v101 - v001) * tx,
                c11 = v011 + (v111 - v011) * tx;
              const c0 = c00 + (c10 - c00) * ty,
                c1 = c01 + (c11 - c01) * ty;
              d = c0 + (c1 - c0) * tz;
              if (!(d < MARGIN)) break;
              const wx = 1 - tx,
                wy = 1 - ty,
                wz = 1 - tz;
              let gx =
                (v100 - v000) * wy * wz + (v110 - v010) * ty * wz + (v101 - v001) * wy * tz + (v111 - v011) * ty * tz;
              let gy =
                (v010 - v000) * wx * wz + (v110 - v100) * tx * wz + (v011 - v001) * wx * tz + (v111 - v101) * tx * tz;
              let gz =
                (v001 - v000) * wx * wy + (v101 - v100) * tx * wy + (v011 - v010) * wx * ty + (v111 - v110) * tx * ty;
              const l = Math.sqrt(gx * gx + gy * gy + gz * gz);
              if (l > 1e-12) {
                gx /= l;
                gy /= l;
                gz /= l;
              } else {
                gx = 0;
                gy = 1;
                gz = 0;
              }
              grad[0] = gx;
              grad[1] = gy;
              grad[2] = gz;
            } else {
              d = field.gradient(x, y, z, grad);
              if (!(d < MARGIN)) break;
            }
            const s = MARGIN - d;
            x += grad[0]! * s;
            y += grad[1]! * s;
            z += grad[2]! * s;
            // a short step lands within a hair of the margin (the field is nearly linear across a
            // cell): no second look, which cost as much again; deep points are looked at again
            if (s < SHORT_STEP_CM) break;
          }
      }
      out[o++] = x;
      out[o++] = y;
      out[o++] = z;
    }
    if (cutNear) trimStrand(out, o0, n, keep);
    const ci = (colourAt + q - from) * 3;
    colours[ci] = cr;
    colours[ci + 1] = cg;
    colours[ci + 2] = cb;
  }
}

let scratch = new Float64Array(64);
/** A zeroed-on-use accumulator of at least len doubles, kept between calls. */
function scratchOf(len: number): Float64Array {
  if (scratch.length < len) scratch = new Float64Array(len);
  return scratch;
}

/** The cut length of a cluster's edge strands on the side of it where a fill root lies (offset d from its root). */
export function rimAt(rim: NonNullable<Sampled['rim']>, dx: number, dy: number, dz: number): number {
  const u = rim.axes;
  return rim.lengths[sectorOf(dx * u[0]! + dy * u[1]! + dz * u[2]!, dx * u[3]! + dy * u[4]! + dz * u[5]!)]!;
}
