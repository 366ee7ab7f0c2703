// Turning a 2D stroke into a 3D control curve (paper, 4.1): the depth of each new control
// point follows the depth changes of nearby clusters that flow the same way on screen.
// Shared by implanting and lengthening.
import type { P2 } from './gestures/geometry.ts';
import type { Vec3 } from '../math/vec3.ts';
import { distance } from '../math/vec3.ts';
import { chainOutside, keepOutside, resample } from '../hair/curve.ts';
import type { Cluster } from '../hair/cluster.ts';
import type { Camera } from '../view/camera.ts';
import { basis, project, unproject } from '../view/camera.ts';
import type { DistanceField } from '../surface/distance-field.ts';

/**
 * tau, the neighbourhood of the depth estimation: control points of other clusters farther than
 * this from the previous new control point (in camera space, i.e. in cm) are ignored, and the
 * weight of the nearer ones falls linearly to 0 at tau. 5 cm is two and a half control segments:
 * far enough to reach the next cluster over (clusters are 2 cm wide and people implant them side
 * by side), near enough that hair on another part of the head does not bend the new one.
 */
export const DEPTH_TAU_CM = 5;
/** Neighbour segments whose screen direction differs from the stroke's by more are ignored. */
export const DEPTH_MAX_ANGLE_DEG = 30;

/**
 * How a neighbour segment's depth change is measured. 'paper': per cm of the segment's 3D
 * length, as the paper's b_i formula has it (a sine: at most 1, so a new curve can never go
 * deeper than across, and one drawn beside a cluster that runs mostly away from the viewer
 * comes out flatter than it). 'across' (the default): per cm of the segment's length across
 * the view (a tangent, clamped to +-MAX_DEPTH_SLOPE), so that a stroke drawn beside a cluster
 * takes on that cluster's 3D direction. Everything else (tau, weights, cos theta, the 30 degree
 * filter, the fall-back to the view plane) is the paper's.
 */
export type DepthSlopeForm = 'paper' | 'across';
export const DEPTH_SLOPE_FORM: DepthSlopeForm = 'across';
/** Steepest depth change per cm across the view that a neighbour can impose (about 72 degrees). */
export const MAX_DEPTH_SLOPE = 3;

/**
 * Walks the pixel path and returns points `step` px apart along it (by arc length), starting at
 * path[0]; the remainder shorter than a step is dropped. At most maxSegments segments.
 */
export function equalSegments2D(path: readonly P2[], stepPx: number, maxSegments = Infinity): P2[] {
  if (path.length === 0 || !(stepPx > 0)) return [];
  const out: P2[] = [path[0]!];
  let carried = 0; // arc length walked since the last emitted point
  for (let i = 1; i < path.length && out.length - 1 < maxSegments; i++) {
    const a = path[i - 1]!,
      b = path[i]!;
    const len = Math.hypot(b[0] - a[0], b[1] - a[1]);
    if (!(len > 0)) continue;
    let used = 0;
    while (carried + (len - used) >= stepPx && out.length - 1 < maxSegments) {
      used += stepPx - carried;
      carried = 0;
      const s = used / len;
      out.push([a[0] + (b[0] - a[0]) * s, a[1] + (b[1] - a[1]) * s]);
    }
    carried += len - used;
  }
  return out;
}

export interface ProjectedCluster {
  readonly points: readonly Vec3[];
  readonly depth: Float64Array;
  readonly sx: Float64Array;
  readonly sy: Float64Array;
}

export function projectCluster(cam: Camera, c: Cluster, b = basis(cam)): ProjectedCluster {
  const n = c.points.length;
  const depth = new Float64Array(n),
    sx = new Float64Array(n),
    sy = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const p = project(cam, c.points[i]!, b);
    depth[i] = p.depth;
    sx[i] = p.x;
    sy[i] = p.y;
  }
  return { points: c.points, depth, sx, sy };
}

/**
 * The paper's b_i: the weighted mean depth slope of nearby clusters flowing like the stroke
 * segment (dx, dy) near `prev`, or null when no neighbour qualifies.
 */
function depthSlope(
  prev: Vec3,
  dx: number,
  dy: number,
  neighbours: readonly ProjectedCluster[],
  tau: number,
  form: DepthSlopeForm,
): number | null {
  return weightedDepthSlope(prev, dx, dy, neighbours, tau, form)?.slope ?? null;
}

/** b_i with the sum of the neighbours' weights (how much the paper's estimate has to go on). */
export function weightedDepthSlope(
  prev: Vec3,
  dx: number,
  dy: number,
  neighbours: readonly ProjectedCluster[],
  tau: number = DEPTH_TAU_CM,
  form: DepthSlopeForm = DEPTH_SLOPE_FORM,
): { slope: number; weight: number } | null {
  const pl = Math.hypot(dx, dy);
  if (!(pl > 0)) return null;
  const px = dx / pl,
    py = dy / pl;
  const cosMax = Math.cos((DEPTH_MAX_ANGLE_DEG * Math.PI) / 180);
  let num = 0,
    den = 0;
  for (const nb of neighbours) {
    // the closest control point of this cluster to prev, if within tau
    let a = -1,
      best = tau;
    for (let k = 0; k < nb.points.length; k++) {
      const d = distance(prev, nb.points[k]!);
      if (d < best) {
        best = d;
        a = k;
      }
    }
    if (a < 0) continue;
    if (a === 0) a = 1; // the root has no segment before it: use the first segment
    const qx = nb.sx[a]! - nb.sx[a - 1]!,
      qy = nb.sy[a]! - nb.sy[a - 1]!;
    const ql = Math.hypot(qx, qy);
    if (!(ql > 1e-9)) continue;
    const cos = (px * qx + py * qy) / ql;
    if (!(cos >= cosMax)) continue;
    const dz = nb.depth[a]! - nb.depth[a - 1]!;
    const seg3 = distance(nb.points[a]!, nb.points[a - 1]!);
    const seg = form === 'paper' ? seg3 : Math.sqrt(Math.max(0, seg3 * seg3 - dz * dz));
    if (!(seg > 1e-9)) continue;
    const w = 1 - best / tau;
    const slope = Math.max(-MAX_DEPTH_SLOPE, Math.min(MAX_DEPTH_SLOPE, dz / seg));
    num += w * cos * slope;
    den += w;
  }
  return den > 0 ? { slope: num / den, weight: den } : null;
}

/**
 * Lifts a 2D polyline of equal segments into 3D (paper, 4.1). poly[0] is where `start` projects;
 * each next point takes the previous depth plus b_i times the segment's length, then is
 * back-projected (see DepthSlopeForm for how b_i measures a neighbour's depth change). With no
 * qualifying neighbours b_i = 0: the curve stays in the view plane at
 * the start's depth. Segment lengths are converted from pixels to cm at the previous point's
 * depth, so that b_i (a depth change per cm of curve) keeps its units.
 */
export function liftPolyline(
  poly: readonly P2[],
  start: Vec3,
  cam: Camera,
  neighbours: readonly Cluster[],
  tau = DEPTH_TAU_CM,
  form: DepthSlopeForm = DEPTH_SLOPE_FORM,
): Vec3[] {
  const b = basis(cam);
  const near = neighbours.map((c) => projectCluster(cam, c, b));
  const out: Vec3[] = [start];
  let z = project(cam, start, b).depth;
  for (let i = 1; i < poly.length; i++) {
    const p0 = poly[i - 1]!,
      p1 = poly[i]!;
    const dx = p1[0] - p0[0],
      dy = p1[1] - p0[1];
    const slope = depthSlope(out[i - 1]!, dx, dy, near, tau, form) ?? 0;
    const lenCm = (Math.hypot(dx, dy) * z) / b.focal;
    z = Math.max(cam.near * 1.01, z + slope * lenCm);
    out.push(unproject(cam, p1[0], p1[1], z, b));
  }
  return out;
}

/**
 * The paper's "simple smoothing" of the new 3D polyline: a few Laplacian passes that round off
 * sharp angles. The first `fixed` points (the root; for lengthening, the existing cluster) and
 * the tip stay where they are.
 */
export function smoothPolyline(points: readonly Vec3[], fixed = 1, passes = 2): Vec3[] {
  let cur = points.slice();
  for (let k = 0; k < passes; k++) {
    const next = cur.slice();
    for (let i = Math.max(1, fixed); i + 1 < cur.length; i++) {
      const a = cur[i - 1]!,
        p = cur[i]!,
        c = cur[i + 1]!;
      next[i] = [
        0.5 * p[0] + 0.25 * (a[0] + c[0]),
        0.5 * p[1] + 0.25 * (a[1] + c[1]),
        0.5 * p[2] + 0.25 * (a[2] + c[2]),
      ];
    }
    cur = next;
  }
  return cur;
}

/** How far outside the head new control points are kept (cm). */
export const OUTSIDE_MARGIN_CM = 0.2;

/**
 * Final shaping of a new curve: control segments of exactly `segment` (2 cm), every point kept
 * OUTSIDE_MARGIN_CM outside the head. points[0] (the root, or the end a lengthening grows from)
 * stays. Resampling then pushing out stretches segments (up to 2.2 cm), so the pushed curve is
 * walked again from the root with exact segments, turning each point out of the head about its
 * predecessor (chainOutside): both hold at the end.
 */
export function finishCurve(points: readonly Vec3[], field: DistanceField, segment: number): Vec3[] {
  const once = keepOutside(resample(points, segment), field, OUTSIDE_MARGIN_CM);
  return chainOutside(once, field, segment, OUTSIDE_MARGIN_CM);
}
