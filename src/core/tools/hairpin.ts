// Virtual hairpins (paper, 4.6): a double tap on a cluster pins its control point closest to the
// tap, so combing leaves that point (and everything between it and the root) where it is; a
// double tap on a pin removes it. The grammar decides that a stroke is the second tap of a
// double tap; this tool only acts on where it landed.
import { mapClusters } from '../hair/hairstyle.ts';
import { withChanges } from '../hair/cluster.ts';
import { pointsOf } from '../sketch/gestures/geometry.ts';
import { closestControlPoint, projectPoints, viewOf } from '../sketch/screen.ts';
import { defineTool, unchanged } from './tool.ts';

export const hairpinTool = defineTool({
  name: 'hairpin',
  when: [
    {
      gestures: ['tap'],
      end: 'tip',
      levels: [1, 2, 3],
      after: 'tap',
      startsOn: 'hair',
      says: 'double tap with the tip on a cluster: pin its closest control point (on a pin: remove it)',
    },
  ],
  cursor: 'style',
  apply(style, stroke, targets, ctx) {
    const tap = pointsOf(stroke)[0];
    if (!tap || style.clusters.length === 0) return unchanged(style);
    const near = targets.pins;
    if (near.length > 0) {
      // Level 1 removes the nearest pin; levels 2 and 3 every pin under the tap.
      const gone = stroke.level === 1 ? near.slice(0, 1) : near;
      return {
        style: mapClusters(style, (c) => {
          const drop = gone.filter((h) => h.cluster.id === c.id).map((h) => h.index);
          return drop.length ? withChanges(c, { pins: c.pins.filter((i) => !drop.includes(i)) }) : undefined;
        }),
      };
    }
    // Level 1 pins the closest cluster on the ray; levels 2 and 3 every cluster on it.
    const ids = new Set(targets.atLevel(stroke.level === 1 ? 1 : 2).map((c) => c.id));
    if (ids.size === 0) return unchanged(style);
    const [x, y] = tap;
    const v = viewOf(ctx.camera);
    return {
      style: mapClusters(style, (c) => {
        if (!ids.has(c.id)) return undefined;
        const { index } = closestControlPoint(projectPoints(v, c.points), x, y);
        return c.pins.includes(index) ? undefined : withChanges(c, { pins: [...c.pins, index] });
      }),
    };
  },
});
