import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import { makeCluster, strandCount, withChanges, type Cluster } from '../../../src/core/hair/cluster.ts';
import { MAX_STRANDS } from '../../../src/core/hair/constants.ts';
import { emptyHairstyle, mapClusters, type Hairstyle } from '../../../src/core/hair/hairstyle.ts';
import { sampleHairstyle } from '../../../src/core/hair/sample-style.ts';
import type { Vec3 } from '../../../src/core/math/vec3.ts';
import { StrandCache } from '../../../src/core/strands/cache.ts';
import { generateClusterStrands } from '../../../src/core/strands/generate.ts';
import { createNodeStrandPool } from '../../../src/core/strands/parallel.ts';
import { tessellateStrands, tessellatedCount } from '../../../src/core/strands/tessellate.ts';
import type { ClusterStrands } from '../../../src/core/strands/types.ts';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { exactSignedDistance, type DistanceField } from '../../../src/core/surface/distance-field.ts';
import { buildPseudoNormals } from '../../../src/core/surface/pseudo-normals.ts';
import { runs } from '../../support/fc-runs.ts';

/** The ground plane y = 0 as an exact field: hair rooted on it and rising never touches it again. */
const plane: DistanceField = {
  distance: (_x, y) => y,
  gradient: (_x, y, _z, out) => {
    out[0] = 0;
    out[1] = 1;
    out[2] = 0;
    return y;
  },
};

const unit = fc.double({ min: -1, max: 1, noNaN: true });
/** A rising control curve from the origin: 2 cm steps with an upward component of at least 0.6. */
const risingCurve = fc.array(fc.tuple(unit, unit), { minLength: 1, maxLength: 15 }).map((steps) => {
  const pts: Vec3[] = [[0, 0, 0]];
  for (const [a, b] of steps) {
    const y = 0.6 + 0.4 * Math.abs(a * b);
    const h = Math.sqrt(1 - y * y),
      l = Math.hypot(a, b) || 1;
    const p = pts[pts.length - 1]!;
    pts.push([p[0] + (2 * h * a) / l, p[1] + 2 * y, p[2] + (2 * h * b) / l]);
  }
  return pts;
});

const point = (s: ClusterStrands, strand: number, k: number): Vec3 => {
  const o = (strand * s.pointsPerStrand + k) * 3;
  return [s.positions[o]!, s.positions[o + 1]!, s.positions[o + 2]!];
};
const dist = (a: Vec3, b: Vec3): number => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const F32 = 1e-5; // float32 output rounding at these magnitudes

describe('strand generation (paper, Section 3)', () => {
  it('makes strandCount(density) strands, 512 at density 1, one point per control point', () => {
    fc.assert(
      fc.property(fc.double({ min: -0.5, max: 1.5, noNaN: true }), risingCurve, (density, points) => {
        const c = makeCluster({ id: 1, points, density });
        const s = generateClusterStrands(c, plane);
        expect(s.strandCount).toBe(Math.round(Math.min(1, Math.max(0, density)) * MAX_STRANDS));
        expect(s.strandCount).toBe(strandCount(c.density));
        expect(s.pointsPerStrand).toBe(points.length);
        expect(s.positions.length).toBe(s.strandCount * points.length * 3);
        expect(s.clusterId).toBe(1);
      }),
      { numRuns: runs(40) },
    );
    expect(
      generateClusterStrands(
        makeCluster({
          id: 1,
          points: [
            [0, 0, 0],
            [0, 2, 0],
          ],
          density: 1,
        }),
        plane,
      ).strandCount,
    ).toBe(512);
  });

  it('keeps every strand point within r of its control point, whatever the frizz and twist', () => {
    fc.assert(
      fc.property(
        risingCurve,
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0.2, max: 3, noNaN: true }),
        fc.double({ min: -180, max: 180, noNaN: true }),
        fc.nat(),
        (points, frizz, radius, tw, seed) => {
          const c = makeCluster({ id: 3, points, frizz, radius, seed, density: 0.3, twist: points.map(() => tw) });
          const s = generateClusterStrands(c, plane);
          for (let i = 0; i < s.strandCount; i++)
            for (let k = 0; k < points.length; k++)
              expect(dist(point(s, i, k), points[k]!)).toBeLessThanOrEqual(radius + F32);
        },
      ),
      { numRuns: runs(60) },
    );
  });

  it('with frizz 0 and no twist, a strand is the control curve offset by its d_0', () => {
    fc.assert(
      fc.property(risingCurve, fc.nat(), (points, seed) => {
        const s = generateClusterStrands(makeCluster({ id: 2, points, seed, frizz: 0, density: 0.2 }), plane);
        for (let i = 0; i < s.strandCount; i++) {
          const root = point(s, i, 0);
          expect(root[1]).toBe(0); // d_0 lies in the root normal's plane (the surface here)
          expect(Math.hypot(root[0], root[2])).toBeLessThanOrEqual(1 + F32);
          for (let k = 1; k < points.length; k++) {
            const p = point(s, i, k),
              c = points[k]!;
            for (let d = 0; d < 3; d++) expect(Math.abs(p[d]! - c[d]! - root[d]!)).toBeLessThan(F32);
          }
        }
      }),
      { numRuns: runs(40) },
    );
  });

  it('twist rotates each cross-section about the curve by the sum of the twists so far', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -90, max: 90, noNaN: true }), { minLength: 2, maxLength: 10 }),
        fc.nat(),
        (tw, seed) => {
          const points: Vec3[] = tw.map((_, k) => [0, 2 * k, 0]);
          const twist = tw.map((t, k) => (k === 0 ? 0 : t));
          const s = generateClusterStrands(makeCluster({ id: 4, points, twist, seed, density: 0.05 }), plane);
          for (let i = 0; i < s.strandCount; i++) {
            const d0 = point(s, i, 0);
            if (Math.hypot(d0[0], d0[2]) < 0.05) continue; // too near the axis to read an angle
            let sum = 0;
            for (let k = 1; k < points.length; k++) {
              sum += twist[k]!;
              const p = point(s, i, k);
              // the axis is +Y, so the rotation is in the x-z plane, counter-clockwise seen from +Y
              const angle = (Math.atan2(p[0], p[2]) - Math.atan2(d0[0], d0[2])) * (180 / Math.PI);
              const diff = ((((angle - sum) % 360) + 540) % 360) - 180;
              expect(Math.abs(diff)).toBeLessThan(0.01);
              expect(p[1]).toBeCloseTo(2 * k, 5);
            }
          }
        },
      ),
      { numRuns: runs(40) },
    );
  });

  it('frizz makes strands vary, more with more frizz', () => {
    const points: Vec3[] = Array.from({ length: 12 }, (_, k) => [0, 2 * k, 0]);
    const spread = (frizz: number): number => {
      const s = generateClusterStrands(makeCluster({ id: 5, points, frizz, density: 1 }), plane);
      let sum = 0;
      for (let i = 0; i < s.strandCount; i++)
        sum += dist(point(s, i, 11), [points[11]![0] + point(s, i, 0)[0], 22, point(s, i, 0)[2]]);
      return sum / s.strandCount;
    };
    expect(spread(0)).toBeLessThan(1e-5);
    expect(spread(0.1)).toBeGreaterThan(0.05);
    expect(spread(0.9)).toBeGreaterThan(spread(0.1) * 2);
  });

  it('is deterministic: same cluster and seed, same bytes; another seed, other strands', () => {
    fc.assert(
      fc.property(risingCurve, fc.nat(), fc.double({ min: 0, max: 1, noNaN: true }), (points, seed, frizz) => {
        const c = makeCluster({ id: 6, points, seed, frizz, density: 0.4, twist: points.map(() => 30) });
        const a = generateClusterStrands(c, plane).positions,
          b = generateClusterStrands(c, plane).positions;
        expect(Buffer.from(a.buffer).equals(Buffer.from(b.buffer))).toBe(true);
        const other = generateClusterStrands(withChanges(c, { seed: seed + 1 }), plane).positions;
        expect(Buffer.from(a.buffer).equals(Buffer.from(other.buffer))).toBe(false);
      }),
      { numRuns: runs(30) },
    );
  });

  it('keeps the roots when only frizz changes, and the first strands when density grows', () => {
    const points: Vec3[] = Array.from({ length: 6 }, (_, k) => [0, 2 * k, 0]);
    const c = makeCluster({ id: 7, points, density: 0.5, frizz: 0.2 });
    const a = generateClusterStrands(c, plane);
    const frizzier = generateClusterStrands(withChanges(c, { frizz: 0.8 }), plane);
    const denser = generateClusterStrands(withChanges(c, { density: 1 }), plane);
    for (let i = 0; i < a.strandCount; i++) {
      expect(point(frizzier, i, 0)).toEqual(point(a, i, 0));
      expect(point(denser, i, 0)).toEqual(point(a, i, 0));
      expect(point(denser, i, 5)).toEqual(point(a, i, 5));
    }
  });

  it('never produces NaN from out-of-range cluster parameters (they are clamped)', () => {
    const c = makeCluster({
      id: 8,
      points: [
        [0, 0, 0],
        [0, 2, 0],
        [0, 4, 0],
      ],
      density: Infinity,
      frizz: -3,
      radius: -1,
      twist: [5, NaN, 1e300],
      colour: [2, -1, NaN],
      rootNormal: [0, 0, 0],
      seed: NaN,
      pins: [0, 1, 1, 9, 1.5],
    });
    expect(c.density).toBe(1);
    expect(c.frizz).toBe(0);
    expect(c.radius).toBe(1);
    expect(c.twist).toEqual([0, 0, 3600]);
    expect(c.colour).toEqual([1, 0, 0]);
    expect(c.rootNormal).toEqual([0, 1, 0]);
    expect(c.pins).toEqual([1]);
    expect(Number.isInteger(c.seed)).toBe(true);
    expect(
      makeCluster({
        id: 9,
        points: [
          [0, 0, 0],
          [0, 1, 0],
        ],
        density: NaN,
        frizz: 7,
        radius: 99,
      }),
    ).toMatchObject({ density: 0.5, frizz: 1, radius: 5 });
    expect(generateClusterStrands(c, plane).positions.every(Number.isFinite)).toBe(true);
    expect(() => makeCluster({ id: 10, points: [[0, 0, 0]] })).toThrow(/at least 2 control points/);
    expect(() =>
      makeCluster({
        id: 11,
        points: [
          [0, 0, 0],
          [NaN, 1, 0],
        ],
      }),
    ).toThrow(/not finite/);
  });
});

describe('strands on the default head', () => {
  const { surface, field } = defaultSurface('first');
  const pn = buildPseudoNormals(surface.mesh);
  const style = sampleHairstyle(surface, field, 24, { frizz: 0.5, twist: 20 });
  const exact = (p: Vec3): number => exactSignedDistance(surface, pn, p[0], p[1], p[2], null);

  it('puts roots on the surface within 0.5 mm and no point deeper than 0.5 mm inside', () => {
    let worstRoot = 0,
      deepest = Infinity;
    for (const c of style.clusters) {
      const s = generateClusterStrands(c, field);
      for (let i = 0; i < s.strandCount; i += 3) {
        worstRoot = Math.max(worstRoot, Math.abs(exact(point(s, i, 0))));
        for (let k = 1; k < s.pointsPerStrand; k++) deepest = Math.min(deepest, exact(point(s, i, k)));
      }
    }
    expect(worstRoot).toBeLessThan(0.05);
    expect(deepest).toBeGreaterThan(-0.05);
  });

  it('keeps the strands of clusters combed flat onto the head outside it too', () => {
    // a cluster lying on the scalp: control points 2 mm off the surface, so most strand points want to go in
    const root = style.clusters[0]!;
    const g = [0, 0, 0];
    const pts: Vec3[] = [root.points[0]!];
    for (let k = 1; k < 8; k++) {
      const p = pts[k - 1]!;
      let q: Vec3 = [p[0], p[1] - 1.6, p[2] - 1.2];
      const d = field.gradient(q[0], q[1], q[2], g);
      q = [q[0] + g[0]! * (0.2 - d), q[1] + g[1]! * (0.2 - d), q[2] + g[2]! * (0.2 - d)];
      pts.push(q);
    }
    const flat = withChanges(root, { points: pts, frizz: 0.3 });
    const s = generateClusterStrands(flat, field);
    let deepest = Infinity,
      worstRoot = 0;
    for (let i = 0; i < s.strandCount; i++) {
      worstRoot = Math.max(worstRoot, Math.abs(exact(point(s, i, 0))));
      for (let k = 1; k < s.pointsPerStrand; k++) deepest = Math.min(deepest, exact(point(s, i, k)));
    }
    expect(worstRoot).toBeLessThan(0.05);
    expect(deepest).toBeGreaterThan(-0.05);
  });

  it('keeps strand points within r of the control curve, up to the push out of the head', () => {
    for (const c of style.clusters.slice(0, 8)) {
      const s = generateClusterStrands(c, field);
      for (let i = 0; i < s.strandCount; i += 5)
        for (let k = 1; k < s.pointsPerStrand; k++)
          expect(dist(point(s, i, k), c.points[k]!)).toBeLessThanOrEqual(c.radius + 0.05);
    }
  });
});

describe('strand cache', () => {
  const { surface, field } = defaultSurface('first');
  const style: Hairstyle = sampleHairstyle(surface, field, 6, { density: 0.2 });

  it('regenerates only the clusters that are new objects and drops removed ones', () => {
    const cache = new StrandCache(field);
    const first = cache.update(style);
    expect([...first.keys()]).toEqual(style.clusters.map((c) => c.id));
    expect(cache.changed.length).toBe(6);
    const target = style.clusters[2]!;
    const edited = mapClusters(style, (c) => (c.id === target.id ? withChanges(c, { frizz: 0.7 }) : undefined));
    const second = cache.update(edited);
    expect(cache.changed).toEqual([target.id]);
    for (const c of style.clusters) if (c.id !== target.id) expect(second.get(c.id)).toBe(first.get(c.id));
    expect(second.get(target.id)).not.toBe(first.get(target.id));
    const removed = mapClusters(edited, (c) => (c.id === style.clusters[0]!.id ? null : undefined));
    const third = cache.update(removed);
    expect(cache.removed).toEqual([style.clusters[0]!.id]);
    expect(cache.changed).toEqual([]);
    expect(third.has(style.clusters[0]!.id)).toBe(false);
    expect(cache.update(emptyHairstyle()).size).toBe(0);
  });
});

describe('tessellation', () => {
  it('passes through every control point and gives unit tangents', () => {
    fc.assert(
      fc.property(risingCurve, fc.integer({ min: 1, max: 8 }), (points, n) => {
        const s = generateClusterStrands(makeCluster({ id: 1, points, density: 0.01, frizz: 0.5 }), plane);
        const per = tessellatedCount(points.length, n);
        const positions = new Float32Array(s.strandCount * per * 3),
          tangents = new Float32Array(s.strandCount * per * 3);
        tessellateStrands(s, n, positions, tangents);
        expect(positions.length).toBe(s.strandCount * per * 3);
        for (let i = 0; i < s.strandCount; i++)
          for (let k = 0; k < points.length; k++) {
            const o = (i * per + k * n) * 3,
              p = point(s, i, k);
            expect([positions[o], positions[o + 1], positions[o + 2]]).toEqual(p);
          }
        for (let q = 0; q < tangents.length; q += 3)
          expect(Math.hypot(tangents[q]!, tangents[q + 1]!, tangents[q + 2]!)).toBeCloseTo(1, 5);
        expect(tessellateStrands(s, n)).toEqual(positions);
      }),
      { numRuns: runs(30) },
    );
  });

  it('is smooth: a tessellated circle-ish curve stays close to the circle between control points', () => {
    const points: Vec3[] = Array.from({ length: 13 }, (_, k) => [10 * Math.cos(k / 6), 10 * Math.sin(k / 6), 0]);
    const flat = Float32Array.from(points.flat());
    const out = tessellateStrands({ strandCount: 1, pointsPerStrand: 13, positions: flat }, 8);
    for (let q = 8 * 3; q < out.length - 8 * 3; q += 3)
      expect(Math.abs(Math.hypot(out[q]!, out[q + 1]!) - 10)).toBeLessThan(0.01);
  });
});

describe('parallel generation', () => {
  const { surface, field } = defaultSurface('first');
  const pool = createNodeStrandPool(field.grid, 2);
  const shared = createNodeStrandPool(field.grid, 1, field); // one worker plus this thread
  afterAll(() => {
    pool.close();
    shared.close();
  });

  it('gives the same bytes as generating one cluster at a time', async () => {
    const style = sampleHairstyle(surface, field, 12, { frizz: 0.4, twist: 10 });
    const clusters: Cluster[] = [...style.clusters, withChanges(style.clusters[0]!, { density: 0 })];
    for (const p of [pool, shared]) {
      const par = await p.generate(clusters);
      expect(par.map((s) => s.clusterId)).toEqual(clusters.map((c) => c.id));
      clusters.forEach((c, i) => {
        const one = generateClusterStrands(c, field);
        expect(par[i]!.strandCount).toBe(one.strandCount);
        expect(Buffer.from(par[i]!.positions.slice().buffer).equals(Buffer.from(one.positions.buffer))).toBe(true);
      });
    }
    expect(shared.size).toBe(2);
  });
});
