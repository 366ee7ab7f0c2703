// Strand generation, exactly as the paper's Section 3:
//   p_k = twist(c_k + d_k, theta_1 + ... + theta_k), a rotation about the axis c_{k-1} -> c_k,
//   d_k = d_{k-1} + e,  e = y x,  x a random unit vector, y uniform in [0, min(L, sigma r)]
//   (x from a table of 65,536 evenly spread directions, y in 65,536 steps: one draw per point),
//   L the distance along x from d_{k-1} to the cluster's cylinder (so |d_k| <= r),
//   d_0 uniform in the disc of radius r around c_0 in the root normal's plane, and the root
//   moved onto the surface with p_new = p_0 - d * gradient.
// Points are kept out of the surface with the distance field. Everything runs on flat Float64
// scratch arrays with inline vector maths, and uses only + - * / sqrt and our seeded PRNG, so
// the same cluster gives the same bytes in every engine.
import type { Cluster } from '../hair/cluster.ts';
import { strandCount } from '../hair/cluster.ts';
import { createRandom, mixSeed } from '../math/random.ts';
import { unitDirections } from '../math/directions.ts';
import { sincos } from '../math/trig.ts';
import type { DistanceField } from '../surface/distance-field.ts';
import { trimStrand } from './strand-length.ts';
import { lengthOf, rootAxes } from '../hair/strand-lengths.ts';
import type { ClusterStrands } from './types.ts';

/** Strand points closer to the surface than this are pushed out to it (cm). */
export const STRAND_MARGIN_CM = 0.02;
/** Control points are kept this far out of the surface (cm). */
export const CONTROL_MARGIN_CM = 0.05;
/** At clump 1 the tip's strands lie within (1 - this) of the cluster radius of the curve. */
export const CLUMP_TIP_GATHER = 0.85;

/**
 * How much of the gathering is done at t along the curve (0 root, 1 tip): smoothstep, flat at
 * the root (no pinch where the strands leave the scalp), narrowing through the middle and flat
 * again at the tip, so a lock keeps its fullness near the head and its tail reads as one
 * bundle: an ogive, not the straight taper of a cone.
 */
export const lockProfile = (t: number): number => {
  const u = t > 0 ? Math.min(t, 1) : 0; // NaN gives 0
  return u * u * (3 - 2 * u);
};

/** The cluster data generation reads: a Cluster, or the same fields sent to a worker. */
export type ClusterLike = Omit<Cluster, 'colour' | 'pins'>;

let scratch = new Float64Array(0);
// uniforms drawn in bulk and consumed in order: the same stream as one next() at a time
const BULK = 2048;
const rootU = new Float64Array(BULK);
const noiseU = new Float64Array(BULK);
const g = new Float64Array(3);
const sc = new Float64Array(2);

function scratchFor(n: number): Float64Array {
  if (scratch.length < n * 14) scratch = new Float64Array(Math.max(n * 14, 64 * 14));
  return scratch;
}

/**
 * Whether a point is inside the field's box shrunk by `inset`. Generation only looks the field
 * up inside its box: outside it the surface is far anyway, and a worker's copy of the grid
 * (which has no closest-point fallback) then gives exactly the same strands.
 */
export const inBox = (field: DistanceField, x: number, y: number, z: number, inset: number): boolean => {
  const b = field.bounds;
  if (!b) return true;
  return (
    x >= b.min[0] + inset &&
    y >= b.min[1] + inset &&
    z >= b.min[2] + inset &&
    x <= b.max[0] - inset &&
    y <= b.max[1] - inset &&
    z <= b.max[2] - inset
  );
};

/** Generates one cluster's strands into a new Float32Array. */
export function generateClusterStrands(cluster: ClusterLike, field: DistanceField): ClusterStrands {
  const count = strandCount(cluster.density);
  const n = cluster.points.length;
  const positions = new Float32Array(count * n * 3);
  generateInto(cluster, field, positions, 0);
  return { clusterId: cluster.id, strandCount: count, pointsPerStrand: n, positions };
}

/**
 * Writes strandCount(density) * points.length * 3 floats into out from offset, strand after
 * strand, root first; returns the number of floats written.
 */
export function generateInto(cluster: ClusterLike, field: DistanceField, out: Float32Array, offset: number): number {
  const count = strandCount(cluster.density);
  const n = cluster.points.length;
  if (count === 0 || n === 0) return 0;
  const r = cluster.radius > 0 && Number.isFinite(cluster.radius) ? cluster.radius : 1;
  const sigma = Number.isFinite(cluster.frizz) ? Math.min(1, Math.max(0, cluster.frizz)) : 0;
  const step = sigma * r;
  const S = scratchFor(n);
  // layout: C (3n) control points, R (9n) cumulative twist rotations, near (n), gather (n)
  const C = 0,
    R = 3 * n,
    NEAR = 12 * n,
    GATHER = 13 * n;
  const clump = cluster.clump !== undefined && cluster.clump > 0 ? Math.min(1, cluster.clump) : 0;
  if (clump > 0)
    for (let k = 0; k < n; k++) S[GATHER + k] = 1 - CLUMP_TIP_GATHER * clump * lockProfile(n > 1 ? k / (n - 1) : 0);

  // control points, kept out of the surface (the root stays where it is)
  for (let k = 0; k < n; k++) {
    const p = cluster.points[k]!;
    let x = p[0],
      y = p[1],
      z = p[2];
    if (k > 0 && inBox(field, x, y, z, 0)) {
      for (let it = 0; it < 4; it++) {
        const d = field.gradient(x, y, z, g);
        if (!(d < CONTROL_MARGIN_CM)) break;
        const s = CONTROL_MARGIN_CM - d;
        x += g[0]! * s;
        y += g[1]! * s;
        z += g[2]! * s;
      }
    }
    S[C + 3 * k] = x;
    S[C + 3 * k + 1] = y;
    S[C + 3 * k + 2] = z;
  }

  // per control point: rotation by the cumulative twist about c_{k-1} -> c_k, and whether any
  // strand point around it can come near the surface (else no field lookups there)
  let theta = 0;
  for (let k = 0; k < n; k++) {
    const o = R + 9 * k;
    if (k > 0) theta += ((cluster.twist[k] ?? 0) * Math.PI) / 180;
    let ax = 0,
      ay = 0,
      az = 0;
    if (k > 0) {
      ax = S[C + 3 * k]! - S[C + 3 * k - 3]!;
      ay = S[C + 3 * k + 1]! - S[C + 3 * k - 2]!;
      az = S[C + 3 * k + 2]! - S[C + 3 * k - 1]!;
      const l = Math.sqrt(ax * ax + ay * ay + az * az);
      if (l > 1e-12) {
        ax /= l;
        ay /= l;
        az /= l;
      } else ax = ay = az = 0;
    }
    if (theta === 0 || (ax === 0 && ay === 0 && az === 0)) {
      S[o] = 1;
      S[o + 1] = 0;
      S[o + 2] = 0;
      S[o + 3] = 0;
      S[o + 4] = 1;
      S[o + 5] = 0;
      S[o + 6] = 0;
      S[o + 7] = 0;
      S[o + 8] = 1;
    } else {
      sincos(theta, sc);
      const s = sc[0]!,
        c = sc[1]!,
        t = 1 - c;
      // Rodrigues: R = c I + s [a]x + t a a^T, row-major
      S[o] = c + t * ax * ax;
      S[o + 1] = t * ax * ay - s * az;
      S[o + 2] = t * ax * az + s * ay;
      S[o + 3] = t * ay * ax + s * az;
      S[o + 4] = c + t * ay * ay;
      S[o + 5] = t * ay * az - s * ax;
      S[o + 6] = t * az * ax - s * ay;
      S[o + 7] = t * az * ay + s * ax;
      S[o + 8] = c + t * az * az;
    }
    const x = S[C + 3 * k]!,
      y = S[C + 3 * k + 1]!,
      z = S[C + 3 * k + 2]!;
    S[NEAR + k] = inBox(field, x, y, z, 2 * r) && field.distance(x, y, z) < r + STRAND_MARGIN_CM + 0.05 ? 1 : 0;
  }

  // the root plane: u any unit vector across the root normal, v = n x u
  const ax = rootAxes(cluster.rootNormal);
  const ux = ax[0]!,
    uy = ax[1]!,
    uz = ax[2]!,
    vx = ax[3]!,
    vy = ax[4]!,
    vz = ax[5]!;

  // two streams: roots do not move when frizz changes, and the first strands stay when density changes
  const rootRng = createRandom(cluster.seed >>> 0);
  const noiseRng = createRandom(mixSeed(cluster.seed >>> 0, 0x5eed));
  let ri = BULK,
    ni = BULK;
  const c0x = S[C]!,
    c0y = S[C + 1]!,
    c0z = S[C + 2]!;
  const rootInBox = inBox(field, c0x, c0y, c0z, 2 * r);
  const r2 = r * r;
  const inner2 = (r - step) * (r - step);
  const DIRS = unitDirections();
  let w = offset;
  const cuts = cluster.strandLengths; // strand cuts: each strand shortened after it is grown
  for (let s = 0; s < count; s++) {
    const w0 = w;
    // d_0: uniform in the disc (rejection keeps it uniform and free of trigonometry)
    let a: number, b: number;
    do {
      if (ri === BULK) {
        rootRng.fill(rootU);
        ri = 0;
      }
      a = 2 * rootU[ri++]! - 1;
      if (ri === BULK) {
        rootRng.fill(rootU);
        ri = 0;
      }
      b = 2 * rootU[ri++]! - 1;
    } while (a * a + b * b > 1);
    let dx = r * (a * ux + b * vx),
      dy = r * (a * uy + b * vy),
      dz = r * (a * uz + b * vz);
    // the root, moved onto the surface: p_new = p_0 - d * gradient. One step is as close as the
    // field itself can tell (about 0.02 mm on the default head): more steps do not improve it.
    let px = c0x + dx,
      py = c0y + dy,
      pz = c0z + dz;
    if (rootInBox) {
      const d = field.gradient(px, py, pz, g);
      px -= d * g[0]!;
      py -= d * g[1]!;
      pz -= d * g[2]!;
    }
    out[w++] = px;
    out[w++] = py;
    out[w++] = pz;
    for (let k = 1; k < n; k++) {
      if (step > 0) {
        // x: a random unit vector, from the direction table by the high 16 bits of one draw;
        // the low 16 bits choose y within its range
        if (ni === BULK) {
          noiseRng.fill(noiseU);
          ni = 0;
        }
        const bits = noiseU[ni++]! * 4294967296; // the uint32 behind the uniform, exactly
        const di = (bits >>> 16) * 3;
        const ex = DIRS[di]!,
          ey = DIRS[di + 1]!,
          ez = DIRS[di + 2]!;
        const frac = (bits & 0xffff) / 65536 + 1 / 131072; // centre of its 16-bit bin
        // (L is at least r - |d|, so while |d| <= r - sigma r the range is just sigma r)
        const d2 = dx * dx + dy * dy + dz * dz;
        let span = step;
        if (d2 > inner2) {
          const bd = dx * ex + dy * ey + dz * ez;
          const L = -bd + Math.sqrt(Math.max(0, bd * bd - (d2 - r2)));
          if (L < step) span = L;
        }
        const y = frac * span;
        dx += y * ex;
        dy += y * ey;
        dz += y * ez;
        const dd = dx * dx + dy * dy + dz * dz;
        if (dd > r2) {
          const f = r / Math.sqrt(dd);
          dx *= f;
          dy *= f;
          dz *= f;
        } // rounding only
      }
      const o = R + 9 * k;
      let qx = S[o]! * dx + S[o + 1]! * dy + S[o + 2]! * dz;
      let qy = S[o + 3]! * dx + S[o + 4]! * dy + S[o + 5]! * dz;
      let qz = S[o + 6]! * dx + S[o + 7]! * dy + S[o + 8]! * dz;
      if (clump > 0) {
        // the strand's offset from the curve, drawn in toward it (not d itself: the walk goes on unclumped)
        const f = S[GATHER + k]!;
        qx *= f;
        qy *= f;
        qz *= f;
      }
      px = S[C + 3 * k]! + qx;
      py = S[C + 3 * k + 1]! + qy;
      pz = S[C + 3 * k + 2]! + qz;
      if (S[NEAR + k]) {
        for (let it = 0; it < 3; it++) {
          const d = field.gradient(px, py, pz, g);
          if (!(d < STRAND_MARGIN_CM)) break;
          const m = STRAND_MARGIN_CM - d;
          px += g[0]! * m;
          py += g[1]! * m;
          pz += g[2]! * m;
        }
      }
      out[w++] = px;
      out[w++] = py;
      out[w++] = pz;
    }
    if (cuts) trimStrand(out, w0, n, lengthOf(cuts, s));
  }
  return w - offset;
}
