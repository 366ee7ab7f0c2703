// Fill version 2's bytes pinned: every strand (points, counts, colours) of fixed scenes, built on
// one thread, on this thread and a worker, and after a run of one-cluster edits. Work on its speed
// must leave these digests as they are.
import { createHash } from 'node:crypto';
import { afterAll, describe, expect, it } from 'vitest';
import { DEFAULT_COLOUR, withChanges } from '../../../src/core/hair/cluster.ts';
import { emptyHairstyle, type Hairstyle, mapClusters } from '../../../src/core/hair/hairstyle.ts';
import { DEFAULT_FILL2 } from '../../../src/core/strands/fill2.ts';
import { FillCache, generateFill } from '../../../src/core/strands/fill-cache.ts';
import { FillPool } from '../../../src/core/strands/fill-pool.ts';
import { spawnNodeWorker } from '../../../src/core/strands/parallel.ts';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { fillDigest } from '../../support/fill-measure.ts';
import { allScenes, head } from '../../support/fill-scenes.ts';
import { scalpLocks } from '../../support/head-views.ts';

// digests of fill version 2 (90c8fb2; the varied head since e3fc34a split a step pushes left over 2.4 cm)
const PINNED: Record<string, string> = {
  parting: 'a9a590601526539f2c9c1d12e7e0d65e1ed6046f8aaa62a3cb99973e8aebcbd7',
  'cut lock': '0f4a63979b3bfc8add54c38732c9e20c94d0e08f5c5edb9ee1d4ea291d3a243f',
  bob: '770a00802f2c4cbb2a3bde5522b4a35c5b37793bc258dc3f4673f6b67bc301e0',
  'long parted': '8ab1fa8c4236bddadfa5cb7c89a03d4265303f25b3b2ddb7d450e387385f58e1',
  ponytail: 'f29f4452a7817504191d3a9f047333df24eadb0182efdbbcc6692adb17b5e182',
  'ponytail (plan)': '25ca40d5d967646da78150d264ea065183bae70813977d7afe4e9f2588c4acde',
  mohawk: '4435e3817910f3c1ceb3086b65350f1c9e3e7a096e57b5d835fb1471eae9edfc',
  bench: 'e471b5b9e64caaef261c23acb82505ff18247e7c1849d96eaa916cc79cadc905',
  varied: 'a282703ba3efb51b4b763a978bfba9eb457afe338fc308fe39405861c9f582bc',
  'bench-edits': '22d302b8b4ee962f352fba2efcdbdca7661bbae5d55b75a1d21659d774981e7a',
  'varied-edits': 'da2f44e9d8da8e4439ea6271e03dc1ba02bc4db1ac64520c0d3a1f8bea6e60bf',
};

/** The benchmark's head: 24 locks over the first head's scalp, some twisted, frizzy or strand cut. */
function benchStyle(): Hairstyle {
  const { surface, field } = defaultSurface('first');
  const style = scalpLocks(
    { ...emptyHairstyle(), fill: DEFAULT_FILL2 },
    { surface, field, activeColour: DEFAULT_COLOUR, followHead: true },
  );
  return style;
}

/** The same with twist, frizz and strand cuts on a few clusters (the paths plain locks skip). */
const varied = (style: Hairstyle): Hairstyle =>
  mapClusters(style, (c) => {
    const k = c.id % 5;
    if (k === 1) return withChanges(c, { twist: c.twist.map((_, i) => (i ? 25 : 0)) });
    if (k === 2) return withChanges(c, { frizz: 0.6 });
    if (k === 3) return withChanges(c, { strandLengths: Array.from({ length: 256 }, (_, s) => (s % 3 ? 0.5 : 1)) });
    return c;
  });

/** A run of one-cluster combs as the benchmark makes them, through one cache: the last result. */
function edited(style: Hairstyle, mesh: ReturnType<typeof head>['mesh'], field: ReturnType<typeof head>['field']) {
  const cache = new FillCache(mesh, field);
  cache.update(style);
  let current = style;
  const digests: string[] = [];
  for (let k = 1; k <= 8; k++) {
    const target = current.clusters[(k * 5) % current.clusters.length]!;
    const dx = k % 2 ? 0.3 : -0.3;
    current = mapClusters(current, (c) =>
      c === target ? withChanges(c, { points: c.points.map((p, i) => (i ? [p[0] + dx, p[1], p[2]] : p)) }) : c,
    );
    digests.push(fillDigest(cache.update(current)));
  }
  return { current, digests };
}

describe('fill version 2 bytes', () => {
  const first = defaultSurface('first');
  const bench = benchStyle();
  const pool = new FillPool(first.field.grid, spawnNodeWorker);
  afterAll(() => pool.close());

  it('pins every scene on the mannequin', () => {
    const { mesh, field } = head();
    const got: Record<string, string> = {};
    for (const s of allScenes(DEFAULT_FILL2)) got[s.name] = fillDigest(generateFill(s.style, mesh, field));
    for (const [k, v] of Object.entries(got)) expect(v, k).toBe(PINNED[k]);
  });

  it('pins the benchmark head, plain and varied, one thread and two', async () => {
    const got: Record<string, string> = {};
    for (const [name, style] of [
      ['bench', bench],
      ['varied', varied(bench)],
    ] as const) {
      const one = fillDigest(generateFill(style, first.mesh, first.field));
      const two = fillDigest(await new FillCache(first.mesh, first.field).build(style, pool));
      expect(two).toBe(one);
      got[name] = one;
    }
    for (const [k, v] of Object.entries(got)) expect(v, k).toBe(PINNED[k]);
  });

  it('pins a run of edits', () => {
    const got: Record<string, string> = {};
    for (const [name, style] of [
      ['bench', bench],
      ['varied', varied(bench)],
    ] as const) {
      const { current, digests } = edited(style, first.mesh, first.field);
      expect(digests[digests.length - 1]).toBe(fillDigest(generateFill(current, first.mesh, first.field)));
      got[`${name}-edits`] = createHash('sha256').update(digests.join(',')).digest('hex');
    }
    for (const [k, v] of Object.entries(got)) expect(v, k).toBe(PINNED[k]);
  });
});
