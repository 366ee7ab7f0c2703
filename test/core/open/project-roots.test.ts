// A project opened on its surface keeps its roots on it: roots within 0.05 cm are left exactly as
// they are (the same project), roots further off are moved onto it with their whole cluster and a
// note says how many and how far, and a root more than 10 cm off is refused, naming the cluster.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { clusterJson, loadProject, type Project, saveProject } from '../../../src/core/formats/project.ts';
import { makeCluster } from '../../../src/core/hair/cluster.ts';
import { MAX_ROOT_OFFSET_CM, ROOT_SLACK_CM, RootsOffSurface } from '../../../src/core/hair/roots.ts';
import { addScaled, normalize, type Vec3 } from '../../../src/core/math/vec3.ts';
import { meshHash } from '../../../src/core/formats/mesh-hash.ts';
import { openProject, withRootsOnSurface } from '../../../src/core/open/project-scene.ts';
import { defaultCamera } from '../../../src/core/view/camera.ts';
import { demoProject } from '../../support/demo-project.ts';
import { runs } from '../../support/fc-runs.ts';
import { CENTRE, RADIUS, sphereMesh, sphereSurface } from '../../support/tools-fixtures.ts';

const surface = sphereSurface();
const mesh = sphereMesh();

/** A project on the sphere whose cluster i has its root `off[i]` cm out along its normal. */
function projectWith(off: readonly number[]): Project {
  const clusters = off.map((d, i) => {
    const n = normalize([Math.cos(i * 2.1), 0.8, Math.sin(i * 2.1)] as Vec3);
    const root = surface.closestPoint(addScaled(CENTRE, n, RADIUS));
    const r = addScaled(root.point, root.normal, d);
    const points: Vec3[] = [r, addScaled(r, root.normal, 2), addScaled(addScaled(r, root.normal, 2), [0, -1, 0], 2)];
    return makeCluster({ id: i + 1, points, twist: [0, 10, 20], pins: [1], rootNormal: root.normal, radius: 1.5 });
  });
  return {
    style: { surface: { kind: 'mesh', name: 'sphere', hash: meshHash(mesh) }, clusters, nextId: off.length + 1 },
    camera: defaultCamera(),
    activeColour: [0.2, 0.1, 0.05],
    mesh: { mesh, name: 'sphere', sourceUnits: 'cm', sourceUpAxis: '+Y' },
  };
}

describe('roots when a project is opened', () => {
  it('property: on it (within 0.05 cm) untouched, off it moved whole with a note, far off refused', () => {
    const offset = fc.oneof(
      fc.double({ min: 0, max: ROOT_SLACK_CM * 0.99, noNaN: true }),
      fc.double({ min: ROOT_SLACK_CM * 1.01, max: MAX_ROOT_OFFSET_CM * 0.99, noNaN: true }),
      fc.double({ min: MAX_ROOT_OFFSET_CM * 1.01, max: 500, noNaN: true }),
    );
    fc.assert(
      fc.property(fc.array(offset, { minLength: 1, maxLength: 6 }), (off) => {
        const p = projectWith(off);
        const far = off.findIndex((d) => d > MAX_ROOT_OFFSET_CM);
        if (far >= 0) {
          expect(() => withRootsOnSurface(p, surface)).toThrow(RootsOffSurface);
          expect(() => withRootsOnSurface(p, surface)).toThrow(
            new RegExp(`^clusters\\[${far}\\]: the root is [\\d.]+ cm from the surface \\(more than 10 cm\\)`),
          );
          return;
        }
        const o = withRootsOnSurface(p, surface);
        const moved = off.filter((d) => d > ROOT_SLACK_CM);
        if (moved.length === 0) {
          expect(o.project).toBe(p); // the same bytes when saved
          expect(o.notes).toEqual([]);
          return;
        }
        expect(o.notes).toHaveLength(1);
        expect(o.notes[0]).toMatch(
          moved.length === 1
            ? /^1 cluster's root was [\d.]+ cm off the surface: moved onto it$/
            : new RegExp(
                `^${moved.length} clusters' roots were [\\d.]+ cm to [\\d.]+ cm off the surface: moved onto it$`,
              ),
        );
        for (const [i, c] of o.project.style.clusters.entries()) {
          const was = p.style.clusters[i]!;
          if (off[i]! <= ROOT_SLACK_CM) {
            expect(c).toBe(was);
            continue;
          }
          expect(surface.closestPoint(c.points[0]!).distance).toBeLessThan(1e-9);
          // the whole curve moved: its shape, and every other field, as they were
          const { points, ...rest } = c;
          const { points: wasPoints, ...wasRest } = was;
          expect(rest).toEqual(wasRest);
          for (const [k, q] of points.entries())
            for (let j = 0; j < 3; j++)
              expect(q[j]! - points[0]![j]!).toBeCloseTo(wasPoints[k]![j]! - wasPoints[0]![j]!, 9);
        }
        const again = loadProject(saveProject(o.project));
        expect(again.ok).toBe(true);
      }),
      { numRuns: runs(40) },
    );
  });

  it('a project of the demo hairstyle, its roots on a sphere 0.04 to 2.3 cm off the first head: opened with them on the head', () => {
    const p = demoProject({ clusters: 12, points: 5, density: 0.05 });
    const o = openProject(p);
    expect(o.notes).toHaveLength(1);
    expect(o.notes[0]).toMatch(/^1[01] clusters' roots were 0\.\d+ cm to 2\.\d\d cm off the surface: moved onto it$/);
    for (const c of o.project.style.clusters)
      expect(o.scene.surface.closestPoint(c.points[0]!).distance).toBeLessThanOrEqual(ROOT_SLACK_CM);
    // and opened again, nothing more moves
    const twice = openProject(o.project);
    expect(twice.notes).toEqual([]);
    expect(twice.project.style.clusters.map(clusterJson)).toEqual(o.project.style.clusters.map(clusterJson));
  });
});
