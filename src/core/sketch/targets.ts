// What a stroke acts on (paper, Section 4), computed in one place from the hairstyle before the
// stroke, the view it was drawn in, its start and its level. The grammar reads `under`; the
// chosen tool reads the rest. Both read the same object, so they cannot disagree about what
// lies under the pen. Start facts are computed once, on first use; facts that depend on the
// whole stroke (a circle's inside, where a cut crosses) are computed when a tool asks.
import type { Profile } from '../profile/profile.ts';
import type { Cluster, Hairstyle } from '../hair/hairstyle.ts';
import { fillOn, findCluster } from '../hair/hairstyle.ts';
import type { FillGroup } from '../strands/fill.ts';
import { COLOUR_WHEEL_RADIUS_PX, COMB_SEGMENT_PX } from '../hair/constants.ts';
import type { Vec3 } from '../math/vec3.ts';
import { addScaled, distance, dot, sub } from '../math/vec3.ts';
import type { Camera } from '../view/camera.ts';
import type { Surface, SurfaceHit } from '../surface/surface.ts';
import type { P2 } from './gestures/geometry.ts';
import type { Level } from './pressure.ts';
import { fillNear } from './fill-screen.ts';
import { clustersOnRay, geometryNear, nearestClusterEnd, pickCluster, pickSurface } from './picking.ts';
import {
  closestOnSegment,
  headDepth,
  hitCurve,
  inFront,
  pixelRadius,
  projectPoints,
  rootVisible,
  type ScreenPoint,
  surfaceAt,
  type View,
  viewOf,
} from './screen.ts';

/** A lengthening stroke must start within this many pixels of a cluster's projected end... */
export const LENGTHEN_RADIUS_PX = 16;
/** ...or, where the end reaches past (picking 4), this many beyond it, on from its last segment. */
export const LENGTHEN_PAST_PX = 30;
/**
 * How "no hair or head within 30 px" (the colour wheel's clearance, paper 4.7) is measured, as
 * the session profile says: from a cluster's control curve, or from the hair as drawn, its
 * silhouette (`silhouettePicking`), so a stroke that starts on the edge of a lock acts on the
 * lock; and whether fill strands count as hair (`fillIsHair`, with fill on): a stroke that starts
 * on fill far from any cluster is then on hair, not on nothing.
 */
export type PickingRules = Pick<Profile, 'silhouettePicking' | 'fillIsHair'> &
  Partial<Pick<Profile, 'eraserSkipsWheel' | 'endReachesPast'>>;

const NOTHING_KNOWN: ReadonlySet<Under> = new Set();

/** The fill strands of a hairstyle (the hair scene's), for fillIsHair. */
export type FillOf = (style: Hairstyle) => ReadonlyMap<number, FillGroup>;

/** A tap this close to a pin (or within the cluster's projected radius, if larger) hits the pin. */
export const PIN_HIT_PX = 8;

/**
 * What lies under a stroke's start, for the grammar (several can hold at once): 'cluster-end'
 * within LENGTHEN_RADIUS_PX of a cluster's projected end, 'cluster' on a cluster (level-1 pick),
 * 'surface' on the model, 'nothing' when no hair or model lies within 30 px (paper, 4.7).
 */
export type Under = 'cluster-end' | 'cluster' | 'surface' | 'nothing';

/** Where an eraser stroke crosses a cluster's projected control curve. */
export interface CutPoint {
  /** Index of the control segment crossed (points[k] to points[k + 1]). */
  readonly k: number;
  /** Parameter along that segment in 3D (perspective-correct), 0..1. */
  readonly t: number;
  readonly depth: number;
  readonly x: number;
  readonly y: number;
}

export interface PinHit {
  readonly cluster: Cluster;
  readonly index: number;
  readonly dist: number;
}

/** Parameters (a along p0-p1, b along q0-q1) where two 2D segments cross, or null. */
function segmentCross(p0: P2, p1: P2, q0: ScreenPoint, q1: ScreenPoint): { a: number; b: number } | null {
  const rx = p1[0] - p0[0],
    ry = p1[1] - p0[1],
    sx = q1.x - q0.x,
    sy = q1.y - q0.y;
  const den = rx * sy - ry * sx;
  if (Math.abs(den) < 1e-12) return null;
  const qpx = q0.x - p0[0],
    qpy = q0.y - p0[1];
  const a = (qpx * sy - qpy * sx) / den;
  const b = (qpx * ry - qpy * rx) / den;
  return a >= 0 && a <= 1 && b >= 0 && b <= 1 ? { a, b } : null;
}

/**
 * The crossing of the stroke with c's projected control curve nearest the root, counting only
 * crossings the stroke reaches from outside the silhouette and leaves to outside it again,
 * and (when `surface` is given) that lie in front of the head. Null when there is none.
 */
export function cutCrossing(v: View, c: Cluster, pts: readonly P2[], surface?: Surface): CutPoint | null {
  const P = projectPoints(v, c.points);
  const outside = pts.map((p) => hitCurve(v, c, P, p[0], p[1]) === null);
  let best: CutPoint | null = null;
  for (let s = 0; s + 1 < pts.length; s++) {
    for (let k = 0; k + 1 < P.length; k++) {
      const a = P[k]!,
        b = P[k + 1]!;
      if (a.depth <= v.cam.near || b.depth <= v.cam.near) continue;
      if (best && k > best.k) break;
      const hit = segmentCross(pts[s]!, pts[s + 1]!, a, b);
      if (!hit) continue;
      // The stroke must come from outside the cluster and go on to outside it.
      if (!outside.slice(0, s + 1).includes(true) || !outside.slice(s + 1).includes(true)) continue;
      const f = hit.b;
      // Screen parameter f on a projected segment -> 3D parameter (perspective division).
      const t = (f * a.depth) / (f * a.depth + (1 - f) * b.depth);
      const depth = a.depth + (b.depth - a.depth) * t;
      const x = pts[s]![0] + (pts[s + 1]![0] - pts[s]![0]) * hit.a;
      const y = pts[s]![1] + (pts[s + 1]![1] - pts[s]![1]) * hit.a;
      if (surface && !inFront(depth, headDepth(v, surface, x, y), c.radius)) continue;
      if (!best || k < best.k || (k === best.k && t < best.t)) best = { k, t, depth, x, y };
    }
  }
  return best;
}

/** Distance from p to the 3D segment a-b. */
function distToSegment(p: Vec3, a: Vec3, b: Vec3): number {
  const ab = sub(b, a);
  const l2 = dot(ab, ab);
  const t = l2 > 1e-12 ? Math.min(1, Math.max(0, dot(sub(p, a), ab) / l2)) : 0;
  return distance(p, addScaled(a, ab, t));
}

export class Targets {
  readonly view: View;
  private memo: {
    surface?: SurfaceHit | null;
    closest?: Cluster | null;
    onRay?: readonly Cluster[];
    rootedUnder?: readonly Cluster[];
    end?: Cluster | null;
    under?: ReadonlySet<Under>;
  } = {};

  constructor(
    /** The hairstyle before the stroke. */
    readonly style: Hairstyle,
    /** The view the stroke was started in. */
    readonly camera: Camera,
    readonly model: Surface,
    /** The stroke's first sample (CSS px). */
    readonly x: number,
    readonly y: number,
    readonly level: Level,
    readonly picking: PickingRules,
    /** The fill strands, where they count as hair (fillIsHair); absent: clusters only. */
    readonly fill?: FillOf,
  ) {
    this.view = viewOf(camera);
  }

  /** Where the ray through the start meets the model, its normal towards the viewer. */
  get surface(): SurfaceHit | null {
    if (this.memo.surface === undefined) this.memo.surface = pickSurface(this.camera, this.model, this.x, this.y);
    return this.memo.surface;
  }

  /** Level 1: the closest cluster along the ray through the start (or just beside it on screen). */
  get closest(): Cluster | null {
    if (this.memo.closest === undefined) {
      const h = pickCluster(this.style, this.camera, this.x, this.y, this.model);
      this.memo.closest = h ? (findCluster(this.style, h.clusterId) ?? null) : null;
    }
    return this.memo.closest;
  }

  /** Level 2: every cluster the ray meets between the viewer and the model, front to back. */
  get onRay(): readonly Cluster[] {
    if (this.memo.onRay === undefined) {
      const maxT = this.surface ? this.surface.distance : Infinity;
      this.memo.onRay = clustersOnRay(this.style, this.camera, this.x, this.y, maxT)
        .map((h) => findCluster(this.style, h.clusterId))
        .filter((c): c is Cluster => c !== undefined);
    }
    return this.memo.onRay;
  }

  /** Level 3: the clusters whose footprint (root disc) holds the surface point under the start. */
  get rootedUnder(): readonly Cluster[] {
    if (this.memo.rootedUnder === undefined) {
      const s = this.surface;
      this.memo.rootedUnder = s ? this.style.clusters.filter((c) => distance(c.points[0]!, s.point) <= c.radius) : [];
    }
    return this.memo.rootedUnder;
  }

  /** The clusters of the stroke's level: the closest, all on the ray, or those rooted under the start. */
  get clusters(): readonly Cluster[] {
    return this.atLevel(this.level);
  }

  atLevel(level: Level): readonly Cluster[] {
    if (level === 3) return this.rootedUnder;
    if (level === 2) return this.onRay;
    return this.closest ? [this.closest] : [];
  }

  /** The cluster whose projected end lies within LENGTHEN_RADIUS_PX of the start (nearest). */
  get end(): Cluster | null {
    if (this.memo.end === undefined) {
      const past = this.picking.endReachesPast === true ? LENGTHEN_PAST_PX : LENGTHEN_RADIUS_PX;
      const e = nearestClusterEnd(this.style, this.camera, this.x, this.y, LENGTHEN_RADIUS_PX, past);
      this.memo.end = e ? (findCluster(this.style, e.clusterId) ?? null) : null;
    }
    return this.memo.end;
  }

  /** What lies under the start, for the grammar. */
  get under(): ReadonlySet<Under> {
    if (this.memo.under === undefined) {
      const under = new Set<Under>();
      const silhouette = this.picking.silhouettePicking;
      const r = COLOUR_WHEEL_RADIUS_PX;
      if (
        !geometryNear(this.style, this.camera, this.model, this.x, this.y, r, silhouette) &&
        !(
          this.picking.fillIsHair &&
          this.fill &&
          fillOn(this.style) &&
          fillNear(this.style, this.fill, this.camera, this.x, this.y, r)
        )
      )
        under.add('nothing');
      else {
        if (this.end) under.add('cluster-end');
        if (this.closest) under.add('cluster');
        if (this.surface) under.add('surface');
      }
      this.memo.under = under;
    }
    return this.memo.under;
  }

  /**
   * What lies under the start for a stroke of this pen end: for the eraser where it skips the
   * colour wheel (eraserSkipsWheel), empty space is not 'nothing' (no row for empty space takes
   * it), so the eraser's own tools read it and act on what it crosses.
   */
  underFor(end: 'tip' | 'eraser'): ReadonlySet<Under> {
    const under = this.under;
    return end === 'eraser' && this.picking.eraserSkipsWheel === true && under.has('nothing') ? NOTHING_KNOWN : under;
  }

  /**
   * The comb's level-1 target: the closest cluster, else the one whose projected control points
   * come nearest the start within reachPx (the comb's reach), in front of the head.
   */
  combTarget(reachPx = COMB_SEGMENT_PX): Cluster | null {
    if (this.closest) return this.closest;
    const v = this.view;
    const head = headDepth(v, this.model, this.x, this.y);
    let best: Cluster | null = null,
      bestD = reachPx;
    for (const c of this.style.clusters) {
      for (const p of projectPoints(v, c.points)) {
        if (p.depth <= v.cam.near || !inFront(p.depth, head, c.radius)) continue;
        const d = Math.hypot(p.x - this.x, p.y - this.y);
        if (d < bestD) {
          bestD = d;
          best = c;
        }
      }
    }
    return best;
  }

  /**
   * The cluster a circle centred at (cx, cy) acts on at level 1: the closest on the ray through
   * the centre, else the one whose projected curve comes nearest, inside the circle.
   */
  nearestToCentre(cx: number, cy: number, radiusPx: number): Cluster | null {
    const atCentre = new Targets(this.style, this.camera, this.model, cx, cy, 1, this.picking, this.fill).closest;
    if (atCentre) return atCentre;
    const v = this.view;
    let best: Cluster | null = null,
      bestD = radiusPx;
    for (const c of this.style.clusters) {
      const P = projectPoints(v, c.points);
      for (let i = 0; i + 1 < P.length; i++) {
        const a = P[i]!,
          b = P[i + 1]!;
        if (a.depth <= v.cam.near || b.depth <= v.cam.near) continue;
        const { dist, t } = closestOnSegment(cx, cy, a, b);
        if (dist >= bestD) continue;
        const x = a.x + (b.x - a.x) * t,
          y = a.y + (b.y - a.y) * t;
        if (!inFront(a.depth + (b.depth - a.depth) * t, headDepth(v, this.model, x, y), c.radius)) continue;
        bestD = dist;
        best = c;
      }
    }
    return best;
  }

  /**
   * Inside a circle: level 2 every cluster with a control point inside it in front of the head,
   * level 3 the clusters rooted in the visible scalp inside it.
   */
  insideCircle(cx: number, cy: number, radiusPx: number, level: 2 | 3): Cluster[] {
    const v = this.view;
    const out: Cluster[] = [];
    for (const c of this.style.clusters) {
      const P = projectPoints(v, c.points);
      if (level === 3) {
        const r = P[0]!;
        if (Math.hypot(r.x - cx, r.y - cy) <= radiusPx && rootVisible(v, this.model, c, r)) out.push(c);
        continue;
      }
      const inside = P.some(
        (p) =>
          p.depth > v.cam.near &&
          Math.hypot(p.x - cx, p.y - cy) <= radiusPx &&
          inFront(p.depth, headDepth(v, this.model, p.x, p.y), c.radius),
      );
      if (inside) out.push(c);
    }
    return out;
  }

  /**
   * Where the stroke cuts across clusters (in front of the head): at level 1 only the cluster
   * crossed closest to the viewer, at level 2 every one crossed.
   */
  crossings(pts: readonly P2[], level: 1 | 2): Map<number, CutPoint> {
    const cuts = new Map<number, CutPoint>();
    for (const c of this.style.clusters) {
      const at = cutCrossing(this.view, c, pts, this.model);
      if (at) cuts.set(c.id, at);
    }
    if (level === 1 && cuts.size > 1) {
      let front: number | null = null,
        depth = Infinity;
      for (const [id, at] of cuts)
        if (at.depth < depth) {
          depth = at.depth;
          front = id;
        }
      for (const id of [...cuts.keys()]) if (id !== front) cuts.delete(id);
    }
    return cuts;
  }

  /** Clusters whose root disc the stroke's trace on the surface passes over (gaps off the head break it). */
  rootsAlong(pts: readonly P2[]): Cluster[] {
    const hits = pts.map((p) => surfaceAt(this.view, this.model, p[0], p[1]));
    const pieces: [Vec3, Vec3][] = [];
    for (let i = 0; i < hits.length; i++) {
      const h = hits[i];
      if (!h) continue;
      pieces.push([h, hits[i + 1] ?? h]);
    }
    if (pieces.length === 0) return [];
    return this.style.clusters.filter((c) => pieces.some(([a, b]) => distToSegment(c.points[0]!, a, b) <= c.radius));
  }

  /** Visible pins within reach of the start, nearest first. */
  get pins(): PinHit[] {
    const v = this.view;
    const hits: PinHit[] = [];
    const head = headDepth(v, this.model, this.x, this.y);
    for (const c of this.style.clusters) {
      if (c.pins.length === 0) continue;
      const P = projectPoints(v, c.points);
      for (const i of c.pins) {
        const p = P[i]!;
        if (p.depth <= v.cam.near || !inFront(p.depth, head, c.radius)) continue;
        const d = Math.hypot(p.x - this.x, p.y - this.y);
        if (d <= Math.max(PIN_HIT_PX, pixelRadius(v, c.radius, p.depth))) hits.push({ cluster: c, index: i, dist: d });
      }
    }
    return hits.sort((a, b) => a.dist - b.dist);
  }
}
