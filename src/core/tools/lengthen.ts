// Lengthening (paper, 4.2): a level-1 tip stroke that starts near the end of a cluster grows
// that cluster along the stroke, with the same depth estimation as implanting.
import { withChanges } from '../hair/cluster.ts';
import type { Hairstyle } from '../hair/hairstyle.ts';
import { MAX_CONTROL_POINTS, SEGMENT_CM } from '../hair/constants.ts';
import { basis, project } from '../view/camera.ts';
import { nearestClusterEnd } from '../sketch/picking.ts';
import { equalSegments2D, finishCurve, liftPolyline, smoothPolyline, type Pt2 } from '../sketch/depth.ts';

import { ToolMessage, type Tool } from './tool.ts';
import { finiteSamples } from './implant.ts';

/** A lengthening stroke must start within this many pixels of a cluster's projected end. */
export const LENGTHEN_RADIUS_PX = 16;

export const lengthen: Tool = {
  name: 'lengthen',
  apply(style, stroke, ctx): Hairstyle {
    const samples = finiteSamples(stroke.samples);
    if (samples.length < 2) throw new ToolMessage('lengthen: draw a stroke, not a single point');
    const cam = ctx.camera, b = basis(cam);
    const start = samples[0]!;
    const end = nearestClusterEnd(style, cam, start.x, start.y, LENGTHEN_RADIUS_PX);
    if (!end) throw new ToolMessage(`lengthen: start within ${LENGTHEN_RADIUS_PX} px of a cluster's end`);
    const c = style.clusters.find((k) => k.id === end.clusterId)!;
    const room = MAX_CONTROL_POINTS - c.points.length;
    if (room <= 0) throw new ToolMessage(`lengthen: the cluster already has ${MAX_CONTROL_POINTS} control points`);
    const tip = c.points[c.points.length - 1]!;
    const tp = project(cam, tip, b);
    const stepPx = (SEGMENT_CM * b.focal) / tp.depth;
    // the new part starts at the cluster's end and then follows the stroke
    const path: Pt2[] = [{ x: tp.x, y: tp.y }, ...samples.map((s) => ({ x: s.x, y: s.y }))];
    const poly = equalSegments2D(path, stepPx, room);
    if (poly.length < 2) throw new ToolMessage(`lengthen: the stroke is shorter than one 2 cm segment (${stepPx.toFixed(0)} px here)`);
    const others = style.clusters.filter((k) => k.id !== c.id);
    const lifted = liftPolyline(poly, tip, cam, others);
    // smooth across the joint (the old curve's last segment steers it) but move no old point
    const joined = smoothPolyline([...c.points, ...lifted.slice(1)], c.points.length);
    const tail = finishCurve(joined.slice(c.points.length - 1), ctx.field, SEGMENT_CM).slice(1, room + 1);
    if (tail.length === 0) throw new ToolMessage('lengthen: the stroke is too short to add a segment');
    const points = [...c.points, ...tail];
    const twist = [...c.twist, ...tail.map(() => 0)];
    return { ...style, clusters: style.clusters.map((k) => (k === c ? withChanges(c, { points, twist }) : k)) };
  },
};
