// Where a cluster's root belongs: on its surface. Tools root clusters on it, and a file written
// by hairsketch keeps them there within its rounding; a root further off came from another mesh,
// a moved one, or an edit elsewhere. Opening such work moves each such cluster onto the surface
// (the whole curve, so its 2 cm segments, twist and pins stay) and says how many and how far;
// a root absurdly far off means the hair was not made on this surface, and it is refused.
import type { Vec3 } from '../math/vec3.ts';
import type { Cluster } from './cluster.ts';

/** A root this close to the surface is on it (a file's rounding, float arithmetic), cm. */
export const ROOT_SLACK_CM = 0.05;
/** A root further off than this is not this surface's hair: refused, cm. */
export const MAX_ROOT_OFFSET_CM = 10;

/** The closest surface point to p and how far it is. */
export type Closest = (p: Vec3) => { readonly point: Vec3; readonly distance: number };

export interface RootsOnSurface {
  /** The clusters, each moved one a new object (the others the same objects). */
  readonly clusters: readonly Cluster[];
  readonly moved: number;
  /** Smallest and largest distance of the moved roots, cm (0 when none moved). */
  readonly nearest: number;
  readonly farthest: number;
}

export class RootsOffSurface extends Error {}

/** The cluster (or curve) with every point moved by the offset that puts its root on `onto`. */
export function movedRoot<C extends { readonly points: readonly Vec3[] }>(c: C, onto: Vec3): C {
  const r = c.points[0]!;
  const d: Vec3 = [onto[0] - r[0], onto[1] - r[1], onto[2] - r[2]];
  const points = c.points.map(
    (p, i): Vec3 => (i === 0 ? [onto[0], onto[1], onto[2]] : [p[0] + d[0], p[1] + d[1], p[2] + d[2]]),
  );
  return { ...c, points };
}

/**
 * Every root more than ROOT_SLACK_CM off the surface moved onto it (see movedRoot); throws
 * RootsOffSurface naming the first root more than MAX_ROOT_OFFSET_CM off (`where(i)` says which).
 */
export function rootsOnSurface(
  clusters: readonly Cluster[],
  closest: Closest,
  where: (i: number) => string = (i) => `clusters[${i}]`,
): RootsOnSurface {
  let moved = 0,
    nearest = Infinity,
    farthest = 0;
  const out = clusters.map((c, i) => {
    const hit = closest(c.points[0]!);
    if (!(hit.distance > ROOT_SLACK_CM)) return c;
    if (!(hit.distance <= MAX_ROOT_OFFSET_CM))
      throw new RootsOffSurface(
        `${where(i)}: the root is ${cm(hit.distance)} from the surface (more than ${MAX_ROOT_OFFSET_CM} cm): this hair was not made on this surface`,
      );
    moved++;
    nearest = Math.min(nearest, hit.distance);
    farthest = Math.max(farthest, hit.distance);
    return movedRoot(c, hit.point);
  });
  return { clusters: moved ? out : clusters, moved, nearest: moved ? nearest : 0, farthest };
}

const cm = (d: number): string => `${d < 0.1 ? d.toFixed(3) : d.toFixed(2)} cm`;

/** What moving the roots did, for the person: how many and how far; null when nothing moved. */
export function rootsNote(r: RootsOnSurface): string | null {
  if (!r.moved) return null;
  const far = r.nearest === r.farthest ? cm(r.farthest) : `${cm(r.nearest)} to ${cm(r.farthest)}`;
  return r.moved === 1
    ? `1 cluster's root was ${far} off the surface: moved onto it`
    : `${r.moved} clusters' roots were ${far} off the surface: moved onto it`;
}
