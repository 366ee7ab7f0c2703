// Shortening a cluster: its control curve ends at a point along it, the root side kept (paper,
// 4.3). Cutting, strand cuts and any tool that shortens hair end a curve here, so a shortened
// cluster always keeps at least MIN_CUT_LENGTH_CM past its root and a tip outside the head.
import type { Vec3 } from '../math/vec3.ts';
import { addScaled, distance, lerp, normalize, sub } from '../math/vec3.ts';
import type { DistanceField } from '../surface/distance-field.ts';
import { type Cluster, withChanges } from './cluster.ts';

/** A cut never leaves less than this much hair past the root (removing hair is level 3's job). */
export const MIN_CUT_LENGTH_CM = 0.1;
/** A cut tip that would lie inside the head is moved this far outside it. */
export const TIP_MARGIN_CM = 0.05;

/** A place on a control polyline: segment k (points[k] to points[k + 1]), fraction t along it. */
export interface CurveAt {
  readonly k: number;
  readonly t: number;
}

/**
 * c ending at `at`: control points up to segment k, then the point there. (Where the straight
 * segment dips into the head, the tip is moved out along the field.) c itself at its own tip.
 */
export function trimAt(c: Cluster, at: CurveAt, field?: DistanceField): Cluster {
  const { k } = at;
  const a = c.points[k]!,
    b = c.points[k + 1]!;
  if (k === c.points.length - 2 && at.t >= 1 - 1e-9) return c;
  let tip: Vec3 = lerp(a, b, at.t);
  if (k === 0 && distance(tip, a) < MIN_CUT_LENGTH_CM) tip = addScaled(a, normalize(sub(b, a)), MIN_CUT_LENGTH_CM);
  if (field) {
    const g = [0, 0, 0];
    const d = field.gradient(tip[0], tip[1], tip[2], g);
    if (d < 0) tip = addScaled(tip, [g[0]!, g[1]!, g[2]!], TIP_MARGIN_CM - d);
  }
  const points = [...c.points.slice(0, k + 1), tip];
  return withChanges(c, {
    points,
    twist: c.twist.slice(0, k + 2),
    pins: c.pins.filter((i) => i <= k),
  });
}

/** Where along the polyline the arc length from the root is `lengthCm` (the tip, past its end). */
export function curveAtLength(points: readonly Vec3[], lengthCm: number): CurveAt {
  let left = Math.max(0, lengthCm);
  for (let k = 0; k + 1 < points.length; k++) {
    const d = distance(points[k]!, points[k + 1]!);
    if (left <= d && d > 0) return { k, t: left / d };
    left -= d;
  }
  return { k: Math.max(0, points.length - 2), t: 1 };
}

/** c made `byCm` shorter at its tip along its control curve (at least MIN_CUT_LENGTH_CM stays). */
export function trimBy(c: Cluster, byCm: number, field?: DistanceField): Cluster {
  let total = 0;
  for (let k = 0; k + 1 < c.points.length; k++) total += distance(c.points[k]!, c.points[k + 1]!);
  if (!(byCm > 0)) return c;
  return trimAt(c, curveAtLength(c.points, Math.max(MIN_CUT_LENGTH_CM, total - byCm)), field);
}
