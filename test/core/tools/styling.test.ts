// Twist, frizz, density and hairpins at each pressure level, with exact model checks.
import { describe, expect, it } from 'vitest';
import { twistTool } from '../../../src/core/tools/twist.ts';
import { frizzTool, frizzFor, projectedDiameter } from '../../../src/core/tools/frizz.ts';
import { densityTool } from '../../../src/core/tools/density.ts';
import { hairpinTool } from '../../../src/core/tools/hairpin.ts';
import { selfIntersections, scribbleAmplitude } from '../../../src/core/sketch/gestures/analysis.ts';
import { pointsOf } from '../../../src/core/sketch/gestures/geometry.ts';
import { viewOf, projectPoints, closestControlPoint } from '../../../src/core/sketch/screen.ts';
import type { Cluster } from '../../../src/core/hair/cluster.ts';
import {
  allFinite,
  circle,
  context,
  hanging,
  onSphere,
  px,
  stroke,
  styleOf,
  twirl,
  zigzag,
  run,
} from '../../support/tools-fixtures.ts';

const ctx = context();
const byId = (s: { clusters: readonly Cluster[] }, id: number) => s.clusters.find((c) => c.id === id)!;
const back = hanging(1, [0, 0.5, 0.866], 8);
const front = hanging(2, [0, 0.3, 0.954], 8);
const lone = hanging(3, [0.55, 0.45, 0.7], 8);

describe('twist (paper 4.5)', () => {
  it('each overlap within the silhouette adds 15 degrees at the closest control point (clockwise)', () => {
    const p = px(ctx, back.points[4]!);
    const pts = twirl(p.x, p.y, 10, 4, 1);
    const overlaps = selfIntersections(pointsOf(stroke(pts)));
    expect(overlaps.length).toBeGreaterThanOrEqual(3);
    const out = run(twistTool, styleOf([back]), stroke(pts, 1), ctx);
    const c = byId(out, 1);
    const P = projectPoints(viewOf(ctx.camera), back.points);
    const expected = new Array(back.points.length).fill(0);
    for (const o of overlaps) expected[closestControlPoint(P, o.point[0], o.point[1]).index] += 15;
    expect(c.twist).toEqual(expected);
    expect(c.twist.reduce((a, b) => a + b, 0)).toBe(15 * overlaps.length);
    expect(c.twist[0]).toBe(0);
    expect(c.points).toEqual(back.points);
  });

  it('counter-clockwise removes 15 degrees per overlap', () => {
    const p = px(ctx, back.points[4]!);
    const pts = twirl(p.x, p.y, 10, 3, -1);
    const n = selfIntersections(pointsOf(stroke(pts))).length;
    const c = byId(run(twistTool, styleOf([back]), stroke(pts, 1), ctx), 1);
    expect(c.twist.reduce((a, b) => a + b, 0)).toBe(-15 * n);
  });

  it('level 1 twists the front cluster only, level 2 both on the ray', () => {
    const p = px(ctx, front.points[4]!);
    const pts = twirl(p.x, p.y, 8, 3, 1);
    const l1 = run(twistTool, styleOf([back, front]), stroke(pts, 1), ctx);
    expect(byId(l1, 1)).toBe(back);
    expect(byId(l1, 2).twist.some((t) => t > 0)).toBe(true);
    const l2 = run(twistTool, styleOf([back, front]), stroke(pts, 2), ctx);
    expect(byId(l2, 1).twist.some((t) => t > 0)).toBe(true);
    expect(byId(l2, 2).twist.some((t) => t > 0)).toBe(true);
  });

  it('level 3 twists the clusters rooted under the start', () => {
    const r = px(ctx, lone.points[0]!);
    const out = run(twistTool, styleOf([lone]), stroke(twirl(r.x, r.y, 8, 3, 1), 3), ctx);
    expect(byId(out, 3).twist.some((t) => t > 0)).toBe(true);
  });

  it('a twirl over empty space or off the silhouette is a no-op', () => {
    const style = styleOf([back, front]);
    expect(run(twistTool, style, stroke(twirl(60, 60, 10, 4, 1), 1), ctx)).toBe(style);
    // Starts on the cluster, but the loops are all 80 px to its side.
    const p = px(ctx, front.points[4]!);
    const off = [[p.x, p.y], ...twirl(p.x + 80, p.y, 10, 4, 1)] as [number, number][];
    expect(run(twistTool, style, stroke(off, 1), ctx)).toBe(style);
    expect(run(twistTool, style, stroke([[p.x, p.y]], 1), ctx)).toBe(style);
  });
});

describe('frizz (paper 4.5)', () => {
  it('maps the amplitude: >= the projected diameter -> 1, <= a quarter -> 0, linear between', () => {
    expect(frizzFor(40, 40)).toBe(1);
    expect(frizzFor(80, 40)).toBe(1);
    expect(frizzFor(10, 40)).toBe(0);
    expect(frizzFor(2, 40)).toBe(0);
    expect(frizzFor(25, 40)).toBeCloseTo(0.5, 12); // (D/4 + D) / 2
    expect(frizzFor(17.5, 40)).toBeCloseTo(0.25, 12);
    expect(frizzFor(NaN, 40)).toBeNaN();
    expect(frizzFor(10, 0)).toBeNaN();
  });

  it('a big scribble frizzes the cluster fully, a tiny one straightens it, a middling one lands between', () => {
    const p = px(ctx, back.points[4]!);
    const D = projectedDiameter(viewOf(ctx.camera), back, p.x, p.y);
    expect(D).toBeGreaterThan(20);
    const big = run(frizzTool, styleOf([back]), stroke(zigzag(p.x, p.y, 1.3 * D), 1), ctx);
    expect(byId(big, 1).frizz).toBe(1);
    const frizzy = styleOf([{ ...back, frizz: 0.7 }]);
    const tiny = run(frizzTool, frizzy, stroke(zigzag(p.x, p.y, D / 10), 1), ctx);
    expect(byId(tiny, 1).frizz).toBe(0);
    const midPts = zigzag(p.x, p.y, 0.6 * D);
    const mid = run(frizzTool, styleOf([back]), stroke(midPts, 1), ctx);
    const f = byId(mid, 1).frizz;
    expect(f).toBeCloseTo(frizzFor(scribbleAmplitude(pointsOf(stroke(midPts))), D), 12);
    expect(f).toBeGreaterThan(0.1);
    expect(f).toBeLessThan(0.9);
  });

  it('level 3 frizzes the clusters rooted under the start, and only those', () => {
    const r = px(ctx, lone.points[0]!);
    const out = run(frizzTool, styleOf([back, front, lone]), stroke(zigzag(r.x, r.y, 90), 3), ctx);
    expect(byId(out, 3).frizz).toBe(1);
    expect(byId(out, 1)).toBe(back);
    expect(byId(out, 2)).toBe(front);
    // a scribble starting on bare scalp, away from every root, changes nothing
    const bare = px(ctx, onSphere([-0.6, 0.5, 0.62]));
    const style = styleOf([back, front, lone]);
    expect(run(frizzTool, style, stroke(zigzag(bare.x, bare.y, 90), 3), ctx)).toBe(style);
  });

  it('level 1 frizzes the front cluster, level 2 both; nothing under the start: no-op', () => {
    const p = px(ctx, front.points[4]!);
    const s = zigzag(p.x, p.y, 90);
    const l1 = run(frizzTool, styleOf([back, front]), stroke(s, 1), ctx);
    expect([byId(l1, 1).frizz, byId(l1, 2).frizz]).toEqual([0, 1]);
    const l2 = run(frizzTool, styleOf([back, front]), stroke(s, 2), ctx);
    expect([byId(l2, 1).frizz, byId(l2, 2).frizz]).toEqual([1, 1]);
    const style = styleOf([back, front]);
    expect(run(frizzTool, style, stroke(zigzag(40, 40, 60), 2), ctx)).toBe(style);
  });
});

describe('density (paper 4.4)', () => {
  it('level 1: +0.05 per clockwise circle, -0.05 counter-clockwise, on the cluster closest to the centre', () => {
    const p = px(ctx, front.points[4]!);
    const style = styleOf([back, front]);
    for (const turns of [1, 2, 3]) {
      const up = run(densityTool, style, stroke(circle(p.x, p.y, 25, turns, 1), 1, true), ctx);
      expect(byId(up, 2).density).toBe([0.55, 0.6, 0.65][turns - 1]);
      expect(byId(up, 1)).toBe(back);
      const down = run(densityTool, style, stroke(circle(p.x, p.y, 25, turns, -1), 1, true), ctx);
      expect(byId(down, 2).density).toBe([0.45, 0.4, 0.35][turns - 1]);
    }
  });

  it('is live: applied to the stroke so far, it counts the circles completed so far', () => {
    const p = px(ctx, front.points[4]!);
    const style = styleOf([front]);
    const pts = circle(p.x, p.y, 25, 3, 1);
    const seen = new Set<number>();
    for (let n = 2; n <= pts.length; n++)
      seen.add(byId(run(densityTool, style, stroke(pts.slice(0, n), 1, true), ctx), 2).density);
    expect([...seen].sort()).toEqual([0.5, 0.55, 0.6, 0.65]);
    expect(densityTool.live).toBe(true);
  });

  it('level 2: every cluster inside the circle; level 3: the clusters rooted inside it', () => {
    const p = px(ctx, front.points[4]!);
    const far = px(ctx, lone.points[4]!);
    expect(Math.hypot(far.x - p.x, far.y - p.y)).toBeGreaterThan(60);
    const style = styleOf([back, front, lone]);
    const l2 = run(densityTool, style, stroke(circle(p.x, p.y, 40, 2, 1), 2, true), ctx);
    expect(l2.clusters.map((c) => c.density)).toEqual([0.6, 0.6, 0.5]);
    const r = px(ctx, lone.points[0]!);
    const l3 = run(densityTool, style, stroke(circle(r.x, r.y, 20, 1, -1), 3, true), ctx);
    expect(l3.clusters.map((c) => c.density)).toEqual([0.5, 0.5, 0.45]);
  });

  it('clamps to [0, 1]', () => {
    const p = px(ctx, front.points[4]!);
    const full = styleOf([{ ...front, density: 0.98 }]);
    expect(byId(run(densityTool, full, stroke(circle(p.x, p.y, 25, 3, 1), 1, true), ctx), 2).density).toBe(1);
    const thin = styleOf([{ ...front, density: 0.02 }]);
    expect(byId(run(densityTool, thin, stroke(circle(p.x, p.y, 25, 3, -1), 1, true), ctx), 2).density).toBe(0);
    const zero = styleOf([{ ...front, density: 0 }]);
    expect(run(densityTool, zero, stroke(circle(p.x, p.y, 25, 1, -1), 1, true), ctx)).toBe(zero);
  });

  it('a circle of zero radius, a half circle, or circles over nothing change nothing', () => {
    const p = px(ctx, front.points[4]!);
    const style = styleOf([front]);
    expect(run(densityTool, style, stroke(circle(p.x, p.y, 0, 3, 1), 1, true), ctx)).toBe(style);
    expect(run(densityTool, style, stroke(circle(p.x, p.y, 25, 0.5, 1), 1, true), ctx)).toBe(style);
    expect(run(densityTool, style, stroke(circle(60, 60, 25, 2, 1), 2, true), ctx)).toBe(style);
    const bare = px(ctx, onSphere([0.2, -0.5, 1]));
    expect(run(densityTool, style, stroke(circle(bare.x, bare.y, 20, 2, 1), 3, true), ctx)).toBe(style);
  });
});

describe('hairpins (paper 4.6)', () => {
  it('a double tap pins the closest control point; another on the pin removes it', () => {
    const q = px(ctx, front.points[5]!);
    const style = styleOf([back, front]);
    const pinned = run(hairpinTool, style, stroke([[q.x + 3, q.y - 4]], 1), ctx);
    expect(byId(pinned, 2).pins).toEqual([5]);
    expect(byId(pinned, 1)).toBe(back);
    const unpinned = run(hairpinTool, pinned, stroke([[q.x - 2, q.y + 2]], 1), ctx);
    expect(byId(unpinned, 2).pins).toEqual([]);
  });

  it('level 2 pins every cluster on the ray', () => {
    const q = px(ctx, front.points[5]!);
    const out = run(hairpinTool, styleOf([back, front]), stroke([[q.x, q.y]], 2), ctx);
    expect(byId(out, 2).pins).toEqual([5]);
    expect(byId(out, 1).pins.length).toBe(1);
  });

  it('a double tap on nothing changes nothing', () => {
    const style = styleOf([back, front]);
    expect(run(hairpinTool, style, stroke([[30, 30]], 1), ctx)).toBe(style);
    expect(run(hairpinTool, style, stroke([[NaN, 30]], 1), ctx)).toBe(style);
    expect(run(hairpinTool, style, stroke([], 2), ctx)).toBe(style);
    expect(allFinite(style)).toBe(true);
  });
});
