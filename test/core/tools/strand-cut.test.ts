import { describe, expect, it } from 'vitest';
import { type Cluster, makeCluster, strandCount } from '../../../src/core/hair/cluster.ts';
import { generateClusterStrands } from '../../../src/core/strands/generate.ts';
import { Targets } from '../../../src/core/sketch/targets.ts';
import { cutTool } from '../../../src/core/tools/cut.ts';
import { context, hanging, line, px, run, stroke, styleOf } from '../../support/tools-fixtures.ts';
import { NEWEST_PROFILE } from '../../../src/core/profile/profile.ts';

const ctx = { ...context(), strandCuts: true };
const tips = (c: Cluster) => {
  const g = generateClusterStrands(c, ctx.field);
  const n = g.pointsPerStrand;
  return Array.from({ length: g.strandCount }, (_, s) => {
    const o = (s * n + n - 1) * 3;
    return px(ctx, [g.positions[o]!, g.positions[o + 1]!, g.positions[o + 2]!]);
  });
};
/** Distance in px from (x, y) to the segment a-b. */
const toSegment = (x: number, y: number, a: readonly number[], b: readonly number[]) => {
  const ex = b[0]! - a[0]!,
    ey = b[1]! - a[1]!;
  const t = Math.max(0, Math.min(1, ((x - a[0]!) * ex + (y - a[1]!) * ey) / (ex * ex + ey * ey)));
  return Math.hypot(x - a[0]! - t * ex, y - a[1]! - t * ey);
};

describe('strand cuts (issue 11)', () => {
  const a = hanging(1, [0, 0.5, 0.866], 8, { density: 0.3 });

  it('an oblique cut across a cluster cuts each strand where the stroke crosses it: an oblique edge', () => {
    const m = px(ctx, a.points[5]!);
    const from = [m.x - 60, m.y - 25] as const,
      to = [m.x + 60, m.y + 25] as const;
    const out = run(cutTool, styleOf([a]), stroke(line(from, to, 30), 1, true), ctx);
    const c = out.clusters[0]!;
    expect(c.strandLengths).toBeDefined();
    const t = tips(c);
    for (const p of t) expect(toSegment(p.x, p.y, from, to)).toBeLessThan(2.5);
    // the edge is oblique: strands further right end lower on screen, as the stroke does
    const left = t.filter((p) => p.x < m.x - 5),
      right = t.filter((p) => p.x > m.x + 5);
    const mean = (q: typeof t) => q.reduce((s, p) => s + p.y, 0) / q.length;
    expect(mean(right) - mean(left)).toBeGreaterThan(5);
    // the curve now ends where the longest strand does, which is full length on it
    expect(c.points.length).toBeLessThan(a.points.length);
    expect(c.points.length).toBeGreaterThanOrEqual(6);
    expect(Math.max(...Array.from({ length: 512 }, (_, s) => c.strandLengths![s] ?? 1))).toBe(1);
    for (const f of c.strandLengths!) expect(f >= 0 && f <= 1).toBe(true);
  });

  it('a strand the stroke does not cross keeps its length, to the byte', () => {
    const m = px(ctx, a.points[5]!);
    // from the left, ending at the cluster's middle: only the left half of the strands is crossed
    const out = run(cutTool, styleOf([a]), stroke(line([m.x - 60, m.y], [m.x, m.y], 30), 1, true), ctx);
    const c = out.clusters[0]!;
    expect(c.points).toEqual(a.points); // the longest strands are uncut: the curve keeps its length
    const before = generateClusterStrands(a, ctx.field),
      after = generateClusterStrands(c, ctx.field);
    const n = a.points.length;
    let kept = 0,
      cut = 0;
    for (let s = 0; s < before.strandCount; s++) {
      const x = before.positions.subarray(s * n * 3, (s + 1) * n * 3),
        y = after.positions.subarray(s * n * 3, (s + 1) * n * 3);
      if ((c.strandLengths![s] ?? 1) === 1) {
        expect(Array.from(y)).toEqual(Array.from(x));
        kept++;
      } else cut++;
    }
    expect(kept).toBeGreaterThan(20);
    expect(cut).toBeGreaterThan(20);
  });

  it('strands the density does not show yet are cut too: raising it grows no uncut hair past the edge', () => {
    const m = px(ctx, a.points[5]!);
    const out = run(cutTool, styleOf([a]), stroke(line([m.x - 60, m.y], [m.x + 60, m.y], 30), 1, true), ctx);
    const c = out.clusters[0]!;
    const shown = strandCount(a.density);
    const dense = makeCluster({ ...c, density: 1 });
    const t = tips(dense);
    expect(t.length).toBeGreaterThan(shown * 2);
    for (const p of t.slice(shown)) expect(Math.abs(p.y - m.y)).toBeLessThan(2.5);
  });

  it('a second cut shortens only the strands it crosses; old cuts stay', () => {
    const m = px(ctx, a.points[5]!);
    const once = run(cutTool, styleOf([a]), stroke(line([m.x - 60, m.y], [m.x + 60, m.y], 30), 1, true), ctx);
    const m2 = px(ctx, a.points[3]!);
    const twice = run(cutTool, once, stroke(line([m2.x - 60, m2.y], [m2.x, m2.y], 30), 1, true), ctx);
    const c1 = once.clusters[0]!,
      c2 = twice.clusters[0]!;
    // fractions are of the curve, which the second cut shortened only if every strand was crossed
    const end = (c: Cluster, s: number) => (c.strandLengths![s] ?? 1) * (c.points.length - 1);
    let shorter = 0,
      same = 0;
    for (let s = 0; s < 512; s++) {
      if (end(c2, s) < end(c1, s) - 1e-3) shorter++;
      else {
        expect(end(c2, s)).toBeCloseTo(end(c1, s), 3);
        same++;
      }
    }
    expect(shorter).toBeGreaterThan(50);
    expect(same).toBeGreaterThan(50);
  });

  it('a stroke that crosses no strand changes nothing and says so; without the setting the curve is cut', () => {
    const m = px(ctx, a.points[5]!);
    const miss = cutTool.apply(
      styleOf([a]),
      stroke(line([m.x + 200, m.y], [m.x + 300, m.y], 20), 1, true),
      new Targets(styleOf([a]), ctx.camera, ctx.surface, m.x + 200, m.y, 1, NEWEST_PROFILE),
      { ...ctx, gesture: 'straight' },
    );
    expect(miss.style.clusters[0]).toBe(a);
    expect(miss.message).toMatch(/across the strands/);
    const old = run(
      cutTool,
      styleOf([a]),
      stroke(line([m.x - 60, m.y - 25], [m.x + 60, m.y + 25], 30), 1, true),
      context(),
    );
    expect(old.clusters[0]!.strandLengths).toBeUndefined();
    expect(old.clusters[0]!.points.length).toBeLessThan(a.points.length);
  });

  it('level 1 cuts the front cluster only, level 2 every cluster crossed', () => {
    const back = hanging(1, [0, 0.5, 0.866], 8, { density: 0.2 });
    const front = hanging(2, [0, 0.3, 0.954], 8, { density: 0.2 });
    const m = px(ctx, front.points[5]!);
    const s = line([m.x - 80, m.y], [m.x + 80, m.y], 30);
    const l1 = run(cutTool, styleOf([back, front]), stroke(s, 1, true), ctx);
    expect(l1.clusters[0]).toBe(back);
    expect(l1.clusters[1]!.strandLengths).toBeDefined();
    const l2 = run(cutTool, styleOf([back, front]), stroke(s, 2, true), ctx);
    expect(l2.clusters[0]!.strandLengths).toBeDefined();
    expect(l2.clusters[1]!.strandLengths).toBeDefined();
  });
});
