// Combing and curling (paper, 4.5): the stroke, resampled to rho = 30 px segments, acts as a
// chain of forces in the image plane. Segment i (start q_i, unit direction v_i, length L_i <= rho)
// moves every free control point whose projection p_j lies within rho of q_i by
// w * L_i * v_i with w = 1 - d/rho: a point right at q_i travels the whole segment, so hair
// follows the comb, and the hair past a pushed point is carried with it. (The paper writes "w v_i"; taken literally in pixels that is at most 1 px
// per segment, which does not visibly move hair, so the push is scaled by the segment length.)
// Moved points are back-projected at their own original depth, then the curve is relaxed
// (segment lengths kept, no sharp bends, outside the head) and its strands regenerate.
// Pins (4.6): nothing between two pins moves, the root counting as one, so only points past
// the last pin are free; relaxation never moves a pinned point.
import type { Cluster, Hairstyle } from '../hair/hairstyle.ts';
import { mapClusters } from '../hair/hairstyle.ts';
import { withChanges } from '../hair/cluster.ts';
import { COMB_SEGMENT_PX } from '../hair/constants.ts';
import type { Vec3 } from '../math/vec3.ts';
import { addScaled, dot, normalize, sub } from '../math/vec3.ts';
import { unproject } from '../view/camera.ts';
import type { Stroke } from '../sketch/sample.ts';
import { pointsOf, resample2d, type P2 } from '../sketch/gestures/geometry.ts';
import type { DistanceField } from '../surface/distance-field.ts';
import type { Tool, ToolContext } from './tool.ts';
import { clustersAt, headDepth, inFront, projectPoints, viewOf, type View } from './screen.ts';

/** The comb's segments: start, unit direction and length in pixels. */
export interface CombSegment {
  readonly x: number;
  readonly y: number;
  readonly dx: number;
  readonly dy: number;
  readonly length: number;
}

export function combSegments(pts: readonly P2[], rho = COMB_SEGMENT_PX): CombSegment[] {
  const q = resample2d(pts, rho, true);
  const out: CombSegment[] = [];
  for (let i = 0; i + 1 < q.length; i++) {
    const a = q[i]!, b = q[i + 1]!;
    const length = Math.hypot(b[0] - a[0], b[1] - a[1]);
    if (!(length > 1e-9)) continue;
    out.push({ x: a[0], y: a[1], dx: (b[0] - a[0]) / length, dy: (b[1] - a[1]) / length, length });
  }
  return out;
}

/** Relaxation keeps combed points at least this far outside the head (cm). */
export const COMB_MARGIN_CM = 0.1;
/** Bends sharper than this between consecutive segments are smoothed away (degrees). */
export const MAX_BEND_DEG = 60;

/** q moved out of the head along the field's gradient, then back onto the sphere of radius len about a. */
function outside(q: Vec3, a: Vec3, len: number, field: DistanceField): Vec3 {
  const g = [0, 0, 0];
  let p = q;
  for (let k = 0; k < 4; k++) {
    const d = field.gradient(p[0], p[1], p[2], g);
    if (!(d < COMB_MARGIN_CM)) return p;
    p = addScaled(p, [g[0]!, g[1]!, g[2]!], COMB_MARGIN_CM - d);
    const dir = normalize(sub(p, a));
    if (dir[0] === 0 && dir[1] === 0 && dir[2] === 0) return p;
    p = addScaled(a, dir, len);
  }
  const d = field.gradient(p[0], p[1], p[2], g);
  return d < 0 ? addScaled(p, [g[0]!, g[1]!, g[2]!], COMB_MARGIN_CM - d) : p;
}

/**
 * Relaxes a pushed control polyline: points 0..fixed stay exactly where they are; the free
 * points are smoothed where they bend by more than MAX_BEND_DEG, then rebuilt outward from the
 * last fixed point with each segment given back its length (follow the leader), kept out of the head.
 */
export function relaxCurve(points: readonly Vec3[], fixed: number, lengths: readonly number[], field: DistanceField, iterations = 4): Vec3[] {
  const p = points.slice();
  const n = p.length;
  const cosMax = Math.cos((MAX_BEND_DEG * Math.PI) / 180);
  for (let it = 0; it < iterations; it++) {
    if (it > 0) {
      for (let j = fixed + 1; j < n - 1; j++) {
        const a = normalize(sub(p[j]!, p[j - 1]!)), b = normalize(sub(p[j + 1]!, p[j]!));
        if (dot(a, b) < cosMax) {
          const m = p[j - 1]!, e = p[j + 1]!;
          p[j] = [0.5 * p[j]![0] + 0.25 * (m[0] + e[0]), 0.5 * p[j]![1] + 0.25 * (m[1] + e[1]), 0.5 * p[j]![2] + 0.25 * (m[2] + e[2])];
        }
      }
    }
    let prevDir: Vec3 = fixed > 0 ? normalize(sub(p[fixed]!, p[fixed - 1]!)) : normalize(sub(points[1]!, points[0]!));
    for (let j = fixed + 1; j < n; j++) {
      let dir = normalize(sub(p[j]!, p[j - 1]!));
      if (dir[0] === 0 && dir[1] === 0 && dir[2] === 0) dir = prevDir;
      p[j] = outside(addScaled(p[j - 1]!, dir, lengths[j - 1]!), p[j - 1]!, lengths[j - 1]!, field);
      prevDir = dir;
    }
  }
  return p;
}

/** Index of the last control point that may not move: the root (0) or the outermost pin. */
export const lastFixed = (c: Cluster): number => (c.pins.length ? c.pins[c.pins.length - 1]! : 0);

/** c combed by the segments under view v; the same object when nothing moved. */
export function combCluster(c: Cluster, segs: readonly CombSegment[], v: View, field: DistanceField, rho = COMB_SEGMENT_PX): Cluster {
  const fixed = lastFixed(c);
  const n = c.points.length;
  if (fixed >= n - 1) return c;
  const P = projectPoints(v, c.points);
  const xs = P.map((p) => p.x), ys = P.map((p) => p.y);
  let moved = false;
  for (const s of segs) {
    // The hair past a pushed point is dragged along with it: a point the segment does not reach
    // itself takes the push of the point before it (relaxation then restores the lengths).
    let carryX = 0, carryY = 0;
    for (let j = fixed + 1; j < n; j++) {
      if (P[j]!.depth <= v.cam.near) { carryX = carryY = 0; continue; }
      const d = Math.hypot(xs[j]! - s.x, ys[j]! - s.y);
      if (d < rho) {
        const w = 1 - d / rho;
        carryX = w * s.length * s.dx;
        carryY = w * s.length * s.dy;
      }
      if (carryX === 0 && carryY === 0) continue;
      xs[j] = xs[j]! + carryX;
      ys[j] = ys[j]! + carryY;
      moved = true;
    }
  }
  if (!moved) return c;
  // Points before the first one the comb reached stay exactly where they were.
  let first = fixed + 1;
  while (first < n && xs[first] === P[first]!.x && ys[first] === P[first]!.y) first++;
  const hold = Math.max(fixed, first - 1);
  const pushed: Vec3[] = c.points.map((p, j) => (j <= fixed || P[j]!.depth <= v.cam.near ? p : unproject(v.cam, xs[j]!, ys[j]!, P[j]!.depth, v.b)));
  const lengths = c.points.slice(1).map((p, i) => Math.hypot(p[0] - c.points[i]![0], p[1] - c.points[i]![1], p[2] - c.points[i]![2]));
  const points = relaxCurve(pushed, hold, lengths, field);
  return withChanges(c, { points });
}

/** The clusters a comb stroke starting at (x, y) moves (level 1: closest; level 2: all on the ray). */
export function combTargets(style: Hairstyle, v: View, ctx: ToolContext, x: number, y: number, level: 1 | 2 | 3, rho = COMB_SEGMENT_PX): Cluster[] {
  if (level === 3) return [];
  const picked = clustersAt(style, v, ctx.surface, x, y, level).map((p) => p.cluster);
  if (picked.length > 0 || level === 2) return picked;
  // Level 1 off every silhouette: the cluster whose projected control points come closest
  // to the start, within rho (the comb's reach), in front of the head.
  const head = headDepth(v, ctx.surface, x, y);
  let best: Cluster | null = null, bestD = rho;
  for (const c of style.clusters) {
    const P = projectPoints(v, c.points);
    for (const p of P) {
      if (p.depth <= v.cam.near || !inFront(p.depth, head, c.radius)) continue;
      const d = Math.hypot(p.x - x, p.y - y);
      if (d < bestD) { bestD = d; best = c; }
    }
  }
  return best ? [best] : [];
}

export const combTool: Tool = {
  name: 'comb',
  apply(style: Hairstyle, stroke: Stroke, ctx: ToolContext): Hairstyle {
    const pts = pointsOf(stroke);
    if (pts.length < 2 || style.clusters.length === 0) return style;
    const segs = combSegments(pts);
    if (segs.length === 0) return style;
    const v = viewOf(ctx.camera);
    const targets = combTargets(style, v, ctx, pts[0]![0], pts[0]![1], stroke.level);
    if (targets.length === 0) return style;
    const ids = new Set(targets.map((c) => c.id));
    return mapClusters(style, (c) => (ids.has(c.id) ? combCluster(c, segs, v, ctx.field) : undefined));
  },
};
