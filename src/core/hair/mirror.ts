// Mirror (issue 10, part 3): a stroke's effect applied again across the head's mid-plane. A pure
// step from (style before the stroke, style after it) to the style with both sides: clusters the
// stroke made get a mirrored twin (unless they cross the plane: no doubles), clusters it removed
// lose theirs, and what it changed on a cluster is changed the same way on the cluster mirrored
// to it, field by field as CLUSTER_FIELDS says. The engine commits the result as one undo step.
import type { Vec3 } from '../math/vec3.ts';
import { carriedLengths } from './strand-lengths.ts';
import { CLUSTER_FIELDS, type Cluster, makeCluster, withChanges } from './cluster.ts';
import type { Hairstyle } from './hairstyle.ts';

export type MirrorAxis = 'x' | 'y' | 'z';

/** The plane: normal along `axis`, through `at` on that axis (cm). */
export interface MirrorPlane {
  readonly axis: MirrorAxis;
  readonly at: number;
}

/** The session profile's behaviours that decide what a mirrored edit carries (CLUSTER_FIELDS' onlyWith). */
export interface MirrorRules {
  /** A clump change goes to the partner (logs made before it leave the partner's clump). */
  readonly mirrorClump: boolean;
  /**
   * A new lock always gets its twin, even beside an existing pair (new work, whose implants never
   * replace a lock); before, a lock already where the twin would go stood in for it.
   */
  readonly implantAdds?: boolean;
}

/** The default head's mid-plane. */
export const DEFAULT_MIRROR: MirrorPlane = { axis: 'x', at: 0 };

const index = (a: MirrorAxis): 0 | 1 | 2 => (a === 'x' ? 0 : a === 'y' ? 1 : 2);

export function reflectPoint(p: Vec3, plane: MirrorPlane): Vec3 {
  const i = index(plane.axis);
  const q: [number, number, number] = [p[0], p[1], p[2]];
  q[i] = 2 * plane.at - p[i];
  return q;
}

export function reflectDirection(v: Vec3, plane: MirrorPlane): Vec3 {
  const i = index(plane.axis);
  const q: [number, number, number] = [v[0], v[1], v[2]];
  q[i] = -v[i];
  return q;
}

/** Distance of a point from the plane (cm). */
export const planeDistance = (p: Vec3, plane: MirrorPlane): number => Math.abs(p[index(plane.axis)] - plane.at);

/** A cluster crosses the plane when its footprint does: it is its own mirror image. */
const crosses = (c: Cluster, plane: MirrorPlane): boolean => planeDistance(c.points[0]!, plane) < c.radius;

/** The cluster (other than c) whose root is nearest to c's mirrored root, within its footprint. */
function partnerOf(c: Cluster, among: readonly Cluster[], plane: MirrorPlane): Cluster | undefined {
  const m = reflectPoint(c.points[0]!, plane);
  let best: Cluster | undefined,
    bestD = Infinity;
  for (const k of among) {
    if (k.id === c.id) continue;
    const r = k.points[0]!;
    const d = Math.hypot(r[0] - m[0], r[1] - m[1], r[2] - m[2]);
    if (d < k.radius && d < bestD) {
      best = k;
      bestD = d;
    }
  }
  return best;
}

/** The mirror image of c (id and seed given), field by field. */
function mirrored(c: Cluster, id: number, seed: number, plane: MirrorPlane): Cluster {
  const fields: Record<string, unknown> = { id };
  let lengths = false;
  for (const [key, rule] of Object.entries(CLUSTER_FIELDS) as [
    keyof typeof CLUSTER_FIELDS,
    (typeof CLUSTER_FIELDS)[keyof typeof CLUSTER_FIELDS],
  ][]) {
    const v = c[key];
    if (rule.twin === 'reflect') fields[key] = c.points.map((p) => reflectPoint(p, plane));
    else if (rule.twin === 'reflect-direction') fields[key] = reflectDirection(c.rootNormal, plane);
    else if (rule.twin === 'negate') fields[key] = c.twist.map(negate);
    else if (rule.twin === 'new') fields[key] = seed;
    else if (rule.twin === 'lengths') lengths = c.strandLengths !== undefined;
    else fields[key] = v;
  }
  const image = makeCluster(fields as Parameters<typeof makeCluster>[0]);
  return lengths ? withChanges(image, { strandLengths: mirroredLengths(c, image, plane) }) : image;
}

/** The strand lengths of c's mirror image `p`: the cut edge mirrored (see carriedLengths). */
const mirroredLengths = (c: Cluster, p: Cluster, plane: MirrorPlane): number[] | undefined =>
  carriedLengths(c, p, (v) => reflectDirection(v as Vec3, plane));

/** -t, but 0 stays 0 (not -0, which a project file would write as "-0"). */
const negate = (t: number): number => (t === 0 ? 0 : -t);

const sameList = (a: readonly number[], b: readonly number[]): boolean =>
  a.length === b.length && a.every((v, i) => v === b[i]);

/** Whether a field differs between two versions of a cluster (strand cuts: a new list is a change). */
function differs(key: keyof typeof CLUSTER_FIELDS, a: Cluster, b: Cluster): boolean {
  if (key === 'points') return a.points.length !== b.points.length || a.points.some((q, i) => q !== b.points[i]);
  if (key === 'strandLengths') return a.strandLengths !== b.strandLengths;
  const x = a[key],
    y = b[key];
  if (Array.isArray(x) && Array.isArray(y)) return !sameList(x as readonly number[], y as readonly number[]);
  return x !== y;
}

/** What changed from c0 to c1, mirrored, applied to the partner p, field by field (CLUSTER_FIELDS). */
function mirrorChange(c0: Cluster, c1: Cluster, p: Cluster, plane: MirrorPlane, rules: MirrorRules): Cluster {
  const changes: Record<string, unknown> = {};
  const pointsChanged = differs('points', c0, c1);
  for (const [key, rule] of Object.entries(CLUSTER_FIELDS) as [
    keyof typeof CLUSTER_FIELDS,
    (typeof CLUSTER_FIELDS)[keyof typeof CLUSTER_FIELDS],
  ][]) {
    if (rule.change === 'keep' || (rule.onlyWith && !rules[rule.onlyWith])) continue;
    if (!(differs(key, c0, c1) || (rule.withPoints && pointsChanged))) continue;
    // the partner's root stays exactly where it is (its reflection can differ in the last bit)
    if (rule.change === 'reflect')
      changes[key] = c1.points.map((q, i) => (i === 0 ? p.points[0]! : reflectPoint(q, plane)));
    else if (rule.change === 'negate') changes[key] = c1.twist.map(negate);
    else if (rule.change === 'lengths') changes[key] = mirroredLengths(c1, p, plane);
    else changes[key] = c1[key];
  }
  return Object.keys(changes).length === 0 ? p : withChanges(p, changes);
}

/**
 * The style after a stroke with its effect also applied mirrored across the plane. Returns
 * `after` itself when there is nothing to mirror.
 */
export function mirrorEffect(before: Hairstyle, after: Hairstyle, plane: MirrorPlane, rules: MirrorRules): Hairstyle {
  if (after === before) return after;
  const was = new Map(before.clusters.map((c) => [c.id, c]));
  const now = new Set(after.clusters.map((c) => c.id));
  const touched = after.clusters.filter((c) => was.get(c.id) !== c);
  const removed = before.clusters.filter((c) => !now.has(c.id));
  const replace = new Map<number, Cluster | null>(); // partner id -> new partner (null: remove)
  const twins: Cluster[] = [];
  let nextId = after.nextId;
  const touchedIds = new Set(touched.map((c) => c.id));
  for (const c of removed) {
    const p = partnerOf(c, before.clusters, plane);
    if (p && now.has(p.id) && !touchedIds.has(p.id) && !crosses(c, plane)) replace.set(p.id, null);
  }
  for (const c of touched) {
    const c0 = was.get(c.id);
    if (crosses(c, plane)) continue;
    if (!c0) {
      // a new cluster: a twin on the other side, unless one is already there
      const there = partnerOf(c, after.clusters, plane);
      if (!rules.implantAdds && there && !touchedIds.has(there.id) && !replace.has(there.id)) continue;
      const id = nextId++;
      twins.push(mirrored(c, id, Math.imul(id, 2654435761) >>> 0, plane));
      continue;
    }
    const p = partnerOf(c0, before.clusters, plane);
    // a partner the stroke changed itself (a stroke across both sides) keeps what it did
    if (!p || touchedIds.has(p.id) || !now.has(p.id)) continue;
    replace.set(p.id, mirrorChange(c0, c, p, plane, rules));
  }
  if (replace.size === 0 && twins.length === 0) return after;
  const clusters: Cluster[] = [];
  for (const c of after.clusters) {
    const r = replace.get(c.id);
    if (r === null) continue;
    clusters.push(r ?? c);
  }
  clusters.push(...twins);
  return { ...after, clusters, nextId };
}

/** A loaded mesh's mid-plane: across its width (x), through the middle of its bounds. */
export function midPlane(mesh: { readonly positions: Float32Array }, axis: MirrorAxis = 'x'): MirrorPlane {
  const i = index(axis);
  let lo = Infinity,
    hi = -Infinity;
  for (let k = i; k < mesh.positions.length; k += 3) {
    lo = Math.min(lo, mesh.positions[k]!);
    hi = Math.max(hi, mesh.positions[k]!);
  }
  return { axis, at: Number.isFinite(lo + hi) ? (lo + hi) / 2 : 0 };
}

const AXES: readonly MirrorAxis[] = ['x', 'y', 'z'];

/** The axis after `a` in the page's cycle x, y, z. */
export const nextAxis = (a: MirrorAxis): MirrorAxis => AXES[(AXES.indexOf(a) + 1) % AXES.length]!;

/**
 * The plane the page mirrors across for an axis: on the default head its mid-plane x = 0
 * exactly (the head is built symmetric), otherwise through the middle of the mesh's bounds.
 */
export function planeAlong(
  axis: MirrorAxis,
  mesh: { readonly positions: Float32Array },
  defaultHead: boolean,
): MirrorPlane {
  return defaultHead && axis === 'x' ? DEFAULT_MIRROR : midPlane(mesh, axis);
}
