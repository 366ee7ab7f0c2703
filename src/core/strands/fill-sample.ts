// A cluster's control curve resampled for fill shaping: n points evenly along its length, as
// offsets from its root, with what shaping needs per sample (see fill.ts).
import type { Cluster } from '../hair/cluster.ts';
import { sincos } from '../math/trig.ts';
import type { DistanceField } from '../surface/distance-field.ts';
import { FILL_BEND_CM, FILL_LIFT_CM } from './fill-bend.ts';
import { inBox } from './generate.ts';
import { rimLengths, rootAxes } from '../hair/strand-lengths.ts';

const sc = new Float64Array(2);

/** What shaping reads of a cluster, sampled at `n` points evenly along its length. */
export interface Sampled {
  /** Offsets from the root (xyz per sample). */
  readonly o: Float64Array;
  /** Weight of the turn into the fill root's frame per sample: 1 on the head, fading to 0 as the curve leaves it. */
  readonly bend: Float64Array;
  /** How many leading samples have bend above 0 (bend never rises again: the rest are only shifted). */
  readonly turned: number;
  /** Sine and cosine of the cumulative twist and the segment axis per sample, when the cluster is twisted. */
  readonly twist: { readonly sin: Float64Array; readonly cos: Float64Array; readonly axis: Float64Array } | null;
  /** Strand cuts at the cluster's edge per sector round its root, with the root plane's axes; null when uncut. */
  readonly rim: { readonly lengths: Float64Array; readonly axes: Float64Array } | null;
}

/** What sampling reads of a cluster (a Cluster, or its plain copy in a worker). */
export type SampleSource = Pick<Cluster, 'points' | 'twist' | 'rootNormal' | 'seed' | 'density' | 'strandLengths'>;

export function sampleCluster(c: SampleSource, n: number, field: DistanceField): Sampled {
  const m = c.points.length;
  const cum = new Float64Array(m);
  for (let k = 1; k < m; k++) {
    const a = c.points[k - 1]!,
      b = c.points[k]!;
    cum[k] = cum[k - 1]! + Math.sqrt((b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2 + (b[2] - a[2]) ** 2);
  }
  const L = cum[m - 1]!;
  const twisted = c.twist.some((t) => t !== 0);
  const tw = new Float64Array(m);
  for (let k = 1; k < m; k++) tw[k] = tw[k - 1]! + ((c.twist[k] ?? 0) * Math.PI) / 180;
  const o = new Float64Array(3 * n),
    bend = new Float64Array(n);
  const angle = twisted ? new Float64Array(n) : null,
    axis = twisted ? new Float64Array(3 * n) : null;
  const r0 = c.points[0]!;
  let seg = 1;
  for (let k = 0; k < n; k++) {
    const s = n > 1 ? (L * k) / (n - 1) : 0;
    while (seg < m - 1 && cum[seg]! < s) seg++;
    const a = c.points[seg - 1]!,
      b = c.points[seg]!;
    const len = cum[seg]! - cum[seg - 1]!;
    const t = len > 1e-12 ? Math.min(1, Math.max(0, (s - cum[seg - 1]!) / len)) : 0;
    const x = a[0] + (b[0] - a[0]) * t,
      y = a[1] + (b[1] - a[1]) * t,
      z = a[2] + (b[2] - a[2]) * t;
    o[3 * k] = x - r0[0];
    o[3 * k + 1] = y - r0[1];
    o[3 * k + 2] = z - r0[2];
    // turned with the root frame while the curve lies on the head, fading to a plain shift as it
    // leaves it (never back: hair that has left the head hangs)
    // (outside the field's box the head is far: a worker's copy of the grid then gives the same)
    const far = inBox(field, x, y, z, 0) ? field.distance(x, y, z) : Infinity;
    const off = Math.min(1, Math.max(0, (far - FILL_LIFT_CM) / FILL_BEND_CM));
    bend[k] = k === 0 ? 1 : Math.min(bend[k - 1]!, 1 - off);
    if (angle && axis) {
      angle[k] = tw[seg - 1]! + (tw[seg]! - tw[seg - 1]!) * t;
      const l = len > 1e-12 ? len : 1;
      axis[3 * k] = (b[0] - a[0]) / l;
      axis[3 * k + 1] = (b[1] - a[1]) / l;
      axis[3 * k + 2] = (b[2] - a[2]) / l;
    }
  }
  let twist: Sampled['twist'] = null;
  if (angle && axis) {
    const sin = new Float64Array(n),
      cos = new Float64Array(n);
    for (let k = 0; k < n; k++) {
      sincos(angle[k]!, sc);
      sin[k] = sc[0]!;
      cos[k] = sc[1]!;
    }
    twist = { sin, cos, axis };
  }
  const lengths = rimLengths(c);
  let turned = 0;
  while (turned < n && bend[turned]! > 0) turned++;
  return { o, bend, turned, twist, rim: lengths ? { lengths, axes: rootAxes(c.rootNormal) } : null };
}
