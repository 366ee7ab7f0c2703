// Strand cuts (issue 11): a strand keeps its own length, stored in its cluster, through
// regeneration, and fill strands beside a cut cluster are cut with it.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { DEFAULT_COLOUR, makeCluster, withChanges } from '../../../src/core/hair/cluster.ts';
import { emptyHairstyle, type Hairstyle, mapClusters } from '../../../src/core/hair/hairstyle.ts';
import { generateFill } from '../../../src/core/strands/fill-cache.ts';
import { hairStrands } from '../../../src/core/scene/hair-scene.ts';
import { FILL_REACH_CM } from '../../../src/core/strands/fill.ts';
import { distance } from '../../../src/core/math/vec3.ts';
import { generateClusterStrands } from '../../../src/core/strands/generate.ts';
import { trimStrand } from '../../../src/core/strands/strand-length.ts';
import { carriedLengths, rootAxes, rootDisc } from '../../../src/core/hair/strand-lengths.ts';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { runs } from '../../support/fc-runs.ts';
import { scalpLocks } from '../../support/head-views.ts';
import { hanging, sphereField } from '../../support/tools-fixtures.ts';

const polyLength = (p: Float32Array, start: number, n: number) => {
  let l = 0;
  for (let k = 1; k < n; k++) {
    const o = start + 3 * k;
    l += Math.hypot(p[o]! - p[o - 3]!, p[o + 1]! - p[o - 2]!, p[o + 2]! - p[o - 1]!);
  }
  return l;
};

describe('a strand shortened to its length', () => {
  const field = sphereField();
  const c = hanging(1, [0, 0.5, 0.866], 8, { density: 0.1, frizz: 0.3 });
  const full = generateClusterStrands(c, field);
  const n = full.pointsPerStrand;

  it('keeps its root, its point count, and ends on its own curve at the fraction asked', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), fc.nat(full.strandCount - 1), (f, s) => {
        const one = full.positions.slice(s * n * 3, (s + 1) * n * 3);
        const cut = one.slice();
        trimStrand(cut, 0, n, f);
        expect(Array.from(cut.subarray(0, 3))).toEqual(Array.from(one.subarray(0, 3)));
        // no longer than the strand it came from (a Catmull-Rom point lies near the polyline)
        expect(polyLength(cut, 0, n)).toBeLessThanOrEqual(polyLength(one, 0, n) * f * 1.05 + 1e-3);
        if (f === 1) expect(cut).toEqual(one);
      }),
      { numRuns: runs(100) },
    );
  });

  it('generation grows each strand to its stored length; an absent list is every strand full', () => {
    const lengths = Array.from({ length: full.strandCount }, (_, s) => (s % 2 ? 1 : 0.5));
    const cut = generateClusterStrands(withChanges(c, { strandLengths: lengths }), field);
    for (let s = 0; s < full.strandCount; s++) {
      const a = polyLength(full.positions, s * n * 3, n),
        b = polyLength(cut.positions, s * n * 3, n);
      if (s % 2) expect(b).toBe(a);
      else expect(b / a).toBeCloseTo(0.5, 1);
    }
    expect(makeCluster({ ...c, strandLengths: [1, 1, 1] }).strandLengths).toBeUndefined();
  });

  it('every export reads the cut strands: the strands exports are written from end at the cut', () => {
    const lengths = new Array(512).fill(0.25);
    const style = {
      surface: { kind: 'default-head' as const },
      clusters: [withChanges(c, { strandLengths: lengths })],
      nextId: 2,
    };
    const g = hairStrands(style, field).clusters.get(c.id)!;
    expect(g.pointsPerStrand).toBe(n);
    for (let s = 0; s < g.strandCount; s++) {
      const a = polyLength(full.positions, s * n * 3, n),
        b = polyLength(g.positions, s * n * 3, n);
      expect(b / a).toBeLessThan(0.3);
    }
  });

  it('knows where generation roots each strand in the disc', () => {
    const disc = rootDisc(c.seed, full.strandCount);
    const ax = rootAxes(c.rootNormal);
    const r0 = c.points[0]!;
    for (let s = 0; s < full.strandCount; s++) {
      const o = s * n * 3;
      const d = [full.positions[o]! - r0[0], full.positions[o + 1]! - r0[1], full.positions[o + 2]! - r0[2]];
      // the root was moved onto the sphere along the field's gradient: in-plane it is where the disc says
      const a = d[0]! * ax[0]! + d[1]! * ax[1]! + d[2]! * ax[2]!,
        b = d[0]! * ax[3]! + d[1]! * ax[4]! + d[2]! * ax[5]!;
      expect(Math.hypot(a - disc[2 * s]! * c.radius, b - disc[2 * s + 1]! * c.radius)).toBeLessThan(0.1);
    }
  });
});

describe('a cut carried to a copy or a mirror image (another seed)', () => {
  it('each new strand takes the length of the source strand rooted where it is', () => {
    const src = { seed: 11, rootNormal: [0, 1, 0] as const };
    const disc = rootDisc(src.seed, 512);
    const cut = { ...src, strandLengths: Array.from({ length: 512 }, (_, s) => (disc[2 * s]! < 0 ? 0.5 : 1)) };
    const dst = { seed: 977, rootNormal: [0, 1, 0] as const };
    const to = rootDisc(dst.seed, 512);
    const same = carriedLengths(cut, dst, (v) => v)!;
    const agree = same.filter((f, s) => f === (to[2 * s]! < 0 ? 0.5 : 1)).length;
    expect(agree).toBeGreaterThan(0.95 * 512);
    // turned half a turn about the normal, the cut side turns with it
    const turned = carriedLengths(cut, dst, (v) => [-v[0], v[1], -v[2]])!;
    const flipped = turned.filter((f, s) => f === (to[2 * s]! > 0 ? 0.5 : 1)).length;
    expect(flipped).toBeGreaterThan(0.95 * 512);
    expect(carriedLengths(src, dst, (v) => v)).toBeUndefined();
  });
});

describe('fill strands beside a cut cluster', () => {
  const { surface, field, mesh } = defaultSurface('first');
  const bald: Hairstyle = { ...emptyHairstyle(), fill: { on: true, density: 0.1 } };
  const style = scalpLocks(bald, { surface, field, activeColour: DEFAULT_COLOUR, followHead: true });
  const target = style.clusters[5]!;
  const half = mapClusters(style, (c) =>
    c.id === target.id ? withChanges(c, { strandLengths: new Array(512).fill(0.5) }) : undefined,
  );

  it('are cut with it; fill beside uncut clusters is not touched', () => {
    const before = generateFill(style, mesh, field),
      after = generateFill(half, mesh, field);
    const mean = (g: { strandCount: number; pointsPerStrand: number; positions: Float32Array }) => {
      let l = 0;
      for (let s = 0; s < g.strandCount; s++)
        l += polyLength(g.positions, s * g.pointsPerStrand * 3, g.pointsPerStrand);
      return l / g.strandCount;
    };
    let shortened = 0,
      far = 0;
    for (const [id, g] of before) {
      const h = after.get(id)!;
      if (g.sourceId === target.id) {
        expect(mean(h) / mean(g)).toBeLessThan(0.8);
        shortened++;
      }
      // a group rooted beyond the reach of the cut cluster is the same bytes
      const src = style.clusters.find((c) => c.id === g.sourceId)!;
      if (distance(src.points[0]!, target.points[0]!) > 2 * FILL_REACH_CM) {
        expect(h.positions).toEqual(g.positions);
        far++;
      }
    }
    expect(shortened).toBe(1);
    expect(far).toBeGreaterThan(0);
  });
});
