// Combing and curling (paper, 4.5): the stroke, resampled to rho = 30 px segments, acts as a
// chain of forces in the image plane. Segment i (start q_i, unit direction v_i, length L_i <= rho)
// moves every free control point whose projection p_j lies within rho of q_i by
// w * L_i * v_i with w = 1 - d/rho: a point right at q_i travels the whole segment, so hair
// follows the comb, and the hair past a pushed point is carried with it. (The paper writes "w v_i"; taken literally in pixels that is at most 1 px
// per segment, which does not visibly move hair, so the push is scaled by the segment length.)
// Moved points are back-projected at their own original depth, then the curve is relaxed
// (hair/curve.ts: 2 cm segments, no bends over 60 degrees, outside the head; points before the
// first one the comb reached are held) and its strands regenerate.
// Pins (4.6): nothing between two pins moves, the root counting as one, so only points past
// the last pin are free; relaxation never moves a pinned point.
import type { Cluster } from '../hair/hairstyle.ts';
import { mapClusters } from '../hair/hairstyle.ts';
import { withChanges } from '../hair/cluster.ts';
import { COMB_SEGMENT_PX, SEGMENT_CM } from '../hair/constants.ts';
import type { Vec3 } from '../math/vec3.ts';
import { addScaled, distance, normalize, scale, sub } from '../math/vec3.ts';
import { relax } from '../hair/curve.ts';
import { unproject } from '../view/camera.ts';
import { pointsOf, resample2d, type P2 } from '../sketch/gestures/geometry.ts';
import type { DistanceField } from '../surface/distance-field.ts';
import { projectPoints, type View, viewOf } from '../sketch/screen.ts';
import { type CombFlow, combFlow, falloffWeight, HEAD_RELEASE_CM, headCap, liftCombed } from './comb-flow.ts';
import { defineTool, unchanged } from './tool.ts';

/** The comb's segments: start, unit direction and length in pixels. */
export interface CombSegment {
  readonly x: number;
  readonly y: number;
  readonly dx: number;
  readonly dy: number;
  readonly length: number;
}

export function combSegments(pts: readonly P2[], rho = COMB_SEGMENT_PX): CombSegment[] {
  const q = resample2d(pts, rho, true);
  const out: CombSegment[] = [];
  for (let i = 0; i + 1 < q.length; i++) {
    const a = q[i]!,
      b = q[i + 1]!;
    const length = Math.hypot(b[0] - a[0], b[1] - a[1]);
    if (!(length > 1e-9)) continue;
    out.push({ x: a[0], y: a[1], dx: (b[0] - a[0]) / length, dy: (b[1] - a[1]) / length, length });
  }
  return out;
}

/** Relaxation keeps combed points at least this far outside the head (cm). */
export const COMB_MARGIN_CM = 0.1;
/** Bends sharper than this between consecutive segments are opened up (degrees); curls keep up to this. */
export const MAX_BEND_DEG = 60;
/** Smoothing iterations after a comb: few, so that a curl drawn with the comb survives. */
export const COMB_RELAX_ITERATIONS = 4;

/**
 * The last word on the free points (after `hold`): each is put at its segment's exact length
 * from the one before, along its direction, and if that is inside the head (or closer than
 * COMB_MARGIN_CM) it is pushed out along the field's gradient and put back on that sphere
 * (relaxation pushes out last, which can stretch segments; this keeps both constraints).
 */
function settle(
  points: readonly Vec3[],
  hold: number,
  lengthOf: (j: number) => number,
  field: DistanceField,
  cap?: readonly number[],
): Vec3[] {
  const p = points.slice();
  const g = [0, 0, 0];
  for (let j = hold + 1; j < p.length; j++) {
    const a = p[j - 1]!,
      len = lengthOf(j);
    let dir = normalize(sub(p[j]!, a));
    if (dir[0] === 0 && dir[1] === 0 && dir[2] === 0) dir = normalize(sub(a, p[j - 2] ?? addScaled(a, [0, 1, 0], 1)));
    let q = addScaled(a, dir, len);
    // the 3D comb: hair that lay on the head is drawn back to within its cap of it (on the same sphere)
    const most = cap?.[j] ?? Infinity;
    for (let k = 0; k < 4 && most < Infinity; k++) {
      const d = field.gradient(q[0], q[1], q[2], g);
      if (!(d > most)) break;
      q = addScaled(a, normalize(sub(addScaled(q, [g[0]!, g[1]!, g[2]!], most - d), a)), len);
    }
    for (let k = 0; k < 6; k++) {
      const d = field.gradient(q[0], q[1], q[2], g);
      if (!(d < COMB_MARGIN_CM)) break;
      const out = normalize(sub(addScaled(q, [g[0]!, g[1]!, g[2]!], COMB_MARGIN_CM - d + 1e-4), a));
      q = addScaled(a, out, len);
    }
    if (field.distance(q[0], q[1], q[2]) < 0) {
      // Still inside (the segment points deep into the head): turn it towards the outward
      // direction at its start until it is out.
      field.gradient(a[0], a[1], a[2], g);
      const n: Vec3 = [g[0]!, g[1]!, g[2]!];
      for (const t of [0.25, 0.5, 0.75, 1]) {
        q = addScaled(a, normalize(addScaled(scale(dir, 1 - t), n, t)), len);
        if (field.distance(q[0], q[1], q[2]) >= COMB_MARGIN_CM) break;
      }
    }
    const d = field.gradient(q[0], q[1], q[2], g);
    // Still inside after that (a crease of the surface): outside wins over the exact length.
    if (d < 0) q = addScaled(q, [g[0]!, g[1]!, g[2]!], COMB_MARGIN_CM - d);
    p[j] = q;
  }
  return p;
}

/**
 * The field as relaxation needs it: where it has a bounding box (the grid field), a point
 * outside the box is outside the surface by at least its distance to the box, so beyond the
 * margin that lower bound is returned instead of an exact (slow, BVH) query: relaxation only
 * asks "is it within the margin?" there.
 */
export function boundedField(field: DistanceField, beyond = COMB_MARGIN_CM): DistanceField {
  const b = (field as { bounds?: { min: Vec3; max: Vec3 } }).bounds;
  if (!b) return field;
  const box = (x: number, y: number, z: number, out: Float64Array | number[] | null): number => {
    const dx = x < b.min[0] ? x - b.min[0] : x > b.max[0] ? x - b.max[0] : 0;
    const dy = y < b.min[1] ? y - b.min[1] : y > b.max[1] ? y - b.max[1] : 0;
    const dz = z < b.min[2] ? z - b.min[2] : z > b.max[2] ? z - b.max[2] : 0;
    const d = Math.sqrt(dx * dx + dy * dy + dz * dz);
    if (out && d > 0) {
      out[0] = dx / d;
      out[1] = dy / d;
      out[2] = dz / d;
    }
    return d;
  };
  return {
    distance: (x, y, z) => {
      const d = box(x, y, z, null);
      return d >= beyond ? d : field.distance(x, y, z);
    },
    gradient: (x, y, z, out) => {
      const d = box(x, y, z, out);
      return d >= beyond ? d : field.gradient(x, y, z, out);
    },
  };
}

/** Index of the last control point that may not move: the root (0) or the outermost pin. */
export const lastFixed = (c: Cluster): number => (c.pins.length ? c.pins[c.pins.length - 1]! : 0);

/** c combed by the segments under view v; the same object when nothing moved. */
export function combCluster(
  c: Cluster,
  segs: readonly CombSegment[],
  v: View,
  exact: DistanceField,
  rho = COMB_SEGMENT_PX,
  flow?: CombFlow,
): Cluster {
  const field = boundedField(exact);
  const fixed = lastFixed(c);
  const n = c.points.length;
  if (fixed >= n - 1) return c;
  const P = projectPoints(v, c.points);
  const xs = P.map((p) => p.x),
    ys = P.map((p) => p.y);
  let moved = false;
  for (const s of segs) {
    // The hair past a pushed point is dragged along with it: a point the segment does not reach
    // itself takes the push of the point before it (relaxation then restores the lengths).
    let carryX = 0,
      carryY = 0;
    for (let j = fixed + 1; j < n; j++) {
      if (P[j]!.depth <= v.cam.near) {
        carryX = carryY = 0;
        continue;
      }
      const d = Math.hypot(xs[j]! - s.x, ys[j]! - s.y);
      if (d < rho) {
        const w = 1 - d / rho;
        carryX = w * s.length * s.dx;
        carryY = w * s.length * s.dy;
      }
      if (carryX === 0 && carryY === 0) continue;
      const f = flow ? falloffWeight(flow.falloff, j, n) : 1;
      xs[j] = xs[j]! + carryX * f;
      ys[j] = ys[j]! + carryY * f;
      moved = true;
    }
  }
  if (!moved) return c;
  // Points before the first one the comb reached stay exactly where they were.
  let first = fixed + 1;
  while (first < n && xs[first] === P[first]!.x && ys[first] === P[first]!.y) first++;
  const hold = Math.max(fixed, first - 1);
  const pushed: Vec3[] = c.points.map((p, j) =>
    j < first || P[j]!.depth <= v.cam.near
      ? p
      : flow
        ? liftCombed(v, flow, p, P[j]!.depth, P[j]!, xs[j]!, ys[j]!)
        : unproject(v.cam, xs[j]!, ys[j]!, P[j]!.depth, v.b),
  );
  const held = Array.from({ length: hold + 1 }, (_, i) => i);
  const relaxed = relax(pushed, held, field, {
    segment: SEGMENT_CM,
    maxAngleDeg: MAX_BEND_DEG,
    iterations: COMB_RELAX_ITERATIONS,
    margin: COMB_MARGIN_CM,
  });
  // A cut tip is shorter than 2 cm and keeps its length; every other free segment is 2 cm.
  const tipLen = Math.min(SEGMENT_CM, distance(c.points[n - 1]!, c.points[n - 2]!));
  const cap = flow ? c.points.map((p) => headCap(flow, p)) : undefined;
  const points = settle(relaxed, hold, (j) => (j === n - 1 ? tipLen : SEGMENT_CM), field, cap);
  return withChanges(c, { points });
}

export const combTool = defineTool({
  name: 'comb',
  when: [
    {
      gestures: ['smooth', 'straight'],
      end: 'tip',
      levels: [1, 2],
      startsOn: 'hair',
      says: 'tip, level 1-2, smooth stroke: comb or curl (1 the closest cluster, 2 all on the ray)',
    },
  ],
  cursor: (t) => (t.under.has('cluster') ? 'style' : 'default'),
  apply(style, stroke, targets, ctx) {
    const pts = pointsOf(stroke);
    if (pts.length < 2 || style.clusters.length === 0 || stroke.level === 3) return unchanged(style);
    const segs = combSegments(pts);
    if (segs.length === 0) return unchanged(style);
    // level 1: the closest cluster, or the nearest within the comb's reach; level 2: all on the ray
    const picked = stroke.level === 1 ? [targets.combTarget()].filter((c) => c !== null) : targets.onRay;
    if (picked.length === 0) return unchanged(style);
    const ids = new Set(picked.map((c) => c.id));
    const v = viewOf(ctx.camera);
    // the 3D comb (session setting `comb`): depth from the head and the neighbours, and the falloff
    // (the field as the flow reads it: past HEAD_RELEASE_CM outside its box only "far" matters)
    const near = ctx.comb ? boundedField(ctx.field, HEAD_RELEASE_CM + 1) : ctx.field;
    const flow = ctx.comb ? combFlow(v, style.clusters, ids, near, ctx.comb.falloff) : undefined;
    return {
      style: mapClusters(style, (c) =>
        ids.has(c.id) ? combCluster(c, segs, v, ctx.field, COMB_SEGMENT_PX, flow) : undefined,
      ),
    };
  },
});
