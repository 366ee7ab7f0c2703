// Fill version 2's strands (what each one is: see fill2.ts). shapeStrands2 shapes a run of layout
// roots, each strand with as many points as its own length needs (one every FILL2_SPACING_CM or
// closer); packStrands2 / packInPlace write them out with their group's point count (its longest
// strand's), a shorter strand's last point repeated to fill: a short strand costs only its own
// points.
//
// Only + - * / sqrt on data paths: the same bytes in every engine and on every thread.
import { unitDirections } from '../math/directions.ts';
import type { DistanceField } from '../surface/distance-field.ts';
import { GridDistanceField } from '../surface/distance-field.ts';
import { type CoarseField, coarseField } from './coarse-field.ts';
import { FILL_NEIGHBOURS, type FillLayout, type FillSource, flatSources, hash2, rimAt } from './fill.ts';
import type { FillRoots } from './fill-roots.ts';
import { extensionOf, HEIGHT_MAX_CM, SAMPLE_CM, type Sampled2, STRIDE } from './fill2-sample.ts';
import { inBox, STRAND_MARGIN_CM } from './generate.ts';
import { nearMask } from './near-mask.ts';

/** Strand points are at most this far apart along the curve they follow (cm), as a cluster's control points. */
export const FILL2_SPACING_CM = 2;
/**
 * Parting: a neighbour whose curve leaves in a direction with a cosine below AGREE_LO to the
 * nearest one's (about 73 degrees) does not shape the strand, at AGREE_HI (53) and above it fully does.
 */
export const AGREE_LO = 0.3;
export const AGREE_HI = 0.6;
/** Past its pin, a gathered strand lies within this share of the pinned cluster's radius of its curve. */
export const PIN_GATHER = 0.7;
/** A strand is fully gathered into a tail once pinned neighbours have this share of its weight. */
export const PIN_SHARE = 0.5;
/** Blended tip tangents shorter than this do not make an end plane (tips that point apart): the mean length is kept. */
const MIN_END_PLANE = 0.3;
/** Every this many points along the part of a strand on the head is fitted to its neighbours' height... */
const FIT_EVERY = 3;
/** ...pulled down to it when it is up to this much above it since the last fitted point (cm)... */
const FIT_PULL_CM = 2;
/** ...less when higher, and not at all from this on (cm). */
const FIT_FREE_CM = 4;
const FIT_TAPER = 1 / (FIT_FREE_CM - FIT_PULL_CM);
/** A fitted strand reaching this far past its end plane is cut back to it (cm). */
const END_SLACK_CM = 0.2;
/** A fitted point moves at most this much more than the last one per cm along the strand... */
const FIT_RATE = 0.35;
/** ...and from this much on the strand's steps are looked at again (see respread). */
const FIT_QUIET = 0.15;
/** A step the push out of the head stretched past this (cm) is shortened to SEG_BACK_CM and pushed again. */
const SEG_MOST_CM = 2.3;
const SEG_BACK_CM = 2.1;
/** How many times a stretched step is shortened and pushed again. */
const SEG_TRIES = 4;
const PT = new Float64Array(3);
/** A bent strand with a step longer than this (cm) is spread evenly along itself again. */
const RESPREAD_CM = 2.1;
/** The end plane is looked for in steps of this along the curve (cm). */
const END_STEP_CM = 1;
const FRIZZ_RADIUS_CM = 1;
const SHORT_STEP_CM = 0.05;
const MARGIN = STRAND_MARGIN_CM;
const SAMPLE_INV = 1 / SAMPLE_CM;
const K = FILL_NEIGHBOURS;

/** Points per strand for strands up to `longest` cm: one every FILL2_SPACING_CM or closer. */
export const pointsFor = (longest: number): number => Math.max(2, Math.ceil(longest / FILL2_SPACING_CM - 1e-9) + 1);

/** The most of reals[from, to): a group's points per strand (at least 2). */
export function mostPoints(reals: Int32Array, from: number, to: number): number {
  let m = 2;
  for (let i = from; i < to; i++) if (reals[i]! > m) m = reals[i]!;
  return m;
}

/**
 * How much longer than its length a gathered strand is drawn out (cm): the way across to its
 * anchor's curve (at most the distance between their roots) and one point on the pin.
 */
function gatherExtra(flat: Float64Array): number {
  const afo = ST[AFO]!;
  const dx = ST[RX]! - flat[afo]!,
    dy = ST[RY]! - flat[afo + 1]!,
    dz = ST[RZ]! - flat[afo + 2]!;
  return Math.sqrt(dx * dx + dy * dy + dz * dz) + FILL2_SPACING_CM;
}

// ---- one strand's neighbours, weights and end plane ---------------------------------------

/** Per neighbour (at most K): turn matrix, weight, sampled curve, cluster index, T turned back. */
const QM = new Float64Array(9 * K);
const WN = new Float64Array(K);
const SAMP: (Sampled2 | null)[] = [null, null, null];
const CI = new Int32Array(K);
const TAU = new Float64Array(3 * K);
/** The strand's end plane: T (xyz), T . root - c, c. */
const END = new Float64Array(5);

// What setup found for the current strand, one strand at a time on every thread: in typed arrays,
// as module-level number variables would box every value written to them.
const ST = new Float64Array(13);
const RX = 0,
  RY = 1,
  RZ = 2,
  LBAR = 3,
  PLANE = 4,
  FRIZZ = 5,
  CR = 6,
  CG = 7,
  CB = 8,
  GATHER = 9,
  PIN_S = 10,
  PIN_R = 11,
  AFO = 12;
/** Neighbour count, anchor (the pinned neighbour a gathered strand goes with, or -1). */
const SI = new Int32Array(2);

interface Inputs {
  readonly P: Float64Array;
  readonly N: Float64Array;
  readonly NB: Int32Array;
  readonly WW: Float64Array;
  readonly ROOTS: Int32Array;
  readonly flat: Float64Array;
  readonly sampled: (Sampled2 | undefined)[];
  readonly sample: (cluster: number) => Sampled2;
}

/**
 * The neighbours of layout root q that shape its strand: each one's turn into the root's frame
 * (the minimal rotation from its root normal to the fill root's, as version 1), its weight once
 * neighbours leaving the other way than the nearest one are dropped; the blended frizz and
 * colour, and the anchor a gathered strand goes with.
 */
function setup(inp: Inputs, q: number): void {
  const { P, N, NB, WW, ROOTS, flat, sampled, sample } = inp;
  const root = ROOTS[q]!;
  const rx = P[3 * root]!,
    ry = P[3 * root + 1]!,
    rz = P[3 * root + 2]!;
  const nx = N[3 * root]!,
    ny = N[3 * root + 1]!,
    nz = N[3 * root + 2]!;
  let cnt = 0;
  let d0x = 0,
    d0y = 0,
    d0z = 0,
    wsum = 0;
  for (let j = 0; j < K; j++) {
    const ci = NB[q * K + j]!;
    if (ci < 0) break;
    const S = sampled[ci] ?? (sampled[ci] = sample(ci));
    const fo = 12 * ci;
    const m0 = flat[fo + 3]!,
      m1 = flat[fo + 4]!,
      m2 = flat[fo + 5]!;
    const vx = m1 * nz - m2 * ny,
      vy = m2 * nx - m0 * nz,
      vz = m0 * ny - m1 * nx;
    const cosA = m0 * nx + m1 * ny + m2 * nz;
    const f = cosA > -0.99 ? 1 / (1 + cosA) : 0; // opposite normals: no turn at all
    const o9 = 9 * j;
    const q00 = 1 - f * (vy * vy + vz * vz),
      q01 = -vz + f * vx * vy,
      q02 = vy + f * vx * vz,
      q10 = vz + f * vx * vy,
      q11 = 1 - f * (vx * vx + vz * vz),
      q12 = -vx + f * vy * vz,
      q20 = -vy + f * vx * vz,
      q21 = vx + f * vy * vz,
      q22 = 1 - f * (vx * vx + vy * vy);
    QM[o9] = q00;
    QM[o9 + 1] = q01;
    QM[o9 + 2] = q02;
    QM[o9 + 3] = q10;
    QM[o9 + 4] = q11;
    QM[o9 + 5] = q12;
    QM[o9 + 6] = q20;
    QM[o9 + 7] = q21;
    QM[o9 + 8] = q22;
    // parting: where this neighbour's hair goes, turned into the root's frame, against the nearest's
    const sd = S.dir;
    const ex = q00 * sd[0]! + q01 * sd[1]! + q02 * sd[2]!,
      ey = q10 * sd[0]! + q11 * sd[1]! + q12 * sd[2]!,
      ez = q20 * sd[0]! + q21 * sd[1]! + q22 * sd[2]!;
    let a = 1;
    if (j === 0) {
      d0x = ex;
      d0y = ey;
      d0z = ez;
    } else {
      const c = ex * d0x + ey * d0y + ez * d0z;
      a = c >= AGREE_HI ? 1 : c <= AGREE_LO ? 0 : (c - AGREE_LO) / (AGREE_HI - AGREE_LO);
    }
    const w = WW[q * K + j]! * a;
    WN[j] = w;
    wsum += w;
    SAMP[j] = S;
    CI[j] = ci;
    cnt++;
  }
  let pinW = 0,
    anchorW = 0;
  let frizz = 0,
    cr = 0,
    cg = 0,
    cb = 0,
    anchor = -1;
  for (let j = 0; j < cnt; j++) {
    const w = (WN[j] = WN[j]! / wsum);
    const S = SAMP[j]!;
    if (S.pinS > 0) {
      // the gather uses the layout's weights (pinned neighbours also keep the strand from fading)
      const lw = WW[q * K + j]!;
      pinW += lw;
      if (lw > anchorW) {
        anchorW = lw;
        anchor = j;
      }
    }
    if (w === 0) continue;
    const fo = 12 * CI[j]!;
    frizz += w * flat[fo + 6]!;
    cr += w * flat[fo + 7]!;
    cg += w * flat[fo + 8]!;
    cb += w * flat[fo + 9]!;
  }
  const afo = anchor >= 0 ? 12 * CI[anchor]! : 0;
  ST[RX] = rx;
  ST[RY] = ry;
  ST[RZ] = rz;
  ST[FRIZZ] = frizz;
  ST[CR] = cr;
  ST[CG] = cg;
  ST[CB] = cb;
  ST[GATHER] = anchor >= 0 ? Math.min(1, pinW / PIN_SHARE) : 0;
  ST[PIN_S] = anchor >= 0 ? SAMP[anchor]!.pinS : 1;
  ST[PIN_R] = anchor >= 0 ? PIN_GATHER * flat[afo + 10]! : 0;
  ST[AFO] = afo;
  SI[0] = cnt;
  SI[1] = anchor;
}

/**
 * The current strand's end (after setup): each neighbour's end (its tip, or the cut edge on this
 * root's side) as a plane across its tip tangent, blended (T . p = c), and the neighbours' mean
 * length; and for psi, T turned back into each neighbour's frame.
 */
function setupEnds(flat: Float64Array): void {
  const cnt = SI[0]!,
    rx = ST[RX]!,
    ry = ST[RY]!,
    rz = ST[RZ]!;
  let Tx = 0,
    Ty = 0,
    Tz = 0,
    Tc = 0,
    lbar = 0;
  for (let j = 0; j < cnt; j++) {
    const w = WN[j]!;
    if (w === 0) continue;
    const S = SAMP[j]!;
    const fo = 12 * CI[j]!;
    const tip = S.tip;
    let L = S.length,
      Ex = tip[0]!,
      Ey = tip[1]!,
      Ez = tip[2]!,
      tx = tip[3]!,
      ty = tip[4]!,
      tz = tip[5]!;
    if (S.rim) {
      // strand cuts: the cut edge on the side of the cluster where this root lies
      const keep = rimAt(S.rim, rx - flat[fo]!, ry - flat[fo + 1]!, rz - flat[fo + 2]!);
      if (keep < 1) {
        L *= keep;
        const u = L * SAMPLE_INV;
        const i = Math.min(Math.floor(u), S.count - 2);
        const t = u - i;
        const UV = S.UV,
          o = STRIDE * i,
          p = o + STRIDE;
        const ax = UV[o]! + UV[o + 3]!,
          ay = UV[o + 1]! + UV[o + 4]!,
          az = UV[o + 2]! + UV[o + 5]!;
        const bx = UV[p]! + UV[p + 3]!,
          by = UV[p + 1]! + UV[p + 4]!,
          bz = UV[p + 2]! + UV[p + 5]!;
        Ex = flat[fo]! + ax + (bx - ax) * t;
        Ey = flat[fo + 1]! + ay + (by - ay) * t;
        Ez = flat[fo + 2]! + az + (bz - az) * t;
        const l = Math.sqrt((bx - ax) * (bx - ax) + (by - ay) * (by - ay) + (bz - az) * (bz - az));
        if (l > 1e-9) {
          tx = (bx - ax) / l;
          ty = (by - ay) / l;
          tz = (bz - az) / l;
        }
      }
    }
    Tx += w * tx;
    Ty += w * ty;
    Tz += w * tz;
    Tc += w * (Ex * tx + Ey * ty + Ez * tz);
    lbar += w * L;
  }
  ST[LBAR] = lbar;
  ST[PLANE] = Math.sqrt(Tx * Tx + Ty * Ty + Tz * Tz);
  END[0] = Tx;
  END[1] = Ty;
  END[2] = Tz;
  END[3] = Tx * rx + Ty * ry + Tz * rz - Tc;
  END[4] = Tc;
  // psi's turn of T back into each neighbour's frame: T . (Q U) = (Q^T T) . U
  for (let j = 0; j < cnt; j++) {
    const w = WN[j]!,
      o9 = 9 * j;
    TAU[3 * j] = w * (QM[o9]! * Tx + QM[o9 + 3]! * Ty + QM[o9 + 6]! * Tz);
    TAU[3 * j + 1] = w * (QM[o9 + 1]! * Tx + QM[o9 + 4]! * Ty + QM[o9 + 7]! * Tz);
    TAU[3 * j + 2] = w * (QM[o9 + 2]! * Tx + QM[o9 + 5]! * Ty + QM[o9 + 8]! * Tz);
  }
}

/**
 * psi(s) = T . p(s) - c along the strand's unpushed curve at s (p(s) blended from the neighbours,
 * mixed towards the anchor's curve as a gathered strand is): where it turns positive the strand
 * has reached its end plane.
 */
function psiAt(s: number, flat: Float64Array): number {
  const cnt = SI[0]!,
    gather = ST[GATHER]!;
  const u = s * SAMPLE_INV + 0.5;
  const Tx = END[0]!,
    Ty = END[1]!,
    Tz = END[2]!;
  let v = END[3]!;
  for (let j = 0; j < cnt; j++) {
    const w = WN[j]!;
    if (w === 0) continue;
    const S = SAMP[j]!;
    const UV = S.UV,
      o = STRIDE * Math.min(u | 0, S.count - 1);
    v +=
      TAU[3 * j]! * UV[o]! +
      TAU[3 * j + 1]! * UV[o + 1]! +
      TAU[3 * j + 2]! * UV[o + 2]! +
      w * (Tx * UV[o + 3]! + Ty * UV[o + 4]! + Tz * UV[o + 5]!);
  }
  if (gather > 0) {
    const g = gather * Math.min(1, s / ST[PIN_S]!);
    if (g > 0) {
      const A = SAMP[SI[1]!]!,
        afo = ST[AFO]!;
      const UV = A.UV,
        o = STRIDE * Math.min(u | 0, A.count - 1);
      const va =
        Tx * (flat[afo]! + UV[o]! + UV[o + 3]!) +
        Ty * (flat[afo + 1]! + UV[o + 1]! + UV[o + 4]!) +
        Tz * (flat[afo + 2]! + UV[o + 2]! + UV[o + 5]!) -
        END[4]!;
      v += g * (va - v);
    }
  }
  return v;
}

/**
 * Where the current strand ends (cm along its curve): from the neighbours' mean length forward to
 * the blended end plane (reaching on along their tips at most extensionOf), or back towards the
 * root to it when the mean length is already past it.
 */
function endLength(flat: Float64Array): number {
  const lbar = ST[LBAR]!;
  if (ST[PLANE]! < MIN_END_PLANE) return lbar;
  const smax = lbar + extensionOf(lbar);
  let sa = lbar,
    fa = psiAt(sa, flat);
  if (fa < 0) {
    while (sa < smax) {
      const sb = Math.min(smax, sa + END_STEP_CM);
      const fb = psiAt(sb, flat);
      if (fb >= 0) return sa + ((sb - sa) * -fa) / (fb - fa);
      sa = sb;
      fa = fb;
    }
    return smax;
  }
  while (sa > 0) {
    const s0 = Math.max(0, sa - END_STEP_CM);
    const f0 = psiAt(s0, flat);
    if (f0 < 0) return s0 + ((sa - s0) * -f0) / (fa - f0);
    sa = s0;
    fa = f0;
  }
  return 0;
}

const inputsOf = (
  cs: readonly FillSource[],
  pool: Pick<FillRoots, 'positions' | 'normals'>,
  layout: Pick<FillLayout, 'roots' | 'nb' | 'w'>,
  sampled: (Sampled2 | undefined)[],
  sample: (cluster: number) => Sampled2,
): Inputs => ({
  P: pool.positions,
  N: pool.normals,
  NB: layout.nb,
  WW: layout.w,
  ROOTS: layout.roots,
  flat: flatSources(cs),
  sampled,
  sample,
});

// ---- the points -----------------------------------------------------------------------------

const grad = new Float64Array(3);
let accBuf = new Float64Array(192);
/** The blended curve's scratch (3 per point), kept between calls. */
function accOf(len: number): Float64Array {
  if (accBuf.length < len) accBuf = new Float64Array(len);
  return accBuf;
}
let arcBuf = new Float64Array(64);
let sBuf = new Float64Array(64);
let iBuf = new Int32Array(64);

/**
 * Where along its curve each of the n points of the current strand, L long, lies (cm), into sk:
 * evenly; a gathered one has a point on its pin, evenly before and after it. Returns the pin's
 * point for a gathered strand (its last point when it ends short of the pin), or 0.
 */
function spacing(sk: Float64Array, n: number, L: number, gathered: boolean, flat: Float64Array): number {
  const pinS = ST[PIN_S]!;
  if (gathered && L > pinS && n > 2) {
    // its way across to the anchor: k points up to the pin (at most FILL2_SPACING_CM apart along
    // the way across), the rest after it
    const across = gatherExtra(flat) - FILL2_SPACING_CM;
    const after = Math.ceil((L - pinS) / FILL2_SPACING_CM - 1e-9);
    const k = Math.max(1, Math.min(n - 1 - Math.max(1, after), Math.ceil((pinS + across) / FILL2_SPACING_CM - 1e-9)));
    const a = pinS / k,
      b = (L - pinS) / (n - 1 - k);
    for (let j = 0; j <= k; j++) sk[j] = a * j;
    for (let j = k + 1; j < n; j++) sk[j] = pinS + b * (j - k);
    return k;
  }
  const ds = n > 1 ? L / (n - 1) : 0;
  for (let j = 0; j < n; j++) sk[j] = ds * j;
  // a gathered strand ending short of its pin is spread evenly along its way across whole
  return gathered ? n - 1 : 0;
}

/**
 * Shapes the strands of layout roots [from, to) into `out`, strand i of the run at float
 * outAt + 3 cap i, each with as many points as its length needs (at most cap), their counts
 * into reals[realsAt + i] and their colours into colours from strand `colourAt` on. With
 * `only`, just the strands i with only[i] = 1 (an edit's stale ones: one call for a whole group,
 * not one per run of them). Returns whether some strand needed more than cap (and was cut short).
 */
export function shapeStrands2(
  cs: readonly FillSource[],
  pool: Pick<FillRoots, 'positions' | 'normals'>,
  layout: Pick<FillLayout, 'roots' | 'nb' | 'w' | 'fade'>,
  from: number,
  to: number,
  cap: number,
  sampled: (Sampled2 | undefined)[],
  sample: (cluster: number) => Sampled2,
  field: DistanceField,
  out: Float32Array,
  outAt: number,
  reals: Int32Array,
  realsAt: number,
  colours: Float32Array,
  colourAt: number,
  only?: Uint8Array,
): boolean {
  const inp = inputsOf(cs, pool, layout, sampled, sample);
  const flat = inp.flat;
  let over = false;
  const FADE = layout.fade!;
  const DIRS = unitDirections();
  const mask = nearMask(field, MARGIN).grid;
  const bits = mask?.bits;
  const [mox, moy, moz] = mask?.origin ?? [0, 0, 0];
  const minv = mask?.inv ?? 0;
  const [mcx, mcy, mcz] = mask?.cells ?? [0, 0, 0];
  // the field's grid read inline (GridDistanceField's arithmetic), as version 1 does
  const G = field instanceof GridDistanceField ? field.grid : null;
  const gv = G?.values;
  const [gox, goy, goz] = G?.origin ?? [0, 0, 0];
  const [gnx, gny, gnz] = G?.dims ?? [0, 0, 0];
  const ginv = G ? 1 / G.cell : 0;
  const gsz = gnx * gny;
  // the coarse field the points on the head are fitted with (none without a grid: no fitting)
  const C = G ? coarseField(G) : null;
  const box = field.bounds;
  const bx0 = box ? box.min[0] : -Infinity,
    by0 = box ? box.min[1] : -Infinity,
    bz0 = box ? box.min[2] : -Infinity,
    bx1 = box ? box.max[0] : Infinity,
    by1 = box ? box.max[1] : Infinity,
    bz1 = box ? box.max[2] : Infinity;
  const acc = accOf(3 * cap);
  if (sBuf.length < cap) {
    sBuf = new Float64Array(cap);
    iBuf = new Int32Array(cap);
  }
  const sk = sBuf,
    idx = iBuf;
  const ROOT_IDS = inp.ROOTS;
  for (let q = from; q < to; q++) {
    if (only && only[q - from] !== 1) continue;
    setup(inp, q);
    const cnt = SI[0]!,
      rx = ST[RX]!,
      ry = ST[RY]!,
      rz = ST[RZ]!,
      frizz = ST[FRIZZ]!;
    const root = ROOT_IDS[q]!;
    // its length (to its end plane, less its fade) and so its points; a gathered strand is drawn
    // out across to its anchor by at most gatherExtra, and has one point on the pin
    setupEnds(flat);
    const L = endLength(flat) * FADE[q]!;
    const gathered = ST[GATHER]! > 0 && L > 0;
    const wanted = pointsFor(gathered ? L + gatherExtra(flat) : L);
    if (wanted > cap) over = true;
    let n = Math.min(cap, wanted);
    const kPin = spacing(sk, n, L, gathered, flat);
    const ds = n > 1 ? sk[n - 1]! / (n - 1) : 0;
    // each point's nearest sample (a quarter centimetre apart), before a neighbour's own end
    for (let k = 0; k < n; k++) idx[k] = (sk[k]! * SAMPLE_INV + 0.5) | 0;
    // the blended curve, neighbour by neighbour (each one's turn in locals for its run of points);
    // each point takes the neighbour's nearest sample, a quarter centimetre apart
    acc[0] = rx;
    acc[1] = ry;
    acc[2] = rz;
    for (let j = 0; j < cnt; j++) {
      const w = WN[j]!;
      if (w === 0) continue;
      const S = SAMP[j]!;
      const o9 = 9 * j;
      const q00 = w * QM[o9]!,
        q01 = w * QM[o9 + 1]!,
        q02 = w * QM[o9 + 2]!,
        q10 = w * QM[o9 + 3]!,
        q11 = w * QM[o9 + 4]!,
        q12 = w * QM[o9 + 5]!,
        q20 = w * QM[o9 + 6]!,
        q21 = w * QM[o9 + 7]!,
        q22 = w * QM[o9 + 8]!;
      const UV = S.UV,
        last = S.count - 1;
      // the nearest neighbour (always weighed) starts the sum at the root
      const first = j === 0;
      for (let k = 1; k < n; k++) {
        const i = Math.min(idx[k]!, last);
        const o = STRIDE * i;
        const Ux = UV[o]!,
          Uy = UV[o + 1]!,
          Uz = UV[o + 2]!;
        const ax = q00 * Ux + q01 * Uy + q02 * Uz + w * UV[o + 3]!,
          ay = q10 * Ux + q11 * Uy + q12 * Uz + w * UV[o + 4]!,
          az = q20 * Ux + q21 * Uy + q22 * Uz + w * UV[o + 5]!;
        if (first) {
          acc[3 * k] = rx + ax;
          acc[3 * k + 1] = ry + ay;
          acc[3 * k + 2] = rz + az;
        } else {
          acc[3 * k] += ax;
          acc[3 * k + 1] += ay;
          acc[3 * k + 2] += az;
        }
      }
      const tw = S.twist;
      if (tw) {
        // twist turns the part of the root's offset within the cluster's radius about the curve
        const fo = 12 * CI[j]!;
        const ddx = rx - flat[fo]!,
          ddy = ry - flat[fo + 1]!,
          ddz = rz - flat[fo + 2]!;
        const dl = Math.sqrt(ddx * ddx + ddy * ddy + ddz * ddz);
        const radius = flat[fo + 10]!;
        const clip = dl > radius ? radius / dl : 1;
        const ex = ddx * clip,
          ey = ddy * clip,
          ez = ddz * clip;
        for (let k = 1; k < n; k++) {
          const i = Math.min(idx[k]!, last);
          const sn = tw.sin[i]!,
            co = tw.cos[i]!;
          const ax = tw.axis[3 * i]!,
            ay = tw.axis[3 * i + 1]!,
            az = tw.axis[3 * i + 2]!;
          const ad = ax * ex + ay * ey + az * ez;
          acc[3 * k] += w * (ex * (co - 1) + (ay * ez - az * ey) * sn + ax * ad * (1 - co));
          acc[3 * k + 1] += w * (ey * (co - 1) + (az * ex - ax * ez) * sn + ay * ad * (1 - co));
          acc[3 * k + 2] += w * (ez * (co - 1) + (ax * ey - ay * ex) * sn + az * ad * (1 - co));
        }
      }
    }
    if (C) {
      const moved = fitToHead(acc, idx, n, ds, C);
      if (!gathered && (endOnPlane(acc, sk, n) || moved)) n = respread(acc, n, cap);
    }
    reals[realsAt + q - from] = n;
    if (ST[GATHER]! > 0) gatherInto(acc, sk, n, kPin, flat);
    // frizz: the paper's random walk within a radius, its steps scaled to the spacing (a cluster's is 2 cm)
    const step = frizz * FRIZZ_RADIUS_CM * (ds / FILL2_SPACING_CM);
    let fx = 0,
      fy = 0,
      fz = 0,
      Dx = 0,
      Dy = 0,
      Dz = 0;
    let o = outAt + 3 * cap * (q - from);
    let px0 = rx,
      py0 = ry,
      pz0 = rz;
    for (let k = 0; k < n; k++) {
      if (k > 0 && step > 0) {
        const hh = hash2(root, k);
        const di = (hh >>> 16) * 3;
        const yy = ((hh & 0xffff) / 65536) * step;
        fx += yy * DIRS[di]!;
        fy += yy * DIRS[di + 1]!;
        fz += yy * DIRS[di + 2]!;
        const f2 = fx * fx + fy * fy + fz * fz;
        if (f2 > FRIZZ_RADIUS_CM * FRIZZ_RADIUS_CM) {
          const sc = FRIZZ_RADIUS_CM / Math.sqrt(f2);
          fx *= sc;
          fy *= sc;
          fz *= sc;
        }
      }
      // a push out of the head carries the rest of the strand with it: it slides over the head
      const x0 = acc[3 * k]! + fx + Dx,
        y0 = acc[3 * k + 1]! + fy + Dy,
        z0 = acc[3 * k + 2]! + fz + Dz;
      let x = x0,
        y = y0,
        z = z0;
      // kept out of the head (version 1's push, the fine field read inline); a step the push
      // stretched past SEG_MOST_CM is shortened towards the last point and pushed again
      if (k > 0 && x >= bx0 && y >= by0 && z >= bz0 && x <= bx1 && y <= by1 && z <= bz1) {
        let look = true;
        if (bits) {
          const mx = (x - mox) * minv,
            my = (y - moy) * minv,
            mz = (z - moz) * minv;
          if (mx >= 0 && my >= 0 && mz >= 0 && mx < mcx && my < mcy && mz < mcz)
            look = bits[Math.floor(mx) + mcx * (Math.floor(my) + mcy * Math.floor(mz))] === 1;
        }
        if (look) {
          for (let it = 0; it < 6; it++) {
            const ux = (x - gox) * ginv,
              uy = (y - goy) * ginv,
              uz = (z - goz) * ginv;
            let d: number;
            if (gv && ux >= 0 && uy >= 0 && uz >= 0 && ux <= gnx - 1 && uy <= gny - 1 && uz <= gnz - 1) {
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
            const sp = MARGIN - d;
            x += grad[0]! * sp;
            y += grad[1]! * sp;
            z += grad[2]! * sp;
            // a short first step lands within a hair of the margin; a deeper point is looked at again
            if (sp < SHORT_STEP_CM && it === 0) break;
          }
        }
      }
      if (k > 0 && (x !== x0 || y !== y0 || z !== z0)) {
        const sx = x - px0,
          sy = y - py0,
          sz = z - pz0;
        let sl = Math.sqrt(sx * sx + sy * sy + sz * sz);
        // each push turns the step further along the head, so a few tries bring it within bounds
        for (let t = 0; t < SEG_TRIES && sl > SEG_MOST_CM; t++) {
          const f = SEG_BACK_CM / sl;
          PT[0] = px0 + (x - px0) * f;
          PT[1] = py0 + (y - py0) * f;
          PT[2] = pz0 + (z - pz0) * f;
          pushOut(field, PT);
          x = PT[0]!;
          y = PT[1]!;
          z = PT[2]!;
          sl = Math.sqrt((x - px0) * (x - px0) + (y - py0) * (y - py0) + (z - pz0) * (z - pz0));
        }
      }
      Dx += x - x0;
      Dy += y - y0;
      Dz += z - z0;
      px0 = x;
      py0 = y;
      pz0 = z;
      out[o++] = x;
      out[o++] = y;
      out[o++] = z;
    }
    if (n < cap) reals[realsAt + q - from] = splitLong(out, outAt + 3 * cap * (q - from), n, cap, field);
    const ci3 = (colourAt + q - from) * 3;
    colours[ci3] = ST[CR]!;
    colours[ci3 + 1] = ST[CG]!;
    colours[ci3 + 2] = ST[CB]!;
  }
  return over;
}

/**
 * The turned curves are exact on a sphere; on a head they drift off it or into it (a fill root on
 * the crown following a lock down the flatter side ends centimetres out). Every FIT_EVERY-th point
 * where its neighbours lie on the head (beta of them, their bend) goes that far towards their
 * height over the head there, along the head's normal, read from the coarse field; the moves are
 * shared out linearly between those points, from nothing at the root, and the last one is carried
 * on past where they leave the head (the hanging part hangs from where the strand left it).
 */
function fitToHead(acc: Float64Array, idx: Int32Array, n: number, ds: number, C: CoarseField): boolean {
  const cnt = SI[0]!;
  const cv = C.values,
    O = C.origin,
    Dm = C.dims;
  const cox = O[0],
    coy = O[1],
    coz = O[2],
    cnx = Dm[0],
    cny = Dm[1],
    cnz = Dm[2];
  const cinv = 1 / C.cell,
    csz = cnx * cny;
  let prev = 0,
    px = 0,
    py = 0,
    pz = 0,
    bent = false;
  for (let k = FIT_EVERY; ; k += FIT_EVERY) {
    if (k > n - 1) k = n - 1;
    let beta = 0,
      h = 0;
    for (let j = 0; j < cnt; j++) {
      const w = WN[j]!;
      if (w === 0) continue;
      const S = SAMP[j]!;
      const o = STRIDE * Math.min(idx[k]!, S.count - 1);
      beta += w * S.UV[o + 6]!;
      h += w * S.UV[o + 7]!;
    }
    let mx = px,
      my = py,
      mz = pz;
    if (beta > 0) {
      // where the point is with the moves so far carried on
      const x = acc[3 * k]! + px,
        y = acc[3 * k + 1]! + py,
        z = acc[3 * k + 2]! + pz;
      const ux = (x - cox) * cinv,
        uy = (y - coy) * cinv,
        uz = (z - coz) * cinv;
      if (ux >= 0 && uy >= 0 && uz >= 0 && ux <= cnx - 1 && uy <= cny - 1 && uz <= cnz - 1) {
        const i = Math.min(Math.floor(ux), cnx - 2),
          jj = Math.min(Math.floor(uy), cny - 2),
          kk = Math.min(Math.floor(uz), cnz - 2);
        const tx = ux - i,
          ty = uy - jj,
          tz = uz - kk;
        const c = i + cnx * jj + csz * kk;
        const v000 = cv[c]!,
          v100 = cv[c + 1]!,
          v010 = cv[c + cnx]!,
          v110 = cv[c + cnx + 1]!,
          v001 = cv[c + csz]!,
          v101 = cv[c + csz + 1]!,
          v011 = cv[c + csz + cnx]!,
          v111 = cv[c + csz + cnx + 1]!;
        const c00 = v000 + (v100 - v000) * tx,
          c10 = v010 + (v110 - v010) * tx,
          c01 = v001 + (v101 - v001) * tx,
          c11 = v011 + (v111 - v011) * tx;
        const c0 = c00 + (c10 - c00) * ty,
          c1 = c01 + (c11 - c01) * ty;
        const d = c0 + (c1 - c0) * tz;
        if (d < HEIGHT_MAX_CM) {
          let t = d + beta * (h - d);
          if (t < MARGIN) t = MARGIN;
          // far above since the last fitted point: the head has fallen away under the strand
          // (past a jaw, an ear, the nape): it is left there, the hair leaves the head
          const e = d - t;
          if (e > FIT_PULL_CM) t = e >= FIT_FREE_CM ? d : d - FIT_PULL_CM * (FIT_FREE_CM - e) * FIT_TAPER;
          const wx = 1 - tx,
            wy = 1 - ty,
            wz = 1 - tz;
          const gx =
            (v100 - v000) * wy * wz + (v110 - v010) * ty * wz + (v101 - v001) * wy * tz + (v111 - v011) * ty * tz;
          const gy =
            (v010 - v000) * wx * wz + (v110 - v100) * tx * wz + (v011 - v001) * wx * tz + (v111 - v101) * tx * tz;
          const gz =
            (v001 - v000) * wx * wy + (v101 - v100) * tx * wy + (v011 - v010) * wx * ty + (v111 - v110) * tx * ty;
          const l = Math.sqrt(gx * gx + gy * gy + gz * gz);
          if (l > 1e-12) {
            // at most FIT_RATE cm of move per cm along the strand: its steps stretch little
            let f = (t - d) / l;
            const most = FIT_RATE * (k - prev) * ds;
            if (f > most) f = most;
            else if (f < -most) f = -most;
            if (f > FIT_QUIET * (k - prev) * ds || f < -FIT_QUIET * (k - prev) * ds) bent = true;
            mx += gx * f;
            my += gy * f;
            mz += gz * f;
          }
        }
      }
    }
    // the moves of points prev+1 .. k, shared out linearly from the last fitted point's; past
    // where the neighbours leave the head the last move is carried on to the tip
    const last = !(beta > 0) || k === n - 1;
    // nothing moved yet and nothing more to move: the strand is left as it is
    if (last && mx === 0 && my === 0 && mz === 0 && px === 0 && py === 0 && pz === 0) return bent;
    const per = 1 / (k - prev);
    for (let q = prev + 1; q <= k; q++) {
      const f = (q - prev) * per;
      acc[3 * q] += px + (mx - px) * f;
      acc[3 * q + 1] += py + (my - py) * f;
      acc[3 * q + 2] += pz + (mz - pz) * f;
    }
    if (last) {
      // carried on along the strand, less its part across the end plane over the next points:
      // the strand still ends on the plane its length was found on
      const T0 = END[0]!,
        T1 = END[1]!,
        T2 = END[2]!;
      const tl = ST[PLANE]!;
      const across = tl >= MIN_END_PLANE ? (mx * T0 + my * T1 + mz * T2) / (tl * tl) : 0;
      for (let q = k + 1; q < n; q++) {
        const f = across * Math.min(1, (q - k) / FIT_EVERY);
        acc[3 * q] += mx - f * T0;
        acc[3 * q + 1] += my - f * T1;
        acc[3 * q + 2] += mz - f * T2;
      }
      return bent;
    }
    prev = k;
    px = mx;
    py = my;
    pz = mz;
  }
}

let endBuf = new Float64Array(192);

/** Moves the point p out of the head to the margin, looking again until it is (the rare second push). */
function pushOut(field: DistanceField, p: Float64Array): void {
  for (let it = 0; it < 6; it++) {
    const x = p[0]!,
      y = p[1]!,
      z = p[2]!;
    if (field.bounds && !inBox(field, x, y, z, 0)) return;
    const d = field.gradient(x, y, z, grad);
    if (!(d < MARGIN)) return;
    p[0] = x + grad[0]! * (MARGIN - d);
    p[1] = y + grad[1]! * (MARGIN - d);
    p[2] = z + grad[2]! * (MARGIN - d);
  }
}

/** A step longer than this after its pushes is split in two where the strand has room (cm). */
const SEG_SPLIT_CM = 2.4;

/**
 * Splits each step of the n-point strand at out[start..] still longer than SEG_SPLIT_CM (where
 * pushes along the head's normal lengthen it as much as they shorten it: down the back of the
 * head onto the neck) at its middle, pushed out of the head, while the strand has room for a
 * point. Returns its points.
 */
function splitLong(out: Float32Array, start: number, n: number, cap: number, field: DistanceField): number {
  while (n < cap) {
    let at = -1,
      most = SEG_SPLIT_CM * SEG_SPLIT_CM;
    for (let k = 1; k < n; k++) {
      const o = start + 3 * k;
      const dx = out[o]! - out[o - 3]!,
        dy = out[o + 1]! - out[o - 2]!,
        dz = out[o + 2]! - out[o - 1]!;
      const l2 = dx * dx + dy * dy + dz * dz;
      if (l2 > most) {
        most = l2;
        at = k;
      }
    }
    if (at < 0) break;
    const o = start + 3 * at;
    out.copyWithin(o + 3, o, start + 3 * n);
    PT[0] = (out[o - 3]! + out[o + 3]!) / 2;
    PT[1] = (out[o - 2]! + out[o + 4]!) / 2;
    PT[2] = (out[o - 1]! + out[o + 5]!) / 2;
    pushOut(field, PT);
    out[o] = PT[0]!;
    out[o + 1] = PT[1]!;
    out[o + 2] = PT[2]!;
    n++;
  }
  return n;
}

/** T . p - c at point k of acc: how far past the end plane it lies (times |T|). */
const pastPlane = (acc: Float64Array, k: number): number =>
  END[0]! * acc[3 * k]! + END[1]! * acc[3 * k + 1]! + END[2]! * acc[3 * k + 2]! - END[4]!;

/**
 * Fitting a strand to the head moves it along the head's normal, which below the head's widest
 * part has a share downwards: a strand whose end was on its end plane can reach past it. Its
 * points are then spread evenly again up to where it crosses the plane (along the same polyline).
 */
function endOnPlane(acc: Float64Array, sk: Float64Array, n: number): boolean {
  if (ST[PLANE]! < MIN_END_PLANE || n < 3) return false;
  if (!(pastPlane(acc, n - 1) > END_SLACK_CM * ST[PLANE]!)) return false;
  // the last point short of the plane, and where the polyline crosses it after that
  let k = n - 2;
  while (k > 0 && !(pastPlane(acc, k) < 0)) k--;
  if (k === 0) return false;
  const a = pastPlane(acc, k),
    b = pastPlane(acc, k + 1);
  const end = sk[k]! + ((sk[k + 1]! - sk[k]!) * -a) / (b - a);
  if (endBuf.length < 3 * n) endBuf = new Float64Array(3 * n);
  const src = endBuf;
  for (let i = 0; i < 3 * n; i++) src[i] = acc[i]!;
  let seg = 1;
  for (let j = 1; j < n; j++) {
    const s = (end * j) / (n - 1);
    while (seg < n - 1 && sk[seg]! < s) seg++;
    const s0 = sk[seg - 1]!,
      s1 = sk[seg]!;
    const t = s1 > s0 ? Math.min(1, (s - s0) / (s1 - s0)) : 0;
    for (let d = 0; d < 3; d++)
      acc[3 * j + d] = src[3 * seg - 3 + d]! + (src[3 * seg + d]! - src[3 * seg - 3 + d]!) * t;
  }
  return true;
}

/**
 * A strand bent by its fit or cut back to its plane may have stretched steps: spread its points
 * evenly along it again, as many as its new length needs (at most cap). Returns how many.
 */
function respread(acc: Float64Array, n: number, cap: number): number {
  // squared steps first: most bent strands have none too long, and are left without a sqrt
  let stretched = false;
  for (let k = 1; k < n && !stretched; k++) {
    const dx = acc[3 * k]! - acc[3 * k - 3]!,
      dy = acc[3 * k + 1]! - acc[3 * k - 2]!,
      dz = acc[3 * k + 2]! - acc[3 * k - 1]!;
    stretched = dx * dx + dy * dy + dz * dz > RESPREAD_CM * RESPREAD_CM;
  }
  if (!stretched) return n;
  if (arcBuf.length < n) arcBuf = new Float64Array(n);
  const arc = arcBuf;
  arc[0] = 0;
  for (let k = 1; k < n; k++) {
    const dx = acc[3 * k]! - acc[3 * k - 3]!,
      dy = acc[3 * k + 1]! - acc[3 * k - 2]!,
      dz = acc[3 * k + 2]! - acc[3 * k - 1]!;
    arc[k] = arc[k - 1]! + Math.sqrt(dx * dx + dy * dy + dz * dz);
  }
  const total = arc[n - 1]!;
  const m = Math.min(cap, Math.max(n, pointsFor(total)));
  if (endBuf.length < 3 * n) endBuf = new Float64Array(3 * n);
  const src = endBuf;
  for (let i = 0; i < 3 * n; i++) src[i] = acc[i]!;
  let seg = 1;
  for (let j = 1; j < m - 1; j++) {
    const s = (total * j) / (m - 1);
    while (seg < n - 1 && arc[seg]! < s) seg++;
    const a = arc[seg - 1]!,
      b = arc[seg]!;
    const t = b > a ? Math.min(1, (s - a) / (b - a)) : 0;
    for (let d = 0; d < 3; d++)
      acc[3 * j + d] = src[3 * seg - 3 + d]! + (src[3 * seg + d]! - src[3 * seg - 3 + d]!) * t;
  }
  for (let d = 0; d < 3; d++) acc[3 * (m - 1) + d] = src[3 * (n - 1) + d]!;
  return m;
}

/**
 * A gathered strand's offset from its anchor's curve shrinks linearly from the root to the pin,
 * to within the anchor's radius, and stays there past it (the strand goes into the tail). Pulling
 * the strand across stretches its steps up to the pin: those points are spread evenly again
 * along it, from the root to the point on the pin (kPin), which stays where it is.
 */
function gatherInto(acc: Float64Array, sk: Float64Array, n: number, kPin: number, flat: Float64Array): void {
  const A = SAMP[SI[1]!]!,
    afo = ST[AFO]!,
    gather = ST[GATHER]!,
    pinS = ST[PIN_S]!,
    pinR = ST[PIN_R]!;
  const UV = A.UV,
    last = A.count - 1;
  const ax0 = flat[afo]!,
    ay0 = flat[afo + 1]!,
    az0 = flat[afo + 2]!;
  for (let k = 1; k < n; k++) {
    const s = sk[k]!;
    const o = STRIDE * Math.min((s * SAMPLE_INV + 0.5) | 0, last);
    const ex = acc[3 * k]! - (ax0 + UV[o]! + UV[o + 3]!),
      ey = acc[3 * k + 1]! - (ay0 + UV[o + 1]! + UV[o + 4]!),
      ez = acc[3 * k + 2]! - (az0 + UV[o + 2]! + UV[o + 5]!);
    const el = Math.sqrt(ex * ex + ey * ey + ez * ez);
    const kappa = el > pinR ? pinR / el : 1;
    const g = gather * Math.min(1, s / pinS) * (1 - kappa);
    acc[3 * k] -= g * ex;
    acc[3 * k + 1] -= g * ey;
    acc[3 * k + 2] -= g * ez;
  }
  const m = kPin > 1 ? kPin : 0;
  if (m === 0) return;
  if (arcBuf.length < m + 1) arcBuf = new Float64Array(m + 1);
  const arc = arcBuf;
  arc[0] = 0;
  for (let k = 1; k <= m; k++) {
    const dx = acc[3 * k]! - acc[3 * k - 3]!,
      dy = acc[3 * k + 1]! - acc[3 * k - 2]!,
      dz = acc[3 * k + 2]! - acc[3 * k - 1]!;
    arc[k] = arc[k - 1]! + Math.sqrt(dx * dx + dy * dy + dz * dz);
  }
  const total = arc[m]!;
  if (!(total > 0)) return;
  const src = accOf2(3 * (m + 1));
  for (let i = 0; i < 3 * (m + 1); i++) src[i] = acc[i]!;
  let seg = 1;
  for (let k = 1; k < m; k++) {
    const s = (total * k) / m;
    while (seg < m && arc[seg]! < s) seg++;
    const a = arc[seg - 1]!,
      b = arc[seg]!;
    const t = b > a ? (s - a) / (b - a) : 0;
    for (let c = 0; c < 3; c++)
      acc[3 * k + c] = src[3 * seg - 3 + c]! + (src[3 * seg + c]! - src[3 * seg - 3 + c]!) * t;
  }
}

let acc2Buf = new Float64Array(192);
function accOf2(len: number): Float64Array {
  if (acc2Buf.length < len) acc2Buf = new Float64Array(len);
  return acc2Buf;
}

/**
 * Writes `count` strands shaped by shapeStrands2 (strand i at float 3 cap i of `from`, reals[i]
 * points) into out from float outAt on, n points each: a strand with fewer repeats its last.
 */
export function packStrands2(
  from: Float32Array,
  cap: number,
  reals: Int32Array,
  realsAt: number,
  count: number,
  n: number,
  out: Float32Array,
  outAt: number,
): void {
  for (let i = 0; i < count; i++) {
    const m = reals[realsAt + i]!;
    const src = 3 * cap * i,
      dst = outAt + 3 * n * i;
    for (let k = 0; k < 3 * m; k++) out[dst + k] = from[src + k]!;
    const x = from[src + 3 * m - 3]!,
      y = from[src + 3 * m - 2]!,
      z = from[src + 3 * m - 1]!;
    for (let k = m; k < n; k++) {
      out[dst + 3 * k] = x;
      out[dst + 3 * k + 1] = y;
      out[dst + 3 * k + 2] = z;
    }
  }
}

let runBuf = new Float32Array(0);
/** The scratch shapeStrands2 writes a run of `floats` into, kept between calls. */
export function runScratch(floats: number): Float32Array {
  if (runBuf.length < floats) runBuf = new Float32Array(Math.max(floats, 2 * runBuf.length));
  return runBuf;
}

/**
 * packStrands2 within one buffer: the strands shaped at stride cap from float at on are moved
 * down to stride n (n at most cap: each one lands at or before where it was, after the last).
 */
export function packInPlace(
  buf: Float32Array,
  at: number,
  cap: number,
  reals: Int32Array,
  realsAt: number,
  count: number,
  n: number,
): void {
  for (let i = 0; i < count; i++) {
    const m = reals[realsAt + i]!;
    const src = at + 3 * cap * i,
      dst = at + 3 * n * i;
    if (src !== dst) buf.copyWithin(dst, src, src + 3 * m);
    const e = dst + 3 * m - 3;
    const x = buf[e]!,
      y = buf[e + 1]!,
      z = buf[e + 2]!;
    for (let k = m; k < n; k++) {
      buf[dst + 3 * k] = x;
      buf[dst + 3 * k + 1] = y;
      buf[dst + 3 * k + 2] = z;
    }
  }
}
