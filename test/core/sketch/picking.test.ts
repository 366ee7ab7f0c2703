import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { makeCluster } from '../../../src/core/hair/cluster.ts';
import { emptyHairstyle, type Hairstyle } from '../../../src/core/hair/hairstyle.ts';
import { defaultCamera, project } from '../../../src/core/view/camera.ts';
import { geometryNear, nearestClusterEnd, pick, rayClusterHit } from '../../../src/core/sketch/picking.ts';
import type { Vec3 } from '../../../src/core/math/vec3.ts';
import { sphereScene } from '../../support/sketch-fixtures.ts';

const cam = defaultCamera(1024, 768);
const column = (id: number, x: number, z: number, radius = 1) =>
  makeCluster({ id, radius, points: [0, 1, 2, 3, 4].map((k) => [x, 10 - 2 * k, z] as Vec3) });

// two clusters in front of the sphere (z = 12 and 14), one behind it (z = -14), one off to the side
const style: Hairstyle = {
  ...emptyHairstyle(),
  clusters: [column(1, 0, 12), column(2, 0, 14), column(3, 0, -14), column(4, 20, 0)],
  nextId: 5,
};
const { surface } = sphereScene();
const at = (p: Vec3) => project(cam, p);

describe('picking', () => {
  it('level 1 takes the cluster closest along the ray', () => {
    const s = at([0, 6, 14]);
    const p = pick(style, cam, surface, s.x, s.y, 1);
    expect(p.clusters.map((c) => c.clusterId)).toEqual([2]);
    // beside the head: only the cluster there
    const q = at([20, 6, 0]);
    expect(pick(style, cam, surface, q.x, q.y, 1).clusters.map((c) => c.clusterId)).toEqual([4]);
  });

  it('level 2 takes every cluster the ray crosses in front of the model, front to back', () => {
    const s = at([0, 6, 13]);
    const p = pick(style, cam, surface, s.x, s.y, 2);
    expect(p.clusters.map((c) => c.clusterId)).toEqual([2, 1]);
    expect(p.surface).not.toBeNull();
    // the cluster behind the head is hidden by it
    expect(p.clusters.some((c) => c.clusterId === 3)).toBe(false);
    for (const h of p.clusters) expect(h.t).toBeLessThan(p.surface!.distance);
  });

  it('level 3 takes the surface, its normal facing the viewer', () => {
    const s = at([0, 6, 9]);
    const p = pick(style, cam, surface, s.x, s.y, 3);
    expect(p.clusters).toEqual([]);
    expect(p.surface).not.toBeNull();
    const [x, y, z] = p.surface!.point;
    expect(Math.hypot(x, y - 6, z)).toBeCloseTo(9, 0);
    expect(z).toBeGreaterThan(0);
    expect(p.surface!.normal[2]).toBeGreaterThan(0.5);
    // off the model: nothing
    expect(pick(style, cam, surface, 5, 5, 3).surface).toBeNull();
  });

  it('a thin cluster is picked within a few pixels of its projected curve', () => {
    const thin: Hairstyle = { ...emptyHairstyle(), clusters: [column(7, 16, 0, 0.02)], nextId: 8 };
    const s = at([16, 6, 0]);
    expect(pick(thin, cam, surface, s.x + 4, s.y, 1).clusters.map((c) => c.clusterId)).toEqual([7]);
    expect(pick(thin, cam, surface, s.x + 12, s.y, 1).clusters).toEqual([]);
  });

  it('the ray enters a cylinder at its radius (property)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -0.95, max: 0.95, noNaN: true }),
        fc.double({ min: 0, max: 8, noNaN: true }),
        (off, y) => {
          // a straight cluster along +x at the origin; a ray down -z offset by `off` in y
          const c = makeCluster({
            id: 1,
            points: [
              [-4, 0, 0],
              [-2, 0, 0],
              [0, 0, 0],
              [2, 0, 0],
              [4, 0, 0],
            ],
          });
          const h = rayClusterHit(c, [y - 4, off, 30], [0, 0, -1]);
          expect(h).not.toBeNull();
          expect(h!.t).toBeCloseTo(30 - Math.sqrt(1 - off * off), 6);
          expect(rayClusterHit(c, [y - 4, 1.05, 30], [0, 0, -1])).toBeNull();
        },
      ),
    );
  });

  it('finds cluster ends and empty space around the cursor', () => {
    const tip = at([20, 2, 0]);
    expect(nearestClusterEnd(style, cam, tip.x + 5, tip.y, 12)?.clusterId).toBe(4);
    expect(nearestClusterEnd(style, cam, tip.x + 30, tip.y, 12)).toBeNull();
    expect(geometryNear(style, cam, surface, 5, 5, 30)).toBe(false);
    const edge = at([0, 6, 9]);
    expect(geometryNear(emptyHairstyle(), cam, surface, edge.x, edge.y, 30)).toBe(true);
    // just outside the sphere's silhouette, within 30 px of it
    const rim = at([9.6, 6, 0]);
    expect(geometryNear(emptyHairstyle(), cam, surface, rim.x + 10, rim.y, 30)).toBe(true);
    expect(geometryNear(emptyHairstyle(), cam, surface, rim.x + 80, rim.y, 30)).toBe(false);
  });

  it('non-finite cursor positions pick nothing', () => {
    for (const level of [1, 2, 3] as const) {
      const p = pick(style, cam, surface, Number.NaN, 100, level);
      expect(p.clusters).toEqual([]);
      expect(p.surface).toBeNull();
    }
  });
});
