// Plain 2D polyline helpers for stroke analysis. Points are screen pixels, y down.
import type { Stroke } from '../sample.ts';

export type P2 = readonly [number, number];

/** The stroke's finite positions in order, without exact repeats of the previous point. */
export function pointsOf(stroke: Stroke | undefined): P2[] {
  const out: P2[] = [];
  const samples = stroke?.samples ?? [];
  for (const s of samples) {
    const x = s?.x;
    const y = s?.y;
    if (typeof x !== 'number' || typeof y !== 'number' || !Number.isFinite(x) || !Number.isFinite(y)) continue;
    const last = out[out.length - 1];
    if (last && last[0] === x && last[1] === y) continue;
    out.push([x, y]);
  }
  return out;
}

export function dist(a: P2, b: P2): number {
  return Math.hypot(b[0] - a[0], b[1] - a[1]);
}

export function pathLength(pts: readonly P2[]): number {
  let len = 0;
  for (let i = 1; i < pts.length; i++) len += dist(pts[i - 1], pts[i]);
  return len;
}

/** Arc length from the first point to each point (same length as pts). */
export function cumulativeLengths(pts: readonly P2[]): number[] {
  const out = new Array<number>(pts.length);
  let len = 0;
  for (let i = 0; i < pts.length; i++) {
    if (i > 0) len += dist(pts[i - 1], pts[i]);
    out[i] = len;
  }
  return out;
}

/**
 * Points at arc lengths 0, spacing, 2*spacing, ... along the path (the first point is kept).
 * The remainder shorter than one spacing is dropped unless keepEnd, which appends the last
 * point (the final segment is then shorter). A bad spacing returns a copy.
 */
export function resample2d(pts: readonly P2[], spacing: number, keepEnd = false): P2[] {
  if (pts.length === 0) return [];
  if (!(spacing > 0) || !Number.isFinite(spacing)) return pts.slice();
  const out: P2[] = [pts[0]];
  let need = spacing; // distance still to walk before the next output point
  for (let i = 1; i < pts.length; i++) {
    const a = pts[i - 1];
    const b = pts[i];
    const seg = dist(a, b);
    let used = 0;
    // The small tolerance keeps a point that lands exactly on the end despite rounding.
    while (seg - used >= need - spacing * 1e-9) {
      used += need;
      const t = Math.min(1, used / seg);
      out.push([a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t]);
      need = spacing;
    }
    need -= seg - used;
  }
  const last = pts[pts.length - 1];
  if (keepEnd && pts.length > 1 && dist(out[out.length - 1], last) > spacing * 1e-6) out.push(last);
  return out;
}

/**
 * Moving average over 2k+1 points; the window shrinks symmetrically near the ends, so the
 * first and last points stay where they are and the point count is unchanged.
 */
export function smooth2d(pts: readonly P2[], k: number): P2[] {
  const n = pts.length;
  const r0 = Math.max(0, Math.floor(Number.isFinite(k) ? k : 0));
  if (r0 === 0 || n < 3) return pts.slice();
  const sx = new Float64Array(n + 1);
  const sy = new Float64Array(n + 1);
  for (let i = 0; i < n; i++) {
    sx[i + 1] = sx[i] + pts[i][0];
    sy[i + 1] = sy[i] + pts[i][1];
  }
  const out: P2[] = new Array(n);
  for (let i = 0; i < n; i++) {
    const r = Math.min(r0, i, n - 1 - i);
    const w = 2 * r + 1;
    out[i] = [(sx[i + r + 1] - sx[i - r]) / w, (sy[i + r + 1] - sy[i - r]) / w];
  }
  return out;
}

export function centroid(pts: readonly P2[]): P2 {
  if (pts.length === 0) return [0, 0];
  let x = 0;
  let y = 0;
  for (const p of pts) {
    x += p[0];
    y += p[1];
  }
  return [x / pts.length, y / pts.length];
}

export interface Box {
  minX: number;
  minY: number;
  maxX: number;
  maxY: number;
}

export function bounds(pts: readonly P2[]): Box {
  const b = { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
  for (const p of pts) {
    if (p[0] < b.minX) b.minX = p[0];
    if (p[1] < b.minY) b.minY = p[1];
    if (p[0] > b.maxX) b.maxX = p[0];
    if (p[1] > b.maxY) b.maxY = p[1];
  }
  return b;
}

/** Bounding-box diagonal in px (0 for fewer than two points). */
export function extent(pts: readonly P2[]): number {
  if (pts.length < 2) return 0;
  const b = bounds(pts);
  return Math.hypot(b.maxX - b.minX, b.maxY - b.minY);
}

/** Most points a measuring path gets: a huge or wildly long stroke is sampled more coarsely. */
export const MAX_PATH_POINTS = 3000;

/** `spacing`, or coarser when the path would get more than MAX_PATH_POINTS points. */
export function boundedSpacing(pts: readonly P2[], spacing: number): number {
  return Math.max(spacing, pathLength(pts) / MAX_PATH_POINTS);
}

/**
 * Keeps a point only once it is at least `step` px from the last one kept (and always the
 * last point), so a pen resting in place does not leave a knot of jittered samples.
 */
export function decimate(pts: readonly P2[], stepPx: number): P2[] {
  if (pts.length < 3) return pts.slice();
  const out: P2[] = [pts[0]];
  for (let k = 1; k < pts.length - 1; k++) if (dist(pts[k], out[out.length - 1]) >= stepPx) out.push(pts[k]);
  const last = pts[pts.length - 1];
  if (out.length > 1 && dist(last, out[out.length - 1]) < stepPx) out[out.length - 1] = last;
  else out.push(last);
  return out;
}

/**
 * A noise-reduced copy for measuring shape: equal spacing (so slow, dense stretches do not
 * weigh more) and a light moving average (so pen jitter does not add turning or length).
 * Samples closer than 2 px to the previous one kept are dropped first (a resting pen, jitter
 * knots). spacing defaults to 1/120 of the stroke's extent, kept within 1..4 px; the
 * average spans about `span` px (default 3). At most about MAX_PATH_POINTS points come out.
 */
export function cleanPath(pts: readonly P2[], spacing?: number, span = 3): P2[] {
  if (pts.length < 2) return pts.slice();
  const s = spacing ?? Math.min(4, Math.max(1, extent(pts) / 120));
  const kept = decimate(pts, 2);
  const res = resample2d(kept, boundedSpacing(kept, s), true);
  const k = Math.max(1, Math.round(span / s));
  return smooth2d(res, k);
}
