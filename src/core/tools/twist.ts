// Twisting (paper, 4.5): a twirl stroke with the tip. The clusters come from the stroke's start
// and level; every place where the twirl overlaps itself turns the closest control point of each
// such cluster by 15 degrees, if the overlap lies within that cluster's silhouette. A clockwise
// twirl (on screen) adds twist, a counter-clockwise one removes it.
import type { Hairstyle } from '../hair/hairstyle.ts';
import { mapClusters } from '../hair/hairstyle.ts';
import { withChanges } from '../hair/cluster.ts';
import { TWIST_STEP_DEG } from '../hair/constants.ts';
import type { Stroke } from '../sketch/sample.ts';
import { pointsOf } from '../sketch/gestures/geometry.ts';
import { selfIntersections, turning } from '../sketch/gestures/analysis.ts';
import type { Tool, ToolContext } from './tool.ts';
import { closestControlPoint, clustersAt, hitCurve, projectPoints, viewOf } from './screen.ts';

export const twistTool: Tool = {
  name: 'twist',
  apply(style: Hairstyle, stroke: Stroke, ctx: ToolContext): Hairstyle {
    const pts = pointsOf(stroke);
    if (pts.length < 4 || style.clusters.length === 0) return style;
    const overlaps = selfIntersections(pts);
    if (overlaps.length === 0) return style;
    const step = (turning(pts) >= 0 ? 1 : -1) * TWIST_STEP_DEG;
    const v = viewOf(ctx.camera);
    const targets = clustersAt(style, v, ctx.surface, pts[0]![0], pts[0]![1], stroke.level);
    if (targets.length === 0) return style;
    const ids = new Set(targets.map((t) => t.cluster.id));
    return mapClusters(style, (c) => {
      if (!ids.has(c.id)) return undefined;
      const P = projectPoints(v, c.points);
      const twist = c.twist.slice();
      let changed = false;
      for (const o of overlaps) {
        const [x, y] = o.point;
        if (!hitCurve(v, c, P, x, y)) continue;
        twist[closestControlPoint(P, x, y).index]! += step;
        changed = true;
      }
      return changed ? withChanges(c, { twist }) : undefined;
    });
  },
};
