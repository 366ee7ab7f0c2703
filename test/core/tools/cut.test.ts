import { describe, expect, it } from 'vitest';
import { cutTool } from '../../../src/core/tools/cut.ts';
import { MIN_CUT_LENGTH_CM } from '../../../src/core/hair/trim.ts';
import { distance } from '../../../src/core/math/vec3.ts';
import {
  allFinite,
  context,
  hanging,
  line,
  onSphere,
  px,
  straight,
  stroke,
  styleOf,
  run,
} from '../../support/tools-fixtures.ts';
import type { Cluster } from '../../../src/core/hair/cluster.ts';

const ctx = context();

/** Distance from p to the polyline of c (to check a tip lies on the original curve). */
function distToCurve(c: Cluster, p: readonly number[]): number {
  let best = Infinity;
  for (let i = 0; i + 1 < c.points.length; i++) {
    const a = c.points[i]!,
      b = c.points[i + 1]!;
    const ab = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    const l2 = ab[0]! ** 2 + ab[1]! ** 2 + ab[2]! ** 2;
    const t = Math.max(
      0,
      Math.min(1, ((p[0]! - a[0]) * ab[0]! + (p[1]! - a[1]) * ab[1]! + (p[2]! - a[2]) * ab[2]!) / l2),
    );
    best = Math.min(best, Math.hypot(a[0] + ab[0]! * t - p[0]!, a[1] + ab[1]! * t - p[1]!, a[2] + ab[2]! * t - p[2]!));
  }
  return best;
}

describe('cut (paper 4.3)', () => {
  // A horizontal cluster growing out of the sphere's right side, 16 cm long.
  const side = straight(1, [1, 0, 0], [1, 0, 0], 8);

  it('level 1: the cluster is shorter and ends exactly where the stroke crossed it', () => {
    const mid = px(ctx, side.points[4]!);
    const x = mid.x + 7; // between control points 4 and 5
    const out = run(cutTool, styleOf([side]), stroke(line([x, mid.y - 60], [x + 3, mid.y + 60]), 1, true), ctx);
    const c = out.clusters[0]!;
    expect(c.id).toBe(side.id);
    expect(c.points.length).toBe(6);
    const tip = c.points[5]!;
    const tp = px(ctx, tip);
    // The stroke's line at the tip's height: x + 3 * (y - (mid.y - 60)) / 120.
    expect(Math.abs(tp.x - (x + (3 * (tp.y - (mid.y - 60))) / 120))).toBeLessThan(1e-6);
    expect(distToCurve(side, tip)).toBeLessThan(1e-9);
    expect(c.points.slice(0, 5)).toEqual(side.points.slice(0, 5));
    expect(distance(c.points[4]!, tip)).toBeGreaterThan(0);
    expect(distance(c.points[4]!, tip)).toBeLessThan(2);
    expect(c.twist.length).toBe(6);
  });

  it('level 1 cuts only the front one of two crossed clusters; level 2 cuts both', () => {
    const back = straight(1, [1, 0, 0], [1, 0, 0], 8);
    const front = straight(2, [0.8, 0, 0.6], [1, 0, 0], 8);
    const x = px(ctx, front.points[6]!).x;
    const y = px(ctx, front.points[6]!).y;
    const s = line([x, y - 80], [x, y + 80]);
    const l1 = run(cutTool, styleOf([back, front]), stroke(s, 1, true), ctx);
    expect(l1.clusters.find((c) => c.id === 1)).toBe(back);
    expect(l1.clusters.find((c) => c.id === 2)!.points.length).toBeLessThan(front.points.length);
    const l2 = run(cutTool, styleOf([back, front]), stroke(s, 2, true), ctx);
    expect(l2.clusters.find((c) => c.id === 1)!.points.length).toBeLessThan(back.points.length);
    expect(l2.clusters.find((c) => c.id === 2)!.points.length).toBeLessThan(front.points.length);
  });

  it('level 2 does not cut hair behind the head', () => {
    const front = hanging(1, [0.2, 0.5, 0.85], 8);
    const behind = hanging(2, [0.2, 0.5, -0.85], 8);
    const p = px(ctx, front.points[3]!);
    const out = run(cutTool, styleOf([front, behind]), stroke(line([p.x - 60, p.y], [p.x + 60, p.y]), 2, true), ctx);
    expect(out.clusters.find((c) => c.id === 1)!.points.length).toBe(4);
    expect(out.clusters.find((c) => c.id === 2)).toBe(behind);
  });

  it('a stroke that never leaves the cluster is a no-op', () => {
    const mid = px(ctx, side.points[4]!);
    const style = styleOf([side]);
    // Starts outside, crosses the curve, ends inside the silhouette (8 px past the centre line).
    expect(run(cutTool, style, stroke(line([mid.x, mid.y - 60], [mid.x, mid.y + 8]), 1, true), ctx)).toBe(style);
    // Wholly inside the silhouette.
    expect(run(cutTool, style, stroke(line([mid.x, mid.y - 6], [mid.x, mid.y + 6]), 2, true), ctx)).toBe(style);
    // Along the cluster without crossing it.
    expect(run(cutTool, style, stroke(line([mid.x - 80, mid.y - 40], [mid.x + 80, mid.y - 40]), 1, true), ctx)).toBe(
      style,
    );
  });

  it('a cut at the root keeps a short stub and never loses the cluster', () => {
    const facing = straight(1, [0.6, 0, 0.8], [1, 0, 0], 8);
    const r = px(ctx, facing.points[0]!);
    const out = run(
      cutTool,
      styleOf([facing]),
      stroke(line([r.x + 0.5, r.y - 60], [r.x + 0.5, r.y + 60]), 1, true),
      ctx,
    );
    const c = out.clusters[0]!;
    expect(c.points.length).toBe(2);
    expect(c.points[0]).toEqual(facing.points[0]);
    expect(distance(c.points[0]!, c.points[1]!)).toBeGreaterThanOrEqual(MIN_CUT_LENGTH_CM - 1e-12);
    expect(allFinite(out)).toBe(true);
  });

  it('keeps the pins on the root side and drops those past the cut', () => {
    const pinned = straight(1, [1, 0, 0], [1, 0, 0], 8, { pins: [2, 7] });
    const p = px(ctx, pinned.points[4]!);
    const out = run(cutTool, styleOf([pinned]), stroke(line([p.x + 5, p.y - 60], [p.x + 5, p.y + 60]), 1, true), ctx);
    expect(out.clusters[0]!.pins).toEqual([2]);
  });

  it('level 3 removes the clusters whose roots the stroke crosses on the scalp, and no others', () => {
    const a = hanging(1, [0.3, 0.6, 0.75], 6);
    const b = hanging(2, [-0.4, 0.6, 0.7], 6);
    const r = px(ctx, a.points[0]!);
    const out = run(cutTool, styleOf([a, b]), stroke(line([r.x - 30, r.y - 20], [r.x + 30, r.y + 20]), 3, true), ctx);
    expect(out.clusters.map((c) => c.id)).toEqual([2]);
    // A stroke over bare scalp removes nothing.
    const bare = px(ctx, onSphere([0, -0.2, 1]));
    const style = styleOf([a, b]);
    expect(run(cutTool, style, stroke(line([bare.x - 30, bare.y], [bare.x + 30, bare.y]), 3, true), ctx)).toBe(style);
  });

  it('bad strokes change nothing', () => {
    const style = styleOf([side]);
    const mid = px(ctx, side.points[4]!);
    expect(run(cutTool, style, stroke([[mid.x, mid.y]], 1, true), ctx)).toBe(style);
    expect(
      run(
        cutTool,
        style,
        stroke(
          [
            [NaN, NaN],
            [Infinity, 3],
          ],
          2,
          true,
        ),
        ctx,
      ),
    ).toBe(style);
    expect(run(cutTool, style, stroke([], 3, true), ctx)).toBe(style);
    expect(run(cutTool, styleOf([]), stroke(line([0, 0], [500, 500]), 1, true), ctx).clusters).toEqual([]);
  });
});
