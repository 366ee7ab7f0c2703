// Image-space geometry of strokes and clusters (paper, Sections 4.3-4.6 all work on the
// projection of control curves): projected curves, silhouette hits, what lies in front of the head.
import type { Cluster } from '../hair/hairstyle.ts';
import type { Vec3 } from '../math/vec3.ts';
import type { Basis, Camera } from '../view/camera.ts';
import { basis, pixelRay, project } from '../view/camera.ts';
import type { Surface } from '../surface/surface.ts';

export interface ScreenPoint {
  readonly x: number;
  readonly y: number;
  /** View depth in cm (positive in front of the eye). */
  readonly depth: number;
}

export interface View {
  readonly cam: Camera;
  readonly b: Basis;
}

export const viewOf = (cam: Camera): View => ({ cam, b: basis(cam) });

export const projectPoints = (v: View, pts: readonly Vec3[]): ScreenPoint[] => pts.map((p) => project(v.cam, p, v.b));

/** Radius in pixels of a world length `cm` seen at view depth `depth`. */
export const pixelRadius = (v: View, cm: number, depth: number): number => (cm * v.b.focal) / Math.max(depth, 1e-6);

/** Closest point of the 2D segment a-b to (x, y): distance and parameter t in [0, 1]. */
export function closestOnSegment(x: number, y: number, a: ScreenPoint, b: ScreenPoint): { dist: number; t: number } {
  const dx = b.x - a.x,
    dy = b.y - a.y;
  const l2 = dx * dx + dy * dy;
  const t = l2 > 1e-12 ? Math.min(1, Math.max(0, ((x - a.x) * dx + (y - a.y) * dy) / l2)) : 0;
  return { dist: Math.hypot(a.x + dx * t - x, a.y + dy * t - y), t };
}

export interface CurveHit {
  /** View depth of the curve where the pixel meets it. */
  readonly depth: number;
  /** Pixel distance from the projected control curve. */
  readonly dist: number;
  /** Pixel radius of the cluster there (its silhouette half-width). */
  readonly radiusPx: number;
}

/**
 * Where the pixel (x, y) falls on a cluster's silhouette (the projected cylinder around its
 * control polyline), front-most part first; null when it misses. Parts behind the eye are ignored.
 */
export function hitCurve(v: View, c: Cluster, pts: readonly ScreenPoint[], x: number, y: number): CurveHit | null {
  let best: CurveHit | null = null;
  for (let i = 0; i + 1 < pts.length; i++) {
    const a = pts[i]!,
      b = pts[i + 1]!;
    if (a.depth <= v.cam.near || b.depth <= v.cam.near) continue;
    const { dist, t } = closestOnSegment(x, y, a, b);
    const depth = a.depth + (b.depth - a.depth) * t;
    const radiusPx = pixelRadius(v, c.radius, depth);
    if (dist <= radiusPx && (!best || depth < best.depth)) best = { depth, dist, radiusPx };
  }
  return best;
}

/** View depth of the head along the ray through (x, y); Infinity where the ray misses it. */
export function headDepth(v: View, surface: Surface, x: number, y: number): number {
  const ray = pixelRay(v.cam, x, y, v.b);
  const hit = surface.raycast(ray.origin, ray.dir, v.cam.near);
  if (!hit) return Infinity;
  return hit.distance * (ray.dir[0] * v.b.forward[0] + ray.dir[1] * v.b.forward[1] + ray.dir[2] * v.b.forward[2]);
}

/** The surface point under the pixel, or null. */
export function surfaceAt(v: View, surface: Surface, x: number, y: number): Vec3 | null {
  const ray = pixelRay(v.cam, x, y, v.b);
  return surface.raycast(ray.origin, ray.dir, v.cam.near)?.point ?? null;
}

/** A point at view depth `depth` is in front of the head at that pixel (with slack `slack` cm). */
export const inFront = (depth: number, head: number, slack: number): boolean => depth <= head + slack;

/** Is the root of c visible on the surface (not hidden behind the head)? */
export function rootVisible(v: View, surface: Surface, c: Cluster, root: ScreenPoint): boolean {
  if (root.depth <= v.cam.near) return false;
  return inFront(root.depth, headDepth(v, surface, root.x, root.y), c.radius);
}

/** Index of the control point (never the root) whose projection is closest to (x, y). */
export function closestControlPoint(
  pts: readonly ScreenPoint[],
  x: number,
  y: number,
): { index: number; dist: number } {
  let index = 1,
    dist = Infinity;
  for (let j = 1; j < pts.length; j++) {
    const d = Math.hypot(pts[j]!.x - x, pts[j]!.y - y);
    if (d < dist) {
      dist = d;
      index = j;
    }
  }
  return { index, dist };
}
