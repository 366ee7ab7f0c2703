import { describe, expect, it } from 'vitest';
import { combTool, combSegments, COMB_MARGIN_CM } from '../../../src/core/tools/comb.ts';
import { hairpinTool } from '../../../src/core/tools/hairpin.ts';
import { distance } from '../../../src/core/math/vec3.ts';
import type { Cluster } from '../../../src/core/hair/cluster.ts';
import {
  allFinite,
  CENTRE,
  context,
  hanging,
  line,
  px,
  RADIUS,
  straight,
  stroke,
  styleOf,
  run,
} from '../../support/tools-fixtures.ts';

const ctx = context();
const lengths = (c: Cluster) => c.points.slice(1).map((p, i) => distance(p, c.points[i]!));
const byId = (s: { clusters: readonly Cluster[] }, id: number) => s.clusters.find((c) => c.id === id)!;

describe('comb and curl (paper 4.5)', () => {
  const a = hanging(1, [0, 0.5, 0.866], 8);

  it('resamples the stroke into 30 px segments (the last may be shorter)', () => {
    const segs = combSegments(line([0, 0], [100, 0], 50));
    expect(segs.map((s) => s.length)).toEqual([30, 30, 30, 10].map((v) => expect.closeTo(v, 9)));
    expect(segs.every((s) => s.dx === 1 && s.dy === 0)).toBe(true);
  });

  it('level 1 pushes the cluster along the stroke; the root never moves; segments keep 2 cm', () => {
    const p = px(ctx, a.points[4]!);
    const out = run(combTool, styleOf([a]), stroke(line([p.x, p.y], [p.x + 240, p.y + 40], 60), 1), ctx);
    const c = byId(out, 1);
    expect(c).not.toBe(a);
    expect(c.points[0]).toEqual(a.points[0]);
    expect(c.points.length).toBe(a.points.length);
    for (const l of lengths(c)) expect(l).toBeCloseTo(2, 6);
    // The free end went to the right on screen, where the comb went.
    expect(px(ctx, c.points[8]!).x).toBeGreaterThan(px(ctx, a.points[8]!).x + 60);
    for (const q of c.points.slice(1))
      expect(distance(q, CENTRE)).toBeGreaterThanOrEqual(RADIUS + COMB_MARGIN_CM - 1e-9);
    expect(allFinite(out)).toBe(true);
  });

  it('level 1 moves only the front cluster on the ray, level 2 every cluster on it', () => {
    const back = hanging(1, [0, 0.5, 0.866], 8);
    const front = hanging(2, [0, 0.3, 0.954], 8);
    const p = px(ctx, front.points[4]!);
    const s = line([p.x, p.y], [p.x + 200, p.y], 40);
    const l1 = run(combTool, styleOf([back, front]), stroke(s, 1), ctx);
    expect(byId(l1, 1)).toBe(back);
    expect(byId(l1, 2)).not.toBe(front);
    const l2 = run(combTool, styleOf([back, front]), stroke(s, 2), ctx);
    expect(byId(l2, 1)).not.toBe(back);
    expect(byId(l2, 2)).not.toBe(front);
  });

  it('nothing between the root and the last pin moves; past it the comb works', () => {
    const pinned = hanging(1, [0, 0.5, 0.866], 8, { pins: [2, 5] });
    const p = px(ctx, pinned.points[6]!);
    const out = run(combTool, styleOf([pinned]), stroke(line([p.x, p.y], [p.x + 200, p.y + 50], 60), 1), ctx);
    const c = byId(out, 1);
    expect(c.points.slice(0, 6)).toEqual(pinned.points.slice(0, 6));
    expect(c.points.slice(6)).not.toEqual(pinned.points.slice(6));
    expect(c.pins).toEqual([2, 5]);
    for (const l of lengths(c)) expect(l).toBeCloseTo(2, 6);
  });

  it('a cut cluster keeps its short tip when combed', () => {
    const c0 = hanging(1, [0, 0.5, 0.866], 8);
    const cut = {
      ...c0,
      points: [...c0.points.slice(0, 8), [c0.points[7]![0], c0.points[7]![1] - 0.7, c0.points[7]![2]] as const],
      twist: c0.twist.slice(0, 9),
    };
    const p = px(ctx, cut.points[5]!);
    const c = byId(run(combTool, styleOf([cut]), stroke(line([p.x, p.y], [p.x + 150, p.y], 30), 1), ctx), 1);
    const l = lengths(c);
    expect(l[l.length - 1]).toBeCloseTo(0.7, 9);
    for (const v of l.slice(0, -1)) expect(v).toBeCloseTo(2, 6);
  });

  it('a cluster pinned at its tip does not move at all', () => {
    const pinned = hanging(1, [0, 0.5, 0.866], 8, { pins: [8] });
    const p = px(ctx, pinned.points[4]!);
    const style = styleOf([pinned]);
    expect(run(combTool, style, stroke(line([p.x, p.y], [p.x + 200, p.y], 40), 1), ctx)).toBe(style);
  });

  it('a comb that would push hair into the head leaves it outside, with its length and parts', () => {
    // Out of the right side, combed from the tip leftwards straight across the head.
    const side = straight(1, [1, 0, 0], [1, 0, 0], 8);
    const tip = px(ctx, side.points[8]!);
    const out = run(combTool, styleOf([side]), stroke(line([tip.x, tip.y], [tip.x - 500, tip.y], 80), 1), ctx);
    const c = byId(out, 1);
    expect(c.points.length).toBe(9);
    expect(c.points[0]).toEqual(side.points[0]);
    expect(allFinite(out)).toBe(true);
    for (const q of c.points.slice(1)) expect(distance(q, CENTRE) - RADIUS).toBeGreaterThanOrEqual(-1e-9);
    for (const l of lengths(c)) expect(Math.abs(l - 2)).toBeLessThan(0.05);
  });

  it('a comb over empty space, or a one-point stroke, changes nothing', () => {
    const style = styleOf([a]);
    expect(run(combTool, style, stroke(line([20, 20], [200, 40]), 1), ctx)).toBe(style);
    const p = px(ctx, a.points[4]!);
    expect(run(combTool, style, stroke([[p.x, p.y]], 1), ctx)).toBe(style);
    expect(
      run(
        combTool,
        style,
        stroke(
          [
            [p.x, p.y],
            [NaN, 4],
          ],
          2,
        ),
        ctx,
      ),
    ).toBe(style);
  });

  it('a ponytail: comb clusters together, pin them, comb the rest; the pinned part holds', () => {
    // Three clusters hanging side by side; the outer two are combed in onto the middle one.
    const cs = [-0.3, 0, 0.3].map((x, i) => hanging(i + 1, [x, 0.5, 0.8], 11));
    let style = styleOf(cs);
    const gather = px(ctx, cs[1]!.points[5]!);
    for (const c of [cs[0]!, cs[2]!]) {
      const p = px(ctx, c.points[4]!);
      style = run(combTool, style, stroke(line([p.x, p.y], [gather.x, gather.y], 30), 1), ctx);
    }
    // One hard double tap where they meet pins every cluster on the ray.
    const band = px(ctx, style.clusters[1]!.points[6]!);
    style = run(hairpinTool, style, stroke([[band.x, band.y]], 2), ctx);
    expect(style.clusters.every((c) => c.pins.length === 1)).toBe(true);
    const held = style.clusters.map((c) => c.points.slice(0, c.pins[0]! + 1));
    const spread = (s: typeof style) => {
      const xs = s.clusters.map((c) => px(ctx, c.points[c.points.length - 1]!).x);
      return Math.max(...xs) - Math.min(...xs);
    };
    expect(spread(style)).toBeLessThan(0.25 * spread(styleOf(cs)));
    // Comb the tails sideways at level 2: everything up to the pins stays.
    const t = px(ctx, style.clusters[1]!.points[8]!);
    const combed = run(combTool, style, stroke(line([t.x, t.y], [t.x + 200, t.y + 60], 40), 2), ctx);
    expect(combed.clusters.map((c, i) => c.points.slice(0, style.clusters[i]!.pins[0]! + 1))).toEqual(held);
    expect(combed.clusters.every((c, i) => c !== style.clusters[i])).toBe(true);
    expect(allFinite(combed)).toBe(true);
  });
});
