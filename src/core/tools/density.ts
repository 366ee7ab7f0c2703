// Density (paper, 4.4): circles drawn with the eraser. Each full circle changes density by 0.05,
// clockwise up and counter-clockwise down, while the stroke is still being drawn (the tool is
// `live`: the engine applies it to the pre-stroke style with the stroke so far, on every sample,
// so one stroke is one undo step). Level 1: the cluster closest to the circle's centre; level 2:
// every cluster with a control point inside the circle, in front of the head; level 3: the
// clusters rooted in the visible scalp inside the circle.
import type { Cluster, Hairstyle } from '../hair/hairstyle.ts';
import { mapClusters } from '../hair/hairstyle.ts';
import { withChanges, clamp } from '../hair/cluster.ts';
import { DENSITY_STEP } from '../hair/constants.ts';
import type { Stroke } from '../sketch/sample.ts';
import { pointsOf } from '../sketch/gestures/geometry.ts';
import { circles } from '../sketch/gestures/analysis.ts';
import type { Tool, ToolContext } from './tool.ts';
import {
  closestOnSegment,
  clustersAt,
  headDepth,
  inFront,
  projectPoints,
  rootVisible,
  viewOf,
  type View,
} from './screen.ts';

/** Circles smaller than this (radius, px) are jitter, not a density gesture. */
export const MIN_CIRCLE_PX = 3;

function closestToCentre(
  style: Hairstyle,
  v: View,
  ctx: ToolContext,
  cx: number,
  cy: number,
  radius: number,
): Cluster[] {
  const picked = clustersAt(style, v, ctx.surface, cx, cy, 1);
  if (picked.length) return [picked[0]!.cluster];
  // Nothing under the centre: the cluster whose projected curve comes closest, inside the circle.
  let best: Cluster | null = null,
    bestD = radius;
  for (const c of style.clusters) {
    const P = projectPoints(v, c.points);
    for (let i = 0; i + 1 < P.length; i++) {
      const a = P[i]!,
        b = P[i + 1]!;
      if (a.depth <= v.cam.near || b.depth <= v.cam.near) continue;
      const { dist, t } = closestOnSegment(cx, cy, a, b);
      if (dist >= bestD) continue;
      const x = a.x + (b.x - a.x) * t,
        y = a.y + (b.y - a.y) * t;
      if (!inFront(a.depth + (b.depth - a.depth) * t, headDepth(v, ctx.surface, x, y), c.radius)) continue;
      bestD = dist;
      best = c;
    }
  }
  return best ? [best] : [];
}

function insideCircle(
  style: Hairstyle,
  v: View,
  ctx: ToolContext,
  cx: number,
  cy: number,
  radius: number,
  level: 2 | 3,
): Cluster[] {
  const out: Cluster[] = [];
  for (const c of style.clusters) {
    const P = projectPoints(v, c.points);
    if (level === 3) {
      const r = P[0]!;
      if (Math.hypot(r.x - cx, r.y - cy) <= radius && rootVisible(v, ctx.surface, c, r)) out.push(c);
      continue;
    }
    const inside = P.some(
      (p) =>
        p.depth > v.cam.near &&
        Math.hypot(p.x - cx, p.y - cy) <= radius &&
        inFront(p.depth, headDepth(v, ctx.surface, p.x, p.y), c.radius),
    );
    if (inside) out.push(c);
  }
  return out;
}

export const densityTool: Tool = {
  name: 'density',
  live: true,
  apply(style: Hairstyle, stroke: Stroke, ctx: ToolContext): Hairstyle {
    const pts = pointsOf(stroke);
    if (pts.length < 3 || style.clusters.length === 0) return style;
    const { count, direction, centre, radius } = circles(pts);
    if (count < 1 || !(radius >= MIN_CIRCLE_PX) || !Number.isFinite(centre[0]) || !Number.isFinite(centre[1]))
      return style;
    const delta = count * direction * DENSITY_STEP;
    const v = viewOf(ctx.camera);
    const [cx, cy] = centre;
    const targets =
      stroke.level === 1
        ? closestToCentre(style, v, ctx, cx, cy, radius)
        : insideCircle(style, v, ctx, cx, cy, radius, stroke.level);
    if (targets.length === 0) return style;
    const ids = new Set(targets.map((c) => c.id));
    return mapClusters(style, (c) => {
      if (!ids.has(c.id)) return undefined;
      // Snapped to 1e-9 so that repeated 0.05 steps land on round values (0.6, not 0.6000000000000001).
      const d = clamp(Math.round((c.density + delta) * 1e9) / 1e9, 0, 1);
      return d !== c.density ? withChanges(c, { density: d }) : undefined;
    });
  },
};
