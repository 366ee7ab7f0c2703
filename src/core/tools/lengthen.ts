// Lengthening (paper, 4.2): a level-1 tip stroke that starts near the end of a cluster grows
// that cluster along the stroke, with the same depth estimation as implanting.
import type { P2 } from '../sketch/gestures/geometry.ts';
import { withChanges } from '../hair/cluster.ts';
import { distance } from '../math/vec3.ts';
import { MAX_CONTROL_POINTS, SEGMENT_CM } from '../hair/constants.ts';
import { basis, project } from '../view/camera.ts';
import { LENGTHEN_RADIUS_PX } from '../sketch/targets.ts';
import { equalSegments2D, finishCurve, liftPolyline, smoothPolyline } from '../sketch/depth.ts';

import { arrivingSlope, liftFollowingHead } from '../sketch/head-depth.ts';
import { defineTool, unchanged } from './tool.ts';
import { finiteSamples } from './implant.ts';

/** A last segment shorter than 2 cm by more than this (cm) is a cut tip: lengthening regrows it. */
export const SHORT_TIP_TOL_CM = 1e-3;

export const lengthenTool = defineTool({
  name: 'lengthen',
  when: [
    {
      gestures: ['smooth', 'straight'],
      end: 'tip',
      levels: [1],
      under: 'cluster-end',
      startsOn: 'cluster-end',
      says: "tip, level 1, smooth stroke from near a cluster's end: lengthen it along the stroke",
    },
  ],
  cursor: 'style',
  apply(style, stroke, targets, ctx) {
    const samples = finiteSamples(stroke.samples);
    if (samples.length < 2) return unchanged(style, 'lengthen: draw a stroke, not a single point');
    const cam = ctx.camera,
      b = basis(cam);
    const c = targets.end;
    if (!c) return unchanged(style, `lengthen: start within ${LENGTHEN_RADIUS_PX} px of a cluster's end`);
    // A cut cluster ends in a short segment. Grown as it is, that short piece would become an
    // inner segment (every inner segment is 2 cm), so its tip is dropped and the new part grows
    // from the point before it, through where the tip was (on screen); the first new point takes
    // over the tip's index (and a pin on it).
    const n0 = c.points.length;
    const short = n0 > 1 && distance(c.points[n0 - 1]!, c.points[n0 - 2]!) < SEGMENT_CM - SHORT_TIP_TOL_CM;
    const kept = short ? c.points.slice(0, -1) : c.points;
    const room = MAX_CONTROL_POINTS - kept.length;
    if (room <= 0) return unchanged(style, `lengthen: the cluster already has ${MAX_CONTROL_POINTS} control points`);
    const tip = kept[kept.length - 1]!;
    const tp = project(cam, tip, b);
    const stepPx = (SEGMENT_CM * b.focal) / tp.depth;
    // the new part starts at the cluster's end (through the dropped tip) and then follows the stroke
    const via: P2[] = short ? [project(cam, c.points[n0 - 1]!, b)].map((q) => [q.x, q.y] as const) : [];
    const path: P2[] = [[tp.x, tp.y], ...via, ...samples.map((s) => [s.x, s.y] as const)];
    const poly = equalSegments2D(path, stepPx, room);
    if (poly.length < 2)
      return unchanged(style, `lengthen: the stroke is shorter than one 2 cm segment (${stepPx.toFixed(0)} px here)`);
    const others = style.clusters.filter((k) => k.id !== c.id);
    const lifted = ctx.followHead
      ? liftFollowingHead(poly, tip, cam, others, ctx.surface, { startSlope: arrivingSlope(kept, cam) })
      : liftPolyline(poly, tip, cam, others);
    // smooth across the joint (the old curve's last segment steers it) but move no old point
    const joined = smoothPolyline([...kept, ...lifted.slice(1)], kept.length);
    const tail = finishCurve(joined.slice(kept.length - 1), ctx.field, SEGMENT_CM).slice(1, room + 1);
    if (tail.length === 0) return unchanged(style, 'lengthen: the stroke is too short to add a segment');
    const points = [...kept, ...tail];
    const twist = [...c.twist.slice(0, kept.length), ...tail.map(() => 0)];
    return {
      style: { ...style, clusters: style.clusters.map((k) => (k === c ? withChanges(c, { points, twist }) : k)) },
    };
  },
});
