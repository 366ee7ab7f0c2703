// Twisting (paper, 4.5): a twirl stroke with the tip. The clusters come from the stroke's start
// and level; every place where the twirl overlaps itself turns the closest control point of each
// such cluster by 15 degrees, if the overlap lies within that cluster's silhouette. A clockwise
// twirl (on screen) adds twist, a counter-clockwise one removes it.
import { mapClusters } from '../hair/hairstyle.ts';
import { withChanges } from '../hair/cluster.ts';
import { TWIST_STEP_DEG } from '../hair/constants.ts';
import { pointsOf } from '../sketch/gestures/geometry.ts';
import { selfIntersections, turning } from '../sketch/gestures/analysis.ts';
import { closestControlPoint, hitCurve, projectPoints, viewOf } from '../sketch/screen.ts';
import { defineTool, unchanged } from './tool.ts';

export const twistTool = defineTool({
  name: 'twist',
  // with the tip only twirls mean something: a twirl that hardly advances reads as a circle
  when: [
    {
      gestures: ['twirl', 'circle'],
      end: 'tip',
      levels: [1, 2, 3],
      startsOn: 'hair',
      says: 'tip, twirl (self-overlapping loops, or a circle): twist 15 degrees per overlap (1 closest, 2 all on the ray, 3 clusters rooted under the start)',
    },
  ],
  cursor: 'style',
  apply(style, stroke, targets, ctx) {
    const pts = pointsOf(stroke);
    if (pts.length < 4 || style.clusters.length === 0) return unchanged(style);
    const overlaps = selfIntersections(pts);
    if (overlaps.length === 0) return unchanged(style);
    const step = (turning(pts) >= 0 ? 1 : -1) * TWIST_STEP_DEG;
    const ids = new Set(targets.clusters.map((c) => c.id));
    if (ids.size === 0) return unchanged(style);
    const v = viewOf(ctx.camera);
    return {
      style: mapClusters(style, (c) => {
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
      }),
    };
  },
});
