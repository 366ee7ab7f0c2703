// Measurements of a drawn 2D stroke that the recognizer and the tools share.
// Points are screen pixels with y down, so a positive cross product turns clockwise as seen.
import type { Stroke } from '../sample.ts';
import {
  type P2,
  boundedSpacing,
  cumulativeLengths,
  centroid,
  decimate,
  dist,
  extent,
  pathLength,
  pointsOf,
  resample2d,
  smooth2d,
} from './geometry.ts';

/** A tap stays within this many px of where it started ... */
export const TAP_RADIUS_PX = 10;
/** ... and lasts at most this long (pen down to up). */
export const TAP_MAX_MS = 300;
/** A second tap counts as a double tap when it starts within this time after the first ended ... */
export const DOUBLE_TAP_MS = 350;
/** ... and within this distance of the first tap. */
export const DOUBLE_TAP_PX = 12;

export interface Crossing {
  readonly point: P2;
  /** The earlier segment (pts[i] -> pts[i+1]) and the later one that crossed it. */
  readonly i: number;
  readonly j: number;
}

export interface CrossingOptions {
  /** A crossing that closes a loop shorter than this (px of path) is jitter, not an overlap. Default 8. */
  readonly minLoop?: number;
  /** Crossings closer than this (px), on nearby stretches of both passes, count once. Default 4. */
  readonly merge?: number;
}

/**
 * The path at equal spacing with, for each new point, the index of the pts segment it lies on;
 * then a moving average over about 3 px. Corners round off by about a pixel, jitter goes.
 */
function cleanIndexed(pts: readonly P2[]): { q: P2[]; src: number[] } {
  const len = pathLength(pts);
  const spacing = Math.max(1, Math.min(4, extent(pts) / 150), len / 1500);
  const q: P2[] = [pts[0]];
  const src: number[] = [0];
  let need = spacing;
  for (let i = 1; i < pts.length; i++) {
    const a = pts[i - 1];
    const b = pts[i];
    const seg = dist(a, b);
    let used = 0;
    while (seg - used >= need) {
      used += need;
      const t = used / seg;
      q.push([a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t]);
      src.push(i - 1);
      need = spacing;
    }
    need -= seg - used;
  }
  const last = pts[pts.length - 1];
  if (dist(q[q.length - 1], last) > 1e-9) {
    q.push(last);
    src.push(pts.length - 2);
  }
  return { q: smooth2d(q, Math.max(1, Math.round(1.5 / spacing))), src };
}

/**
 * Where the stroke crosses itself: segment i of pts is crossed by a later segment j.
 * Found on the path resampled at equal spacing (1..4 px) and lightly averaged, so per-sample
 * jitter makes no tiny loops; a crossing that closes a loop shorter than minLoop px is
 * dropped, and a pass that wiggles across an earlier one counts once. The point lies on the
 * averaged path (within about a pixel of pts). Sorted in stroke order: by when the pen made
 * the crossing (j, then i).
 */
export function selfIntersections(pts: readonly P2[], opts: CrossingOptions = {}): Crossing[] {
  const minLoop = opts.minLoop ?? 8;
  const merge = opts.merge ?? 4;
  if (pts.length < 3) return [];
  const { q, src } = cleanIndexed(pts);
  const n = q.length;
  if (n < 4) return [];
  const cum = cumulativeLengths(q);
  type Hit = { point: P2; i: number; j: number; si: number; sj: number };
  const hits: Hit[] = [];
  // Segments go into a uniform grid as they are drawn; each new one is tested against the
  // earlier ones sharing a cell (non-adjacent only).
  const cell = Math.max(8, 4 * dist(q[0], q[1] ?? q[0]));
  const grid = new Map<number, number[]>();
  const stamp = new Int32Array(n).fill(-1);
  const cellsOf = (k: number, visit: (list: number[] | undefined, key: number) => void): void => {
    const a = q[k];
    const b = q[k + 1];
    const x0 = Math.floor(Math.min(a[0], b[0]) / cell),
      x1 = Math.floor(Math.max(a[0], b[0]) / cell);
    const y0 = Math.floor(Math.min(a[1], b[1]) / cell),
      y1 = Math.floor(Math.max(a[1], b[1]) / cell);
    for (let cx = x0; cx <= x1; cx++)
      for (let cy = y0; cy <= y1; cy++) {
        const key = cx * 4194304 + cy;
        visit(grid.get(key), key);
      }
  };
  for (let j = 0; j < n - 1; j++) {
    const c = q[j];
    const d = q[j + 1];
    const sx = d[0] - c[0];
    const sy = d[1] - c[1];
    cellsOf(j, (list) => {
      if (!list) return;
      for (const i of list) {
        if (i > j - 2 || stamp[i] === j) continue;
        stamp[i] = j;
        const a = q[i];
        const b = q[i + 1];
        const rx = b[0] - a[0];
        const ry = b[1] - a[1];
        const den = rx * sy - ry * sx;
        if (Math.abs(den) < 1e-12) continue; // parallel or collinear: not a crossing
        const ax = c[0] - a[0];
        const ay = c[1] - a[1];
        const t = (ax * sy - ay * sx) / den;
        const u = (ax * ry - ay * rx) / den;
        // Half-open so a crossing through a shared vertex is found once.
        if (t < 0 || t >= 1 || u < 0 || u >= 1) continue;
        const si = cum[i] + t * Math.hypot(rx, ry);
        const sj = cum[j] + u * Math.hypot(sx, sy);
        if (sj - si < minLoop) continue;
        hits.push({ point: [a[0] + rx * t, a[1] + ry * t], i: src[i], j: src[j], si, sj });
      }
    });
    cellsOf(j, (list, key) => {
      if (list) list.push(j);
      else grid.set(key, [j]);
    });
  }
  hits.sort((h, k) => h.sj - k.sj || h.si - k.si);
  // Group near-duplicates (same place, same two stretches of path) and keep each group's middle.
  const group = hits.map((_, k) => k);
  const find = (k: number): number => (group[k] === k ? k : (group[k] = find(group[k])));
  const near = 3 * merge;
  for (let a = 0; a < hits.length; a++) {
    for (let b = a + 1; b < hits.length && hits[b].sj - hits[a].sj <= near; b++) {
      if (Math.abs(hits[b].si - hits[a].si) <= near && dist(hits[a].point, hits[b].point) <= merge) {
        group[find(b)] = find(a);
      }
    }
  }
  const members = new Map<number, Hit[]>();
  hits.forEach((h, k) => {
    const g = find(k);
    const list = members.get(g);
    if (list) list.push(h);
    else members.set(g, [h]);
  });
  const out: Crossing[] = [];
  for (const list of members.values()) {
    const h = list[(list.length - 1) >> 1];
    out.push({ point: h.point, i: h.i, j: h.j });
  }
  out.sort((a, b) => a.j - b.j || a.i - b.i);
  return out;
}

/**
 * Total signed turning of the path in radians; positive = clockwise on screen (y down).
 * The heading at each point is the chord to the first later point at least `baseline` px
 * away (default 5), so pen jitter that steps back and forth by less than that adds no turning
 * (loops must be a few times larger than the baseline to count). baseline = 0 gives the exact
 * sum of the polyline's turns.
 */
export function turning(pts: readonly P2[], baseline = 5): number {
  if (baseline > 0) {
    let total = 0;
    let prev = NaN;
    let m = 0;
    for (let k = 0; k < pts.length; k++) {
      if (m <= k) m = k + 1;
      while (m < pts.length && dist(pts[k], pts[m]) < baseline) m++;
      if (m >= pts.length) break;
      const h = Math.atan2(pts[m][1] - pts[k][1], pts[m][0] - pts[k][0]);
      if (!Number.isNaN(prev)) {
        let d = h - prev;
        d -= 2 * Math.PI * Math.round(d / (2 * Math.PI));
        total += d;
      }
      prev = h;
    }
    return total;
  }
  return polylineTurns(pts, false);
}

/** Sum of |turn| in radians (how much the stroke bends, whichever way). */
export function absTurning(pts: readonly P2[]): number {
  return polylineTurns(pts, true);
}

/** Sum of the turns between successive non-zero polyline segments, signed or absolute. */
function polylineTurns(pts: readonly P2[], absolute: boolean): number {
  let total = 0;
  let px = 0;
  let py = 0;
  let have = false;
  for (let k = 1; k < pts.length; k++) {
    const dx = pts[k][0] - pts[k - 1][0];
    const dy = pts[k][1] - pts[k - 1][1];
    if (dx === 0 && dy === 0) continue;
    if (have) {
      const a = Math.atan2(px * dy - py * dx, px * dx + py * dy);
      total += absolute ? Math.abs(a) : a;
    }
    px = dx;
    py = dy;
    have = true;
  }
  return total;
}

/** Signed angle (radians, + = clockwise on screen) that the path sweeps around `c`. */
export function winding(pts: readonly P2[], c: P2): number {
  let total = 0;
  let prev = NaN;
  for (const p of pts) {
    const dx = p[0] - c[0];
    const dy = p[1] - c[1];
    if (dx === 0 && dy === 0) continue;
    const a = Math.atan2(dy, dx);
    if (!Number.isNaN(prev)) {
      let d = a - prev;
      if (d > Math.PI) d -= 2 * Math.PI;
      else if (d <= -Math.PI) d += 2 * Math.PI;
      total += d;
    }
    prev = a;
  }
  return total;
}

export interface Circles {
  /** Full turns completed so far (a turn that stops short by up to 25 degrees counts). */
  readonly count: number;
  /** 1 = clockwise on screen, -1 = counter-clockwise (1 when there is no turn at all). */
  readonly direction: 1 | -1;
  readonly centre: P2;
  /** Mean distance of the path from the centre, px. */
  readonly radius: number;
}

/** How far short of 360 degrees a turn may stop and still count as a full circle. */
const CIRCLE_SLACK = (25 * Math.PI) / 180;

/** Cumulative signed angle around c after each point of q (first entry 0). */
function partialWinding(q: readonly P2[], c: P2): Float64Array {
  const out = new Float64Array(q.length);
  let prev = Math.atan2(q[0][1] - c[1], q[0][0] - c[0]);
  for (let k = 1; k < q.length; k++) {
    const a = Math.atan2(q[k][1] - c[1], q[k][0] - c[0]);
    let d = a - prev;
    d -= 2 * Math.PI * Math.round(d / (2 * Math.PI));
    out[k] = out[k - 1] + d;
    prev = a;
  }
  return out;
}

/**
 * Full circles drawn so far, counted as the angle the path sweeps around a centre. The path
 * is taken at 2 px spacing without averaging, so a longer stroke extends the same points;
 * the first 5 px from where the pen landed are left out.
 * The centre for counting is the centroid of the first full loop (found around the centroid
 * of the whole path): once a loop is drawn it stays put, so calling this on the stroke so
 * far counts each new loop once, even when the circles drift or spiral, and a hook at the end
 * that turns back does not take a loop away (the count is the most reached along the path).
 * `centre` and `radius` describe the whole path (centroid, mean distance).
 */
export function circles(pts: readonly P2[]): Circles {
  const kept = decimate(pts, 2);
  const path = resample2d(kept, boundedSpacing(kept, 2), true);
  // Where the pen lands it may wobble in place: count from where it first leaves 5 px.
  let from = 0;
  while (from < path.length && dist(path[from], path[0]) < 5) from++;
  const q = path.slice(Math.max(0, from - 1));
  if (q.length < 3) return { count: 0, direction: 1, centre: q[0] ?? [0, 0], radius: 0 };
  const all = centroid(q);
  let r = 0;
  for (const p of q) r += dist(p, all);
  const radius = r / q.length;
  const full = 2 * Math.PI - CIRCLE_SLACK;
  const w0 = partialWinding(q, all);
  let end = -1;
  for (let k = 0; k < q.length; k++)
    if (Math.abs(w0[k]) >= full) {
      end = k;
      break;
    }
  const centre0 = end < 0 ? all : centroid(q.slice(0, end + 1));
  const w = end < 0 ? w0 : partialWinding(q, centre0);
  const sign = w[w.length - 1] < 0 ? -1 : 1;
  let most = 0;
  for (let k = 0; k < w.length; k++) most = Math.max(most, sign * w[k]);
  return {
    count: Math.max(0, Math.floor((most + CIRCLE_SLACK) / (2 * Math.PI))),
    direction: sign,
    centre: all,
    radius,
  };
}

export interface Scribble {
  /** Mean half peak-to-peak excursion per back-and-forth leg, px, along `axis`. */
  readonly amplitude: number;
  /** Direction changes found along the axis (hysteresis: each must move back at least `hysteresis` px). */
  readonly reversals: number;
  /** Unit vector of the oscillation (perpendicular to the direction of travel, if any). */
  readonly axis: P2;
  /** Mean chord / path length of the full legs (1 = straight zigzag legs; about 0.64 for half circles). */
  readonly legStraightness: number;
  readonly hysteresis: number;
  /** Share of the path length spent going back and forth along the axis (about 0.9 for a scribble, 0.64 for a circle, near 0 for a line). */
  readonly backAndForth: number;
  /** Reversals once the hooks are off: an end leg under half the median inner leg is a hook, not a leg. */
  readonly bodyReversals: number;
  /**
   * The larger end leg (hooks off) / the median inner leg, along the axis; 0 without inner legs.
   * About 1 or less for a scribble, whose legs are alike; well above for a curly brace, whose
   * serifs sweep wider than the wiggles between them.
   */
  readonly endSweep: number;
}

function median(xs: readonly number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  const n = s.length;
  if (n === 0) return NaN;
  return n % 2 ? s[n >> 1] : (s[n / 2 - 1] + s[n / 2]) / 2;
}

/** See Scribble.bodyReversals and endSweep; `ends` are the excursions from pen down to pen up, extrema between. */
function bodyLegs(ends: readonly number[]): { bodyReversals: number; endSweep: number } {
  let legs = ends.slice(1).map((v, k) => Math.abs(v - ends[k]));
  const m = median(legs.slice(1, -1));
  while (legs.length > 1 && legs[0] < 0.5 * m) legs = legs.slice(1);
  while (legs.length > 1 && legs[legs.length - 1] < 0.5 * m) legs = legs.slice(0, -1);
  const inner = legs.slice(1, -1);
  const mid = median(inner);
  return {
    bodyReversals: legs.length - 1,
    endSweep: inner.length > 0 && mid > 0 ? Math.max(legs[0], legs[legs.length - 1]) / mid : 0,
  };
}

/**
 * The back-and-forth of a scribble. The oscillation axis is the direction along which the
 * path goes back and forth most (total variation of the projection minus its net change, over
 * 36 directions): perpendicular to the main axis of travel for a zigzag that advances, along
 * the strokes for a scribble in place. Reversals are extrema of the projection on that axis
 * that the path moves back from by at least max(1.5 px, 12% of the range). The amplitude is
 * half the mean distance between successive reversals along the axis (half peak-to-peak); with
 * fewer than two reversals it is half the range along the axis.
 */
export function scribble(pts: readonly P2[]): Scribble {
  // Reversals are found on a lightly averaged path; the amplitude is then read from the path
  // before averaging, near each reversal, because averaging shaves sharp corners.
  const spacing = Math.min(4, Math.max(1, extent(pts) / 120));
  const kept = decimate(pts, 2);
  const raw = resample2d(kept, boundedSpacing(kept, spacing), true);
  const k = Math.max(1, Math.round(1.5 / spacing));
  const q = smooth2d(raw, k);
  const none: Scribble = {
    amplitude: 0,
    reversals: 0,
    axis: [1, 0],
    legStraightness: 1,
    hysteresis: 0,
    backAndForth: 0,
    bodyReversals: 0,
    endSweep: 0,
  };
  if (q.length < 3) return none;
  let best = -1;
  let axis: P2 = [1, 0];
  const DIRS = 36;
  for (let k = 0; k < DIRS; k++) {
    const a = (k * Math.PI) / DIRS;
    const ux = Math.cos(a);
    const uy = Math.sin(a);
    let tv = 0;
    for (let m = 1; m < q.length; m++) tv += Math.abs((q[m][0] - q[m - 1][0]) * ux + (q[m][1] - q[m - 1][1]) * uy);
    const net = Math.abs((q[q.length - 1][0] - q[0][0]) * ux + (q[q.length - 1][1] - q[0][1]) * uy);
    if (tv - net > best) {
      best = tv - net;
      axis = [ux, uy];
    }
  }
  const total = pathLength(q);
  const backAndForth = total > 0 ? Math.max(0, best) / total : 0;
  const proj = q.map((p) => p[0] * axis[0] + p[1] * axis[1]);
  let lo = Infinity;
  let hi = -Infinity;
  for (const v of proj) {
    if (v < lo) lo = v;
    if (v > hi) hi = v;
  }
  const h = Math.max(1.5, 0.12 * (hi - lo));
  const ext: number[] = [];
  let dir = 0;
  let iHi = 0;
  let iLo = 0;
  let cand = 0;
  for (let k = 1; k < proj.length; k++) {
    const v = proj[k];
    if (dir === 0) {
      if (v > proj[iHi]) iHi = k;
      if (v < proj[iLo]) iLo = k;
      if (proj[iHi] - proj[iLo] >= h) {
        dir = iHi > iLo ? 1 : -1;
        cand = dir > 0 ? iHi : iLo;
      }
    } else if (dir > 0) {
      if (v > proj[cand]) cand = k;
      else if (proj[cand] - v >= h) {
        ext.push(cand);
        dir = -1;
        cand = k;
      }
    } else {
      if (v < proj[cand]) cand = k;
      else if (v - proj[cand] >= h) {
        ext.push(cand);
        dir = 1;
        cand = k;
      }
    }
  }
  if (ext.length < 2)
    return {
      ...none,
      amplitude: (hi - lo) / 2,
      reversals: ext.length,
      axis,
      hysteresis: h,
      backAndForth,
      bodyReversals: ext.length,
    };
  // The extreme of the unaveraged path within the averaging window of each reversal.
  const peak = ext.map((e, m) => {
    const up = m + 1 < ext.length ? proj[e] > proj[ext[m + 1]] : proj[e] > proj[ext[m - 1]];
    let v = proj[e];
    for (let i = Math.max(0, e - k - 1); i <= Math.min(raw.length - 1, e + k + 1); i++) {
      const w = raw[i][0] * axis[0] + raw[i][1] * axis[1];
      v = up ? Math.max(v, w) : Math.min(v, w);
    }
    return v;
  });
  let amp = 0;
  let straight = 0;
  for (let k = 1; k < ext.length; k++) {
    amp += Math.abs(peak[k] - peak[k - 1]) / 2;
    const leg = q.slice(ext[k - 1], ext[k] + 1);
    const len = pathLength(leg);
    straight += len > 0 ? dist(leg[0], leg[leg.length - 1]) / len : 1;
  }
  const legs = ext.length - 1;
  return {
    amplitude: amp / legs,
    reversals: ext.length,
    axis,
    legStraightness: straight / legs,
    hysteresis: h,
    backAndForth,
    ...bodyLegs([proj[0], ...peak, proj[proj.length - 1]]),
  };
}

/** Mean scribble amplitude in px (see `scribble` for how it is measured). */
export function scribbleAmplitude(pts: readonly P2[]): number {
  return scribble(pts).amplitude;
}

/** Chord / path length: 1 for a straight line, towards 0 for a path that comes back. 1 for a path of no length. */
export function straightness(pts: readonly P2[]): number {
  const len = pathLength(pts);
  if (!(len > 0)) return 1;
  return Math.min(1, dist(pts[0], pts[pts.length - 1]) / len);
}

function firstFiniteTime(stroke: Stroke): number {
  for (const s of stroke.samples) if (Number.isFinite(s?.t)) return s.t;
  return NaN;
}

function lastFiniteTime(stroke: Stroke): number {
  for (let k = stroke.samples.length - 1; k >= 0; k--)
    if (Number.isFinite(stroke.samples[k]?.t)) return stroke.samples[k].t;
  return NaN;
}

/**
 * A tap: at least one finite sample, every sample within TAP_RADIUS_PX (10 px) of the first,
 * and at most TAP_MAX_MS (300 ms) from first to last sample (unknown times do not count against it).
 */
export function isTap(stroke: Stroke | undefined): boolean {
  if (!stroke) return false;
  const pts = pointsOf(stroke);
  if (pts.length === 0) return false;
  for (const p of pts) if (dist(p, pts[0]) > TAP_RADIUS_PX) return false;
  const dt = lastFiniteTime(stroke) - firstFiniteTime(stroke);
  return !(dt > TAP_MAX_MS);
}

/**
 * The second tap of a double tap: both strokes are taps with the same pen end, the current one
 * starts at most DOUBLE_TAP_MS (350 ms) after the previous ended (prevEndTime, or the previous
 * stroke's last sample time when that is not finite), and within DOUBLE_TAP_PX (12 px) of it.
 */
export function isDoubleTap(prev: Stroke | undefined, prevEndTime: number, cur: Stroke): boolean {
  return isTap(cur) && followsTap(prev, prevEndTime, cur);
}

/**
 * Whether cur starts where the tap prev ended, at once: the same pen end, at most DOUBLE_TAP_MS
 * later and within DOUBLE_TAP_PX (the second half of a double tap, or a tap-then-drag).
 */
export function followsTap(prev: Stroke | undefined, prevEndTime: number, cur: Stroke): boolean {
  if (!prev || !isTap(prev) || prev.eraser !== cur.eraser) return false;
  const end = Number.isFinite(prevEndTime) ? prevEndTime : lastFiniteTime(prev);
  const gap = firstFiniteTime(cur) - end;
  if (!(gap >= 0 && gap <= DOUBLE_TAP_MS)) return false;
  return dist(pointsOf(prev)[0], pointsOf(cur)[0]) <= DOUBLE_TAP_PX;
}
