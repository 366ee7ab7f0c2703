// Mirror (issue 10, part 3): every stroke's effect applied again across the mid-plane.
import { describe, expect, it } from 'vitest';
import { type Cluster, withChanges } from '../../../src/core/hair/cluster.ts';
import { mapClusters } from '../../../src/core/hair/hairstyle.ts';
import { midPlane, mirrorEffect, nextAxis, planeAlong, reflectPoint } from '../../../src/core/hair/mirror.ts';
import type { Engine } from '../../../src/core/engine/engine.ts';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { defaultCamera, project } from '../../../src/core/view/camera.ts';
import { hanging, styleOf } from '../../support/tools-fixtures.ts';
import { replay } from '../../../src/core/open/replay.ts';
import { testEngine } from '../../support/engine.ts';

const X0 = { axis: 'x', at: 0 } as const;
const left = hanging(1, [0.4, 0.6, 0.7]);
const right = hanging(2, [-0.4, 0.6, 0.7]);
const other = hanging(3, [0.1, 0.9, -0.4]);
const before = styleOf([left, right, other]);

/** The style after a stroke changed cluster 1 only. */
const afterChange = (changes: Partial<Omit<Cluster, 'id'>>) =>
  mapClusters(before, (c) => (c.id === 1 ? withChanges(c, changes) : c));
const byId = (s: typeof before, id: number) => s.clusters.find((c) => c.id === id)!;
const mirrorOf = (pts: readonly (readonly [number, number, number])[]) => pts.map((p) => reflectPoint(p, X0));

describe('mirrorEffect', () => {
  it('implant: a new cluster at x = 3 gets a twin at x = -3, twist reversed', () => {
    const made = hanging(4, [3 / 8, 0.5, Math.sqrt(1 - (3 / 8) ** 2 - 0.25)], 6, { twist: [0, 0, 20, 20, 0, 0, 0] });
    const after = { ...before, clusters: [...before.clusters, made], nextId: 5 };
    const out = mirrorEffect(before, after, X0, { mirrorClump: true });
    expect(out.clusters.length).toBe(5);
    const twin = out.clusters[4]!;
    expect(twin.id).toBe(5);
    expect(out.nextId).toBe(6);
    expect(twin.points[0]![0]).toBeCloseTo(-made.points[0]![0], 12);
    expect(twin.points).toEqual(mirrorOf(made.points));
    expect(twin.twist).toEqual([0, 0, -20, -20, 0, 0, 0]);
    expect(twin.colour).toEqual(made.colour);
  });

  it('implant beside an existing pair: no twin in older work, its own twin in new work', () => {
    // a new lock 0.5 cm from cluster 1: its mirrored root falls inside cluster 2's footprint
    const made = hanging(4, [0.38, 0.62, Math.sqrt(1 - 0.38 ** 2 - 0.62 ** 2)]);
    const after = { ...before, clusters: [...before.clusters, made], nextId: 5 };
    expect(mirrorEffect(before, after, X0, { mirrorClump: true })).toBe(after);
    const out = mirrorEffect(before, after, X0, { mirrorClump: true, implantAdds: true });
    expect(out.clusters.map((c) => c.id)).toEqual([1, 2, 3, 4, 5]);
    expect(out.clusters[4]!.points).toEqual(mirrorOf(made.points));
    expect(out.clusters[1]).toBe(right);
  });

  it('implant across the mid-plane: no double', () => {
    const made = hanging(4, [0.05, 0.7, 0.7]);
    const after = { ...before, clusters: [...before.clusters, made], nextId: 5 };
    expect(mirrorEffect(before, after, X0, { mirrorClump: true })).toBe(after);
  });

  it('cut and comb: the partner takes the mirrored points, its root unmoved', () => {
    for (const points of [
      left.points.slice(0, 4),
      left.points.map((p, i) => (i ? ([p[0] + 1, p[1], p[2]] as const) : p)),
    ]) {
      const out = mirrorEffect(before, afterChange({ points }), X0, { mirrorClump: true });
      const r = byId(out, 2);
      expect(r.points.length).toBe(points.length);
      expect(r.points[0]).toEqual(right.points[0]);
      expect(r.points.slice(1)).toEqual(mirrorOf(points).slice(1));
      expect(byId(out, 3)).toBe(other);
    }
  });

  it('density, frizz, colour and pins are copied to the partner; twist reversed', () => {
    const cases: [Partial<Omit<Cluster, 'id'>>, (c: Cluster) => unknown, unknown][] = [
      [{ density: 0.8 }, (c) => c.density, 0.8],
      [{ frizz: 0.4 }, (c) => c.frizz, 0.4],
      [{ colour: [0.7, 0.2, 0.1] }, (c) => c.colour, [0.7, 0.2, 0.1]],
      [{ pins: [3] }, (c) => c.pins, [3]],
      [{ twist: [0, 15, 15, 0, 0, 0, 0, 0, 0] }, (c) => c.twist, [0, -15, -15, 0, 0, 0, 0, 0, 0]],
    ];
    for (const [changes, read, want] of cases) {
      const out = mirrorEffect(before, afterChange(changes), X0, { mirrorClump: true });
      expect(read(byId(out, 2))).toEqual(want);
    }
  });

  it('clump is copied to the partner (mirroring 2); a log from before (mirroring 1) leaves it', () => {
    const after = afterChange({ clump: 0.6 });
    expect(byId(mirrorEffect(before, after, X0, { mirrorClump: true }), 2).clump).toBe(0.6);
    expect(byId(mirrorEffect(before, after, X0, { mirrorClump: true }), 2).clump).toBe(0.6);
    expect(byId(mirrorEffect(before, after, X0, { mirrorClump: false }), 2)).toEqual(right);
  });

  it('new logs record mirroring 2; a log without it replays mirroring 1', () => {
    const { surface, field } = defaultSurface('first');
    const log = testEngine({ surface, field, camera: defaultCamera(800, 600) }).sessionLog();
    expect(log.settings.mirroring).toBe(2);
    const old = { ...log, settings: { ...log.settings, mirroring: undefined } };
    expect(replay(old, { surface, field }).sessionLog().settings.mirroring).toBeUndefined();
  });

  it('a stroke that changed both sides keeps what it did; one that changed nothing is kept as it is', () => {
    const both = mapClusters(before, (c) => (c.id !== 3 ? withChanges(c, { density: c.id === 1 ? 0.9 : 0.2 }) : c));
    const out = mirrorEffect(before, both, X0, { mirrorClump: true });
    expect(byId(out, 1).density).toBe(0.9);
    expect(byId(out, 2).density).toBe(0.2);
    expect(mirrorEffect(before, before, X0, { mirrorClump: true })).toBe(before);
  });

  it('a removed cluster takes its partner with it', () => {
    const after = { ...before, clusters: [right, other] };
    expect(mirrorEffect(before, after, X0, { mirrorClump: true }).clusters.map((c) => c.id)).toEqual([3]);
  });
});

describe('mirror in the engine', () => {
  const { surface, field } = defaultSurface('first');
  const cam = defaultCamera(800, 600);
  function implantAt(e: Engine, x: number): void {
    const a = project(cam, [x, 14, 5]);
    const pts = Array.from({ length: 40 }, (_, i) => ({ x: a.x, y: a.y + i * 6 }));
    pts.forEach((p, i) => {
      e.handle({
        type: 'pointer',
        phase: i === 0 ? 'down' : i === pts.length - 1 ? 'up' : 'move',
        x: p.x,
        y: p.y,
        pressure: 0.9,
        pointerType: 'pen',
        eraser: false,
        barrel: false,
        buttons: i === pts.length - 1 ? 0 : 1,
        t: i * 8,
      });
    });
  }

  it('an implant at x = 3 with mirror on makes twins in one undo step, and the log replays to the same bytes', () => {
    const e = testEngine({ surface, field, camera: cam, level: 3, followHead: true });
    e.handle({ type: 'key', key: 'm', ctrl: false, shift: false, alt: false, t: 0 });
    expect(e.feedback.mirror).toEqual({ axis: 'x', at: 0 });
    implantAt(e, 3);
    expect(e.style.clusters.length).toBe(2);
    const [a, b] = e.style.clusters;
    expect(b!.points[0]![0]).toBeCloseTo(-a!.points[0]![0], 9);
    const again = replay(JSON.parse(JSON.stringify(e.sessionLog())), { surface, field });
    expect(JSON.stringify(again.style)).toBe(JSON.stringify(e.style));
    e.handle({ type: 'command', name: 'undo', t: 1000 });
    expect(e.style.clusters.length).toBe(0);
  });

  it('with mirror off (an older log) an implant makes one cluster', () => {
    const e = testEngine({ surface, field, camera: cam, level: 3 });
    implantAt(e, 3);
    expect(e.style.clusters.length).toBe(1);
  });
});

describe('choosing the mirror axis (the page: Shift+M or the axis button)', () => {
  // a box off the origin, as a loaded mesh may be: x 2..10, y -1..5, z 4..7
  const box = {
    positions: new Float32Array([2, -1, 4, 10, -1, 4, 2, 5, 4, 2, -1, 7, 10, 5, 7, 6, 2, 5]),
  };

  it('cycles x, y, z and back to x', () => {
    expect([nextAxis('x'), nextAxis('y'), nextAxis('z')]).toEqual(['y', 'z', 'x']);
  });

  it('puts the plane through the middle of a loaded mesh along the chosen axis', () => {
    expect(planeAlong('x', box, false)).toEqual({ axis: 'x', at: 6 });
    expect(planeAlong('y', box, false)).toEqual({ axis: 'y', at: 2 });
    expect(planeAlong('z', box, false)).toEqual({ axis: 'z', at: 5.5 });
  });

  it("keeps the default head's mid-plane at exactly x = 0, and its other axes through its middle", () => {
    const { mesh } = defaultSurface('first');
    expect(planeAlong('x', mesh, true)).toEqual({ axis: 'x', at: 0 });
    expect(planeAlong('z', mesh, true)).toEqual(midPlane(mesh, 'z'));
    expect(Math.abs(planeAlong('z', mesh, true).at)).toBeLessThan(2);
  });

  it('a mirror command with a z plane twins an implant front to back; the log replays to the same bytes', () => {
    const { surface, field, mesh } = defaultSurface('first');
    const cam = defaultCamera(800, 600);
    const e = testEngine({ surface, field, camera: cam, level: 3, followHead: true });
    const plane = planeAlong('z', mesh, true);
    e.handle({ type: 'command', name: 'mirror', on: true, axis: plane.axis, at: plane.at, t: 0 });
    expect(e.feedback.mirror).toEqual(plane);
    expect(e.state.mirrorChoice).toEqual(plane);
    const a = project(cam, [3, 14, 5]);
    for (let i = 0; i < 40; i++)
      e.handle({
        type: 'pointer',
        phase: i === 0 ? 'down' : i === 39 ? 'up' : 'move',
        x: a.x,
        y: a.y + i * 6,
        pressure: 0.9,
        pointerType: 'pen',
        eraser: false,
        barrel: false,
        buttons: i === 39 ? 0 : 1,
        t: 10 + i * 8,
      });
    expect(e.style.clusters.length).toBe(2);
    const [made, twin] = e.style.clusters;
    expect(twin!.points).toEqual(made!.points.map((p) => reflectPoint(p, plane)));
    expect(twin!.points[0]![0]).toBe(made!.points[0]![0]);
    expect(twin!.points[0]![2]).toBeCloseTo(2 * plane.at - made!.points[0]![2], 12);
    // M switches it off and on again at the same plane
    e.handle({ type: 'key', key: 'm', ctrl: false, shift: false, alt: false, t: 500 });
    expect(e.feedback.mirror).toBeNull();
    expect(e.state.mirrorChoice).toEqual(plane);
    e.handle({ type: 'key', key: 'm', ctrl: false, shift: false, alt: false, t: 600 });
    expect(e.feedback.mirror).toEqual(plane);
    const again = replay(JSON.parse(JSON.stringify(e.sessionLog())), { surface, field });
    expect(JSON.stringify(again.style)).toBe(JSON.stringify(e.style));
    expect(again.feedback.mirror).toEqual(plane);
  });
});
