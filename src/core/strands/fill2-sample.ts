// A cluster's control curve as fill version 2 reads it (fill2.ts): its offset from the root every
// SAMPLE_CM along its length, split into the part that lies on the head (turned into a fill
// root's frame) and the part that hangs off it (only carried across), continued straight along
// the tip for the extension a fill strand may need. Made once per cluster object, for any
// strand point count.
//
// Only + - * / sqrt and the project's sincos: the same bits in every engine.
import type { Cluster } from '../hair/cluster.ts';
import { sincos } from '../math/trig.ts';
import type { DistanceField } from '../surface/distance-field.ts';
import { FILL_BEND_CM, FILL_LIFT_CM } from './fill-bend.ts';
import { inBox } from './generate.ts';
import { rimLengths, rootAxes } from '../hair/strand-lengths.ts';

/** Distance between samples along the curve (cm). */
export const SAMPLE_CM = 0.25;
/** Numbers per sample in Sampled2.UV: U xyz, V xyz, bend, height. */
export const STRIDE = 8;
/** A fill strand that ends short of its neighbours' end reaches on along their tips at most this far (cm)... */
export const EXTEND_CM = 4;
/** ...and at most this share of its length (a short lock's fill is not drawn out to twice its length). */
export const EXTEND_SHARE = 0.3;
/** Heights over the head are kept up to this (cm): a fill strand is only fitted to the head near it. */
export const HEIGHT_MAX_CM = 10;
/** The end plane lies across the curve's direction over this much of its end (cm). */
export const END_SPAN_CM = 4;
/** Where along the curve its direction is read for parting (cm): past the lift off the root. */
export const DIRECTION_CM = 3;

const sc = new Float64Array(2);

/** How far a strand of neighbours up to `length` long may be extended. */
export const extensionOf = (length: number): number => Math.min(EXTEND_CM, EXTEND_SHARE * length);

export interface Sampled2 {
  /** Samples at s = 0, SAMPLE_CM, 2 SAMPLE_CM, ... (the last ones past the tip, on the tip's line). */
  readonly count: number;
  /**
   * Per sample (STRIDE numbers): U xyz and V xyz, their sum the offset from the root: U sums the
   * curve's steps while it lies on the head (a fill root turns them into its frame), V the steps
   * after it has left (hair that hangs keeps hanging the same way), the bend between fading over
   * FILL_BEND_CM as in version 1; then the bend (1 on the head, fading to 0 as it leaves, never
   * rising) and the height over the head (the field's distance, 0 inside, at most HEIGHT_MAX_CM).
   * One array: a lookup reads one run of memory.
   */
  readonly UV: Float64Array;
  /** The control curve's length (cm). */
  readonly length: number;
  /** World tip and its end plane's unit normal (the curve's direction over its last END_SPAN_CM). */
  readonly tip: Float64Array;
  /** Unit direction from the root to the curve DIRECTION_CM along (world): where the hair goes. */
  readonly dir: Float64Array;
  /** Length along the curve to its first pin (cm), or -1 with no pin. */
  readonly pinS: number;
  /** Sine and cosine of the cumulative twist and the segment axis per sample, when twisted. */
  readonly twist: { readonly sin: Float64Array; readonly cos: Float64Array; readonly axis: Float64Array } | null;
  /** Strand cuts at the cluster's edge per sector round its root (see rimLengths), null when uncut. */
  readonly rim: { readonly lengths: Float64Array; readonly axes: Float64Array } | null;
}

/** What version 2 sampling reads of a cluster (a Cluster, or its plain copy in a worker). */
export type Sample2Source = Pick<
  Cluster,
  'points' | 'twist' | 'rootNormal' | 'seed' | 'density' | 'strandLengths' | 'pins'
>;

/** The polyline length of a control curve (what sets a fill group's point count). */
export function curveLength(points: Cluster['points']): number {
  let L = 0;
  for (let k = 1; k < points.length; k++) {
    const a = points[k - 1]!,
      b = points[k]!;
    const dx = b[0] - a[0],
      dy = b[1] - a[1],
      dz = b[2] - a[2];
    L += Math.sqrt(dx * dx + dy * dy + dz * dz);
  }
  return L;
}

export function sampleCluster2(c: Sample2Source, field: DistanceField): Sampled2 {
  const P = c.points;
  const m = P.length;
  const cum = new Float64Array(m);
  for (let k = 1; k < m; k++) {
    const a = P[k - 1]!,
      b = P[k]!;
    const dx = b[0] - a[0],
      dy = b[1] - a[1],
      dz = b[2] - a[2];
    cum[k] = cum[k - 1]! + Math.sqrt(dx * dx + dy * dy + dz * dz);
  }
  const L = cum[m - 1]!;
  const r0 = P[0]!;
  const tipP = P[m - 1]!;
  // the tip's direction: the last segment that has a length
  let tx = 0,
    ty = -1,
    tz = 0;
  for (let k = m - 1; k > 0; k--) {
    const a = P[k - 1]!;
    const dx = tipP[0] - a[0],
      dy = tipP[1] - a[1],
      dz = tipP[2] - a[2];
    const l = Math.sqrt(dx * dx + dy * dy + dz * dz);
    if (l > 1e-9) {
      tx = dx / l;
      ty = dy / l;
      tz = dz / l;
      break;
    }
  }
  // the end plane's normal: the curve's direction over its last END_SPAN_CM (a lock cut where it
  // curves under would tilt a plane across its last segment, and the cut line with it)
  let nx = tx,
    ny = ty,
    nz = tz;
  {
    const s0 = Math.max(0, L - END_SPAN_CM);
    let k = 1;
    while (k < m - 1 && cum[k]! < s0) k++;
    const a = P[k - 1]!,
      b = P[k]!;
    const len = cum[k]! - cum[k - 1]!;
    const t = len > 1e-12 ? Math.min(1, Math.max(0, (s0 - cum[k - 1]!) / len)) : 0;
    const dx = tipP[0] - (a[0] + (b[0] - a[0]) * t),
      dy = tipP[1] - (a[1] + (b[1] - a[1]) * t),
      dz = tipP[2] - (a[2] + (b[2] - a[2]) * t);
    const l = Math.sqrt(dx * dx + dy * dy + dz * dz);
    if (l > 1e-9) {
      nx = dx / l;
      ny = dy / l;
      nz = dz / l;
    }
  }
  const count = Math.floor((L + extensionOf(L)) / SAMPLE_CM) + 3;
  // one buffer for the samples and what every strand reads first (its direction and tip): one run of memory
  const buf = new Float64Array(9 + STRIDE * count);
  const UV = buf.subarray(9);
  UV[6] = 1; // the root lies on the head
  const twisted = c.twist.some((t) => t !== 0);
  const tw = new Float64Array(m);
  for (let k = 1; k < m; k++) tw[k] = tw[k - 1]! + ((c.twist[k] ?? 0) * Math.PI) / 180;
  const angle = twisted ? new Float64Array(count) : null,
    axis = twisted ? new Float64Array(3 * count) : null;

  let seg = 1,
    bend = 1,
    px = 0,
    py = 0,
    pz = 0;
  for (let j = 0; j < count; j++) {
    const s = j * SAMPLE_CM;
    let ox: number, oy: number, oz: number;
    if (s <= L) {
      while (seg < m - 1 && cum[seg]! < s) seg++;
      const a = P[seg - 1]!,
        b = P[seg]!;
      const len = cum[seg]! - cum[seg - 1]!;
      const t = len > 1e-12 ? Math.min(1, Math.max(0, (s - cum[seg - 1]!) / len)) : 0;
      ox = a[0] + (b[0] - a[0]) * t - r0[0];
      oy = a[1] + (b[1] - a[1]) * t - r0[1];
      oz = a[2] + (b[2] - a[2]) * t - r0[2];
      if (angle && axis) {
        angle[j] = tw[seg - 1]! + (tw[seg]! - tw[seg - 1]!) * t;
        const l = len > 1e-12 ? len : 1;
        axis[3 * j] = (b[0] - a[0]) / l;
        axis[3 * j + 1] = (b[1] - a[1]) / l;
        axis[3 * j + 2] = (b[2] - a[2]) / l;
      }
    } else {
      // past the tip: straight on along it
      const e = s - L;
      ox = tipP[0] + tx * e - r0[0];
      oy = tipP[1] + ty * e - r0[1];
      oz = tipP[2] + tz * e - r0[2];
      if (angle && axis) {
        angle[j] = tw[m - 1]!;
        axis[3 * j] = tx;
        axis[3 * j + 1] = ty;
        axis[3 * j + 2] = tz;
      }
    }
    if (j > 0) {
      // the step's share that is turned: 1 on the head, fading as the curve leaves it, never rising
      // (outside the field's box the head is far: a worker's copy of the grid gives the same)
      const x = ox + r0[0],
        y = oy + r0[1],
        z = oz + r0[2];
      const far = inBox(field, x, y, z, 0) ? field.distance(x, y, z) : Infinity;
      const off = Math.min(1, Math.max(0, (far - FILL_LIFT_CM) / FILL_BEND_CM));
      if (1 - off < bend) bend = 1 - off;

      const dx = ox - px,
        dy = oy - py,
        dz = oz - pz;
      const o = STRIDE * j,
        p = o - STRIDE;
      UV[o] = UV[p]! + bend * dx;
      UV[o + 1] = UV[p + 1]! + bend * dy;
      UV[o + 2] = UV[p + 2]! + bend * dz;
      UV[o + 3] = UV[p + 3]! + (1 - bend) * dx;
      UV[o + 4] = UV[p + 4]! + (1 - bend) * dy;
      UV[o + 5] = UV[p + 5]! + (1 - bend) * dz;
      UV[o + 6] = bend;
      UV[o + 7] = Math.min(HEIGHT_MAX_CM, Math.max(0, far));
    }
    px = ox;
    py = oy;
    pz = oz;
  }
  // the direction the hair leaves in, from its offset a little way along (or its tip when shorter)
  const dj = Math.min(Math.round(DIRECTION_CM / SAMPLE_CM), Math.max(1, Math.floor(L / SAMPLE_CM)));
  let dx = UV[STRIDE * dj]! + UV[STRIDE * dj + 3]!,
    dy = UV[STRIDE * dj + 1]! + UV[STRIDE * dj + 4]!,
    dz = UV[STRIDE * dj + 2]! + UV[STRIDE * dj + 5]!;
  const dl = Math.sqrt(dx * dx + dy * dy + dz * dz);
  if (dl > 1e-9) {
    dx /= dl;
    dy /= dl;
    dz /= dl;
  } else {
    [dx, dy, dz] = c.rootNormal;
  }
  let twist: Sampled2['twist'] = null;
  if (angle && axis) {
    const sin = new Float64Array(count),
      cos = new Float64Array(count);
    for (let j = 0; j < count; j++) {
      sincos(angle[j]!, sc);
      sin[j] = sc[0]!;
      cos[j] = sc[1]!;
    }
    twist = { sin, cos, axis };
  }
  const pin = c.pins.length > 0 ? c.pins[0]! : -1;
  const lengths = rimLengths(c);
  return {
    count,
    UV,
    length: L,
    tip: fill(buf.subarray(3, 9), [tipP[0], tipP[1], tipP[2], nx, ny, nz]),
    dir: fill(buf.subarray(0, 3), [dx, dy, dz]),
    pinS: pin > 0 && pin < m ? cum[pin]! : -1,
    twist,
    rim: lengths ? { lengths, axes: rootAxes(c.rootNormal) } : null,
  };
}

function fill(a: Float64Array, v: readonly number[]): Float64Array {
  a.set(v);
  return a;
}
