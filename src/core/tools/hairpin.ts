// Virtual hairpins (paper, 4.6): a double tap on a cluster pins its control point closest to the
// tap, so combing leaves that point (and everything between it and the root) where it is; a
// double tap on a pin removes it. The grammar decides that a stroke is the second tap of a
// double tap; this tool only acts on where it landed.
import type { Cluster, Hairstyle } from '../hair/hairstyle.ts';
import { mapClusters } from '../hair/hairstyle.ts';
import { withChanges } from '../hair/cluster.ts';
import type { Stroke } from '../sketch/sample.ts';
import { pointsOf } from '../sketch/gestures/geometry.ts';
import type { Tool, ToolContext } from './tool.ts';
import {
  closestControlPoint,
  clustersAt,
  headDepth,
  inFront,
  pixelRadius,
  projectPoints,
  viewOf,
  type View,
} from './screen.ts';

/** A tap this close to a pin (or within the cluster's projected radius, if larger) hits the pin. */
export const PIN_HIT_PX = 8;

interface PinHit {
  readonly cluster: Cluster;
  readonly index: number;
  readonly dist: number;
}

/** Visible pins within reach of the tap, nearest first. */
function pinsNear(style: Hairstyle, v: View, ctx: ToolContext, x: number, y: number): PinHit[] {
  const hits: PinHit[] = [];
  const head = headDepth(v, ctx.surface, x, y);
  for (const c of style.clusters) {
    if (c.pins.length === 0) continue;
    const P = projectPoints(v, c.points);
    for (const i of c.pins) {
      const p = P[i]!;
      if (p.depth <= v.cam.near || !inFront(p.depth, head, c.radius)) continue;
      const d = Math.hypot(p.x - x, p.y - y);
      if (d <= Math.max(PIN_HIT_PX, pixelRadius(v, c.radius, p.depth))) hits.push({ cluster: c, index: i, dist: d });
    }
  }
  return hits.sort((a, b) => a.dist - b.dist);
}

export const hairpinTool: Tool = {
  name: 'hairpin',
  apply(style: Hairstyle, stroke: Stroke, ctx: ToolContext): Hairstyle {
    const tap = pointsOf(stroke)[0];
    if (!tap || style.clusters.length === 0) return style;
    const [x, y] = tap;
    const v = viewOf(ctx.camera);
    const near = pinsNear(style, v, ctx, x, y);
    if (near.length > 0) {
      // Level 1 removes the nearest pin; levels 2 and 3 every pin under the tap.
      const gone = stroke.level === 1 ? near.slice(0, 1) : near;
      return mapClusters(style, (c) => {
        const drop = gone.filter((h) => h.cluster.id === c.id).map((h) => h.index);
        return drop.length ? withChanges(c, { pins: c.pins.filter((i) => !drop.includes(i)) }) : undefined;
      });
    }
    // Level 1 pins the closest cluster on the ray; levels 2 and 3 every cluster on it.
    const targets = clustersAt(style, v, ctx.surface, x, y, stroke.level === 1 ? 1 : 2);
    if (targets.length === 0) return style;
    const ids = new Set(targets.map((t) => t.cluster.id));
    return mapClusters(style, (c) => {
      if (!ids.has(c.id)) return undefined;
      const { index } = closestControlPoint(projectPoints(v, c.points), x, y);
      return c.pins.includes(index) ? undefined : withChanges(c, { pins: [...c.pins, index] });
    });
  },
};
