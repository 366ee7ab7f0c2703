// Seeded generator of strokes as people draw them, for tests and the confusion table.
// An ideal shape (in px, around the origin) is bent by low-frequency wobble, given hooks at
// its ends, rotated and placed, then sampled in time with a speed profile (slow start, slower
// in tight turns, uneven), per-sample jitter, optional whole-pixel rounding and a pressure curve.
import { createRandom, type Random } from '../../src/core/math/random.ts';
import type { Sample, Stroke } from '../../src/core/sketch/sample.ts';
import {
  type P2,
  cumulativeLengths,
  pathLength,
  resample2d,
  smooth2d,
} from '../../src/core/sketch/gestures/geometry.ts';
import type { Gesture } from '../../src/core/sketch/gestures/recognize.ts';

export interface SynthOptions {
  /**
   * 0: the clean shape, evenly sampled, no wobble, jitter or hooks. 1 (default): realistic
   * noise. Up to 2: everything noisier (jitter, wobble, hooks, ellipses, drift), a stress test.
   */
  readonly noise?: number;
  /** Overall size in px (length of a line, diameter of a circle or twirl loop, leg of a scribble). */
  readonly size?: number;
  /** Radians; random when left out. */
  readonly rotation?: number;
  /** Where the shape's centre lands, px; random on a 1600 x 1000 screen when left out. */
  readonly origin?: P2;
  readonly eraser?: boolean;
  readonly level?: 1 | 2 | 3;
  /** Circles and twirls: 1 clockwise on screen, -1 counter-clockwise. */
  readonly direction?: 1 | -1;
  /** Circles and twirls: number of loops; scribbles: number of legs. */
  readonly loops?: number;
  /** Time of the first sample, ms. */
  readonly t0?: number;
  /** Combing strokes: which shape (random when left out). */
  readonly comb?: CombShape;
  /** Combing strokes: how fast the hand moves (random when left out). */
  readonly speed?: Speed;
}

/**
 * What an artist draws to comb a wave: a curly brace, an S with a sharp turn in the middle, or a
 * wave of up to one and a quarter periods, each with hooks at both ends. At most two direction
 * reversals along any axis, away from the hooks: every one is a smooth stroke.
 */
export type CombShape = 'brace' | 's-cusp' | 'wave';
export const COMB_SHAPES: readonly CombShape[] = ['brace', 's-cusp', 'wave'];
export type Speed = 'slow' | 'medium' | 'fast';
export const SPEEDS: readonly Speed[] = ['slow', 'medium', 'fast'];
/** Mean pen speed, px/s, for each speed class. */
const SPEED_RANGE: Record<Speed, [number, number]> = { slow: [120, 400], medium: [400, 1200], fast: [1200, 3500] };

/** A generated kind: a gesture, or 'comb' (the combing family above, drawn to be read as smooth). */
export type SynthKind = Gesture | 'comb';

const uniform = (r: Random, a: number, b: number): number => a + (b - a) * r.next();
const logUniform = (r: Random, a: number, b: number): number => Math.exp(uniform(r, Math.log(a), Math.log(b)));
const pick = <T>(r: Random, xs: readonly T[]): T => xs[Math.floor(r.next() * xs.length) % xs.length];
function gauss(r: Random): number {
  const u = Math.max(r.next(), 1e-12);
  return Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * Math.PI * r.next());
}

/** Points of an arc starting at p heading `heading`, turning `turn` radians (+ = clockwise on screen) with radius rad. */
function arc(p: P2, heading: number, turn: number, rad: number, n = 80): P2[] {
  const out: P2[] = [];
  const side = turn >= 0 ? 1 : -1;
  // Centre is to the right of the heading for a clockwise turn (y down).
  const cx = p[0] - side * Math.sin(heading) * rad;
  const cy = p[1] + side * Math.cos(heading) * rad;
  const a0 = Math.atan2(p[1] - cy, p[0] - cx);
  for (let k = 1; k <= n; k++) {
    const a = a0 + (turn * k) / n;
    out.push([cx + Math.cos(a) * rad, cy + Math.sin(a) * rad]);
  }
  return out;
}

function straightShape(r: Random, size: number, noise: number): P2[] {
  const bow = noise * uniform(r, -0.025, 0.025);
  const out: P2[] = [];
  for (let k = 0; k <= 100; k++) {
    const x = k / 100 - 0.5;
    out.push([x * size, bow * (1 - 4 * x * x) * size]);
  }
  return out;
}

/**
 * A visibly curved stroke: it strays at least 10% of its length from its chord, or turns by
 * 100 degrees or more in all (an S can stay close to its chord). Flatter draws are redrawn.
 */
function smoothShape(r: Random, size: number): P2[] {
  for (let attempt = 0; ; attempt++) {
    const pts = smoothCandidate(r, size);
    if (attempt >= 20 || curvedEnough(pts)) return pts;
  }
}

function curvedEnough(pts: readonly P2[]): boolean {
  const a = pts[0];
  const b = pts[pts.length - 1];
  const len = pathLength(pts);
  const chord = Math.hypot(b[0] - a[0], b[1] - a[1]);
  let dev = 0;
  for (const p of pts) {
    const d =
      chord > 0
        ? Math.abs((p[0] - a[0]) * (b[1] - a[1]) - (p[1] - a[1]) * (b[0] - a[0])) / chord
        : Math.hypot(p[0] - a[0], p[1] - a[1]);
    dev = Math.max(dev, d);
  }
  let turn = 0;
  for (let k = 2; k < pts.length; k++) {
    const ux = pts[k - 1][0] - pts[k - 2][0],
      uy = pts[k - 1][1] - pts[k - 2][1];
    const vx = pts[k][0] - pts[k - 1][0],
      vy = pts[k][1] - pts[k - 1][1];
    turn += Math.abs(Math.atan2(ux * vy - uy * vx, ux * vx + uy * vy));
  }
  return dev >= 0.1 * len || turn >= (100 * Math.PI) / 180;
}

function smoothCandidate(r: Random, size: number): P2[] {
  const variant = pick(r, ['arc', 's', 'wave', 'spline'] as const);
  let pts: P2[] = [[0, 0]];
  if (variant === 'arc') {
    const turn = uniform(r, 70, 240) * (Math.PI / 180) * (r.next() < 0.5 ? -1 : 1);
    pts = pts.concat(arc([0, 0], 0, turn, 1));
  } else if (variant === 's') {
    const t1 = uniform(r, 60, 170) * (Math.PI / 180) * (r.next() < 0.5 ? -1 : 1);
    const t2 = -Math.sign(t1) * uniform(r, 60, 170) * (Math.PI / 180);
    const r2 = uniform(r, 0.6, 1.4);
    const first = arc([0, 0], 0, t1, 1);
    pts = pts.concat(first, arc(first[first.length - 1], t1, t2, r2));
  } else if (variant === 'wave') {
    const periods = uniform(r, 0.75, 1.25);
    const amp = uniform(r, 0.08, 0.15);
    for (let k = 1; k <= 160; k++) {
      const u = k / 160;
      pts.push([u, amp * Math.sin(2 * Math.PI * periods * u)]);
    }
  } else {
    // A flowing curve through random control points (Catmull-Rom), like a lock of hair.
    const ctrl: P2[] = [[0, 0]];
    let h = 0;
    for (let k = 0; k < 3; k++) {
      h += uniform(r, -1.1, 1.1);
      const last = ctrl[ctrl.length - 1];
      ctrl.push([last[0] + Math.cos(h), last[1] + Math.sin(h)]);
    }
    pts = pts.concat(catmullRom(ctrl, 40));
  }
  return fitSize(pts, size);
}

/** A Catmull-Rom curve through ctrl, `per` points per span, without the first control point. */
function catmullRom(ctrl: readonly P2[], per: number): P2[] {
  const pts: P2[] = [];
  for (let k = 0; k + 1 < ctrl.length; k++) {
    const p0 = ctrl[Math.max(0, k - 1)],
      p1 = ctrl[k],
      p2 = ctrl[k + 1],
      p3 = ctrl[Math.min(ctrl.length - 1, k + 2)];
    for (let m = 1; m <= per; m++) {
      const t = m / per,
        t2 = t * t,
        t3 = t2 * t;
      const f = (a: number, b: number, c: number, d: number): number =>
        0.5 * (2 * b + (-a + c) * t + (2 * a - 5 * b + 4 * c - d) * t2 + (-a + 3 * b - 3 * c + d) * t3);
      pts.push([f(p0[0], p1[0], p2[0], p3[0]), f(p0[1], p1[1], p2[1], p3[1])]);
    }
  }
  return pts;
}

/** Scale so the bounding-box diagonal is `size`, centred on the origin. */
function fitSize(pts: readonly P2[], size: number): P2[] {
  let minX = Infinity,
    minY = Infinity,
    maxX = -Infinity,
    maxY = -Infinity;
  for (const p of pts) {
    minX = Math.min(minX, p[0]);
    maxX = Math.max(maxX, p[0]);
    minY = Math.min(minY, p[1]);
    maxY = Math.max(maxY, p[1]);
  }
  const s = size / Math.max(Math.hypot(maxX - minX, maxY - minY), 1e-9);
  const cx = (minX + maxX) / 2,
    cy = (minY + maxY) / 2;
  return pts.map((p) => [(p[0] - cx) * s, (p[1] - cy) * s]);
}

function circleShape(r: Random, diameter: number, noise: number, dir: 1 | -1, loops: number): P2[] {
  const R = diameter / 2;
  const aspect = 1 + noise * uniform(r, -0.22, 0.22);
  const tilt = uniform(r, 0, Math.PI);
  // Some people spiral in or out as they go round.
  const grow = noise * (r.next() < 0.2 ? uniform(r, -0.25, 0.25) : uniform(r, -0.08, 0.08)); // radius change per loop
  const driftA = uniform(r, 0, 2 * Math.PI);
  const drift = noise * uniform(r, 0, 0.15) * R; // centre drift per loop
  const overshoot = noise * uniform(r, -0.1, 0.6);
  const start = uniform(r, 0, 2 * Math.PI);
  const total = 2 * Math.PI * loops + overshoot;
  const n = Math.ceil(120 * (loops + 0.2));
  const out: P2[] = [];
  for (let k = 0; k <= n; k++) {
    const th = (total * k) / n;
    const turnsSoFar = th / (2 * Math.PI);
    const rad = R * (1 + grow * turnsSoFar);
    const a = start + dir * th;
    const ex = Math.cos(a) * rad * aspect;
    const ey = (Math.sin(a) * rad) / aspect;
    out.push([
      ex * Math.cos(tilt) - ey * Math.sin(tilt) + Math.cos(driftA) * drift * turnsSoFar,
      ex * Math.sin(tilt) + ey * Math.cos(tilt) + Math.sin(driftA) * drift * turnsSoFar,
    ]);
  }
  // Or start a little outside (or inside) the circle and run into it.
  if (noise > 0 && r.next() < 0.2) {
    const a = out[0];
    const b = out[1];
    const back = uniform(r, 0.3, 0.8) * R;
    const heading = Math.atan2(b[1] - a[1], b[0] - a[0]) + uniform(r, -0.5, 0.5);
    const lead: P2[] = [];
    for (let k = 12; k >= 1; k--)
      lead.push([a[0] - (Math.cos(heading) * back * k) / 12, a[1] - (Math.sin(heading) * back * k) / 12]);
    return lead.concat(out);
  }
  return out;
}

function twirlShape(r: Random, diameter: number, noise: number, dir: 1 | -1, loops: number): P2[] {
  const R = diameter / 2;
  const advance = uniform(r, 0.8, 2.5) * R; // travel per loop
  const bendTotal = noise * uniform(r, -1, 1); // the path the loops travel along may curve
  const aspect = 1 + noise * uniform(r, -0.2, 0.2);
  const start = uniform(r, 0, 2 * Math.PI);
  const n = Math.ceil(120 * loops);
  const total = 2 * Math.PI * loops;
  const out: P2[] = [];
  let cx = 0,
    cy = 0,
    heading = 0;
  const step = (advance * loops) / n;
  const sizeJitter = Array.from({ length: loops + 2 }, () => 1 + noise * uniform(r, -0.15, 0.15));
  for (let k = 0; k <= n; k++) {
    const th = (total * k) / n;
    const li = Math.floor(th / (2 * Math.PI));
    const frac = th / (2 * Math.PI) - li;
    const rad = R * (sizeJitter[li] * (1 - frac) + sizeJitter[li + 1] * frac);
    const a = start + dir * th;
    // Loop in the frame of the travel direction.
    const lx = Math.cos(a) * rad * aspect;
    const ly = (Math.sin(a) * rad) / aspect;
    out.push([
      cx + lx * Math.cos(heading) - ly * Math.sin(heading),
      cy + lx * Math.sin(heading) + ly * Math.cos(heading),
    ]);
    cx += Math.cos(heading) * step;
    cy += Math.sin(heading) * step;
    heading += bendTotal / n;
  }
  return out;
}

function scribbleShape(r: Random, leg: number, noise: number, legs: number): P2[] {
  const travel = uniform(r, 0, 0.9) * leg; // advance per leg, across the legs
  const corners: P2[] = [];
  let along = 0;
  for (let k = 0; k <= legs; k++) {
    const len = leg * (1 + noise * uniform(r, -0.2, 0.2));
    const off = (k % 2 === 0 ? -0.5 : 0.5) * len + noise * uniform(r, -0.08, 0.08) * leg;
    corners.push([along, off]);
    along += travel * (1 + noise * uniform(r, -0.3, 0.3));
  }
  // Rounded turns: resample densely, then a moving average over a fraction of a leg.
  const dense = resample2d(corners, leg / 60, true);
  const round = Math.round(uniform(r, 0.03, 0.15) * 60);
  return smooth2d(dense, round).map((p) => [p[1], p[0]] as P2);
}

/**
 * A combing stroke of the given shape, size px (bounding-box diagonal before the hooks), with
 * hooks at both ends where the pen lands and lifts: sharp (a cusp) or rounded corners as the
 * hand makes them.
 */
function combShape(r: Random, shape: CombShape, size: number): P2[] {
  const sign = (): number => (r.next() < 0.5 ? -1 : 1);
  const deg = Math.PI / 180;
  let path: P2[];
  if (shape === 'brace') {
    // Like "{" drawn in one go (y down, the cusp D pointing to -x): from the serif end A the pen
    // sweeps to B (at or past the stem, a rounded corner), bows out to C and runs into the
    // cusp D; the lower half mirrors it with its own proportions. Each half is rounded on its
    // own, so the cusp stays sharp.
    const half = (dir: 1 | -1): P2[] =>
      braceHalf(dir, {
        width: uniform(r, 0.12, 0.35),
        overshoot: uniform(r, 0, 1),
        serif: uniform(r, 0.06, 0.2),
        bulge: uniform(r, 0, 0.7),
        shoulder: uniform(r, 0.12, 0.3),
        cusp: uniform(r, 0.06, 0.2),
        round: Math.round(uniform(r, 2, 25)),
      });
    const bottom = half(1);
    path = [...half(-1), ...bottom.reverse().slice(1)];
  } else if (shape === 's-cusp') {
    const t1 = sign() * uniform(r, 50, 150) * deg;
    const corner = sign() * uniform(r, 40, 150) * deg;
    const t2 = -Math.sign(t1) * uniform(r, 50, 150) * deg;
    const first = arc([0, 0], 0, t1, 1);
    const mid = first[first.length - 1];
    path = [[0, 0], ...first, ...arc(mid, t1 + corner, t2, uniform(r, 0.6, 1.4))];
  } else {
    const periods = uniform(r, 0.5, 1.25);
    const amp = uniform(r, 0.08, 0.3);
    path = [];
    for (let k = 0; k <= 160; k++) path.push([k / 160, amp * Math.sin(2 * Math.PI * periods * (k / 160))]);
  }
  // Some hands round the cusp a little.
  const dense = resample2d(fitSize(path, size), size / 200, true);
  const rounded = r.next() < 0.5 ? smooth2d(dense, Math.round(uniform(r, 1, 6))) : dense;
  const hookLen = (): number => uniform(r, 0.04, 0.14) * size;
  const hookTurn = (): number => sign() * uniform(r, Math.PI / 3, Math.PI);
  return hook(hook(rounded, false, hookLen(), hookTurn()), true, hookLen(), hookTurn());
}

/** The proportions of one half of a curly brace, as shares of its height (see braceHalf). */
export interface BraceHalf {
  /** How far the serif end A lies out from the stem. */
  readonly width: number;
  /** How far past the stem the serif's corner B swings, as a share of 0.8 x width. */
  readonly overshoot: number;
  /** How far below the serif end B lies. */
  readonly serif: number;
  /** How far the limb bows back out at C, as a share of width; and C's height above the cusp. */
  readonly bulge: number;
  readonly shoulder: number;
  /** How far the cusp D points out. */
  readonly cusp: number;
  /** Corner rounding, moving-average half-width in points (200 points per unit). */
  readonly round: number;
}

/**
 * One half of "{" (height 1, y down, the cusp at the origin pointing to -x), from the serif end
 * (dir -1: the top half, dir 1: the bottom half) to the cusp.
 */
export function braceHalf(dir: 1 | -1, h: BraceHalf): P2[] {
  const poly: P2[] = [
    [h.width, dir * 0.5],
    [-h.overshoot * h.width * 0.8, dir * (0.5 - h.serif)],
    [h.bulge * h.width, dir * h.shoulder],
    [-h.cusp, 0],
  ];
  return smooth2d(resample2d(poly, 0.005, true), h.round);
}

/** A short curl at one end of the path, of length len px, turning by turn radians. */
function hook(path: P2[], atEnd: boolean, len: number, turn: number): P2[] {
  const a = atEnd ? path[path.length - 1] : path[0];
  const b = atEnd ? path[path.length - 2] : path[1];
  const heading = Math.atan2(a[1] - b[1], a[0] - b[0]);
  const curl = arc(a, heading, turn, len / Math.max(Math.abs(turn), 1e-6), 12);
  return atEnd ? path.concat(curl) : curl.reverse().concat(path);
}

/** Low-frequency drift added along the path: sums of slow sines in x and y, amplitude amp px. */
function wobble(r: Random, path: readonly P2[], amp: number): P2[] {
  const cum = cumulativeLengths(path);
  const len = cum[cum.length - 1] || 1;
  const terms = Array.from({ length: 3 }, () => ({
    f: uniform(r, 0.4, 2.5),
    px: uniform(r, 0, 2 * Math.PI),
    py: uniform(r, 0, 2 * Math.PI),
    w: uniform(r, 0.3, 1),
  }));
  const norm = terms.reduce((s, t) => s + t.w, 0);
  return path.map((p, k) => {
    const u = cum[k] / len;
    let dx = 0,
      dy = 0;
    for (const t of terms) {
      dx += t.w * Math.sin(2 * Math.PI * t.f * u + t.px);
      dy += t.w * Math.sin(2 * Math.PI * t.f * u + t.py);
    }
    return [p[0] + (amp * dx) / norm, p[1] + (amp * dy) / norm];
  });
}

/** Sideways shake along the path: amp px, freq cycles per px of path. */
function tremor(r: Random, path: readonly P2[], amp: number, freq: number): P2[] {
  const cum = cumulativeLengths(path);
  const phase = uniform(r, 0, 2 * Math.PI);
  return path.map((p, k) => {
    const a = path[Math.max(0, k - 1)];
    const b = path[Math.min(path.length - 1, k + 1)];
    const len = Math.hypot(b[0] - a[0], b[1] - a[1]) || 1;
    const off = amp * Math.sin(2 * Math.PI * freq * cum[k] + phase);
    return [p[0] - ((b[1] - a[1]) / len) * off, p[1] + ((b[0] - a[0]) / len) * off];
  });
}

/** Sample the path in time: slow start, slower where it turns tightly, uneven, at a device rate. */
function sampleInTime(
  r: Random,
  path: readonly P2[],
  noise: number,
  speed: number,
  t0: number,
): { pts: P2[]; ts: number[] } {
  const fine = resample2d(path, Math.max(0.25, pathLength(path) / 2000), true);
  const n = fine.length;
  const cum = cumulativeLengths(fine);
  const len = cum[n - 1];
  if (!(len > 0)) return { pts: [fine[0]], ts: [t0] };
  // Speed at each fine point: two-thirds power law (slower in tight turns), uneven, slow start.
  const w = 6;
  const v = new Float64Array(n);
  const mod = { f: uniform(r, 0.5, 3), p: uniform(r, 0, 2 * Math.PI), m: noise * uniform(r, 0, 0.4) };
  const ramp = noise * uniform(r, 0.05, 0.25);
  for (let k = 0; k < n; k++) {
    const a = fine[Math.max(0, k - w)],
      b = fine[k],
      c = fine[Math.min(n - 1, k + w)];
    const h1 = Math.atan2(b[1] - a[1], b[0] - a[0]),
      h2 = Math.atan2(c[1] - b[1], c[0] - b[0]);
    let turn = Math.abs(h2 - h1);
    if (turn > Math.PI) turn = 2 * Math.PI - turn;
    const span = Math.max(cum[Math.min(n - 1, k + w)] - cum[Math.max(0, k - w)], 1e-6);
    const curvature = turn / span;
    const u = cum[k] / len;
    const slowStart = ramp > 0 ? 0.25 + 0.75 * Math.min(1, u / ramp) : 1;
    v[k] =
      (noise > 0 ? (1 / (curvature + 0.01)) ** (1 / 3) : 1) *
      slowStart *
      (1 + mod.m * Math.sin(2 * Math.PI * mod.f * u + mod.p));
  }
  // Time to reach each fine point, scaled so the mean speed is `speed` px/s.
  const time = new Float64Array(n);
  for (let k = 1; k < n; k++) time[k] = time[k - 1] + (cum[k] - cum[k - 1]) / Math.max(v[k], 1e-6);
  const scale = len / speed / Math.max(time[n - 1], 1e-12); // seconds per unit of `time`
  const dt = noise > 0 ? pick(r, [1000 / 60, 1000 / 120, 1000 / 133, 1000 / 200]) : 1000 / 120;
  const total = time[n - 1] * scale * 1000;
  const pts: P2[] = [];
  const ts: number[] = [];
  // The pen often rests a moment where it lands.
  const rest = noise > 0 && r.next() < 0.5 ? Math.floor(uniform(r, 1, 6)) : 0;
  let t = 0;
  for (let k = 0; k < rest; k++) {
    pts.push(fine[0]);
    ts.push(t0 + t);
    t += dt;
  }
  let idx = 0;
  for (let s = 0; s <= total + 1e-9; s += dt * (noise > 0 ? uniform(r, 0.8, 1.2) : 1)) {
    const target = s / 1000 / scale;
    while (idx < n - 1 && time[idx + 1] < target) idx++;
    const k1 = Math.min(n - 1, idx + 1);
    const f = time[k1] > time[idx] ? Math.min(1, (target - time[idx]) / (time[k1] - time[idx])) : 0;
    pts.push([fine[idx][0] + (fine[k1][0] - fine[idx][0]) * f, fine[idx][1] + (fine[k1][1] - fine[idx][1]) * f]);
    ts.push(t0 + t + s);
  }
  pts.push(fine[n - 1]);
  ts.push(t0 + t + total + dt * 0.5);
  return { pts, ts };
}

function idealShape(kind: SynthKind, r: Random, o: SynthOptions, noise: number): P2[] {
  const dir = o.direction ?? (r.next() < 0.5 ? 1 : -1);
  switch (kind) {
    case 'straight':
      return straightShape(r, o.size ?? logUniform(r, 20, 600), noise);
    case 'smooth':
      return smoothShape(r, o.size ?? logUniform(r, 40, 600));
    case 'circle': {
      const loops = o.loops ?? pick(r, [1, 1, 1, 2, 2, 3, 4]);
      return circleShape(r, o.size ?? logUniform(r, 20, 600), noise, dir, loops);
    }
    case 'twirl': {
      const loops = o.loops ?? Math.floor(uniform(r, 2, 7));
      return twirlShape(r, o.size ?? logUniform(r, 14, 150), noise, dir, loops);
    }
    case 'scribble': {
      const legs = o.loops ?? Math.floor(uniform(r, 5, 15));
      return scribbleShape(r, o.size ?? logUniform(r, 12, 200), noise, legs);
    }
    case 'comb':
      return combShape(r, o.comb ?? pick(r, COMB_SHAPES), o.size ?? logUniform(r, 30, 600));
    case 'tap':
      return [[0, 0]];
  }
}

function turningOf(path: readonly P2[]): number {
  let total = 0;
  for (let k = 2; k < path.length; k++) {
    const ax = path[k - 1][0] - path[k - 2][0],
      ay = path[k - 1][1] - path[k - 2][1];
    const bx = path[k][0] - path[k - 1][0],
      by = path[k][1] - path[k - 1][1];
    total += Math.atan2(ax * by - ay * bx, ax * bx + ay * by);
  }
  return total;
}

/** Legs of an ideal scribble: the number of half turns of its heading. */
function scribbleLegs(path: readonly P2[]): number {
  let abs = 0;
  for (let k = 2; k < path.length; k++) {
    const ax = path[k - 1][0] - path[k - 2][0],
      ay = path[k - 1][1] - path[k - 2][1];
    const bx = path[k][0] - path[k - 1][0],
      by = path[k][1] - path[k - 1][1];
    abs += Math.abs(Math.atan2(ax * by - ay * bx, ax * bx + ay * by));
  }
  return Math.max(1, Math.round(abs / Math.PI) + 1);
}

/** One synthetic stroke of the given kind. */
export function synthStroke(kind: SynthKind, r: Random, o: SynthOptions = {}): Stroke {
  const noise = Math.max(0, Math.min(2, o.noise ?? 1));
  const level = o.level ?? pick(r, [1, 2, 3] as const);
  const eraser = o.eraser ?? r.next() < 0.5;
  const rot = o.rotation ?? uniform(r, 0, 2 * Math.PI);
  const origin = o.origin ?? [uniform(r, 0, 1600), uniform(r, 0, 1000)];
  const t0 = o.t0 ?? 0;
  let path = idealShape(kind, r, o, noise);
  // People take a while per loop or leg however small it is: the stroke's duration comes from
  // its loops (or legs), and a line or curve takes at least 80..200 ms.
  const units = kind === 'circle' || kind === 'twirl' ? Math.max(1, Math.abs(turningOf(path)) / (2 * Math.PI)) : 1;
  const legs = kind === 'scribble' ? scribbleLegs(path) : 1;
  const len = pathLength(path);
  let duration: number; // ms
  if (kind === 'circle') duration = units * uniform(r, 180, 600);
  else if (kind === 'twirl') duration = units * uniform(r, 130, 400);
  else if (kind === 'scribble') duration = legs * uniform(r, 60, 160);
  else if (kind === 'comb') {
    const [slow, fast] = SPEED_RANGE[o.speed ?? pick(r, SPEEDS)];
    duration = Math.max((1000 * len) / uniform(r, slow, fast), uniform(r, 80, 200));
  } else duration = Math.max((1000 * len) / uniform(r, 250, 1500), uniform(r, 80, 200));
  const speed = Math.max(len, 1) / (duration / 1000);
  if (kind === 'tap') {
    const n = noise > 0 ? Math.floor(uniform(r, 1, 6)) : 2;
    const pts: P2[] = [];
    let x = 0,
      y = 0;
    for (let k = 0; k < n; k++) {
      pts.push([x, y]);
      x += noise * uniform(r, -1.2, 1.2);
      y += noise * uniform(r, -1.2, 1.2);
    }
    path = pts;
  } else if (noise > 0) {
    const size = Math.max(pathLength(path), 1);
    const ext = Math.hypot(
      ...(['x', 'y'].map((_, i) => Math.max(...path.map((p) => p[i])) - Math.min(...path.map((p) => p[i]))) as [
        number,
        number,
      ]),
    );
    path = wobble(r, path, noise * uniform(r, 0.005, kind === 'straight' ? 0.015 : 0.03) * ext);
    // A slow, careful hand trembles: up to a pixel or so, every 30-120 px of path.
    if (r.next() < 0.25) path = tremor(r, path, noise * uniform(r, 0.3, 1.2), 1 / uniform(r, 30, 120));
    const hookLen = (): number => noise * Math.min(uniform(r, 3, 15), 0.1 * Math.min(size, ext));
    const hookTurn = (): number => (r.next() < 0.5 ? -1 : 1) * uniform(r, Math.PI / 3, Math.PI);
    // Combing strokes come with their own hooks.
    if (kind !== 'comb') {
      if (r.next() < 0.6) path = hook(path, true, hookLen(), hookTurn());
      if (r.next() < 0.3) path = hook(path, false, hookLen(), hookTurn());
    }
  }
  const c = Math.cos(rot),
    s = Math.sin(rot);
  const placed: P2[] = path.map((p) => [origin[0] + p[0] * c - p[1] * s, origin[1] + p[0] * s + p[1] * c]);
  let pts: P2[];
  let ts: number[];
  if (kind === 'tap') {
    pts = placed;
    const dur = noise > 0 ? uniform(r, 20, 200) : 60;
    ts = pts.map((_, k) => t0 + (pts.length > 1 ? (dur * k) / (pts.length - 1) : 0));
  } else {
    ({ pts, ts } = sampleInTime(r, placed, noise, speed, t0));
  }
  const sigma = noise * uniform(r, 0.2, 1.2);
  const roundToPixel = noise > 0 && r.next() < 0.3;
  const plateau = (level - 0.5) / 3 + noise * uniform(r, -0.1, 0.1);
  const rampMs = noise > 0 ? uniform(r, 10, 40) : 0;
  const tEnd = ts[ts.length - 1];
  const samples: Sample[] = pts.map((p, k) => {
    let x = p[0] + sigma * gauss(r);
    let y = p[1] + sigma * gauss(r);
    if (roundToPixel) {
      x = Math.round(x);
      y = Math.round(y);
    }
    const t = ts[k];
    const fromStart = t - t0,
      toEnd = tEnd - t;
    const ramp = rampMs > 0 ? Math.min(1, (fromStart + 4) / rampMs, (toEnd + 4) / rampMs) : 1;
    const pressure = Math.min(1, Math.max(0.01, plateau * ramp + noise * 0.02 * gauss(r)));
    return { x, y, pressure, pointerType: 'pen', eraser, t };
  });
  return { samples, eraser, level };
}

/** `count` strokes of one kind from a fixed seed. */
export function synthStrokes(kind: SynthKind, count: number, seed: number, o: SynthOptions = {}): Stroke[] {
  const r = createRandom(seed);
  return Array.from({ length: count }, () => synthStroke(kind, r, o));
}
