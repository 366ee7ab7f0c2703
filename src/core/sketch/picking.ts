// What a stroke acts on at each pressure level (paper, Section 4):
//   level 1: the cluster closest along the ray through the cursor,
//   level 2: every cluster the ray crosses between the viewer and the model,
//   level 3: the surface where the ray meets it.
// A cluster is hit where the ray enters its generalized cylinder: the control polyline swept
// by the cluster's radius (a chain of capsules). Thin or far-away clusters are also picked
// within a few pixels of their projected control curve (screen-space fallback).
import type { Vec3 } from '../math/vec3.ts';
import { addScaled, dot, normalize, sub } from '../math/vec3.ts';
import type { Cluster, Hairstyle } from '../hair/hairstyle.ts';
import type { Camera, Basis } from '../view/camera.ts';
import { basis, pixelRay, project } from '../view/camera.ts';
import type { Surface, SurfaceHit } from '../surface/surface.ts';
import type { Level } from './pressure.ts';

/** Screen-space fallback: a cluster whose projected control curve passes this close is picked. */
export const PICK_SCREEN_PX = 6;

export interface ClusterHit {
  readonly clusterId: number;
  /** Distance along the ray to where it enters the cylinder (for screen-space picks: to the curve). */
  readonly t: number;
  /** Index of the control segment hit (points[segment] -> points[segment + 1]). */
  readonly segment: number;
}

export interface Pick {
  readonly level: Level;
  /** Level 1: at most one cluster; level 2: front to back; level 3: none. */
  readonly clusters: readonly ClusterHit[];
  /** Where the ray meets the model (also computed at levels 1 and 2: it bounds them). */
  readonly surface: SurfaceHit | null;
}

/** Closest approach of the ray o + t*u (unit u, t >= 0) and the segment a -> b. */
function raySegment(o: Vec3, u: Vec3, a: Vec3, b: Vec3): { t: number; s: number; dist: number } {
  const v = sub(b, a);
  const vv = dot(v, v);
  const w = sub(o, a);
  const uv = dot(u, v),
    uw = dot(u, w),
    vw = dot(v, w);
  const den = vv - uv * uv;
  let s = den > 1e-12 ? (vv > 0 ? (vw - uv * uw) / den : 0) : 0;
  s = Math.min(1, Math.max(0, s));
  let t = 0;
  // alternate projections onto the ray and the segment (converges at once when unclamped)
  for (let k = 0; k < 3; k++) {
    t = Math.max(0, dot(sub(addScaled(a, v, s), o), u));
    s = vv > 0 ? Math.min(1, Math.max(0, dot(sub(addScaled(o, u, t), a), v) / vv)) : 0;
  }
  t = Math.max(0, dot(sub(addScaled(a, v, s), o), u));
  const p = addScaled(o, u, t),
    q = addScaled(a, v, s);
  return { t, s, dist: Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]) };
}

/** Where the ray (unit dir) first enters the cluster's generalized cylinder, or null. */
export function rayClusterHit(c: Cluster, origin: Vec3, dir: Vec3): { t: number; segment: number } | null {
  const u = normalize(dir);
  let best: { t: number; segment: number } | null = null;
  for (let i = 0; i + 1 < c.points.length; i++) {
    const h = raySegment(origin, u, c.points[i]!, c.points[i + 1]!);
    if (!(h.dist <= c.radius)) continue;
    const t = Math.max(0, h.t - Math.sqrt(c.radius * c.radius - h.dist * h.dist));
    if (!best || t < best.t) best = { t, segment: i };
  }
  return best;
}

/** The ray's hit with the model, its normal turned towards the viewer. */
export function pickSurface(
  cam: Camera,
  surface: Surface,
  x: number,
  y: number,
  b: Basis = basis(cam),
): SurfaceHit | null {
  if (!Number.isFinite(x) || !Number.isFinite(y)) return null;
  const ray = pixelRay(cam, x, y, b);
  const hit = surface.raycast(ray.origin, ray.dir, cam.near, cam.far);
  if (!hit) return null;
  const n = dot(hit.normal, ray.dir) > 0 ? ([-hit.normal[0], -hit.normal[1], -hit.normal[2]] as Vec3) : hit.normal;
  return { ...hit, normal: n };
}

/** Pixel distance from (x, y) to the cluster's projected control polyline, with the depth there. */
export function screenDistance(
  c: Cluster,
  cam: Camera,
  x: number,
  y: number,
  b: Basis = basis(cam),
): { px: number; segment: number; depth: number } {
  let best = { px: Infinity, segment: -1, depth: Infinity };
  let prev = project(cam, c.points[0]!, b);
  for (let i = 1; i < c.points.length; i++) {
    const cur = project(cam, c.points[i]!, b);
    if (prev.depth > cam.near && cur.depth > cam.near) {
      const ex = cur.x - prev.x,
        ey = cur.y - prev.y;
      const ll = ex * ex + ey * ey;
      const s = ll > 0 ? Math.min(1, Math.max(0, ((x - prev.x) * ex + (y - prev.y) * ey) / ll)) : 0;
      const px = Math.hypot(prev.x + ex * s - x, prev.y + ey * s - y);
      if (px < best.px) best = { px, segment: i - 1, depth: prev.depth + (cur.depth - prev.depth) * s };
    }
    prev = cur;
  }
  return best;
}

/** Every cluster the ray through (x, y) crosses before `maxT`, front to back. */
export function clustersOnRay(
  style: Hairstyle,
  cam: Camera,
  x: number,
  y: number,
  maxT = Infinity,
  b: Basis = basis(cam),
): ClusterHit[] {
  if (!Number.isFinite(x) || !Number.isFinite(y)) return [];
  const ray = pixelRay(cam, x, y, b);
  const hits: ClusterHit[] = [];
  for (const c of style.clusters) {
    const h = rayClusterHit(c, ray.origin, ray.dir);
    if (h && h.t < maxT) hits.push({ clusterId: c.id, t: h.t, segment: h.segment });
  }
  return hits.sort((p, q) => p.t - q.t || p.clusterId - q.clusterId);
}

/** Level 1: the closest cluster along the ray, else the nearest within PICK_SCREEN_PX on screen. */
export function pickCluster(
  style: Hairstyle,
  cam: Camera,
  x: number,
  y: number,
  surface: Surface | null,
  b: Basis = basis(cam),
): ClusterHit | null {
  if (!Number.isFinite(x) || !Number.isFinite(y)) return null;
  const hitS = surface ? pickSurface(cam, surface, x, y, b) : null;
  const maxT = hitS ? hitS.distance : Infinity;
  const onRay = clustersOnRay(style, cam, x, y, maxT, b);
  if (onRay.length > 0) return onRay[0]!;
  // fallback: near the projected curve, in front of the model (depth along the view axis)
  const ray = pixelRay(cam, x, y, b);
  const cosA = dot(ray.dir, b.forward);
  let best: { hit: ClusterHit; px: number } | null = null;
  for (const c of style.clusters) {
    const d = screenDistance(c, cam, x, y, b);
    if (!(d.px <= PICK_SCREEN_PX)) continue;
    const t = d.depth / Math.max(1e-6, cosA);
    if (t > maxT + c.radius) continue;
    if (!best || d.px < best.px || (d.px === best.px && t < best.hit.t))
      best = { hit: { clusterId: c.id, t, segment: d.segment }, px: d.px };
  }
  return best?.hit ?? null;
}

/** The targets of a stroke starting at (x, y) at a level. */
export function pick(style: Hairstyle, cam: Camera, surface: Surface | null, x: number, y: number, level: Level): Pick {
  const b = basis(cam);
  const hitS = surface ? pickSurface(cam, surface, x, y, b) : null;
  if (level === 3) return { level, clusters: [], surface: hitS };
  if (level === 2)
    return { level, clusters: clustersOnRay(style, cam, x, y, hitS ? hitS.distance : Infinity, b), surface: hitS };
  const one = pickCluster(style, cam, x, y, surface, b);
  return { level, clusters: one ? [one] : [], surface: hitS };
}

/** The cluster whose projected end (last control point) is nearest (x, y), within radiusPx. */
export function nearestClusterEnd(
  style: Hairstyle,
  cam: Camera,
  x: number,
  y: number,
  radiusPx: number,
  /** Farther than radiusPx but within this, an end counts where (x, y) lies past it: on from the last segment. */
  pastPx = radiusPx,
): { clusterId: number; px: number } | null {
  if (!Number.isFinite(x) || !Number.isFinite(y)) return null;
  const b = basis(cam);
  let best: { clusterId: number; px: number; depth: number } | null = null;
  for (const c of style.clusters) {
    const n = c.points.length;
    const p = project(cam, c.points[n - 1]!, b);
    if (p.depth <= cam.near) continue;
    const px = Math.hypot(p.x - x, p.y - y);
    if (px > Math.max(radiusPx, pastPx)) continue;
    if (px > radiusPx) {
      // past the end: the start lies ahead of the last segment's direction on screen
      const q = project(cam, c.points[n - 2] ?? c.points[n - 1]!, b);
      if (!((p.x - q.x) * (x - p.x) + (p.y - q.y) * (y - p.y) > 0)) continue;
    }
    if (!best || px < best.px || (px === best.px && p.depth < best.depth))
      best = { clusterId: c.id, px, depth: p.depth };
  }
  return best ? { clusterId: best.clusterId, px: best.px } : null;
}

const surfaceBounds = new WeakMap<Surface, { centre: Vec3; radius: number }>();
function boundsOf(surface: Surface): { centre: Vec3; radius: number } {
  let bs = surfaceBounds.get(surface);
  if (!bs) {
    const P = surface.mesh.positions;
    const lo: [number, number, number] = [Infinity, Infinity, Infinity],
      hi: [number, number, number] = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < P.length; i += 3)
      for (let k = 0; k < 3; k++) {
        lo[k] = Math.min(lo[k]!, P[i + k]!);
        hi[k] = Math.max(hi[k]!, P[i + k]!);
      }
    const centre: Vec3 = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2];
    bs = { centre, radius: Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) / 2 };
    surfaceBounds.set(surface, bs);
  }
  return bs;
}

/**
 * Whether any geometry (hair or model) lies within radiusPx of (x, y) on screen: the paper's
 * test for the colour wheel (4.7). The model is probed by rays on rings around the cursor.
 */
export function geometryNear(
  style: Hairstyle,
  cam: Camera,
  surface: Surface | null,
  x: number,
  y: number,
  radiusPx: number,
  /** Measure from the hair as drawn (the cluster's silhouette), not from its control curve. */
  silhouette = false,
): boolean {
  if (!Number.isFinite(x) || !Number.isFinite(y)) return false;
  const b = basis(cam);
  for (const c of style.clusters) {
    const d = screenDistance(c, cam, x, y, b);
    const halfWidth = silhouette && d.depth > 0 ? (c.radius * b.focal) / d.depth : 0;
    if (d.px - halfWidth <= radiusPx) return true;
  }
  if (!surface) return false;
  // quick reject: the projected bounding sphere of the model is far from the cursor
  const bs = boundsOf(surface);
  const pc = project(cam, bs.centre, b);
  if (pc.depth > bs.radius) {
    const rPx = (bs.radius * b.focal) / Math.sqrt(Math.max(1e-9, pc.depth * pc.depth - bs.radius * bs.radius));
    if (Math.hypot(pc.x - x, pc.y - y) > rPx + radiusPx) return false;
  }
  if (pickSurface(cam, surface, x, y, b)) return true;
  for (const ring of [radiusPx / 3, (2 * radiusPx) / 3, radiusPx]) {
    for (let k = 0; k < 12; k++) {
      const a = (k * Math.PI) / 6;
      if (pickSurface(cam, surface, x + ring * Math.cos(a), y + ring * Math.sin(a), b)) return true;
    }
  }
  return false;
}
