// A surface taken up from its snapshot (the page's cached default head) must answer every query
// exactly as the built one, so a session replays to the same bytes on a first and a later visit.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { saveProject } from '../../../src/core/formats/project.ts';
import { parseSessionLog } from '../../../src/core/formats/session-log.ts';
import { StrandCache } from '../../../src/core/strands/cache.ts';
import { surfaceKey, defaultSurface, defaultSurfaceSnapshot } from '../../../src/core/surface/default-heads.ts';
import { restoreSnapshot, SnapshotError, type SurfaceSnapshot } from '../../../src/core/surface/snapshot.ts';
import { FIXTURES } from '../../support/paths.ts';
import { replay } from '../../../src/core/open/replay.ts';

const built = defaultSurface('first');
// what IndexedDB stores and gives back is a structured clone
const snap: SurfaceSnapshot = structuredClone(defaultSurfaceSnapshot('first'));
const restored = restoreSnapshot(snap, surfaceKey('first'));
const coord = fc.double({ min: -30, max: 30, noNaN: true });
const point = fc.tuple(coord, coord, coord);

describe('surface snapshot', () => {
  it('holds the same mesh, in the same triangle order', () => {
    expect(restored.mesh.positions).toEqual(built.mesh.positions);
    expect(restored.mesh.indices).toEqual(built.mesh.indices);
    expect(restored.mesh.scalp).toEqual(built.mesh.scalp);
  });

  it('ray casts, closest points and distances agree exactly with the built head', () => {
    fc.assert(
      fc.property(point, point, (o, d) => {
        fc.pre(Math.hypot(...d) > 1e-3);
        expect(restored.surface.raycast(o, d)).toEqual(built.surface.raycast(o, d));
        expect(restored.surface.closestPoint(o)).toEqual(built.surface.closestPoint(o));
        const g1: number[] = [0, 0, 0],
          g2: number[] = [0, 0, 0];
        expect(restored.field.gradient(o[0], o[1], o[2], g1)).toBe(built.field.gradient(o[0], o[1], o[2], g2));
        expect(g1).toEqual(g2);
        // beyond the grid the field asks the surface itself
        expect(restored.field.distance(o[0] * 3, o[1] * 3, o[2] * 3)).toBe(
          built.field.distance(o[0] * 3, o[1] * 3, o[2] * 3),
        );
      }),
      { numRuns: 200 },
    );
  });

  it('a recorded session replays to the same project bytes and the same strands', () => {
    const log = parseSessionLog(readFileSync(resolve(FIXTURES, 'ponytail.session.json'), 'utf8'));
    const a = replay(log, built),
      b = replay(log, restored);
    const project = (e: typeof a): string =>
      saveProject({ style: e.committed, camera: e.camera, activeColour: e.activeColour });
    expect(b.committed.clusters.length).toBeGreaterThan(0);
    expect(project(b)).toBe(project(a));
    const sa = new StrandCache(built.field).update(a.committed),
      sb = new StrandCache(restored.field).update(b.committed);
    expect([...sb.keys()]).toEqual([...sa.keys()]);
    for (const [id, s] of sa) expect(sb.get(id)!.positions).toEqual(s.positions);
  });

  it('refuses a snapshot of another head, format or a damaged one, saying why', () => {
    const bad =
      (patch: Partial<Record<keyof SurfaceSnapshot, unknown>>, key = surfaceKey('first')) =>
      () =>
        restoreSnapshot({ ...snap, ...patch }, key);
    expect(() => restoreSnapshot(snap, 'default-head-999/field-1/snapshot-1')).toThrow(/not of "default-head-999/);
    expect(() => restoreSnapshot(null, surfaceKey('first'))).toThrow(SnapshotError);
    expect(bad({ version: 2 })).toThrow(/version 2/);
    expect(bad({ positions: [1, 2, 3] })).toThrow(/mesh arrays/);
    expect(bad({ scalp: new Float32Array(3) })).toThrow(/scalp/);
    expect(bad({ bvhRoots: [] })).toThrow(/BVH/);
    expect(bad({ field: { ...snap.field, values: snap.field.values.subarray(1) } })).toThrow(/values for a/);
    const nan = snap.field.values.slice();
    nan[7] = Number.NaN;
    expect(bad({ field: { ...snap.field, values: nan } })).toThrow(/non-finite/);
    const outOfRange = snap.indices.slice();
    outOfRange[0] = 1e9;
    expect(bad({ indices: outOfRange })).toThrow(/snapshot mesh: triangle 0 uses vertex/);
  });
});
