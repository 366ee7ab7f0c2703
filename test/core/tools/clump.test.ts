// Clumping: the eraser scribble at each level, strands gathering into a lock toward the tip,
// clump 0 giving today's strands exactly, and the value kept by projects.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { clumpTool } from '../../../src/core/tools/clump.ts';
import { frizzFor, projectedDiameter } from '../../../src/core/tools/frizz.ts';
import { withChanges, makeCluster, type Cluster } from '../../../src/core/hair/cluster.ts';
import { generateClusterStrands, lockProfile } from '../../../src/core/strands/generate.ts';
import { scribbleAmplitude } from '../../../src/core/sketch/gestures/analysis.ts';
import { pointsOf } from '../../../src/core/sketch/gestures/geometry.ts';
import { viewOf } from '../../../src/core/sketch/screen.ts';
import { loadProject, saveProject } from '../../../src/core/formats/project.ts';
import { defaultCamera } from '../../../src/core/view/camera.ts';
import { context, hanging, onSphere, px, run, stroke, styleOf, zigzag } from '../../support/tools-fixtures.ts';
import { runs } from '../../support/fc-runs.ts';

const ctx = context();
const back = hanging(1, [0, 0.5, 0.866], 8);
const front = hanging(2, [0, 0.3, 0.954], 8);
const lone = hanging(3, [0.55, 0.45, 0.7], 8);
const byId = (s: { clusters: readonly Cluster[] }, id: number) => s.clusters.find((c) => c.id === id)!;

/** Mean distance of strand points from the control point at k. */
function spread(c: Cluster, k: number): number {
  const s = generateClusterStrands(c, ctx.field);
  const n = s.pointsPerStrand,
    p = c.points[k]!;
  let sum = 0;
  for (let i = 0; i < s.strandCount; i++) {
    const o = (i * n + k) * 3;
    sum += Math.hypot(s.positions[o]! - p[0], s.positions[o + 1]! - p[1], s.positions[o + 2]! - p[2]);
  }
  return sum / s.strandCount;
}

describe('clump', () => {
  it('an eraser scribble sets clump from its amplitude against the projected diameter, as frizz reads it', () => {
    const p = px(ctx, front.points[4]!);
    const pts = zigzag(p.x, p.y, 14);
    const s = stroke(pts, 1, true);
    const out = run(clumpTool, styleOf([back, front]), s, ctx);
    const expected = frizzFor(scribbleAmplitude(pointsOf(s)), projectedDiameter(viewOf(ctx.camera), front, p.x, p.y));
    expect(expected).toBeGreaterThan(0);
    expect(byId(out, 2).clump).toBe(expected);
    expect(byId(out, 1)).toBe(back);
    expect(byId(out, 2).points).toEqual(front.points);
  });

  it('level 2 clumps every cluster on the ray, level 3 those rooted under the start', () => {
    const p = px(ctx, front.points[4]!);
    const l2 = run(clumpTool, styleOf([back, front, lone]), stroke(zigzag(p.x, p.y, 14), 2, true), ctx);
    expect(byId(l2, 1).clump).toBeGreaterThan(0);
    expect(byId(l2, 2).clump).toBeGreaterThan(0);
    expect(byId(l2, 3)).toBe(lone);
    const r = px(ctx, onSphere([0.55, 0.45, 0.7]));
    const l3 = run(clumpTool, styleOf([back, front, lone]), stroke(zigzag(r.x, r.y, 14), 3, true), ctx);
    expect(byId(l3, 3).clump).toBeGreaterThan(0);
    expect(byId(l3, 1)).toBe(back);
  });

  it('a tiny scribble unclumps (clump 0 is absent), and off the hair nothing changes', () => {
    const clumped = withChanges(front, { clump: 0.8 });
    const p = px(ctx, front.points[4]!);
    const out = run(clumpTool, styleOf([clumped]), stroke(zigzag(p.x, p.y, 1), 1, true), ctx);
    expect('clump' in byId(out, 2)).toBe(false);
    expect(byId(out, 2)).toEqual(front);
    const style = styleOf([front]);
    expect(run(clumpTool, style, stroke(zigzag(5, 5, 14), 1, true), ctx)).toBe(style);
  });

  it('clump 0 gives exactly the strands of a cluster without it', () => {
    const a = generateClusterStrands(front, ctx.field).positions;
    const b = generateClusterStrands({ ...front, clump: 0 }, ctx.field).positions;
    expect(Buffer.from(b.buffer, b.byteOffset, b.byteLength)).toEqual(
      Buffer.from(a.buffer, a.byteOffset, a.byteLength),
    );
  });

  it('strands gather toward the tip like a lock: full at the root, thin at the tip, not a cone', () => {
    const c = withChanges(hanging(4, [0, 0.3, 0.954], 10), { clump: 1, density: 0.5 });
    const plain = withChanges(c, { clump: 0 });
    const n = c.points.length;
    expect(spread(c, 0)).toBeCloseTo(spread(plain, 0), 6); // roots do not move
    const tip = spread(c, n - 1) / spread(plain, n - 1);
    expect(tip).toBeLessThan(0.2);
    // a third of the way down the lock is still nearly full (a cone would have lost a third)
    expect(spread(c, 3) / spread(plain, 3)).toBeGreaterThan(0.75);
    for (let k = 1; k < n; k++) expect(spread(c, k)).toBeLessThanOrEqual(spread(plain, k) + 1e-6);
  });

  it('the lock profile rises from 0 to 1, flat at both ends (property)', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }), (a, b) => {
        const [lo, hi] = a <= b ? [a, b] : [b, a];
        expect(lockProfile(lo)).toBeLessThanOrEqual(lockProfile(hi));
        expect(lockProfile(lo)).toBeGreaterThanOrEqual(0);
        expect(lockProfile(hi)).toBeLessThanOrEqual(1);
      }),
      { numRuns: runs(200) },
    );
    expect([lockProfile(0), lockProfile(1), lockProfile(0.5)]).toEqual([0, 1, 0.5]);
  });

  it('projects keep clump; a project without it loads as clump 0 and saves the same bytes', () => {
    const cam = defaultCamera(1024, 768);
    const plain = { style: styleOf([front]), camera: cam, activeColour: front.colour };
    const text = saveProject(plain);
    expect(text).not.toContain('clump');
    const clumped = { ...plain, style: styleOf([withChanges(front, { clump: 0.6 })]) };
    const t2 = saveProject(clumped);
    const back2 = loadProject(t2);
    expect(back2.ok && back2.project.style.clusters[0]!.clump).toBe(0.6);
    expect(back2.ok && saveProject(back2.project)).toBe(t2);
    const bad = loadProject(t2.replace('"clump":0.6', '"clump":1.5'));
    expect(bad.ok).toBe(false);
    expect(makeCluster({ id: 1, points: front.points, clump: 7 }).clump).toBe(1);
  });
});
