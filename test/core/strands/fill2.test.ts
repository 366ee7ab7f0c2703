// Fill version 2 (issue 21) on the mannequin: partings part, cut lines hold, pinned locks gather
// the fill into their tail, a mohawk stays a crest, and every strand of every fill is sampled
// every 2 cm or closer and kept out of the head; the first shaping is unchanged for hairstyles
// without the new setting.
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import { type Cluster, makeCluster, withChanges } from '../../../src/core/hair/cluster.ts';
import { type FillSetting, type Hairstyle, mapClusters, NEW_HEAD } from '../../../src/core/hair/hairstyle.ts';
import type { Vec3 } from '../../../src/core/math/vec3.ts';
import { DEFAULT_FILL2, fill2Of } from '../../../src/core/strands/fill2.ts';
import type { FillGroup } from '../../../src/core/strands/fill.ts';
import { FillCache, generateFill } from '../../../src/core/strands/fill-cache.ts';
import { FillPool } from '../../../src/core/strands/fill-pool.ts';
import { spawnNodeWorker } from '../../../src/core/strands/parallel.ts';
import { loadProject, saveProject } from '../../../src/core/formats/project.ts';
import { defaultCamera } from '../../../src/core/view/camera.ts';
import { runs } from '../../support/fc-runs.ts';
import { crest, fillDigest, pinCheck, strandStats, visibleCoverage } from '../../support/fill-measure.ts';
import {
  bobScene,
  cutBelow,
  cutLockScene,
  flowLock,
  head,
  longPartedScene,
  mohawkScene,
  partingScene,
  planPonytailScene,
  ponytailScene,
  type Scene,
  withMirror,
} from '../../support/fill-scenes.ts';
import { testEngine } from '../../support/engine.ts';

const { surface, field, mesh } = head();
const FILL: FillSetting = DEFAULT_FILL2;

const built = new Map<string, { scene: Scene; fill: Map<number, FillGroup> }>();
function fillOf(make: (f: FillSetting) => Scene, setting: FillSetting = FILL) {
  const key = `${make.name}:${JSON.stringify(setting)}`;
  let b = built.get(key);
  if (!b) {
    const scene = make(setting);
    b = { scene, fill: generateFill(scene.style, mesh, field) };
    built.set(key, b);
  }
  return b;
}

/** Strands breaking the invariants every fill strand keeps: a step over 2.5 cm, a point 0.1 cm inside the head. */
function broken(fill: ReadonlyMap<number, FillGroup>): { strands: number; long: number; inside: number } {
  const st = strandStats(fill, field);
  return {
    strands: st.length,
    long: st.filter((s) => !(s.maxSeg <= 2.5)).length,
    inside: st.filter((s) => !(s.depth <= 0.1)).length,
  };
}

/** Strands rooted at |x| >= minX (and above y) that reach more than `by` cm over to the other side of x = 0. */
function crossers(fill: ReadonlyMap<number, FillGroup>, minX: number, aboveY: number, by = 0.5): number {
  let n = 0;
  for (const g of fill.values()) {
    const m = g.pointsPerStrand,
      P = g.positions;
    for (let s = 0; s < g.strandCount; s++) {
      const o = s * m * 3;
      const rx = P[o]!;
      if (Math.abs(rx) < minX || P[o + 1]! < aboveY) continue;
      for (let k = 1; k < m; k++)
        if (P[o + 3 * k]! * Math.sign(rx) < -by) {
          n++;
          break;
        }
    }
  }
  return n;
}

const lowestTip = (cs: readonly Cluster[]): number => Math.min(...cs.map((c) => c.points[c.points.length - 1]![1]));

describe('fill version 2 on the mannequin', () => {
  const scenes: [string, (f: FillSetting) => Scene][] = [
    ['a parting', partingScene],
    ['one lock cut at y = -4', cutLockScene],
    ['the bob', bobScene],
    ['long hair parted in the centre', longPartedScene],
    ['the plan ponytail', planPonytailScene],
    ['a full ponytail', ponytailScene],
    ['a mohawk', mohawkScene],
  ];

  it.each(scenes)('%s: every strand has steps of 2.5 cm or less and no point 0.1 cm inside the head', (_, make) => {
    const { fill } = fillOf(make);
    const b = broken(fill);
    expect(b.strands).toBeGreaterThan(5000);
    expect(b).toEqual({ strands: b.strands, long: 0, inside: 0 });
  });

  it('(a) a lock and its twin parting to either side of the crown give fill that parts', () => {
    const { fill } = fillOf(partingScene);
    expect(crossers(fill, 0.3, 10)).toBe(0);
    // and the first shaping did not (the left and right offsets averaged inside the head)
    const old = fillOf(partingScene, { on: true, density: 0.5 }).fill;
    expect(broken(old).long).toBeGreaterThan(1000);
  });

  it.each([
    ['fading', FILL],
    ['not fading', { ...FILL, fade: 0 }],
  ] as const)('(b) fill beside a lock cut at y = -4 (%s) ends within 1 cm of the cut', (_, setting) => {
    const { scene, fill } = fillOf(cutLockScene, setting);
    const cutY = scene.cutY!;
    expect(Math.abs(lowestTip(scene.style.clusters) - cutY)).toBeLessThan(0.2);
    const st = strandStats(fill, field).filter((s) => s.root[1] > cutY - 1);
    expect(st.length).toBeGreaterThan(5000);
    expect(st.filter((s) => s.lowY < cutY - 1).length).toBe(0);
    // without the fade, fill rooted all round the lock (above it and below) reaches the cut: a
    // cut edge, not a mean length carried down
    if (setting.fade === 0) expect(st.filter((s) => s.lowY < cutY + 1).length).toBeGreaterThan(st.length / 3);
  });

  it('(c) the bob: fill ends within 1 cm of its cut and of its fringe, and covers the scalp above the ears', () => {
    const { scene, fill } = fillOf(bobScene);
    const cs = scene.style.clusters;
    const long = cs.filter((c) => c.points[c.points.length - 1]![1] < 4);
    const cut = lowestTip(long);
    const st = strandStats(fill, field);
    expect(st.filter((s) => s.root[1] > cut && s.lowY < cut - 1).length).toBe(0);
    // the fringe (the locks ending above the brows): fill rooted over the forehead ends within 1 cm of it
    const fringe = cs.filter((c) => c.points[c.points.length - 1]![1] > 8);
    expect(fringe.length).toBeGreaterThanOrEqual(3);
    const brows = lowestTip(fringe);
    const front = st.filter((s) => s.root[2] > 3 && Math.abs(s.root[0]) < 3.5 && s.root[1] > 12);
    expect(front.length).toBeGreaterThan(1000);
    expect(front.filter((s) => s.lowY < brows - 1).length).toBe(0);
    // above the ears no scalp shows: a root of a strand at least 1 cm long within 0.3 cm
    expect(visibleCoverage(mesh, scene.style, fill, field, 8)).toBeGreaterThanOrEqual(0.95);
    expect(
      visibleCoverage(mesh, scene.style, fillOf(bobScene, { ...FILL, density: 0.15 }).fill, field, 8),
    ).toBeGreaterThanOrEqual(0.95);
  });

  it('(d) long hair parted in the centre parts, falls to the shoulders and covers the scalp', () => {
    const { scene, fill } = fillOf(longPartedScene);
    expect(crossers(fill, 0.3, 12)).toBe(0);
    const st = strandStats(fill, field);
    expect(st.filter((s) => s.lowY < -10).length).toBeGreaterThan(st.length / 2);
    expect(visibleCoverage(mesh, scene.style, fill, field, 8)).toBeGreaterThanOrEqual(0.95);
  });

  it.each([
    ['the plan ponytail', planPonytailScene],
    ['a full ponytail', ponytailScene],
  ] as const)('(e) %s: fill rooted within 3 cm of a pinned lock passes within 1.5 cm of its pin', (_, make) => {
    const { scene, fill } = fillOf(make);
    const p = pinCheck(scene.style, fill, 3, 1.5);
    expect(p.near).toBeGreaterThan(1000);
    expect(p.through).toBe(p.near);
  });

  it('(f) a mohawk stays a crest: fill rising 8 cm or more is rooted within 3 cm of the mid-line', () => {
    const { fill } = fillOf(mohawkScene);
    const c = crest(fill, field, 8);
    expect(c.tall).toBeGreaterThan(5000);
    expect(c.offMid3).toBe(0);
    // the sides are short, not bare of roots: the fade shortens hair beside the crest
    const st = strandStats(fill, field);
    expect(st.filter((s) => Math.abs(s.root[0]) > 3).length).toBeGreaterThan(0);
    expect(Math.max(...st.filter((s) => Math.abs(s.root[0]) > 4).map((s) => s.rise))).toBeLessThan(8);
  });

  it('fades beyond the outermost clusters: nothing grows past the fade, and fade 0 keeps it full', () => {
    const lone = mohawkScene(FILL).style;
    const st = strandStats(generateFill(lone, mesh, field), field);
    const reach = fill2Of(lone)!.reach;
    // every strand's root lies within the crest's footprint plus the fade (1 cm radius, 3 cm fade)
    expect(Math.max(...st.map((s) => Math.abs(s.root[0])))).toBeLessThan(1 + FILL.fade! + 0.5);
    const full = strandStats(generateFill({ ...lone, fill: { ...FILL, fade: 0 } }, mesh, field), field);
    expect(full.length).toBeGreaterThan(st.length * 1.5);
    expect(Math.max(...full.map((s) => Math.abs(s.root[0])))).toBeGreaterThan(reach - 1.5);
  });

  it('gives the same bytes every time', () => {
    const { scene, fill } = fillOf(ponytailScene);
    expect(fillDigest(generateFill(scene.style, mesh, field))).toBe(fillDigest(fill));
  });

  it('keeps the first shaping, byte for byte, for fill without the new setting', () => {
    // digests of the fill made before version 2 existed (commit 690e293)
    expect(fillDigest(fillOf(partingScene, { on: true, density: 0.5 }).fill)).toBe(
      'cfbff7a8163fdec0373a2528eb95675aa2de830bc4208c7f8b7a8ccc1c4ce2c2',
    );
    expect(fillDigest(fillOf(cutLockScene, { on: true, density: 0.5 }).fill)).toBe(
      '2bbd13197237bdfb38b5c774078ca2bbbd6cd4c88181efc4aa6e259c5f29bbd7',
    );
    expect(fillDigest(fillOf(bobScene, { on: true, density: 0.15 }).fill)).toBe(
      '956616011a56a1f891f9258f8e834cff01d4817abd393d5b0eac2cc892f55589',
    );
  });

  it('reads its settings with defaults, and the first shaping without them', () => {
    const s = (fill: FillSetting): Hairstyle => ({ surface: NEW_HEAD, clusters: [], nextId: 1, fill });
    expect(fill2Of(s({ on: true, density: 0.5 }))).toBeNull();
    expect(fill2Of(s({ on: true, density: 0.5, version: 2 }))).toEqual({ reach: 7, fade: 3 });
    expect(fill2Of(s({ on: true, density: 0.5, version: 2, reach: 5, fade: 0 }))).toEqual({ reach: 5, fade: 0 });
    expect(fill2Of(s({ on: true, density: 0.5, version: 2, reach: Number.NaN, fade: -1 }))).toEqual({
      reach: 7,
      fade: 0,
    });
  });

  it('is saved with the hairstyle, and turning fill off and on keeps it', () => {
    const style = cutLockScene({ on: true, density: 0.4, version: 2, reach: 6, fade: 2.5 }).style;
    const text = saveProject({ style, camera: defaultCamera(), activeColour: [0.2, 0.1, 0.05] });
    expect(text).toContain('"fill":{"on":true,"density":0.4,"version":2,"reach":6,"fade":2.5}');
    const loaded = loadProject(text);
    if (!loaded.ok) throw new Error(loaded.error);
    expect(loaded.project.style.fill).toEqual(style.fill);
    expect(saveProject(loaded.project)).toBe(text);
    // a fill of before keeps its line as it was
    const old = saveProject({
      style: { ...style, fill: { on: true, density: 0.5 } },
      camera: defaultCamera(),
      activeColour: [0, 0, 0],
    });
    expect(old).toContain('"fill":{"on":true,"density":0.5},');
    const e = testEngine({ ...head(), camera: defaultCamera(640, 480), style, level: 1 });
    e.handle({ type: 'command', name: 'fill', t: 1 });
    expect(e.committed.fill).toEqual({ ...style.fill, on: false });
    e.handle({ type: 'command', name: 'fill', t: 2 });
    expect(e.committed.fill).toEqual(style.fill);
  });

  it('holds for random locks: steps of 2.5 cm or less and nothing inside the head, on every strand', () => {
    const centre: Vec3 = [0, 8, -1];
    const lock = fc.record({
      theta: fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }),
      phi: fc.double({ min: 0.05, max: 1.5, noNaN: true }),
      dir: fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }),
      drop: fc.double({ min: 4, max: 30, noNaN: true }),
      cut: fc.option(fc.double({ min: -8, max: 14, noNaN: true }), { nil: undefined }),
      pin: fc.option(fc.integer({ min: 1, max: 8 }), { nil: undefined }),
    });
    fc.assert(
      fc.property(fc.array(lock, { minLength: 1, maxLength: 6 }), fc.boolean(), (locks, mirror) => {
        const clusters = locks.map((l, i) => {
          const at: Vec3 = [
            centre[0] + 12 * Math.sin(l.phi) * Math.sin(l.theta),
            centre[1] + 12 * Math.cos(l.phi),
            centre[2] + 12 * Math.sin(l.phi) * Math.cos(l.theta),
          ];
          const hit = surface.closestPoint(at);
          const n = hit.normal;
          // a tangent direction at the root
          const ref: Vec3 = Math.abs(n[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0];
          const t1 = norm(cross(n, ref)),
            t2 = cross(n, t1);
          const d: Vec3 = [
            t1[0] * Math.cos(l.dir) + t2[0] * Math.sin(l.dir),
            t1[1] * Math.cos(l.dir) + t2[1] * Math.sin(l.dir),
            t1[2] * Math.cos(l.dir) + t2[2] * Math.sin(l.dir),
          ];
          let c = flowLock(surface, field, i + 1, hit.point, d, hit.point[1] - l.drop);
          if (l.cut !== undefined) c = cutBelow(c, l.cut, field);
          if (l.pin !== undefined && c.points.length > 2)
            c = makeCluster({ ...c, pins: [Math.min(l.pin, c.points.length - 1)] });
          return c;
        });
        let style: Hairstyle = {
          surface: NEW_HEAD,
          clusters,
          nextId: clusters.length + 1,
          fill: { ...FILL, density: 0.15 },
        };
        if (mirror) style = withMirror(style);
        const b = broken(generateFill(style, mesh, field));
        return b.long === 0 && b.inside === 0;
      }),
      { numRuns: runs(12) },
    );
  });

  describe('regenerated and built on two threads', () => {
    const pool = new FillPool(field.grid, spawnNodeWorker);
    afterAll(() => pool.close());
    const bytes = (style: Hairstyle) => fillDigest(generateFill(style, mesh, field));

    it('regenerates only the strands a combed, cut or twisted cluster shapes, to the same bytes as from scratch', () => {
      const style = bobScene(FILL).style;
      const cache = new FillCache(mesh, field);
      const before = new Map(cache.update(style));
      const total = [...before.values()].reduce((n, g) => n + g.strandCount, 0);
      const target = style.clusters[9]!;
      const edits: ((c: Cluster) => Cluster)[] = [
        (c) => withChanges(c, { points: c.points.map((p, i) => (i === 0 ? p : [p[0] + 0.6, p[1], p[2]])) }),
        (c) => withChanges(c, { points: c.points.slice(0, 5), twist: c.twist.slice(0, 5) }),
        (c) => withChanges(c, { twist: c.twist.map((_, i) => (i ? 20 : 0)) }),
      ];
      let current = style;
      for (const edit of edits) {
        const was = new Map(cache.update(current));
        current = mapClusters(current, (c) => (c.id === target.id ? edit(c) : c));
        const after = cache.update(current);
        expect(cache.reshaped).toBeGreaterThan(0);
        expect(cache.reshaped).toBeLessThan(total / 3);
        expect(fillDigest(after)).toBe(bytes(current));
        let same = 0;
        for (const [id, g] of after) if (was.get(id) === g) same++;
        expect(same).toBeGreaterThan(after.size / 2);
      }
    });

    it('gives the same bytes on this thread and a worker as one thread, pins and strand cuts included', async () => {
      const pony = ponytailScene(FILL).style;
      const long = longPartedScene(FILL).style;
      const cut = mapClusters(long, (c) =>
        c.id === 3 ? withChanges(c, { strandLengths: Array.from({ length: 256 }, (_, s) => (s % 3 ? 0.4 : 1)) }) : c,
      );
      for (const style of [pony, cut, bobScene(FILL).style]) {
        const cache = new FillCache(mesh, field);
        expect(cache.needsBuild(style)).toBe(true);
        const built2 = await cache.build(style, pool);
        expect(fillDigest(built2)).toBe(bytes(style));
        expect(cache.needsBuild(style)).toBe(false);
        const again = cache.update(style);
        expect(cache.reshaped).toBe(0);
        for (const [id, g] of again) expect(g).toBe(built2.get(id));
      }
      // a strand cut shortens the fill beside it
      const st = (s: Hairstyle) => strandStats(generateFill(s, mesh, field), field).filter((x) => x.group === -3);
      const median = (v: number[]) => v.sort((a, b) => a - b)[v.length >> 1]!;
      expect(median(st(cut).map((s) => s.length))).toBeLessThan(0.8 * median(st(long).map((s) => s.length)));
    });

    it('rebuilds the layout when the settings or a pin change', () => {
      const style = ponytailScene(FILL).style;
      const cache = new FillCache(mesh, field);
      cache.update(style);
      expect(cache.needsBuild({ ...style, fill: { ...FILL, fade: 2 } })).toBe(true);
      expect(cache.needsBuild({ ...style, fill: { ...FILL, reach: 6 } })).toBe(true);
      expect(cache.needsBuild({ ...style, fill: { on: true, density: 0.5 } })).toBe(true);
      const unpinned = mapClusters(style, (c) => (c.id === 1 ? withChanges(c, { pins: [] }) : c));
      expect(cache.needsBuild(unpinned)).toBe(true);
      expect(fillDigest(cache.update(unpinned))).toBe(bytes(unpinned));
    });
  });
});

const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const norm = (v: Vec3): Vec3 => {
  const l = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / l, v[1] / l, v[2] / l];
};
