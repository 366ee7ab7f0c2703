// New hair follows the head (issue 10, part 1): locks implanted from the front, both sides and
// the back, drawn from the crown down, lie close over the head and are no flat sheets.
import { describe, expect, it } from 'vitest';
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { emptyHairstyle } from '../../../src/core/hair/hairstyle.ts';
import { DEFAULT_COLOUR } from '../../../src/core/hair/cluster.ts';
import { SEGMENT_CM } from '../../../src/core/hair/constants.ts';
import { basis, project, type Camera } from '../../../src/core/view/camera.ts';
import { distance, dot, type Vec3 } from '../../../src/core/math/vec3.ts';
import { implantTool } from '../../../src/core/tools/implant.ts';
import type { ToolContext } from '../../../src/core/tools/tool.ts';
import { Surface } from '../../../src/core/surface/surface.ts';
import { buildDistanceField, type DistanceField } from '../../../src/core/surface/distance-field.ts';
import { readMesh } from '../../../src/core/import/meshes.ts';
import { HEADS } from '../../support/paths.ts';
import { run, stroke } from '../../support/tools-fixtures.ts';
import { VIEWS, drawLocks, viewFrom } from '../../support/head-views.ts';

/** The default head's jaw line: the chin's lowest point is near y = -7 cm. */
const JAW_Y = -6;

function sceneCtx(surface: Surface, field: DistanceField, camera: Camera, followHead: boolean): ToolContext {
  return { camera, surface, field, activeColour: DEFAULT_COLOUR, followHead, gesture: 'smooth' };
}

function drawAllViews(followHead: boolean) {
  const { surface, field } = defaultSurface('first');
  let style = emptyHairstyle();
  const locks: { id: number; view: Camera }[] = [];
  for (const { cam, columns } of VIEWS) {
    const r = drawLocks(style, sceneCtx(surface, field, cam, followHead), columns);
    style = r.style;
    locks.push(...r.locks);
  }
  return { style, locks, field };
}

/** Spread (cm) of a lock's points along the direction its drawing view looked. */
const depthSpread = (pts: readonly Vec3[], cam: Camera): number => {
  const f = basis(cam).forward;
  const d = pts.map((p) => dot(p, f));
  return Math.max(...d) - Math.min(...d);
};

describe('new hair follows the head', () => {
  it('locks from the front, both sides and the back lie within 2.5 cm of the head above the jaw', () => {
    const { style, field } = drawAllViews(true);
    expect(style.clusters.length).toBe(10);
    const above = style.clusters.flatMap((c) => c.points.slice(1)).filter((p) => p[1] > JAW_Y);
    const near = above.filter((p) => field.distance(p[0], p[1], p[2]) <= 2.5);
    expect(above.length).toBeGreaterThan(60);
    expect(near.length / above.length).toBeGreaterThanOrEqual(0.95);
  });

  it('no lock is a flat sheet facing the view it was drawn from', () => {
    const { style, locks } = drawAllViews(true);
    for (const { id, view } of locks) {
      const c = style.clusters.find((k) => k.id === id)!;
      // all within 1 cm of one plane facing the view means a spread of at most 2 cm
      expect(depthSpread(c.points, view), `lock ${id}`).toBeGreaterThan(2);
    }
  });

  it('keeps the invariants: 2 cm segments (the last may be shorter), every point outside the head', () => {
    const { style, field } = drawAllViews(true);
    for (const c of style.clusters) {
      for (let i = 1; i < c.points.length; i++) {
        const p = c.points[i]!;
        expect(field.distance(p[0], p[1], p[2])).toBeGreaterThan(-0.05);
        const l = distance(p, c.points[i - 1]!);
        if (i < c.points.length - 1) expect(Math.abs(l - SEGMENT_CM)).toBeLessThan(0.1);
        else expect(l).toBeLessThanOrEqual(SEGMENT_CM + 0.1);
      }
    }
  });

  it('without the setting, the locks stay as the paper draws them (the old behaviour)', () => {
    const paper = drawAllViews(false);
    const front = paper.locks[1]!; // the middle lock drawn from the front
    const c = paper.style.clusters.find((k) => k.id === front.id)!;
    const follow = drawAllViews(true).style.clusters.find((k) => k.id === front.id)!;
    expect(c.points).not.toEqual(follow.points);
  });
});

describe.skipIf(!existsSync(resolve(HEADS, 'makehuman-head.obj')))('on the MakeHuman head', () => {
  it('a level-3 stroke from the temple down ends without a hook', async () => {
    const m = await readMesh(readFileSync(resolve(HEADS, 'makehuman-head.obj')), 'makehuman-head.obj');
    const surface = new Surface(m.mesh);
    const field = buildDistanceField(surface);
    const P = surface.mesh.positions;
    const lo = [Infinity, Infinity, Infinity],
      hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < P.length; i++) {
      lo[i % 3] = Math.min(lo[i % 3]!, P[i]!);
      hi[i % 3] = Math.max(hi[i % 3]!, P[i]!);
    }
    const centre: Vec3 = [(lo[0]! + hi[0]!) / 2, (lo[1]! + hi[1]!) / 2, (lo[2]! + hi[2]!) / 2];
    const cam = viewFrom([centre[0], centre[1], centre[2] + 62], centre);
    // the temple: where a ray from the right side meets the head, 6 cm below the top, halfway forward
    const temple = surface.raycast([centre[0] + 60, hi[1]! - 6, (centre[2] + hi[2]!) / 2], [-1, 0, 0])!.point;
    const t = project(cam, temple);
    const pts: [number, number][] = [];
    for (let i = 0; i <= 60; i++) pts.push([t.x - 3, t.y + (260 * i) / 60]);
    const ctx = sceneCtx(surface, field, cam, true);
    const c = run(implantTool, emptyHairstyle(), stroke(pts, 3), ctx).clusters[0]!;
    expect(c.points.length).toBeGreaterThan(4);
    for (let i = 1; i < c.points.length; i++) {
      const p = c.points[i]!;
      // drawn straight down: no point turns back up, and none jumps off the head
      expect(p[1], `point ${i}`).toBeLessThan(c.points[i - 1]![1] + 0.2);
      expect(field.distance(p[0], p[1], p[2]), `point ${i}`).toBeLessThan(1);
    }
  });
});
