import { describe, expect, it } from 'vitest';
import { makeCluster, type Cluster } from '../../../src/core/hair/cluster.ts';
import type { Hairstyle } from '../../../src/core/hair/hairstyle.ts';
import { addScaled, distance, normalize, sub, type Vec3 } from '../../../src/core/math/vec3.ts';
import { Targets } from '../../../src/core/sketch/targets.ts';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { COMB_MARGIN_CM, combTool } from '../../../src/core/tools/comb.ts';
import type { ToolContext } from '../../../src/core/tools/tool.ts';
import { defaultCamera, project } from '../../../src/core/view/camera.ts';
import { context, line, px, straight, stroke, styleOf } from '../../support/tools-fixtures.ts';
import { NEWEST_PROFILE } from '../../../src/core/profile/profile.ts';

const { surface, field } = defaultSurface('first');
const camera = defaultCamera(1024, 768);

/** A cluster rooted on the crown at (x, z) lying over the head towards `dir`, 0.5 cm above it. */
function lying(id: number, x: number, z: number, dir: Vec3, segments = 7): Cluster {
  const hit = surface.raycast([x, 60, z], [0, -1, 0])!;
  const pts: Vec3[] = [hit.point];
  const g = [0, 0, 0];
  for (let k = 0; k < segments; k++) {
    const a = pts[k]!;
    let q = addScaled(a, normalize(dir), 2);
    for (let i = 0; i < 4; i++) {
      const d = field.gradient(q[0], q[1], q[2], g);
      q = addScaled(q, [g[0]!, g[1]!, g[2]!], 0.5 - d);
      q = addScaled(a, normalize(sub(q, a)), 2);
    }
    pts.push(q);
  }
  return makeCluster({ id, points: pts, rootNormal: hit.normal, density: 0.3 });
}

function combed(style: Hairstyle, pts: [number, number][], level: 1 | 2, extra: Partial<ToolContext>) {
  const ctx: ToolContext = { camera, surface, field, activeColour: [0.2, 0.1, 0.05], gesture: 'smooth', ...extra };
  const t = new Targets(style, camera, surface, pts[0]![0], pts[0]![1], level, NEWEST_PROFILE);
  return combTool.apply(style, stroke(pts, level), t, ctx).style;
}

const lengths = (c: Cluster) => c.points.slice(1).map((p, i) => distance(p, c.points[i]!));
const fromHead = (p: Vec3) => field.distance(p[0], p[1], p[2]);

describe('the 3D comb (issue 11)', () => {
  const clusters = [-2, 0, 2].map((x, i) => lying(i + 1, x, 2, [0.3, 0, 1]));
  const style: Hairstyle = { surface: { kind: 'default-head' }, clusters, nextId: 4 };
  // from the point 2 of each cluster: sideways, down towards the ears, and a little up
  const moves: [number, number][] = [
    [120, 0],
    [-120, 0],
    [150, 100],
    [-150, 100],
    [60, -80],
    [100, 250],
  ];

  it('combing from the front over the crown keeps every combed point within 2.5 cm of the head', () => {
    let paperWorst = 0,
      checked = 0;
    for (const c0 of clusters) {
      const a = project(camera, c0.points[2]!);
      for (const [dx, dy] of moves) {
        const s = line([a.x, a.y], [a.x + dx, a.y + dy], 40);
        for (const falloff of [0, 0.5, 1]) {
          const out = combed(style, s, 1, { comb: { falloff } });
          const c = out.clusters.find((k) => k.id === c0.id)!;
          expect(c).not.toBe(c0);
          checked++;
          expect(c.points[0]).toEqual(c0.points[0]);
          for (const l of lengths(c)) expect(l).toBeCloseTo(2, 6);
          for (const p of c.points.slice(1)) {
            expect(fromHead(p)).toBeLessThanOrEqual(2.5);
            expect(fromHead(p)).toBeGreaterThanOrEqual(COMB_MARGIN_CM - 0.01); // the grid field's error
          }
        }
        // the paper's comb (no setting) on the same strokes, for comparison
        const old = combed(style, s, 1, {}).clusters.find((k) => k.id === c0.id)!;
        for (const p of old.points) paperWorst = Math.max(paperWorst, fromHead(p));
      }
    }
    expect(checked).toBe(clusters.length * moves.length * 3);
    // the view-plane comb lifts some of that hair off the head: the test above can fail
    expect(paperWorst).toBeGreaterThan(2.5);
  });

  it('the falloff moves the root end less than the tip', () => {
    const c0 = clusters[1]!;
    const a = project(camera, c0.points[1]!);
    const s = line([a.x, a.y], [a.x + 120, a.y + 40], 40);
    const shift = (falloff: number, j: number) => {
      const c = combed(style, s, 1, { comb: { falloff } }).clusters[1]!;
      return distance(c.points[j]!, c0.points[j]!);
    };
    expect(shift(1, 1)).toBeLessThan(shift(0, 1) * 0.6);
    expect(shift(1, 2)).toBeLessThan(shift(0, 2));
    // every setting still moves the tip
    expect(shift(1, 7)).toBeGreaterThan(1);
  });
});

describe('the 3D comb away from the head', () => {
  // a sphere scene: a cluster standing straight out of the side of the head, its far points >= 6 cm out
  const out = straight(1, [1, 0, 0], [1, 0, 0], 8);
  const ctx = { ...context(), gesture: 'smooth' as const };

  it('with no neighbours, hair far from the head keeps its depth: the paper comb exactly', () => {
    const a = px(ctx, out.points[5]!);
    const s = line([a.x, a.y], [a.x + 10, a.y + 150], 40);
    const t = () => new Targets(styleOf([out]), ctx.camera, ctx.surface, a.x, a.y, 1, NEWEST_PROFILE);
    const paper = combTool.apply(styleOf([out]), stroke(s, 1), t(), ctx).style.clusters[0]!;
    const flow = combTool.apply(styleOf([out]), stroke(s, 1), t(), { ...ctx, comb: { falloff: 0 } }).style.clusters[0]!;
    expect(paper).not.toBe(out);
    expect(flow.points).toEqual(paper.points);
  });

  it('hair far from the head takes its depth from neighbours flowing the same way', () => {
    // a neighbour beside it, flowing down the screen and towards the viewer
    const nb = straight(2, [1, 0, 0], [0, -1, 0.8], 4);
    const shifted = { ...nb, points: nb.points.map((p) => [p[0] + 12, p[1], p[2] - 2] as Vec3) };
    const a = px(ctx, out.points[7]!);
    const s = line([a.x, a.y], [a.x, a.y + 150], 40);
    const style2 = styleOf([out, shifted]);
    const t = () => new Targets(style2, ctx.camera, ctx.surface, a.x, a.y, 1, NEWEST_PROFILE);
    const paper = combTool.apply(style2, stroke(s, 1), t(), ctx).style.clusters[0]!;
    const flow = combTool.apply(style2, stroke(s, 1), t(), { ...ctx, comb: { falloff: 0 } }).style.clusters[0]!;
    // the combed tip came towards the viewer (smaller view depth) where the paper's stays put
    expect(px(ctx, flow.points[8]!).depth).toBeLessThan(px(ctx, paper.points[8]!).depth - 0.3);
    for (const l of lengths(flow)) expect(l).toBeCloseTo(2, 6);
  });
});
