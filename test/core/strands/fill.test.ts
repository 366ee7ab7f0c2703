// Fill (issue 10, part 2): strands between the clusters of a full head, shaped by their nearest
// clusters, regenerated only where a cluster changed.
import { afterAll, describe, expect, it } from 'vitest';
import { DEFAULT_COLOUR, withChanges } from '../../../src/core/hair/cluster.ts';
import { emptyHairstyle, type Hairstyle, mapClusters } from '../../../src/core/hair/hairstyle.ts';
import { FillCache, generateFill } from '../../../src/core/strands/fill-cache.ts';
import type { FillGroup } from '../../../src/core/strands/fill.ts';
import { FillPool } from '../../../src/core/strands/fill-pool.ts';
import { spawnNodeWorker } from '../../../src/core/strands/parallel.ts';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { allRoots, scalpCoverage } from '../../support/fill-coverage.ts';
import { scalpLocks } from '../../support/head-views.ts';

const { surface, field, mesh } = defaultSurface('first');
const bald: Hairstyle = { ...emptyHairstyle(), fill: { on: true, density: 0.5 } };
const full = scalpLocks(bald, { surface, field, activeColour: DEFAULT_COLOUR, followHead: true });
const fill = generateFill(full, mesh, field);

const strands = (g: ReadonlyMap<number, FillGroup>): number => [...g.values()].reduce((n, x) => n + x.strandCount, 0);
/** Group ids with a hash of each group's bytes (comparing a million floats one by one is slow). */
const bytesOf = (g: ReadonlyMap<number, FillGroup>): string[] =>
  [...g.entries()]
    .sort((a, b) => a[0] - b[0])
    .map(([id, x]) => `${id}:${x.pointsPerStrand}:${hashBytes(x.positions)}:${hashBytes(x.colours)}`);
function hashBytes(a: Float32Array): string {
  const u = new Uint32Array(a.buffer, a.byteOffset, a.length);
  let h1 = 0x811c9dc5,
    h2 = 0;
  for (let i = 0; i < u.length; i++) {
    h1 = Math.imul(h1 ^ u[i]!, 0x01000193);
    h2 = (h2 + u[i]!) | 0;
  }
  return `${u.length}-${(h1 >>> 0).toString(16)}-${(h2 >>> 0).toString(16)}`;
}

/** Length of each fill strand of a group. */
function lengths(g: FillGroup): number[] {
  const out: number[] = [];
  const n = g.pointsPerStrand,
    P = g.positions;
  for (let s = 0; s < g.strandCount; s++) {
    let l = 0;
    for (let k = 1; k < n; k++) {
      const o = (s * n + k) * 3;
      l += Math.hypot(P[o]! - P[o - 3]!, P[o + 1]! - P[o - 2]!, P[o + 2]! - P[o - 1]!);
    }
    out.push(l);
  }
  return out;
}

const median = (v: number[]): number => v.slice().sort((a, b) => a - b)[v.length >> 1]!;

describe('fill on a head of 24 clusters', () => {
  it('covers at least 95% of the scalp with a root within 0.3 cm, in about 100,000 strands', () => {
    expect(full.clusters.length).toBe(24);
    const total = strands(fill) + full.clusters.reduce((n, c) => n + Math.round(c.density * 512), 0);
    expect(total).toBeGreaterThan(90_000);
    expect(total).toBeLessThan(115_000);
    expect(scalpCoverage(mesh, allRoots(full, fill, field))).toBeGreaterThanOrEqual(0.95);
    // without fill the clusters alone leave most of the scalp bald
    expect(scalpCoverage(mesh, allRoots(full, new Map(), field))).toBeLessThan(0.5);
  });

  it('keeps every fill strand point outside the head, and every root on it', () => {
    for (const g of fill.values()) {
      const n = g.pointsPerStrand,
        P = g.positions;
      let offRoots = 0,
        inside = 0;
      for (let i = 0; i < P.length; i += 3) {
        const d = field.distance(P[i]!, P[i + 1]!, P[i + 2]!);
        if ((i / 3) % n === 0) offRoots += Math.abs(d) < 0.05 ? 0 : 1;
        else inside += d > -0.01 ? 0 : 1;
      }
      expect({ group: g.clusterId, offRoots, inside }).toEqual({ group: g.clusterId, offRoots: 0, inside: 0 });
    }
  });

  it('gives the same bytes every time', () => {
    expect(bytesOf(generateFill(full, mesh, field))).toEqual(bytesOf(fill));
  });

  it('grows nothing with fill off or absent (an older hairstyle)', () => {
    const { fill: _, ...old } = full;
    expect(generateFill(old, mesh, field).size).toBe(0);
    expect(generateFill({ ...full, fill: { on: false, density: 0.5 } }, mesh, field).size).toBe(0);
  });

  it('regenerates only the strands a combed cluster shapes, to the same bytes as from scratch', () => {
    const cache = new FillCache(mesh, field);
    const before = new Map(cache.update(full));
    const target = full.clusters[10]!;
    // comb: the cluster's points move (its root stays)
    const combed = mapClusters(full, (c) =>
      c === target ? withChanges(c, { points: c.points.map((p, i) => (i === 0 ? p : [p[0] + 0.8, p[1], p[2]])) }) : c,
    );
    const after = cache.update(combed);
    expect(cache.reshaped).toBeGreaterThan(0);
    expect(cache.reshaped).toBeLessThan(strands(before) / 4);
    expect(bytesOf(after)).toEqual(bytesOf(generateFill(combed, mesh, field)));
    let same = 0;
    for (const [id, g] of after) if (before.get(id) === g) same++;
    expect(same).toBeGreaterThan(after.size / 2);
  });

  it('follows a cut: strands nearest a shortened cluster get shorter', () => {
    const target = full.clusters[5]!;
    const cut = mapClusters(full, (c) => (c === target ? withChanges(c, { points: c.points.slice(0, 4) }) : c));
    const was = median(lengths(fill.get(-target.id)!));
    const now = median(lengths(generateFill(cut, mesh, field).get(-target.id)!));
    expect(now).toBeLessThan(was * 0.6);
  });

  it('blends colour: strands nearest a red cluster are red, those of a brown one brown', () => {
    const target = full.clusters[3]!;
    const red = mapClusters(full, (c) => (c === target ? withChanges(c, { colour: [0.9, 0.05, 0.05] }) : c));
    const g = generateFill(red, mesh, field).get(-target.id)!;
    const meanRed = g.colours.filter((_, i) => i % 3 === 0).reduce((a, b) => a + b, 0) / g.strandCount;
    expect(meanRed).toBeGreaterThan(0.45);
    expect(meanRed).toBeLessThan(0.9);
  });

  it('grows denser beside a denser cluster (level-3 density circles change fill locally)', () => {
    const target = full.clusters[7]!;
    const dense = mapClusters(full, (c) => (c === target ? withChanges(c, { density: 1 }) : c));
    const was = fill.get(-target.id)!.strandCount;
    const now = generateFill(dense, mesh, field).get(-target.id)!.strandCount;
    expect(now).toBeGreaterThan(was * 1.4);
  });

  describe('built on two threads (this one and a worker, as the page does)', () => {
    const pool = new FillPool(field.grid, spawnNodeWorker);
    afterAll(() => pool.close());

    it('gives the same bytes as one thread, and leaves the next update nothing to do', async () => {
      const cache = new FillCache(mesh, field);
      expect(cache.needsBuild(full)).toBe(true);
      const built = await cache.build(full, pool);
      expect(bytesOf(built)).toEqual(bytesOf(fill));
      expect(cache.reshaped).toBe(strands(fill));
      expect(cache.needsBuild(full)).toBe(false);
      const again = cache.update(full);
      expect(cache.reshaped).toBe(0);
      for (const [id, g] of again) expect(g).toBe(built.get(id));
      // an edit after a parallel build regenerates as after a one-thread one
      const target = full.clusters[4]!;
      const combed = mapClusters(full, (c) =>
        c === target ? withChanges(c, { twist: c.twist.map((_, i) => (i ? 15 : 0)) }) : c,
      );
      expect(cache.needsBuild(combed)).toBe(false);
      expect(bytesOf(cache.update(combed))).toEqual(bytesOf(generateFill(combed, mesh, field)));
      expect(cache.reshaped).toBeLessThan(strands(fill) / 4);
    });

    it('builds a hairstyle whose curves leave the field box the same on both threads', async () => {
      // a lock pulled far below the head: its samples outside the field's box are "far" on both
      const target = full.clusters[2]!;
      const long = mapClusters(full, (c) =>
        c === target ? withChanges(c, { points: c.points.map((p, i) => [p[0], p[1] - 4 * i, p[2]]) }) : c,
      );
      const b = field.bounds!;
      expect(long.clusters[2]!.points.some((p) => p[1] < b.min[1])).toBe(true);
      expect(bytesOf(await new FillCache(mesh, field).build(long, pool))).toEqual(
        bytesOf(generateFill(long, mesh, field)),
      );
    });

    it("carries strand cuts to the worker: a cut cluster's fill is trimmed the same on both threads", async () => {
      const target = full.clusters[6]!;
      const cut = mapClusters(full, (c) =>
        c === target ? withChanges(c, { strandLengths: Array.from({ length: 256 }, (_, s) => (s % 2 ? 0.3 : 1)) }) : c,
      );
      const one = generateFill(cut, mesh, field);
      expect(bytesOf(one)).not.toEqual(bytesOf(fill));
      expect(bytesOf(await new FillCache(mesh, field).build(cut, pool))).toEqual(bytesOf(one));
    });
  });
});
