// Cutting (paper, 4.3): an eraser stroke that enters a cluster's silhouette on one side and leaves
// it on the other cuts the control curve where the stroke crosses it in image space; the root side
// is kept. Level 1 cuts the closest crossed cluster, level 2 every crossed cluster in front of the
// head, level 3 removes the clusters whose footprint the stroke crosses on the scalp. With the
// session setting `strandCuts` (new work), levels 1 and 2 cut each strand instead (strand-cut.ts).
// Both end the curve with hair/trim.ts.
import { mapClusters } from '../hair/hairstyle.ts';
import { trimAt } from '../hair/trim.ts';
import { pointsOf } from '../sketch/gestures/geometry.ts';
import { strandCutsOf } from './strand-cut.ts';
import { defineTool, unchanged } from './tool.ts';

export const cutTool = defineTool({
  name: 'cut',
  // an eraser stroke that bends a little still reads as a cut; the cut itself requires that it
  // crosses a cluster
  when: [
    {
      gestures: ['straight', 'smooth'],
      end: 'eraser',
      levels: [1, 2, 3],
      startsOn: 'hair',
      says: 'eraser, straight or smooth stroke across a cluster: cut (1 closest, 2 all down to the scalp, 3 remove clusters rooted under it)',
    },
  ],
  cursor: 'cut',
  apply(style, stroke, targets, ctx) {
    const pts = pointsOf(stroke);
    if (pts.length < 2 || style.clusters.length === 0) return unchanged(style);
    if (stroke.level === 3) {
      const gone = new Set(targets.rootsAlong(pts));
      return { style: mapClusters(style, (c) => (gone.has(c) ? null : undefined)) };
    }
    if (ctx.strandCuts) {
      const cut = strandCutsOf(targets.view, style.clusters, pts, ctx.surface, ctx.field, stroke.level);
      if (cut.size === 0) return unchanged(style, 'cut: draw across the strands to cut them');
      return { style: mapClusters(style, (c) => cut.get(c.id)) };
    }
    const cuts = targets.crossings(pts, stroke.level);
    if (cuts.size === 0) return unchanged(style);
    return {
      style: mapClusters(style, (c) => {
        const at = cuts.get(c.id);
        return at ? trimAt(c, at, ctx.field) : undefined;
      }),
    };
  },
});
