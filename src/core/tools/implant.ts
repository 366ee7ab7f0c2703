// Implanting (paper, 4.1): a level-3 tip stroke that starts on the head grows a new cluster
// from the ray's hit under the stroke's start, flowing along the stroke.
import type { P2 } from '../sketch/gestures/geometry.ts';
import type { Vec3 } from '../math/vec3.ts';
import { distance } from '../math/vec3.ts';
import { makeCluster } from '../hair/cluster.ts';
import type { Cluster } from '../hair/hairstyle.ts';
import { CLUSTER_RADIUS_CM, DEFAULT_DENSITY, MAX_CONTROL_POINTS, SEGMENT_CM } from '../hair/constants.ts';
import { basis, project } from '../view/camera.ts';
import { DEPTH_TAU_CM, equalSegments2D, finishCurve, liftPolyline, smoothPolyline } from '../sketch/depth.ts';
import { liftFollowingHead } from '../sketch/head-depth.ts';
import type { Sample } from '../sketch/sample.ts';

import { defineTool, unchanged } from './tool.ts';

/** Neighbours whose roots lie within this distance give a new cluster its density. */
export const DENSITY_NEIGHBOUR_CM = DEPTH_TAU_CM;

/** The samples of a stroke with a finite position (others are dropped, never used). */
export const finiteSamples = (samples: readonly Sample[]): Sample[] =>
  samples.filter((s) => Number.isFinite(s.x) && Number.isFinite(s.y));

/** Distance-weighted mean density of the clusters rooted within DENSITY_NEIGHBOUR_CM of root. */
export function neighbourDensity(clusters: readonly Cluster[], root: Vec3): number {
  let num = 0,
    den = 0;
  for (const c of clusters) {
    const d = distance(c.points[0]!, root);
    if (d >= DENSITY_NEIGHBOUR_CM) continue;
    const w = 1 - d / DENSITY_NEIGHBOUR_CM;
    num += w * c.density;
    den += w;
  }
  return den > 0 ? num / den : DEFAULT_DENSITY;
}

export const implantTool = defineTool({
  name: 'implant',
  // not limited to strokes starting on the surface: the tool itself says where to start instead
  when: [
    {
      gestures: ['smooth', 'straight'],
      end: 'tip',
      levels: [3],
      startsOn: 'scalp',
      says: 'tip, level 3, smooth stroke from the head: implant a new cluster along it',
    },
  ],
  cursor: (t) => (t.under.has('surface') ? 'implant' : 'default'),
  apply(style, stroke, targets, ctx) {
    const samples = finiteSamples(stroke.samples);
    if (samples.length < 2) return unchanged(style, 'implant: draw a stroke, not a single point');
    const cam = ctx.camera,
      b = basis(cam);
    const hit = targets.surface;
    if (!hit) return unchanged(style, 'implant: start the stroke on the head');
    const root = hit.point;
    const rootDepth = project(cam, root, b).depth;
    const stepPx = (SEGMENT_CM * b.focal) / rootDepth;
    const path: P2[] = samples.map((s) => [s.x, s.y] as const);
    const poly = equalSegments2D(path, stepPx, MAX_CONTROL_POINTS - 1);
    if (poly.length < 2)
      return unchanged(style, `implant: the stroke is shorter than one 2 cm segment (${stepPx.toFixed(0)} px here)`);

    // work from before it: a root inside an existing cluster's footprint replaced that cluster
    // (the nearest one) without a word; new work keeps every lock (a parting roots two on one line)
    let replaced = -1,
      nearest = Infinity;
    if (!ctx.implantAdds)
      style.clusters.forEach((c, i) => {
        const d = distance(c.points[0]!, root);
        if (d < c.radius && d < nearest) {
          nearest = d;
          replaced = i;
        }
      });
    const others = style.clusters.filter((_, i) => i !== replaced);

    const lifted = ctx.followHead
      ? liftFollowingHead(poly, root, cam, others, ctx.surface)
      : liftPolyline(poly, root, cam, others);
    const points = finishCurve(smoothPolyline(lifted, 1), ctx.field, SEGMENT_CM).slice(0, MAX_CONTROL_POINTS);
    if (points.length < 2) return unchanged(style, 'implant: the stroke is too short for a cluster');
    const cluster = makeCluster({
      id: style.nextId,
      points,
      radius: CLUSTER_RADIUS_CM,
      colour: ctx.activeColour,
      density: neighbourDensity(others, root),
      rootNormal: hit.normal,
    });
    const clusters = others.slice();
    clusters.splice(replaced >= 0 ? replaced : clusters.length, 0, cluster);
    return { style: { ...style, clusters, nextId: style.nextId + 1 } };
  },
});
