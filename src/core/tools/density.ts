// Density (paper, 4.4): circles drawn with the eraser. Each full circle changes density by 0.05,
// clockwise up and counter-clockwise down, while the stroke is still being drawn (the tool is
// `live`: the engine applies it to the pre-stroke style with the stroke so far, on every sample,
// so one stroke is one undo step). Level 1: the cluster closest to the circle's centre; level 2:
// every cluster with a control point inside the circle, in front of the head; level 3: the
// clusters rooted in the visible scalp inside the circle.
import { mapClusters } from '../hair/hairstyle.ts';
import { withChanges, clamp } from '../hair/cluster.ts';
import { DENSITY_STEP } from '../hair/constants.ts';
import { pointsOf } from '../sketch/gestures/geometry.ts';
import { circles } from '../sketch/gestures/analysis.ts';
import { defineTool, unchanged } from './tool.ts';

/** Circles smaller than this (radius, px) are jitter, not a density gesture. */
export const MIN_CIRCLE_PX = 3;

export const densityTool = defineTool({
  name: 'density',
  live: true,
  // a drifting circle can read as a twirl: with the eraser only circles mean something
  when: [
    {
      gestures: ['circle', 'twirl'],
      end: 'eraser',
      levels: [1, 2, 3],
      startsOn: 'hair',
      says: 'eraser, circles (or a twirl): density +-0.05 per full circle (clockwise thickens)',
    },
  ],
  cursor: 'cut',
  apply(style, stroke, targets) {
    const pts = pointsOf(stroke);
    if (pts.length < 3 || style.clusters.length === 0) return unchanged(style);
    const { count, direction, centre, radius } = circles(pts);
    if (count < 1 || !(radius >= MIN_CIRCLE_PX) || !Number.isFinite(centre[0]) || !Number.isFinite(centre[1]))
      return unchanged(style);
    const delta = count * direction * DENSITY_STEP;
    const [cx, cy] = centre;
    const picked =
      stroke.level === 1
        ? [targets.nearestToCentre(cx, cy, radius)].filter((c) => c !== null)
        : targets.insideCircle(cx, cy, radius, stroke.level);
    if (picked.length === 0) return unchanged(style);
    const ids = new Set(picked.map((c) => c.id));
    return {
      style: mapClusters(style, (c) => {
        if (!ids.has(c.id)) return undefined;
        // Snapped to 1e-9 so that repeated 0.05 steps land on round values (0.6, not 0.6000000000000001).
        const d = clamp(Math.round((c.density + delta) * 1e9) / 1e9, 0, 1);
        return d !== c.density ? withChanges(c, { density: d }) : undefined;
      }),
    };
  },
});
