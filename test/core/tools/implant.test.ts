import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { makeCluster } from '../../../src/core/hair/cluster.ts';
import { emptyHairstyle, type Hairstyle } from '../../../src/core/hair/hairstyle.ts';
import { defaultCamera, project, type Camera } from '../../../src/core/view/camera.ts';
import { implantTool as implant, neighbourDensity } from '../../../src/core/tools/implant.ts';
import { lengthenTool as lengthen } from '../../../src/core/tools/lengthen.ts';
import { LENGTHEN_PAST_PX } from '../../../src/core/sketch/targets.ts';
import type { ToolContext } from '../../../src/core/tools/tool.ts';
import { OUTSIDE_MARGIN_CM, equalSegments2D, liftPolyline } from '../../../src/core/sketch/depth.ts';
import type { Stroke } from '../../../src/core/sketch/sample.ts';
import { distance, type Vec3 } from '../../../src/core/math/vec3.ts';
import { penPath, sphereScene } from '../../support/sketch-fixtures.ts';
import { refusal, run } from '../../support/tools-fixtures.ts';
import { runs } from '../../support/fc-runs.ts';

const { surface, field } = sphereScene();
const front = defaultCamera(1024, 768);
const side: Camera = { ...front, eye: [62, 8, 0] };
const ctxFor = (camera: Camera): ToolContext => ({
  camera,
  surface,
  field,
  activeColour: [0.8, 0.2, 0.1],
  gesture: 'smooth',
});
const stroke = (pts: [number, number][], level: 1 | 2 | 3 = 3): Stroke => ({
  samples: penPath(pts, 0.9),
  eraser: false,
  level,
});
const screen = (cam: Camera, p: Vec3): [number, number] => {
  const q = project(cam, p);
  return [q.x, q.y];
};
const seg = (c: { points: readonly Vec3[] }) =>
  c.points.slice(1).map((p, i) => Math.hypot(p[0] - c.points[i]![0], p[1] - c.points[i]![1], p[2] - c.points[i]![2]));

describe('implanting', () => {
  it('roots a cluster where the ray through the start meets the head, 2 cm segments, outside', () => {
    const top = screen(front, [0, 13, 6]);
    const s = run(
      implant,
      emptyHairstyle(),
      stroke([top, [top[0] + 10, top[1] - 60], [top[0] + 60, top[1] - 120]]),
      ctxFor(front),
    );
    expect(s.clusters).toHaveLength(1);
    const c = s.clusters[0]!;
    expect(field.distance(...c.points[0]!)).toBeCloseTo(0, 1);
    const r = project(front, c.points[0]!);
    expect(Math.hypot(r.x - top[0], r.y - top[1])).toBeLessThan(0.5);
    for (const l of seg(c).slice(0, -1)) expect(l).toBeCloseTo(2, 1);
    for (const p of c.points.slice(1)) expect(field.distance(...p)).toBeGreaterThan(0);
    expect(c.colour).toEqual([0.8, 0.2, 0.1]);
    expect(c.density).toBe(0.5);
    expect(c.id).toBe(1);
    expect(s.nextId).toBe(2);
  });

  it('strokes drawn across the head: every segment exactly 2 cm and every point 0.2 cm outside (property)', () => {
    // the view plane at the root's depth runs through the head here: the curve is pushed out of it
    fc.assert(
      fc.property(
        fc.double({ min: -5, max: 5, noNaN: true }),
        fc.double({ min: 2, max: 6, noNaN: true }),
        fc.double({ min: -250, max: 250, noNaN: true }),
        fc.double({ min: 150, max: 400, noNaN: true }),
        (x0, z0, dx, dy) => {
          // a point on the front of the crown of the test sphere (radius 9 round (0, 6, 0))
          const rootOnTop: Vec3 = [x0, 6 + Math.sqrt(81 - x0 * x0 - z0 * z0), z0];
          const [sx, sy] = screen(front, rootOnTop);
          const s = run(
            implant,
            emptyHairstyle(),
            stroke([
              [sx, sy],
              [sx + dx / 3, sy + dy / 3],
              [sx + dx, sy + dy],
            ]),
            ctxFor(front),
          );
          const c = s.clusters[0]!;
          for (const l of seg(c)) expect(Math.abs(l - 2)).toBeLessThan(1e-6);
          for (const p of c.points.slice(1)) expect(field.distance(...p)).toBeGreaterThan(OUTSIDE_MARGIN_CM - 0.01);
        },
      ),
      { numRuns: runs(60) },
    );
  });

  it('refuses strokes that start off the head, single points and tiny strokes', () => {
    const style = emptyHairstyle();
    expect(
      refusal(
        implant,
        style,
        stroke([
          [5, 5],
          [80, 80],
        ]),
        ctxFor(front),
      ),
    ).toMatch(/start the stroke on the head/);
    const top = screen(front, [0, 13, 6]);
    expect(refusal(implant, style, stroke([top]), ctxFor(front))).toMatch(/single point/);
    expect(refusal(implant, style, stroke([top, [top[0] + 5, top[1]]]), ctxFor(front))).toMatch(
      /shorter than one 2 cm segment/,
    );
  });

  it('a root inside an existing cluster replaces it, in its place in the order', () => {
    const top = screen(front, [0, 13, 6]);
    const ctx = ctxFor(front);
    let s = run(implant, emptyHairstyle(), stroke([top, [top[0], top[1] + 150]]), ctx);
    const far = screen(front, [-6, 10, 6]);
    s = run(implant, s, stroke([far, [far[0] - 10, far[1] + 150]]), ctx);
    const again = run(
      implant,
      s,
      stroke([
        [top[0] + 3, top[1]],
        [top[0] + 120, top[1] + 40],
      ]),
      ctx,
    );
    expect(again.clusters.map((c) => c.id)).toEqual([3, 2]);
  });

  it('new work keeps every lock: a root inside an existing cluster adds one beside it', () => {
    const top = screen(front, [0, 13, 6]);
    const ctx = { ...ctxFor(front), implantAdds: true };
    const first = run(implant, emptyHairstyle(), stroke([top, [top[0], top[1] + 150]]), ctx);
    const parted = run(
      implant,
      first,
      stroke([
        [top[0] + 3, top[1]],
        [top[0] + 120, top[1] + 40],
      ]),
      ctx,
    );
    expect(parted.clusters.map((c) => c.id)).toEqual([1, 2]);
    // the first lock is the same object: nothing about it changed
    expect(parted.clusters[0]).toBe(first.clusters[0]);
    expect(distance(parted.clusters[1]!.points[0]!, first.clusters[0]!.points[0]!)).toBeLessThan(
      first.clusters[0]!.radius,
    );
  });

  it('a new cluster takes the distance-weighted mean density of its neighbours', () => {
    const a = makeCluster({
      id: 1,
      points: [
        [0, 15, 0],
        [0, 17, 0],
      ],
      density: 0.9,
    });
    const b = makeCluster({
      id: 2,
      points: [
        [3, 15, 0],
        [3, 17, 0],
      ],
      density: 0.3,
    });
    const far = makeCluster({
      id: 3,
      points: [
        [0, -3, 0],
        [0, -5, 0],
      ],
      density: 0.0,
    });
    // at a: weight 1 for a, 1 - 3/5 for b
    expect(neighbourDensity([a, b, far], [0, 15, 0])).toBeCloseTo((0.9 + 0.4 * 0.3) / 1.4, 9);
    expect(neighbourDensity([far], [0, 15, 0])).toBe(0.5);
  });

  it('Figure 9: a stroke from the front next to a cluster drawn from the side follows its depth', () => {
    // (a) from the side (camera on +x, screen right = -z): a cluster above the ear sweeping back and down
    const above = screen(side, [9, 8, 2.2]);
    const sideStroke = stroke([above, [above[0] + 90, above[1] + 60], [above[0] + 140, above[1] + 200]]);
    const one = run(implant, emptyHairstyle(), sideStroke, ctxFor(side));
    const first = one.clusters[0]!;
    const goesBack = first.points[0]![2] - first.points[first.points.length - 1]![2];
    expect(goesBack).toBeGreaterThan(5);
    // (b, c) from the front: a similar stroke drawn just beside the cluster's projection
    const fp = first.points.map((p) => screen(front, p));
    const dx = -25; // about 1.2 cm towards the middle of the face at this depth
    const frontStroke = stroke(fp.map(([x, y]) => [x + dx, y] as [number, number]));
    const two = run(implant, one, frontStroke, ctxFor(front));
    expect(two.clusters).toHaveLength(2);
    const second = two.clusters[1]!;
    expect(distance(second.points[0]!, first.points[0]!)).toBeGreaterThan(first.radius); // not a replacement
    // (d) the new cluster goes back in depth like the first, point for point
    const n = Math.min(first.points.length, second.points.length);
    expect(n).toBeGreaterThanOrEqual(first.points.length - 1);
    const dz = (c: typeof first, i: number) => c.points[i]![2] - c.points[0]![2];
    for (let i = 0; i < n; i++) expect(Math.abs(dz(second, i) - dz(first, i))).toBeLessThan(1.5);
    const back2 = second.points[0]![2] - second.points[n - 1]![2];
    expect(back2).toBeGreaterThan(0.75 * (first.points[0]![2] - first.points[n - 1]![2]));
    // the same stroke on a bald head stays in the view plane, only pushed out of the sphere
    const alone = run(implant, emptyHairstyle(), frontStroke, ctxFor(front)).clusters[0]!;
    const backAlone = alone.points[0]![2] - alone.points[alone.points.length - 1]![2];
    expect(backAlone).toBeLessThan(0.5 * back2);
  });

  it("b_i: the neighbour's depth slope, weighted, per cm across the view (or per 3D cm, the paper's form)", () => {
    // a neighbour running down and away from the front camera at 45 degrees, 1 cm to the side
    const nb = makeCluster({
      id: 9,
      points: [0, 1, 2, 3, 4, 5].map((k) => [1, 12 - k * Math.SQRT2, 8 - k * Math.SQRT2] as Vec3),
    });
    const start: Vec3 = [0, 12, 8];
    const p0 = project(front, start);
    // a stroke straight down the screen, 40 px per segment
    const poly = [0, 1, 2].map((k) => [p0.x, p0.y + 40 * k] as const);
    const depth = (p: Vec3) => project(front, p).depth;
    const across = liftPolyline(poly, start, front, [nb]);
    const paper = liftPolyline(poly, start, front, [nb], undefined, 'paper');
    const flat = liftPolyline(poly, start, front, []);
    const cm1 = (40 * depth(start)) / (front.height / 2 / Math.tan((front.fovY * Math.PI) / 360)); // first segment in cm
    const d1 = (pts: Vec3[]) => depth(pts[1]!) - depth(start);
    expect(d1(flat)).toBeCloseTo(0, 9);
    // one neighbour: the weights cancel, b = cos(theta) * slope; theta is small but not 0 (perspective)
    expect(d1(across) / cm1).toBeGreaterThan(0.9);
    expect(d1(across) / cm1).toBeLessThan(1.1);
    expect(d1(paper) / cm1).toBeGreaterThan(0.62);
    expect(d1(paper) / cm1).toBeLessThan(0.75);
    expect(d1(paper) / d1(across)).toBeCloseTo(Math.SQRT1_2, 1);
    // a stroke at right angles on screen is not steered by it (30 degree filter)
    const sideways = liftPolyline(
      [0, 1, 2].map((k) => [p0.x + 40 * k, p0.y] as const),
      start,
      front,
      [nb],
    );
    expect(depth(sideways[1]!) - depth(start)).toBeCloseTo(0, 9);
  });

  it('lifted points project back onto the 2D polyline (property)', () => {
    const nb = makeCluster({
      id: 9,
      points: [
        [2, 14, 4],
        [2, 12.5, 2.7],
        [2, 11, 1.4],
        [2, 9.5, 0.1],
      ],
    });
    fc.assert(
      fc.property(
        fc.array(
          fc.tuple(fc.double({ min: 300, max: 700, noNaN: true }), fc.double({ min: 100, max: 600, noNaN: true })),
          { minLength: 2, maxLength: 12 },
        ),
        (pts) => {
          const poly = equalSegments2D(
            pts.map(([x, y]) => [x, y] as const),
            20,
          );
          if (poly.length < 2) return;
          const start = [0, 10, 20] as Vec3;
          const p0 = project(front, start);
          const shifted = poly.map((p) => [p[0] - poly[0]![0] + p0.x, p[1] - poly[0]![1] + p0.y] as const);
          const lifted = liftPolyline(shifted, start, front, [nb]);
          lifted.forEach((q, i) => {
            const s = project(front, q);
            expect(Math.hypot(s.x - shifted[i]![0], s.y - shifted[i]![1])).toBeLessThan(1e-6);
          });
        },
      ),
    );
  });
});

describe('lengthening', () => {
  const base = (): Hairstyle => {
    const top = screen(front, [0, 13, 6]);
    return run(implant, emptyHairstyle(), stroke([top, [top[0] + 80, top[1] + 10]]), ctxFor(front));
  };

  it('a stroke from near the end grows the cluster along it; old points stay', () => {
    const s = base();
    const c = s.clusters[0]!;
    const end = screen(front, c.points[c.points.length - 1]!);
    const start: [number, number] = [end[0] + 4, end[1] + 3];
    const out = run(
      lengthen,
      s,
      stroke([start, [start[0] + 40, start[1] + 60], [start[0] + 60, start[1] + 160]], 1),
      ctxFor(front),
    );
    const d = out.clusters[0]!;
    expect(d.id).toBe(c.id);
    expect(d.points.length).toBeGreaterThan(c.points.length + 3);
    for (const [i, p] of c.points.entries()) expect(d.points[i]).toEqual(p);
    // 2 cm segments (the implanted ones and the new ones)
    for (const l of seg(d)) expect(Math.abs(l - 2)).toBeLessThan(1e-6);
    expect(d.twist).toHaveLength(d.points.length);
    // the new tip is where the stroke ended, on screen
    const tip = screen(front, d.points[d.points.length - 1]!);
    expect(Math.hypot(tip[0] - (start[0] + 60), tip[1] - (start[1] + 160))).toBeLessThan(45);
  });

  it('a cut cluster regrows from before its short tip: every segment but the last is 2 cm', () => {
    const s = base();
    const c = s.clusters[0]!;
    const n = c.points.length;
    // cut 0.015 cm past the second-to-last point, as a cut near a control point leaves it
    const a = c.points[n - 2]!,
      e = c.points[n - 1]!;
    const t = 0.015 / distance(a, e);
    const cutTip: Vec3 = [a[0] + (e[0] - a[0]) * t, a[1] + (e[1] - a[1]) * t, a[2] + (e[2] - a[2]) * t];
    const cut = makeCluster({ ...c, points: [...c.points.slice(0, -1), cutTip], twist: c.twist, pins: [n - 1] });
    const style: Hairstyle = { ...s, clusters: [cut] };
    const end = screen(front, cutTip);
    const start: [number, number] = [end[0] + 3, end[1] + 2];
    const out = run(
      lengthen,
      style,
      stroke([start, [start[0] + 30, start[1] + 70], [start[0] + 50, start[1] + 170]], 1),
      ctxFor(front),
    );
    const d = out.clusters[0]!;
    expect(d.points.length).toBeGreaterThan(n + 2);
    // the old points up to the one before the tip stay exactly
    for (const [i, p] of cut.points.slice(0, -1).entries()) expect(d.points[i]).toEqual(p);
    const ls = seg(d);
    for (const l of ls.slice(0, -1)) expect(Math.abs(l - 2)).toBeLessThan(1e-6);
    expect(ls[ls.length - 1]!).toBeLessThanOrEqual(2 + 1e-6);
    // the first new point takes over the tip's index, and its pin
    expect(d.pins).toEqual([n - 1]);
    expect(d.twist).toHaveLength(d.points.length);
    for (const p of d.points.slice(1)) expect(field.distance(...p)).toBeGreaterThan(OUTSIDE_MARGIN_CM - 0.01);
  });

  it('a stroke far from every end is refused', () => {
    const s = base();
    const c = s.clusters[0]!;
    const end = screen(front, c.points[c.points.length - 1]!);
    expect(
      refusal(
        lengthen,
        s,
        stroke(
          [
            [end[0] + LENGTHEN_PAST_PX + 10, end[1]],
            [end[0] + 100, end[1] + 100],
          ],
          1,
        ),
        ctxFor(front),
      ),
    ).toMatch(/cluster's end/);
  });
});
