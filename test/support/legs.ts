// Strokes built from a few legs, for the property that a stroke with at most two direction
// reversals is never a scribble: each leg goes across an axis and back (a reversal between
// legs), may bow and advance, the corners between legs are as sharp or round as asked, and
// small hooks may sit at the ends. Sampled like a pen: a sample every `step` px, jitter, times.
import { createRandom } from '../../src/core/math/random.ts';
import { type P2, pathLength, resample2d, smooth2d } from '../../src/core/sketch/gestures/geometry.ts';
import type { Stroke } from '../../src/core/sketch/sample.ts';
import { type BraceHalf, braceHalf } from './synth.ts';

export interface Leg {
  /** Across the axis, as a share of the size (the leg goes the other way from the last one). */
  readonly across: number;
  /** Along the axis, as a share of the size. */
  readonly advance: number;
  /** Sideways bow at the middle, as a share of the leg's length. */
  readonly bow: number;
}

export interface LegStroke {
  readonly legs: readonly Leg[];
  /** Bounding size, px. */
  readonly size: number;
  readonly rotation: number;
  /** Corner rounding: moving-average half-width in hundredths of the size (0 = sharp). */
  readonly round: number;
  /** Hooks at the start and end: length as a share of the shortest leg, and turn (radians, signed); length 0 = none. */
  readonly hooks: readonly [number, number, number, number];
  /** Sample spacing px (a fast hand gives sparse samples) and jitter px. */
  readonly step: number;
  readonly jitter: number;
  readonly seed: number;
}

function hookAt(path: P2[], atEnd: boolean, len: number, turn: number): P2[] {
  if (!(len > 0)) return path;
  const a = atEnd ? path[path.length - 1] : path[0];
  const b = atEnd ? path[path.length - 2] : path[1];
  let h = Math.atan2(a[1] - b[1], a[0] - b[0]);
  const n = 10;
  const out: P2[] = [];
  let p = a;
  for (let k = 0; k < n; k++) {
    h += turn / n;
    p = [p[0] + (Math.cos(h) * len) / n, p[1] + (Math.sin(h) * len) / n];
    out.push(p);
  }
  return atEnd ? path.concat(out) : out.reverse().concat(path);
}

/** The ideal path in px, before sampling. */
export function legPath(s: LegStroke): P2[] {
  let pts: P2[] = [[0, 0]];
  let x = 0;
  let y = 0;
  s.legs.forEach((leg, k) => {
    const dir = k % 2 === 0 ? 1 : -1;
    const x1 = x + leg.advance * s.size;
    const y1 = y + dir * leg.across * s.size;
    const len = Math.hypot(x1 - x, y1 - y);
    const nx = -(y1 - y) / len;
    const ny = (x1 - x) / len;
    for (let m = 1; m <= 40; m++) {
      const t = m / 40;
      const b = 4 * t * (1 - t) * leg.bow * len;
      pts.push([x + (x1 - x) * t + nx * b, y + (y1 - y) * t + ny * b]);
    }
    x = x1;
    y = y1;
  });
  pts = resample2d(pts, s.size / 200, true);
  if (s.round > 0) pts = smooth2d(pts, Math.round(s.round * 2));
  const shortest = Math.min(...s.legs.map((l) => Math.hypot(l.across, l.advance))) * s.size;
  pts = hookAt(pts, false, s.hooks[0] * shortest, s.hooks[1]);
  pts = hookAt(pts, true, s.hooks[2] * shortest, s.hooks[3]);
  const c = Math.cos(s.rotation);
  const n = Math.sin(s.rotation);
  return pts.map((p) => [800 + p[0] * c - p[1] * n, 500 + p[0] * n + p[1] * c]);
}

export function legStroke(s: LegStroke): Stroke {
  return sampled(legPath(s), s.step, s.jitter, s.seed);
}

/** A curly brace of two equal halves, size px tall, placed and turned like legPath. */
export function bracePath(h: BraceHalf, size: number, rotation: number): P2[] {
  const top = braceHalf(-1, h);
  const pts = [...top, ...braceHalf(1, h).reverse().slice(1)];
  const c = Math.cos(rotation);
  const n = Math.sin(rotation);
  return pts.map((p) => [800 + size * (p[0] * c - p[1] * n), 500 + size * (p[0] * n + p[1] * c)]);
}

/** Pen samples along a path: every `step` px (at most 2000), jitter px, 8 ms apart. */
export function sampled(path: readonly P2[], step: number, jitter: number, seed: number): Stroke {
  const r = createRandom(seed);
  const q = resample2d(path, Math.max(step, pathLength(path) / 2000), true);
  return {
    eraser: false,
    level: 2,
    samples: q.map((p, k) => ({
      x: p[0] + jitter * (2 * r.next() - 1),
      y: p[1] + jitter * (2 * r.next() - 1),
      pressure: 0.5,
      pointerType: 'pen' as const,
      eraser: false,
      t: 8 * k,
    })),
  };
}
