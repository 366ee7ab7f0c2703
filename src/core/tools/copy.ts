// Copying clusters (asked for by all of the paper's artists, Section 6). An eraser tap on hair,
// then at once (350 ms, 12 px: a double tap's limits) a drag from there: the tap chose the
// clusters (level 1 the closest, level 2 all on the ray), the drag says where copies go.
// A straight drag puts one copy where it ends; any other drag stamps copies along its path on
// the head, one every cluster width, which is how a hairline is laid quickly.
// A copy is re-rooted on the head, its curve turned by the rotation that takes the source
// root's normal to the new root's (the shortest arc), pushed outside the head with exact 2 cm
// segments; it keeps radius, density, frizz, colour, twist and pins, and takes a new id and seed.
import type { Cluster, Hairstyle } from '../hair/hairstyle.ts';
import { makeCluster, withChanges } from '../hair/cluster.ts';
import { carriedLengths } from '../hair/strand-lengths.ts';
import { MAX_CONTROL_POINTS, SEGMENT_CM } from '../hair/constants.ts';
import type { Vec3 } from '../math/vec3.ts';
import { add, cross, distance, dot, length, perpendicular, rotateAbout, scale, sub } from '../math/vec3.ts';
import { finishCurve } from '../sketch/depth.ts';
import { pickSurface } from '../sketch/picking.ts';
import type { Stroke } from '../sketch/sample.ts';
import type { Surface } from '../surface/surface.ts';
import type { DistanceField } from '../surface/distance-field.ts';
import type { Camera } from '../view/camera.ts';
import { basis } from '../view/camera.ts';
import { finiteSamples } from './implant.ts';
import { defineTool, unchanged } from './tool.ts';

/** One stroke places at most this many copies (a whole hairline is about 40). */
export const MAX_COPIES_PER_STROKE = 64;

/** v turned by the shortest rotation that takes unit vector a to unit vector b. */
export function turnBetween(v: Vec3, a: Vec3, b: Vec3): Vec3 {
  const axis = cross(a, b);
  const s = length(axis),
    c = dot(a, b);
  if (s < 1e-9) return c > 0 ? v : rotateAbout(v, perpendicular(a), Math.PI);
  return rotateAbout(v, scale(axis, 1 / s), Math.atan2(s, c));
}

/** The surface points the stroke's samples see, in stroke order (misses dropped); `lastOnly`: just the last. */
function headPath(stroke: Stroke, cam: Camera, surface: Surface, lastOnly: boolean): Vec3[] {
  const b = basis(cam);
  const samples = finiteSamples(stroke.samples);
  if (lastOnly) samples.reverse();
  const out: Vec3[] = [];
  for (const s of samples) {
    const hit = pickSurface(cam, surface, s.x, s.y, b);
    if (hit) out.push(hit.point);
    if (lastOnly && out.length > 0) break;
  }
  return out;
}

/** Points `step` apart along the polyline (by 3D arc length), from `step` past its start. */
export function stampsAlong(path: readonly Vec3[], stepCm: number, max = MAX_COPIES_PER_STROKE): Vec3[] {
  const out: Vec3[] = [];
  let travelled = 0,
    next = stepCm;
  for (let i = 1; i < path.length && out.length < max; i++) {
    const a = path[i - 1]!,
      d = distance(a, path[i]!);
    while (travelled + d >= next && out.length < max) {
      const t = (next - travelled) / d;
      out.push(add(a, scale(sub(path[i]!, a), t)));
      next += stepCm;
    }
    travelled += d;
  }
  return out;
}

/** A copy of src rooted on the surface nearest `at`, turned with the surface, or null if it cannot be. */
export function copyTo(
  src: Cluster,
  at: Vec3,
  id: number,
  surface: Surface,
  field: DistanceField,
  turn?: { from: Vec3; to: Vec3 },
): Cluster | null {
  const hit = surface.closestPoint(at);
  const root = hit.point,
    from = turn?.from ?? src.rootNormal,
    to = turn?.to ?? hit.normal;
  const r0 = src.points[0]!;
  const moved = src.points.map((p) => add(root, turnBetween(sub(p, r0), from, to)));
  const points = finishCurve(moved, field, SEGMENT_CM).slice(0, MAX_CONTROL_POINTS);
  if (points.length < 2) return null;
  // makeCluster gives a new seed from the new id; the rest is the source's
  const copy = makeCluster({ ...src, id, points, rootNormal: turnBetween(src.rootNormal, from, to), seed: undefined });
  // a cut copy keeps its cut edge: its strands take the lengths of the source's strands rooted where they are
  if (!src.strandLengths) return copy;
  return withChanges(copy, { strandLengths: carriedLengths(src, copy, (v) => turnBetween(v as Vec3, from, to)) });
}

/** The group `sources` copied so that its first cluster roots at `at`; the others keep their places relative to it. */
function copyGroup(
  sources: readonly Cluster[],
  at: Vec3,
  firstId: number,
  surface: Surface,
  field: DistanceField,
): Cluster[] {
  const anchor = sources[0]!;
  const hit = surface.closestPoint(at);
  const turn = { from: anchor.rootNormal, to: hit.normal };
  const out: Cluster[] = [];
  for (const c of sources) {
    const offset = turnBetween(sub(c.points[0]!, anchor.points[0]!), turn.from, turn.to);
    const copy = copyTo(
      c,
      add(hit.point, offset),
      firstId + out.length,
      surface,
      field,
      c === anchor ? undefined : turn,
    );
    if (copy) out.push(copy);
  }
  return out;
}

export const copyTool = defineTool({
  name: 'copy',
  when: [
    {
      gestures: ['smooth', 'straight'],
      end: 'eraser',
      levels: [1, 2],
      after: 'tap',
      startsOn: 'hair',
      says: 'eraser, tap on hair and drag from it at once: copy (1 closest, 2 on the ray); a curve stamps a hairline',
    },
  ],
  cursor: 'implant',
  apply(style, stroke, targets, ctx) {
    const sources = targets.clusters;
    if (sources.length === 0) return unchanged(style, 'copy: tap on a cluster, then drag to where the copies go');
    const straight = ctx.gesture === 'straight';
    const path = headPath(stroke, ctx.camera, ctx.surface, straight);
    if (path.length === 0) return unchanged(style, 'copy: drag onto the head');
    const width = 2 * sources[0]!.radius;
    const places = straight ? path : stampsAlong(path, width);
    if (places.length === 0)
      return unchanged(style, `copy: drag at least one cluster width (${width.toFixed(1)} cm) over the head`);
    const added: Cluster[] = [];
    for (const at of places) added.push(...copyGroup(sources, at, style.nextId + added.length, ctx.surface, ctx.field));
    if (added.length === 0) return unchanged(style, 'copy: no copy fits there');
    const next: Hairstyle = { ...style, clusters: [...style.clusters, ...added], nextId: style.nextId + added.length };
    return { style: next };
  },
});
