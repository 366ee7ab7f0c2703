// Cutting (paper, 4.3): an eraser stroke that enters a cluster's silhouette on one side and leaves
// it on the other cuts the control curve where the stroke crosses it in image space; the root side
// is kept. Level 1 cuts the closest crossed cluster, level 2 every crossed cluster in front of the
// head, level 3 removes the clusters whose footprint the stroke crosses on the scalp.
import type { Cluster, Hairstyle } from '../hair/hairstyle.ts';
import { mapClusters } from '../hair/hairstyle.ts';
import { withChanges } from '../hair/cluster.ts';
import type { Vec3 } from '../math/vec3.ts';
import { distance, lerp, normalize, sub, addScaled, dot } from '../math/vec3.ts';
import type { Stroke } from '../sketch/sample.ts';
import type { Tool, ToolContext } from './tool.ts';
import type { DistanceField } from '../surface/distance-field.ts';
import type { ScreenPoint, View } from './screen.ts';
import { headDepth, hitCurve, inFront, projectPoints, surfaceAt, viewOf } from './screen.ts';
import { pointsOf, type P2 } from '../sketch/gestures/geometry.ts';

/** A cut never leaves less than this much hair past the root (removing hair is level 3's job). */
export const MIN_CUT_LENGTH_CM = 0.1;
/** A cut tip that would lie inside the head is moved this far outside it. */
export const TIP_MARGIN_CM = 0.05;

export interface Crossing {
  /** Index of the control segment crossed (points[k] to points[k + 1]). */
  readonly k: number;
  /** Parameter along that segment in 3D (perspective-correct), 0..1. */
  readonly t: number;
  readonly depth: number;
  readonly x: number;
  readonly y: number;
}

/** Parameters (a along p0-p1, b along q0-q1) where two 2D segments cross, or null. */
function segmentCross(p0: P2, p1: P2, q0: ScreenPoint, q1: ScreenPoint): { a: number; b: number } | null {
  const rx = p1[0] - p0[0],
    ry = p1[1] - p0[1],
    sx = q1.x - q0.x,
    sy = q1.y - q0.y;
  const den = rx * sy - ry * sx;
  if (Math.abs(den) < 1e-12) return null;
  const qpx = q0.x - p0[0],
    qpy = q0.y - p0[1];
  const a = (qpx * sy - qpy * sx) / den;
  const b = (qpx * ry - qpy * rx) / den;
  return a >= 0 && a <= 1 && b >= 0 && b <= 1 ? { a, b } : null;
}

/**
 * The crossing of the stroke with c's projected control curve nearest the root, counting only
 * crossings the stroke reaches from outside the silhouette and leaves to outside it again,
 * and (when `surface` is given) that lie in front of the head. Null when there is none.
 */
export function cutCrossing(v: View, c: Cluster, pts: readonly P2[], ctx?: ToolContext): Crossing | null {
  const P = projectPoints(v, c.points);
  const outside = pts.map((p) => hitCurve(v, c, P, p[0], p[1]) === null);
  let best: Crossing | null = null;
  for (let s = 0; s + 1 < pts.length; s++) {
    for (let k = 0; k + 1 < P.length; k++) {
      const a = P[k]!,
        b = P[k + 1]!;
      if (a.depth <= v.cam.near || b.depth <= v.cam.near) continue;
      if (best && k > best.k) break;
      const hit = segmentCross(pts[s]!, pts[s + 1]!, a, b);
      if (!hit) continue;
      // The stroke must come from outside the cluster and go on to outside it.
      if (!outside.slice(0, s + 1).includes(true) || !outside.slice(s + 1).includes(true)) continue;
      const f = hit.b;
      // Screen parameter f on a projected segment -> 3D parameter (perspective division).
      const t = (f * a.depth) / (f * a.depth + (1 - f) * b.depth);
      const depth = a.depth + (b.depth - a.depth) * t;
      const x = pts[s]![0] + (pts[s + 1]![0] - pts[s]![0]) * hit.a;
      const y = pts[s]![1] + (pts[s + 1]![1] - pts[s]![1]) * hit.a;
      if (ctx && !inFront(depth, headDepth(v, ctx.surface, x, y), c.radius)) continue;
      if (!best || k < best.k || (k === best.k && t < best.t)) best = { k, t, depth, x, y };
    }
  }
  return best;
}

/**
 * c cut at a crossing: control points up to the crossing, ending exactly where it crossed.
 * (Where the straight segment there dips into the head, the tip is moved out along the field.)
 */
export function cutAt(c: Cluster, at: Crossing, field?: DistanceField): Cluster {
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

/** Distance from p to the 3D segment a-b. */
function distToSegment(p: Vec3, a: Vec3, b: Vec3): number {
  const ab = sub(b, a);
  const l2 = dot(ab, ab);
  const t = l2 > 1e-12 ? Math.min(1, Math.max(0, dot(sub(p, a), ab) / l2)) : 0;
  return distance(p, addScaled(a, ab, t));
}

/** Level 3: remove clusters whose root disc the stroke's trace on the surface passes over. */
function removeOnScalp(style: Hairstyle, pts: readonly P2[], v: View, ctx: ToolContext): Hairstyle {
  // Consecutive samples that both land on the surface form the trace; gaps off the head break it.
  const hits = pts.map((p) => surfaceAt(v, ctx.surface, p[0], p[1]));
  const pieces: [Vec3, Vec3][] = [];
  for (let i = 0; i < hits.length; i++) {
    const h = hits[i];
    if (!h) continue;
    const next = hits[i + 1];
    pieces.push([h, next ?? h]);
  }
  if (pieces.length === 0) return style;
  return mapClusters(style, (c) =>
    pieces.some(([a, b]) => distToSegment(c.points[0]!, a, b) <= c.radius) ? null : undefined,
  );
}

export const cutTool: Tool = {
  name: 'cut',
  apply(style: Hairstyle, stroke: Stroke, ctx: ToolContext): Hairstyle {
    const pts = pointsOf(stroke);
    if (pts.length < 2 || style.clusters.length === 0) return style;
    const v = viewOf(ctx.camera);
    if (stroke.level === 3) return removeOnScalp(style, pts, v, ctx);
    const cuts = new Map<number, Crossing>();
    for (const c of style.clusters) {
      const at = cutCrossing(v, c, pts, ctx);
      if (at) cuts.set(c.id, at);
    }
    if (cuts.size === 0) return style;
    if (stroke.level === 1) {
      // Only the cluster crossed closest to the viewer.
      let front: number | null = null,
        depth = Infinity;
      for (const [id, at] of cuts)
        if (at.depth < depth) {
          depth = at.depth;
          front = id;
        }
      for (const id of [...cuts.keys()]) if (id !== front) cuts.delete(id);
    }
    return mapClusters(style, (c) => {
      const at = cuts.get(c.id);
      return at ? cutAt(c, at, ctx.field) : undefined;
    });
  },
};
