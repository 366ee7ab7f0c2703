// Styling-tool figures. comb_ms: a 40-segment (30 px each) comb stroke at level 2 over 10
// clusters on the default head, from the stroke to regenerated strands of the clusters it moved
// (what the engine's StrandCache does after a change). copy_ms: one copy (a straight eraser drag
// from the front cluster to the forehead, level 1) and the copy's regenerated strands.
// comb3d_ms: the comb stroke with the 3D comb (issue 11). strand_cut_ms: a level-2 strand cut
// (issue 11) across the ten clusters, with their regenerated strands.
import { defaultSurface } from '../src/core/surface/default-heads.ts';
import { defaultCamera, project } from '../src/core/view/camera.ts';
import { makeCluster, type Cluster } from '../src/core/hair/cluster.ts';
import type { Hairstyle } from '../src/core/hair/hairstyle.ts';
import type { Vec3 } from '../src/core/math/vec3.ts';
import { combTool, combSegments } from '../src/core/tools/comb.ts';
import { copyTool } from '../src/core/tools/copy.ts';
import { cutTool } from '../src/core/tools/cut.ts';
import { Targets } from '../src/core/sketch/targets.ts';
import { generateClusterStrands } from '../src/core/strands/generate.ts';
import type { Stroke } from '../src/core/sketch/sample.ts';
import { keepOutside } from '../src/core/hair/curve.ts';
import { medianMs } from './util.ts';
import { NEWEST_PROFILE } from '../src/core/profile/profile.ts';
import { recognize } from '../src/core/sketch/gestures/recognize.ts';

export async function run(): Promise<Record<string, number>> {
  const { surface, field } = defaultSurface('first');
  // Ten clusters out of the head's right side at one height, one behind the other as seen from
  // the front, so the ray through one pixel crosses all of them (level 2).
  const y0 = 8;
  const clusters: Cluster[] = [];
  for (let i = 0; i < 10; i++) {
    const z = -4 + i * 0.9;
    const hit = surface.raycast([60, y0, z], [-1, 0, 0]);
    if (!hit) throw new Error('bench: no head at the side');
    const pts: Vec3[] = [];
    for (let k = 0; k < 10; k++) pts.push([hit.point[0] + 2 * k, y0, z]);
    clusters.push(makeCluster({ id: i + 1, points: keepOutside(pts, field), rootNormal: hit.normal, density: 0.5 }));
  }
  const style: Hairstyle = { surface: { kind: 'default-head' }, clusters, nextId: 11 };
  const camera = { ...defaultCamera(1024, 768), eye: [0, y0, 62] as Vec3, target: [0, y0, 0] as Vec3 };
  const ctx = { camera, surface, field, activeColour: [0.2, 0.1, 0.05] as const, gesture: 'smooth' as const };
  // The stroke starts on the clusters 8 cm out and winds down and back: 40 segments of 30 px.
  const s0 = project(camera, [clusters[9]!.points[4]![0], y0, 0]);
  const path: [number, number][] = [];
  for (let i = 0; i <= 1200; i += 3) {
    const a = i / 1200;
    path.push([s0.x + 120 * Math.sin(a * 2 * Math.PI) + 60 * a, s0.y + 250 * Math.sin(a * 3 * Math.PI)]);
  }
  const stroke: Stroke = {
    samples: path.map(([x, y], k) => ({ x, y, pressure: 0.5, pointerType: 'pen', eraser: false, t: k * 4 })),
    eraser: false,
    level: 2,
  };
  const segs = combSegments(path.map((p) => p as readonly [number, number]));
  // the targets stage is part of what a stroke costs: made afresh on every run, as the engine does
  const targetsOf = () => new Targets(style, camera, surface, path[0]![0], path[0]![1], 2, NEWEST_PROFILE);
  const reached = targetsOf().onRay.length;
  if (reached !== 10) throw new Error(`bench: the comb should reach 10 clusters, reaches ${reached}`);
  if (segs.length < 40) throw new Error(`bench: ${segs.length} comb segments`);
  let moved = 0;
  const comb_ms = await medianMs(
    () => {
      const out = combTool.apply(style, stroke, targetsOf(), ctx).style;
      moved = 0;
      out.clusters.forEach((c, i) => {
        if (c !== style.clusters[i]) {
          generateClusterStrands(c, field);
          moved++;
        }
      });
    },
    21,
    3,
  );
  if (moved !== 10) throw new Error(`bench: the comb moved ${moved} clusters, not 10`);
  // the same stroke with the 3D comb (new work's falloff): depth from the head and the neighbours
  const ctx3d = { ...ctx, comb: { falloff: 0.5 } };
  const comb3d_ms = await medianMs(
    () => {
      const out = combTool.apply(style, stroke, targetsOf(), ctx3d).style;
      out.clusters.forEach((c, i) => {
        if (c !== style.clusters[i]) generateClusterStrands(c, field);
      });
    },
    21,
    3,
  );
  // strand cuts: a level-2 eraser stroke across all ten clusters, 6 cm out, with their regenerated strands
  const c0 = project(camera, clusters[0]!.points[3]!);
  const cutStroke: Stroke = {
    samples: Array.from({ length: 31 }, (_, i) => ({
      x: c0.x + 10 + i,
      y: c0.y - 60 + 4 * i,
      pressure: 0.5,
      pointerType: 'pen',
      eraser: true,
      t: i * 8,
    })),
    eraser: true,
    level: 2,
  };
  const cutCtx = { ...ctx, strandCuts: true };
  let cutN = 0;
  const strand_cut_ms = await medianMs(
    () => {
      const t = new Targets(
        style,
        camera,
        surface,
        cutStroke.samples[0]!.x,
        cutStroke.samples[0]!.y,
        2,
        NEWEST_PROFILE,
      );
      const out = cutTool.apply(style, cutStroke, t, cutCtx).style;
      cutN = 0;
      out.clusters.forEach((c, i) => {
        if (c !== style.clusters[i]) {
          generateClusterStrands(c, field);
          cutN++;
        }
      });
    },
    11,
    2,
  );
  if (cutN < 5) throw new Error(`bench: the strand cut cut ${cutN} clusters`);
  const a = project(camera, clusters[9]!.points[3]!),
    b = project(camera, [0, y0 + 4, 0]);
  const copyStroke: Stroke = {
    samples: Array.from({ length: 21 }, (_, i) => ({
      x: a.x + ((b.x - a.x) * i) / 20,
      y: a.y + ((b.y - a.y) * i) / 20,
      pressure: 0.2,
      pointerType: 'pen',
      eraser: true,
      t: i * 8,
    })),
    eraser: true,
    level: 1,
  };
  let copies = 0;
  const copy_ms = await medianMs(
    () => {
      const t = new Targets(style, camera, surface, a.x, a.y, 1, NEWEST_PROFILE);
      const out = copyTool.apply(style, copyStroke, t, { ...ctx, gesture: recognize(copyStroke, 'hooks-off') }).style;
      copies = out.clusters.length - style.clusters.length;
      generateClusterStrands(out.clusters[out.clusters.length - 1]!, field);
    },
    21,
    3,
  );
  if (copies !== 1) throw new Error(`bench: the copy stroke made ${copies} copies, not 1`);
  return { comb_ms, comb3d_ms, copy_ms, strand_cut_ms };
}
