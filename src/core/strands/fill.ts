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
import type { Hairstyle } from '../hair/hairstyle.ts';
import { unitDirections } from '../math/directions.ts';
import type { DistanceField } from '../surface/distance-field.ts';
import type { FillRoots } from './fill-roots.ts';
import type { Sampled } from './fill-sample.ts';
import { STRAND_MARGIN_CM, inBox } from './generate.ts';
import { nearMask } from './near-mask.ts';
import { sectorOf, trimStrand } from './strand-length.ts';

/** Clusters rooted farther than this from a fill root (cm) do not shape it. */
export const FILL_REACH_CM = 7;
/** At most this many clusters shape one fill strand (the nearest). */
export const FILL_NEIGHBOURS = 3;
/** A curve farther than this from the head (cm) starts leaving the fill root's frame... */
export const FILL_LIFT_CM = 1.5;
/** ...and is only shifted, no longer turned, this much farther out (cm). */
export const FILL_BEND_CM = 4;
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
  /** Per group: index of the nearest cluster and its range in roots. */
  readonly groups: readonly { readonly cluster: number; readonly start: number; readonly end: number }[];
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

/** Assigns each pool root its clusters and keeps the roots the local density lets grow. */
export function fillLayout(style: Hairstyle, pool: FillRoots): FillLayout {
  const cs = style.clusters;
  const K = FILL_NEIGHBOURS;
  const density = Math.min(1, Math.max(0, style.fill?.density ?? 0));
  // cluster roots in a dense grid of cells twice the reach over their bounds (one cell of margin),
  // chained per cell; a root's clusters within reach lie in the 2 x 2 x 2 cells nearest to it
  const cell = 2 * FILL_REACH_CM;
  let lx = Infinity,
    ly = Infinity,
    lz = Infinity,
    hx = -Infinity,
    hy = -Infinity,
    hz = -Infinity;
  let maxDensity = 0;
  for (const c of cs) {
    const p = c.points[0]!;
    lx = Math.min(lx, p[0]);
    ly = Math.min(ly, p[1]);
    lz = Math.min(lz, p[2]);
    hx = Math.max(hx, p[0]);
    hy = Math.max(hy, p[1]);
    hz = Math.max(hz, p[2]);
    maxDensity = Math.max(maxDensity, c.density);
  }
  const gx = lx - cell,
    gy = ly - cell,
    gz = lz - cell;
  const dx = Math.floor((hx - gx) / cell) + 2,
    dy = Math.floor((hy - gy) / cell) + 2,
    dz = Math.floor((hz - gz) / cell) + 2;
  const head = new Int32Array(dx * dy * dz).fill(-1),
    chain = new Int32Array(cs.length);
  // chained in reverse so each cell lists its clusters in index order
  for (let i = cs.length - 1; i >= 0; i--) {
    const p = cs[i]!.points[0]!;
    const k =
      Math.floor((p[0] - gx) / cell) + dx * (Math.floor((p[1] - gy) / cell) + dy * Math.floor((p[2] - gz) / cell));
    chain[i] = head[k]!;
    head[k] = i;
  }
  const limit = (density * maxDensity) / DEFAULT_DENSITY;
  const P = pool.positions;
  const bestI = new Int32Array(K),
    bestD = new Float64Array(K);
  const keptRoot = new Int32Array(pool.count),
    keptNb = new Int32Array(pool.count * K),
    keptW = new Float64Array(pool.count * K);
  const w = new Float64Array(K);
  let kept = 0;
  for (let r = 0; r < pool.count; r++) {
    if (!(pool.rank[r]! < limit)) continue; // too sparse to grow even beside the densest cluster
    const x = P[3 * r]!,
      y = P[3 * r + 1]!,
      z = P[3 * r + 2]!;
    const fx = (x - gx) / cell - 0.5,
      fy = (y - gy) / cell - 0.5,
      fz = (z - gz) / cell - 0.5;
    const ix = Math.floor(fx),
      iy = Math.floor(fy),
      iz = Math.floor(fz);
    if (ix < -1 || iy < -1 || iz < -1 || ix >= dx || iy >= dy || iz >= dz) continue;
    bestI.fill(-1);
    bestD.fill(Infinity);
    let inside = false;
    for (let ez = iz; ez <= iz + 1 && !inside; ez++)
      for (let ey = iy; ey <= iy + 1 && !inside; ey++)
        for (let ex = ix; ex <= ix + 1 && !inside; ex++) {
          if (ex < 0 || ey < 0 || ez < 0 || ex >= dx || ey >= dy || ez >= dz) continue;
          for (let i = head[ex + dx * (ey + dy * ez)]!; i >= 0; i = chain[i]!) {
            const c = cs[i]!;
            const p = c.points[0]!;
            const ax = p[0] - x,
              ay = p[1] - y,
              az = p[2] - z;
            const d = Math.sqrt(ax * ax + ay * ay + az * az);
            if (d < c.radius) {
              inside = true;
              break;
            }
            if (!(d < FILL_REACH_CM) || !(d < bestD[K - 1]!)) continue;
            // insert, nearest first (ties by index, so the order never depends on the grid walk)
            let j = K - 1;
            while (j > 0 && (bestD[j - 1]! > d || (bestD[j - 1] === d && bestI[j - 1]! > i))) {
              bestD[j] = bestD[j - 1]!;
              bestI[j] = bestI[j - 1]!;
              j--;
            }
            bestD[j] = d;
            bestI[j] = i;
          }
        }
    if (inside || bestI[0]! < 0) continue;
    let sw = 0,
      rho = 0;
    w.fill(0);
    for (let j = 0; j < K; j++) {
      if (bestI[j]! < 0) break;
      w[j] = weightOf(bestD[j]!);
      sw += w[j]!;
    }
    for (let j = 0; j < K; j++) if (bestI[j]! >= 0) rho += (w[j]! / sw) * cs[bestI[j]!]!.density;
    // the fill is as dense as its clusters: twice the default cluster density reaches every root
    if (!(pool.rank[r]! < (density * rho) / DEFAULT_DENSITY)) continue;
    keptRoot[kept] = r;
    for (let j = 0; j < K; j++) {
      keptNb[kept * K + j] = bestI[j]!;
      keptW[kept * K + j] = bestI[j]! >= 0 ? w[j]! / sw : 0;
    }
    kept++;
  }
  // counting sort by nearest cluster
  const n = kept;
  const counts = new Int32Array(cs.length + 1);
  for (let r = 0; r < n; r++) counts[keptNb[r * K]! + 1]!++;
  const starts = new Int32Array(cs.length + 1);
  for (let i = 1; i <= cs.length; i++) starts[i] = starts[i - 1]! + counts[i - 1]!;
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
  const groups: { cluster: number; start: number; end: number }[] = [];
  for (let i = 0; i < cs.length; i++) {
    const start = starts[i + 1]!,
      end = start + counts[i + 1]!;
    if (end > start) groups.push({ cluster: i, start, end });
  }
  return { roots, nb, w: ww, groups };
}

/** A 32-bit hash of two integers (deterministic per root and point, no generator state to keep). */
function hash2(a: number, b: number): number {
  let h = Math.imul(a ^ 0x27d4eb2d, 0x85ebca6b) ^ Math.imul(b + 0x165667b1, 0xc2b2ae35);
  h ^= h >>> 15;
  h = Math.imul(h, 0x2c1b3c6d);
  h ^= h >>> 12;
  h = Math.imul(h, 0x297a2d39);
  return (h ^ (h >>> 15)) >>> 0;
}

const grad = new Float64Array(3);

/**
 * Writes the strands of layout roots [from, to) into out (pointsPerStrand n each, from strand
 * index `first` of out on) and their colours. `sample(i)` gives cluster i sampled at n points, kept in `sampled`.
 */
export function shapeFill(
  style: Hairstyle,
  pool: FillRoots,
  layout: FillLayout,
  from: number,
  to: number,
  n: number,
  sampled: (Sampled | undefined)[],
  sample: (cluster: number) => Sampled,
  field: DistanceField,
  out: Float32Array,
  colours: Float32Array,
  first: number,
): void {
  const K = FILL_NEIGHBOURS;
  const cs = style.clusters;
  const P = pool.positions,
    N = pool.normals;
  const DIRS = unitDirections();
  const mask = nearMask(field, STRAND_MARGIN_CM);
  const acc = new Float64Array(3 * n);
  for (let q = from; q < to; q++) {
    const root = layout.roots[q]!;
    const rx = P[3 * root]!,
      ry = P[3 * root + 1]!,
      rz = P[3 * root + 2]!;
    const nx = N[3 * root]!,
      ny = N[3 * root + 1]!,
      nz = N[3 * root + 2]!;
    acc.fill(0);
    let frizz = 0,
      keep = 0, // strand cuts: the fraction of its curve the strand keeps, blended
      cutNear = false,
      cr = 0,
      cg = 0,
      cb = 0;
    for (let j = 0; j < K; j++) {
      const ci = layout.nb[q * K + j]!;
      if (ci < 0) break;
      const w = layout.w[q * K + j]!;
      const c = cs[ci]!;
      const S = sampled[ci] ?? (sampled[ci] = sample(ci));
      frizz += w * c.frizz;
      cr += w * c.colour[0];
      cg += w * c.colour[1];
      cb += w * c.colour[2];
      // the minimal rotation from the cluster's root normal to the fill root's: Q = I + [v]x + [v]x^2 / (1 + c)
      const m = c.rootNormal;
      const vx = m[1] * nz - m[2] * ny,
        vy = m[2] * nx - m[0] * nz,
        vz = m[0] * ny - m[1] * nx;
      const cosA = m[0] * nx + m[1] * ny + m[2] * nz;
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
      const r0 = c.points[0]!;
      const ddx = rx - r0[0],
        ddy = ry - r0[1],
        ddz = rz - r0[2];
      if (S.rim) cutNear = true;
      keep += w * (S.rim ? rimAt(S.rim, ddx, ddy, ddz) : 1);
      const so = S.o,
        sb = S.bend;
      for (let k = 0; k < n; k++) {
        const ox = so[3 * k]!,
          oy = so[3 * k + 1]!,
          oz = so[3 * k + 2]!;
        const b = sb[k]!;
        if (b > 0) {
          acc[3 * k] += w * (ox + b * (q00 * ox + q01 * oy + q02 * oz - ox));
          acc[3 * k + 1] += w * (oy + b * (q10 * ox + q11 * oy + q12 * oz - oy));
          acc[3 * k + 2] += w * (oz + b * (q20 * ox + q21 * oy + q22 * oz - oz));
        } else {
          acc[3 * k] += w * ox;
          acc[3 * k + 1] += w * oy;
          acc[3 * k + 2] += w * oz;
        }
      }
      if (S.twist) {
        // twist turns the part of the root's offset within the cluster's radius about the curve
        const dl = Math.sqrt(ddx * ddx + ddy * ddy + ddz * ddz);
        const clip = dl > c.radius ? c.radius / dl : 1;
        const ex = ddx * clip,
          ey = ddy * clip,
          ez = ddz * clip;
        const sin = S.twist.sin,
          cos = S.twist.cos,
          ax3 = S.twist.axis;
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
    let o = (first + q - from) * n * 3;
    const o0 = o;
    for (let k = 0; k < n; k++) {
      if (k > 0 && step > 0) {
        const bits = hash2(root, k);
        const di = (bits >>> 16) * 3;
        const y = ((bits & 0xffff) / 65536) * step;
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
      if (k > 0 && mask.near(x, y, z) && inBox(field, x, y, z, 0) && field.distance(x, y, z) < STRAND_MARGIN_CM)
        for (let it = 0; it < 3; it++) {
          const d = field.gradient(x, y, z, grad);
          if (!(d < STRAND_MARGIN_CM)) break;
          const s = STRAND_MARGIN_CM - d;
          x += grad[0]! * s;
          y += grad[1]! * s;
          z += grad[2]! * s;
        }
      out[o++] = x;
      out[o++] = y;
      out[o++] = z;
    }
    if (cutNear) trimStrand(out, o0, n, keep);
    const ci = (first + q - from) * 3;
    colours[ci] = cr;
    colours[ci + 1] = cg;
    colours[ci + 2] = cb;
  }
}

/** The cut length of a cluster's edge strands on the side of it where a fill root lies (offset d from its root). */
function rimAt(rim: NonNullable<Sampled['rim']>, dx: number, dy: number, dz: number): number {
  const u = rim.axes;
  return rim.lengths[sectorOf(dx * u[0]! + dy * u[1]! + dz * u[2]!, dx * u[3]! + dy * u[4]! + dz * u[5]!)]!;
}
