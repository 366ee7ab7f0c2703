// Clumping (the paper's future work, Section 6): an eraser scribble sets how far the strands of
// the clusters under its start gather toward their control curve toward the tip, from the
// scribble's mean amplitude against the cluster's projected diameter, read as frizz reads it
// (A >= D gives 1, A <= D/4 gives 0). Levels as frizz: 1 closest, 2 all on the ray, 3 rooted under.
import { mapClusters } from '../hair/hairstyle.ts';
import { withChanges } from '../hair/cluster.ts';
import { scribbleAmplitude } from '../sketch/gestures/analysis.ts';
import { pointsOf } from '../sketch/gestures/geometry.ts';
import { viewOf } from '../sketch/screen.ts';
import { frizzFor, projectedDiameter } from './frizz.ts';
import { defineTool, unchanged } from './tool.ts';

export const clumpTool = defineTool({
  name: 'clump',
  when: [
    {
      gestures: ['scribble'],
      end: 'eraser',
      levels: [1, 2, 3],
      startsOn: 'hair',
      says: 'eraser, scribble: clump into a lock by the amplitude (1 closest, 2 on the ray, 3 rooted under)',
    },
  ],
  cursor: 'style',
  apply(style, stroke, targets, ctx) {
    const pts = pointsOf(stroke);
    if (pts.length < 3) return unchanged(style, 'clump: scribble over the hair');
    const amp = scribbleAmplitude(pts);
    if (!Number.isFinite(amp)) return unchanged(style, 'clump: scribble over the hair');
    const ids = new Set(targets.clusters.map((c) => c.id));
    if (ids.size === 0) return unchanged(style, 'clump: start the scribble on hair');
    const v = viewOf(ctx.camera);
    const [x, y] = pts[0]!;
    return {
      style: mapClusters(style, (c) => {
        if (!ids.has(c.id)) return undefined;
        const k = frizzFor(amp, projectedDiameter(v, c, x, y));
        return Number.isFinite(k) && k !== (c.clump ?? 0) ? withChanges(c, { clump: k }) : undefined;
      }),
    };
  },
});
