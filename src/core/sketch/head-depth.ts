// Depth from the head itself (issue 10, part 1), for strokes the paper's estimate (4.1) has
// nothing to go on: a new curve over the head lies on a thin shell just outside the surface seen
// under the pen, and past the silhouette it carries on with the depth slope it left the head
// with, fading out, so a lock wraps a little way round and then falls in the view plane. Where
// neighbour clusters qualify, the paper's depth is blended in by how much weight they carry.
import type { Vec3 } from '../math/vec3.ts';
import type { Cluster } from '../hair/cluster.ts';
import type { Camera } from '../view/camera.ts';
import { basis, pixelRay, project, unproject } from '../view/camera.ts';
import type { Surface } from '../surface/surface.ts';
import { DEPTH_TAU_CM, projectCluster, weightedDepthSlope, type Pt2 } from './depth.ts';

/** How far outside the surface seen under the pen a head-following curve lies (cm). */
export const HEAD_SHELL_CM = 0.5;
/** Steepest depth slope (per cm across the view) a curve keeps when it leaves the silhouette. */
export const EXIT_SLOPE_MAX = 1;
/** What is left of that slope after each further segment past the silhouette. */
export const EXIT_SLOPE_DECAY = 0.5;
/** Neighbour weight at which the paper's estimate takes over completely from the head's. */
export const PAPER_FULL_WEIGHT = 1;

export interface FollowOptions {
  /** Depth slope the curve arrives with (lengthening: its last segment's); 0 for a new root. */
  readonly startSlope?: number;
}

/** View depth of the shell point over the surface seen through pixel (x, y), or null off the head. */
function shellDepth(cam: Camera, surface: Surface, x: number, y: number, b = basis(cam)): number | null {
  const ray = pixelRay(cam, x, y, b);
  const hit = surface.raycast(ray.origin, ray.dir, cam.near);
  if (!hit) return null;
  // a face seen from behind (an open mesh's inside) has its normal turned towards the viewer
  const n = hit.normal;
  const back = n[0] * ray.dir[0] + n[1] * ray.dir[1] + n[2] * ray.dir[2] > 0 ? -1 : 1;
  const p: Vec3 = [
    hit.point[0] + back * n[0] * HEAD_SHELL_CM,
    hit.point[1] + back * n[1] * HEAD_SHELL_CM,
    hit.point[2] + back * n[2] * HEAD_SHELL_CM,
  ];
  return project(cam, p, b).depth;
}

/**
 * Lifts a 2D polyline of equal segments into 3D like liftPolyline, but the depth of each new
 * point comes from the head where the paper's estimate has no neighbours (see the file comment);
 * poly[0] is where `start` projects and stays.
 */
export function liftFollowingHead(
  poly: readonly Pt2[],
  start: Vec3,
  cam: Camera,
  neighbours: readonly Cluster[],
  surface: Surface,
  opts: FollowOptions = {},
  tau = DEPTH_TAU_CM,
): Vec3[] {
  const b = basis(cam);
  const near = neighbours.map((c) => projectCluster(cam, c, b));
  const out: Vec3[] = [start];
  let z = project(cam, start, b).depth;
  let exitSlope = clampSlope(opts.startSlope ?? 0);
  for (let i = 1; i < poly.length; i++) {
    const p0 = poly[i - 1]!,
      p1 = poly[i]!;
    const dx = p1.x - p0.x,
      dy = p1.y - p0.y;
    const lenCm = (Math.hypot(dx, dy) * z) / b.focal;
    const shell = shellDepth(cam, surface, p1.x, p1.y, b);
    let zHead: number;
    if (shell !== null) {
      zHead = shell;
      if (lenCm > 1e-9) exitSlope = clampSlope((shell - z) / lenCm);
    } else {
      zHead = z + exitSlope * lenCm;
      exitSlope *= EXIT_SLOPE_DECAY;
    }
    const paper = weightedDepthSlope(out[i - 1]!, dx, dy, near, tau);
    let zNew = zHead;
    if (paper) {
      const beta = Math.min(1, paper.weight / PAPER_FULL_WEIGHT);
      zNew = beta * (z + paper.slope * lenCm) + (1 - beta) * zHead;
    }
    z = Math.max(cam.near * 1.01, zNew);
    out.push(unproject(cam, p1.x, p1.y, z, b));
  }
  return out;
}

const clampSlope = (s: number): number =>
  Number.isFinite(s) ? Math.max(-EXIT_SLOPE_MAX, Math.min(EXIT_SLOPE_MAX, s)) : 0;

/** Depth slope (per cm across the view) of a curve's last segment: what a lengthening carries on with. */
export function arrivingSlope(points: readonly Vec3[], cam: Camera): number {
  if (points.length < 2) return 0;
  const b = basis(cam);
  const a = project(cam, points[points.length - 2]!, b),
    c = project(cam, points[points.length - 1]!, b);
  const across = (Math.hypot(c.x - a.x, c.y - a.y) * c.depth) / b.focal;
  return across > 1e-9 ? clampSlope((c.depth - a.depth) / across) : 0;
}
