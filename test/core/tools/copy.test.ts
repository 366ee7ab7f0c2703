// Copying clusters: what a copy keeps and changes, level 1 and level 2 sources, one copy for a
// straight drag, stamping along a curved one, and the tap-then-drag that chooses the tool.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { copyTool, copyTo, stampsAlong, turnBetween } from '../../../src/core/tools/copy.ts';
import { distance, dot, length, normalize, sub, type Vec3 } from '../../../src/core/math/vec3.ts';
import { SequenceTracker } from '../../../src/core/sketch/sequences.ts';
import { chooseRow } from '../../../src/core/sketch/grammar.ts';
import { GRAMMAR } from '../../../src/core/tools/index.ts';
import {
  CENTRE,
  RADIUS,
  applyTool,
  context,
  hanging,
  line,
  px,
  stroke,
  styleOf,
} from '../../support/tools-fixtures.ts';
import { runs } from '../../support/fc-runs.ts';

const ctx = context();
const src = hanging(1, [0, 0.3, 0.954], 8, { frizz: 0.4, density: 0.7, colour: [0.5, 0.2, 0.1], twist: [0, 10, 20] });
const behind = hanging(2, [0, 0.25, 0.968], 8);

/** Every inner segment is 2 cm, every point outside the head. */
function wellFormed(points: readonly Vec3[]): void {
  for (let i = 1; i < points.length; i++) expect(distance(points[i - 1]!, points[i]!)).toBeCloseTo(2, 4);
  // the root lies on the mesh, a little inside the round sphere it approximates
  for (const p of points.slice(1)) expect(distance(p, CENTRE)).toBeGreaterThan(RADIUS);
}

describe('copy', () => {
  it('a straight drag puts one copy at its end: rooted on the head, turned with it, parameters kept, new id and seed', () => {
    const a = px(ctx, src.points[2]!);
    const b = px(ctx, [4, 11, 5.5]);
    const out = applyTool(copyTool, styleOf([src]), stroke(line([a.x, a.y], [b.x, b.y]), 1, true), ctx).style;
    expect(out.clusters).toHaveLength(2);
    expect(out.clusters[0]).toBe(src);
    const c = out.clusters[1]!;
    expect(c.id).toBe(2);
    expect(out.nextId).toBe(3);
    expect(c.seed).not.toBe(src.seed);
    expect([c.radius, c.density, c.frizz, c.colour, c.twist.slice(0, 3)]).toEqual([
      src.radius,
      src.density,
      src.frizz,
      src.colour,
      src.twist.slice(0, 3),
    ]);
    expect(distance(c.points[0]!, CENTRE)).toBeCloseTo(RADIUS, 1);
    wellFormed(c.points);
    // the root's normal is the head's there, and the first segment leaves it as the source's did
    const n = normalize(sub(c.points[0]!, CENTRE));
    expect(dot(c.rootNormal, n)).toBeGreaterThan(0.99);
    const first = (k: typeof src) => normalize(sub(k.points[1]!, k.points[0]!));
    expect(dot(first(c), c.rootNormal)).toBeCloseTo(dot(first(src), src.rootNormal), 1);
  });

  it('level 1 copies the front cluster, level 2 both on the ray', () => {
    const a = px(ctx, src.points[3]!);
    const pts = line([a.x, a.y], [a.x + 150, a.y - 40]);
    const style = styleOf([behind, src]);
    expect(applyTool(copyTool, style, stroke(pts, 1, true), ctx).style.clusters).toHaveLength(3);
    const l2 = applyTool(copyTool, style, stroke(pts, 2, true), ctx).style;
    expect(l2.clusters).toHaveLength(4);
    const [c1, c2] = l2.clusters.slice(2);
    // the group keeps its spacing
    const d0 = distance(behind.points[0]!, src.points[0]!);
    expect(distance(c1!.points[0]!, c2!.points[0]!)).toBeCloseTo(d0, 0);
  });

  it('a curved drag stamps one copy every cluster width along its path on the head', () => {
    const a = px(ctx, src.points[2]!);
    const pts: [number, number][] = [];
    for (let i = 0; i <= 60; i++) {
      const t = i / 60;
      pts.push([a.x + 220 * t, a.y - 120 * Math.sin(Math.PI * t) - 60 * t]);
    }
    const out = applyTool(copyTool, styleOf([src]), stroke(pts, 1, true), ctx).style;
    const copies = out.clusters.slice(1);
    expect(copies.length).toBeGreaterThan(4);
    for (let i = 1; i < copies.length; i++) {
      const gap = distance(copies[i - 1]!.points[0]!, copies[i]!.points[0]!);
      expect(gap).toBeGreaterThan(1.5);
      expect(gap).toBeLessThan(2.1);
    }
    for (const c of copies) wellFormed(c.points);
    expect(new Set(copies.map((c) => c.seed)).size).toBe(copies.length);
  });

  it('does nothing, saying why, without a cluster under the start or a head under the drag', () => {
    const a = px(ctx, src.points[2]!);
    const none = styleOf([]);
    const r1 = applyTool(copyTool, none, stroke(line([a.x, a.y], [a.x + 100, a.y]), 1, true), ctx);
    expect(r1.style).toBe(none);
    expect(r1.message).toMatch(/tap on a cluster/);
    const style = styleOf([src]);
    const r2 = applyTool(copyTool, style, stroke(line([a.x, a.y], [a.x + 2, a.y + 1], 2), 1, true), ctx);
    expect(r2.style).toBe(style);
    expect(r2.message).toBeDefined();
  });

  it('is chosen for an eraser drag begun at once where an eraser tap ended; a plain eraser drag still cuts', () => {
    const taps = new SequenceTracker(new Set(['eraser']));
    const tap = { ...stroke([[100, 100]], 1, true) };
    const drag = stroke(line([101, 101], [200, 150]), 1, true);
    const later = { ...drag, samples: drag.samples.map((s) => ({ ...s, t: s.t + 100 })) };
    expect(taps.next('tap', tap)).toBe(false);
    const follows = taps.next('smooth', later);
    expect(follows).toBe(true);
    const under = new Set(['cluster', 'surface'] as const);
    const facts = { gesture: 'smooth', end: 'eraser', level: 1, under, afterTap: follows } as const;
    expect(chooseRow(facts, GRAMMAR)?.tool).toBe('copy');
    expect(chooseRow({ ...facts, afterTap: false }, GRAMMAR)?.tool).toBe('cut');
    // a tip drag after a tip tap stays a comb
    const tipTaps = new SequenceTracker(new Set(['eraser']));
    tipTaps.next('tap', stroke([[100, 100]]));
    expect(tipTaps.next('smooth', { ...later, eraser: false })).toBe(false);
    // logs made before copying (picking version 1) read that pair as a tap and a cut, as they did
    const old = new SequenceTracker(new Set());
    expect(old.next('tap', tap)).toBe(false);
    expect(old.next('smooth', later)).toBe(false);
  });

  it('turnBetween is a rotation taking a to b (property)', () => {
    const unit = fc
      .tuple(
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
      )
      .filter((v) => length(v) > 0.1)
      .map((v) => normalize(v));
    fc.assert(
      fc.property(unit, unit, unit, (a, b, v) => {
        const t = turnBetween(a, a, b);
        expect(distance(t, b)).toBeLessThan(1e-9);
        expect(length(turnBetween(v, a, b))).toBeCloseTo(1, 9);
        expect(dot(turnBetween(v, a, b), t)).toBeCloseTo(dot(v, a), 9);
      }),
      { numRuns: runs(200) },
    );
  });

  it('stamps are one step apart along the path (property)', () => {
    const coord = fc.double({ min: -20, max: 20, noNaN: true });
    fc.assert(
      fc.property(
        fc.array(fc.tuple(coord, coord), { minLength: 2, maxLength: 12 }),
        fc.double({ min: 0.5, max: 4, noNaN: true }),
        (xy, step) => {
          const path: Vec3[] = xy.map(([x, y]) => [x, y, 0]);
          let total = 0;
          for (let i = 1; i < path.length; i++) total += distance(path[i - 1]!, path[i]!);
          const s = stampsAlong(path, step, 1000);
          // floor(total / step) stamps (one fewer where rounding lands on the last), none further apart than a step
          const n = total / step;
          expect(s.length === Math.floor(n) || (s.length === Math.floor(n) - 1 && n - Math.floor(n) < 1e-9)).toBe(true);
          for (let i = 1; i < s.length; i++) expect(distance(s[i - 1]!, s[i]!)).toBeLessThanOrEqual(step + 1e-9);
        },
      ),
      { numRuns: runs(200) },
    );
  });

  it('copyTo keeps a copy outside the head even where the turn would take it in', () => {
    const c = copyTo(src, [0, 6 - RADIUS, 0.1], 9, ctx.surface, ctx.field, { from: src.rootNormal, to: [0, 1, 0] });
    expect(c).not.toBeNull();
    wellFormed(c!.points);
  });
});
