// Cutting (paper, 4.3): an eraser stroke that enters a cluster's silhouette on one side and leaves
// it on the other cuts the control curve where the stroke crosses it in image space; the root side
// is kept. Level 1 cuts the closest crossed cluster, level 2 every crossed cluster in front of the
// head, level 3 removes the clusters whose footprint the stroke crosses on the scalp. With the
// session setting `strandCuts` (new work), levels 1 and 2 cut each strand instead (strand-cut.ts).
import type { Cluster } from '../hair/hairstyle.ts';
import { mapClusters } from '../hair/hairstyle.ts';
import { withChanges } from '../hair/cluster.ts';
import type { Vec3 } from '../math/vec3.ts';
import { addScaled, distance, lerp, normalize, sub } from '../math/vec3.ts';
import type { DistanceField } from '../surface/distance-field.ts';
import { pointsOf } from '../sketch/gestures/geometry.ts';
import type { CutPoint } from '../sketch/targets.ts';
import { strandCutsOf } from './strand-cut.ts';
import { defineTool, unchanged } from './tool.ts';

/** A cut never leaves less than this much hair past the root (removing hair is level 3's job). */
export const MIN_CUT_LENGTH_CM = 0.1;
/** A cut tip that would lie inside the head is moved this far outside it. */
export const TIP_MARGIN_CM = 0.05;

/**
 * c cut at a crossing: control points up to the crossing, ending exactly where it crossed.
 * (Where the straight segment there dips into the head, the tip is moved out along the field.)
 */
export function cutAt(c: Cluster, at: CutPoint, field?: DistanceField): Cluster {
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
        return at ? cutAt(c, at, ctx.field) : undefined;
      }),
    };
  },
});
