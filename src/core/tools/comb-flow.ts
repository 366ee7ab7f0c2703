// The 3D comb (issue 11): the comb moves a control point across the view as the stroke says, and
// the depth of the move comes from the hair around it and from the head. Hair that lies on the
// head (within HEAD_HOLD_CM of it) is kept at its own distance from the head, searched along the
// ray through its new pixel, so combing from the front slides hair over the crown instead of
// lifting it off the head at the sides; hair farther out takes the depth slope of the
// neighbouring clusters flowing the same way (the paper's implant estimate, 4.1), and keeps its
// depth where none qualifies (the paper's comb). Between the two distances the two are blended.
import type { Cluster } from '../hair/cluster.ts';
import type { Vec3 } from '../math/vec3.ts';
import type { DistanceField } from '../surface/distance-field.ts';
import { type ProjectedCluster, projectCluster, weightedDepthSlope } from '../sketch/depth.ts';
import type { View } from '../sketch/screen.ts';
import { unproject } from '../view/camera.ts';

/** Hair this close to the head (cm) keeps its distance from the head when combed... */
export const HEAD_HOLD_CM = 2;
/** ...and hair this far out only follows its neighbours (cm); between, a blend. */
export const HEAD_RELEASE_CM = 4;
/** Newton steps along the ray, and the largest depth change one step may make (cm). */
const STEPS = 8;
const MAX_STEP_CM = 2;

/** What the 3D comb reads besides the stroke: the exact field, the other clusters, the falloff. */
export interface CombFlow {
  readonly field: DistanceField;
  readonly neighbours: readonly ProjectedCluster[];
  /** 0: every free point follows the comb fully (the paper); 1: the root end not at all, the tip fully. */
  readonly falloff: number;
}

/** The flow for combing `combed` under view v: every other cluster is a neighbour. */
export function combFlow(
  v: View,
  all: readonly Cluster[],
  combed: ReadonlySet<number>,
  field: DistanceField,
  falloff: number,
): CombFlow {
  const neighbours = all.filter((c) => !combed.has(c.id)).map((c) => projectCluster(v.cam, c, v.b));
  return { field, neighbours, falloff: Number.isFinite(falloff) ? Math.min(1, Math.max(0, falloff)) : 0 };
}

/** How much of the comb's push control point j of n gets: 1 - falloff at the root end, 1 at the tip. */
export const falloffWeight = (falloff: number, j: number, n: number): number =>
  n > 1 ? 1 - falloff + (falloff * j) / (n - 1) : 1;

/**
 * The view depth at pixel (x, y) where the field's distance is d0 (the point's own distance from
 * the head before the comb), found from `depth` along the ray; where the ray never comes that
 * close (the point was pushed past the head's outline), the depth of its closest approach.
 */
function depthAtDistance(v: View, field: DistanceField, x: number, y: number, depth: number, d0: number): number {
  let z = depth;
  let bestZ = z,
    bestErr = Infinity;
  const g = [0, 0, 0];
  // d(point)/d(depth) along the ray through (x, y)
  const a = unproject(v.cam, x, y, 1, v.b),
    o = unproject(v.cam, x, y, 0, v.b);
  const r: Vec3 = [a[0] - o[0], a[1] - o[1], a[2] - o[2]];
  for (let i = 0; i < STEPS; i++) {
    const p = unproject(v.cam, x, y, z, v.b);
    const d = field.gradient(p[0], p[1], p[2], g);
    const err = d - d0;
    if (Math.abs(err) < bestErr) {
      bestErr = Math.abs(err);
      bestZ = z;
    }
    if (Math.abs(err) < 1e-4) break;
    const slope = g[0]! * r[0] + g[1]! * r[1] + g[2]! * r[2];
    // grazing the head: step towards the closest approach (where the slope changes sign)
    let step = Math.abs(slope) > 0.05 ? -err / slope : err > 0 ? -Math.sign(slope) * MAX_STEP_CM : 0;
    step = Math.max(-MAX_STEP_CM, Math.min(MAX_STEP_CM, step));
    if (step === 0) break;
    z = Math.max(v.cam.near * 1.01, z + step);
  }
  return bestZ;
}

/**
 * Where original point p (projected at `depth`) goes when the comb moved its projection to
 * (x, y): the depth from the head and the neighbours as the file comment says.
 */
export function liftCombed(v: View, flow: CombFlow, p: Vec3, depth: number, from: P2Like, x: number, y: number): Vec3 {
  const d0 = flow.field.distance(p[0], p[1], p[2]);
  const dx = x - from.x,
    dy = y - from.y;
  let z = depth;
  const nb = weightedDepthSlope(p, dx, dy, flow.neighbours);
  if (nb) {
    const beta = Math.min(1, nb.weight);
    z = depth + beta * nb.slope * ((Math.hypot(dx, dy) * depth) / v.b.focal);
  }
  const h = Math.min(1, Math.max(0, (HEAD_RELEASE_CM - d0) / (HEAD_RELEASE_CM - HEAD_HOLD_CM)));
  if (h > 0) z = h * depthAtDistance(v, flow.field, x, y, depth, Math.max(0, d0)) + (1 - h) * z;
  return unproject(v.cam, x, y, Math.max(v.cam.near * 1.01, z), v.b);
}

/**
 * How far from the head a combed point may end up: hair that lay on the head (within
 * HEAD_HOLD_CM) stays within HEAD_HOLD_CM of it (a comb stroke that folds the hair back on itself
 * would otherwise open the fold away from the head); hair farther out is free.
 */
export const headCap = (flow: CombFlow, p: Vec3): number =>
  flow.field.distance(p[0], p[1], p[2]) <= HEAD_HOLD_CM ? HEAD_HOLD_CM : Infinity;

interface P2Like {
  readonly x: number;
  readonly y: number;
}
