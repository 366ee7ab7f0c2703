// Frizzing (paper, 4.5): a scribble with the tip sets the frizziness of the clusters under its
// start from the scribble's mean amplitude A against the cluster's projected diameter D:
// A >= D gives 1, A <= D/4 gives 0, linear in between. It applies to the whole cluster.
import type { Cluster } from '../hair/hairstyle.ts';
import { mapClusters } from '../hair/hairstyle.ts';
import { withChanges, clamp } from '../hair/cluster.ts';
import { pointsOf } from '../sketch/gestures/geometry.ts';
import { scribbleAmplitude } from '../sketch/gestures/analysis.ts';
import { closestControlPoint, hitCurve, pixelRadius, projectPoints, viewOf, type View } from '../sketch/screen.ts';
import { defineTool, unchanged } from './tool.ts';

/** The frizziness for mean scribble amplitude `ampPx` over a cluster `diameterPx` wide. */
export function frizzFor(ampPx: number, diameterPx: number): number {
  if (!Number.isFinite(ampPx) || !(diameterPx > 0)) return NaN;
  return clamp((ampPx - diameterPx / 4) / (diameterPx * 0.75), 0, 1);
}

/** Projected diameter (px) of c where the stroke starts on it (else at its closest control point). */
export function projectedDiameter(v: View, c: Cluster, x: number, y: number): number {
  const P = projectPoints(v, c.points);
  const depth = hitCurve(v, c, P, x, y)?.depth ?? P[closestControlPoint(P, x, y).index]!.depth;
  return 2 * pixelRadius(v, c.radius, depth);
}

export const frizzTool = defineTool({
  name: 'frizz',
  when: [
    {
      gestures: ['scribble'],
      end: 'tip',
      levels: [1, 2, 3],
      startsOn: 'hair',
      says: 'tip, scribble: frizz by the scribble amplitude (1 closest, 2 all on the ray, 3 clusters rooted under the start)',
    },
  ],
  cursor: 'style',
  apply(style, stroke, targets, ctx) {
    const pts = pointsOf(stroke);
    if (pts.length < 3 || style.clusters.length === 0) return unchanged(style);
    const amp = scribbleAmplitude(pts);
    if (!Number.isFinite(amp)) return unchanged(style);
    const ids = new Set(targets.clusters.map((c) => c.id));
    if (ids.size === 0) return unchanged(style);
    const v = viewOf(ctx.camera);
    const [x, y] = pts[0]!;
    return {
      style: mapClusters(style, (c) => {
        if (!ids.has(c.id)) return undefined;
        const f = frizzFor(amp, projectedDiameter(v, c, x, y));
        return Number.isFinite(f) && f !== c.frizz ? withChanges(c, { frizz: f }) : undefined;
      }),
    };
  },
});
