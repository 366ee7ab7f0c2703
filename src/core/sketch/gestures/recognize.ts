// Which kind of stroke was drawn. Pure 2D: the grammar (grammar.ts) adds pen end, level and
// what lies under the start to choose a tool.
import type { RecognizerRules } from '../../profile/profile.ts';
import type { Stroke } from '../sample.ts';
import {
  type P2,
  boundedSpacing,
  centroid,
  cleanPath,
  cumulativeLengths,
  decimate,
  dist,
  extent,
  pathLength,
  pointsOf,
  resample2d,
  smooth2d,
} from './geometry.ts';
import { TAP_RADIUS_PX, absTurning, scribble, selfIntersections, straightness, turning, winding } from './analysis.ts';

export type Gesture = 'tap' | 'straight' | 'circle' | 'twirl' | 'scribble' | 'smooth';

export interface Features {
  /** Finite, distinct points in the stroke. */
  readonly points: number;
  /** Bounding-box diagonal, px. */
  readonly extent: number;
  /** Path length of the cleaned path, px. */
  readonly length: number;
  /** Chord / length of the cleaned path with its end hooks trimmed. */
  readonly straightness: number;
  /** Largest distance from the chord / chord, hooks trimmed. */
  readonly deviation: number;
  /** Chord of the trimmed path, px. */
  readonly chord: number;
  /** Pen jitter estimate: RMS distance of the evenly resampled samples from their 3 px moving average, px. */
  readonly jitter: number;
  /** Signed turning in full turns (+ = clockwise on screen), hooks trimmed. */
  readonly turns: number;
  /** Unsigned turning in full turns between the chords of up to 5 equal pieces (jitter does not add to it). */
  readonly bend: number;
  /** Full turns the whole (untrimmed) path sweeps around its centroid: about 1 per loop of a circle. */
  readonly wound: number;
  /** Turns swept around the centroid / |turns|: near 1 for circles, well below for a travelling twirl. */
  readonly centred: number;
  /** Extent of the looping part / (2 x its loop radius): about 1 for circles, more for a twirl. */
  readonly travel: number;
  /** Median distance between points one full turn apart / loop radius: small when loops retrace one circle, about the advance per loop for a twirl. NaN below one full turn. */
  readonly retrace: number;
  /** Share of the turning done in the sharpest fifth of the path: high for zigzag corners, about 0.2-0.35 for round loops. */
  readonly cornerShare: number;
  /**
   * Self-crossings (see selfIntersections); reported for debugging, not used in the decision.
   * NaN unless asked for: on a retraced circle finding them costs more than all else together.
   */
  readonly crossings: number;
  /** Back-and-forth reversals and how straight the legs between them are. */
  readonly reversals: number;
  readonly legStraightness: number;
  /** Share of the path spent going back and forth along the scribble axis. */
  readonly backAndForth: number;
  /** Reversals with the hooks at the ends left out, and how much wider the end legs sweep (see Scribble). */
  readonly bodyReversals: number;
  readonly endSweep: number;
}

export interface Recognition {
  readonly gesture: Gesture;
  readonly features: Features | null;
}

function zeroFeatures(points: number, ext: number): Features {
  return {
    points,
    extent: ext,
    length: 0,
    straightness: 1,
    deviation: 0,
    chord: 0,
    jitter: 0,
    turns: 0,
    bend: 0,
    wound: 0,
    centred: 0,
    travel: 0,
    retrace: NaN,
    cornerShare: 0,
    crossings: 0,
    reversals: 0,
    legStraightness: 1,
    backAndForth: 0,
    bodyReversals: 0,
    endSweep: 0,
  };
}

/** Drop up to 8% of the length (at most 25 px) at each end, where hooks from pen down and up live. */
function trimEnds(q: readonly P2[]): P2[] {
  const cum = cumulativeLengths(q);
  const len = cum[cum.length - 1] ?? 0;
  const cut = Math.min(0.08 * len, 25);
  const out = q.filter((_, k) => cum[k] >= cut && cum[k] <= len - cut);
  return out.length >= 2 ? out : q.slice();
}

function maxDeviation(q: readonly P2[]): number {
  const a = q[0];
  const b = q[q.length - 1];
  const chord = dist(a, b);
  if (!(chord > 0)) return Infinity;
  const ux = (b[0] - a[0]) / chord;
  const uy = (b[1] - a[1]) / chord;
  let m = 0;
  for (const p of q) m = Math.max(m, Math.abs((p[0] - a[0]) * uy - (p[1] - a[1]) * ux));
  return m / chord;
}

/** See Features.retrace. */
function retrace(body: readonly P2[], radius: number): number {
  if (!(radius > 0)) return NaN;
  const q = resample2d(body, boundedSpacing(body, Math.max(1, radius / 6)), true);
  const n = q.length;
  if (n < 4) return NaN;
  const phi = new Float64Array(n - 1); // unwrapped heading of segment k
  for (let k = 0; k < n - 1; k++) {
    const h = Math.atan2(q[k + 1][1] - q[k][1], q[k + 1][0] - q[k][0]);
    if (k === 0) phi[k] = h;
    else {
      let d = h - (phi[k - 1] % (2 * Math.PI));
      d -= 2 * Math.PI * Math.round(d / (2 * Math.PI));
      phi[k] = phi[k - 1] + d;
    }
  }
  const sign = phi[n - 2] >= phi[0] ? 1 : -1;
  const ds: number[] = [];
  let m = 0;
  for (let k = 0; k < n - 1; k++) {
    if (m < k) m = k;
    while (m < n - 1 && sign * (phi[m] - phi[k]) < 2 * Math.PI) m++;
    if (m >= n - 1) break;
    ds.push(dist(q[k], q[m]));
  }
  if (ds.length === 0) return NaN;
  ds.sort((a, b) => a - b);
  return ds[ds.length >> 1] / radius;
}

/**
 * See Features.cornerShare. Headings are chords of `baseline` px over the path at a quarter
 * of that spacing (at least 1 px); the baseline grows with the distance between samples, so that the corners of a
 * sparsely sampled (fast) round stroke do not count as sharp turns.
 */
function cornerShare(body: readonly P2[], baseline: number): number {
  const q = resample2d(body, boundedSpacing(body, Math.max(1, baseline / 4)), true);
  const inc: number[] = [];
  let prev = NaN;
  let m = 0;
  for (let k = 0; k < q.length; k++) {
    if (m <= k) m = k + 1;
    while (m < q.length && dist(q[k], q[m]) < baseline) m++;
    if (m >= q.length) break;
    const h = Math.atan2(q[m][1] - q[k][1], q[m][0] - q[k][0]);
    if (!Number.isNaN(prev)) {
      let d = h - prev;
      d -= 2 * Math.PI * Math.round(d / (2 * Math.PI));
      inc.push(Math.abs(d));
    }
    prev = h;
  }
  const total = inc.reduce((a, b) => a + b, 0);
  if (!(total > 0)) return 0;
  inc.sort((a, b) => b - a);
  let top = 0;
  for (let k = 0; k < Math.ceil(inc.length / 5); k++) top += inc[k];
  return top / total;
}

/** See Features.jitter. */
function jitterOf(pts: readonly P2[]): number {
  const spacing = Math.min(4, Math.max(1, extent(pts) / 120));
  const kept = decimate(pts, 2);
  const raw = resample2d(kept, boundedSpacing(kept, spacing), true);
  const sm = smooth2d(raw, Math.max(1, Math.round(3 / spacing)));
  let sum = 0;
  for (let k = 0; k < raw.length; k++) sum += (raw[k][0] - sm[k][0]) ** 2 + (raw[k][1] - sm[k][1]) ** 2;
  return raw.length > 0 ? Math.sqrt(sum / raw.length) : 0;
}

function medianStep(pts: readonly P2[]): number {
  const d: number[] = [];
  for (let k = 1; k < pts.length; k++) d.push(dist(pts[k - 1], pts[k]));
  if (d.length === 0) return 0;
  d.sort((a, b) => a - b);
  return d[d.length >> 1];
}

/** Jitter that steps back by less than this adds no turning (see turning). */
const TURN_BASELINE_PX = 5;

/** The features of a stroke; `withCrossings` also counts its self-crossings (the decision does not need them). */
export function features(stroke: Stroke, withCrossings = true): Features | null {
  const pts = pointsOf(stroke);
  if (pts.length === 0) return null;
  const ext = extent(pts);
  if (pts.every((p) => dist(p, pts[0]) <= TAP_RADIUS_PX)) return zeroFeatures(pts.length, ext);
  const q = cleanPath(pts);
  const body = trimEnds(q);
  const length = pathLength(q);
  const turnsSigned = turning(body, TURN_BASELINE_PX) / (2 * Math.PI);
  const bodyLen = pathLength(body);
  const pieces = Math.max(2, Math.min(5, Math.floor(bodyLen / 12)));
  const bend = absTurning(resample2d(body, bodyLen / pieces, true)) / (2 * Math.PI);
  const c = centroid(body);
  const wind = winding(body, c) / (2 * Math.PI);
  const loopRadius = pathLength(body) / Math.max(2 * Math.PI * Math.abs(turnsSigned), 1e-9);
  const sc = scribble(pts);
  return {
    points: pts.length,
    extent: ext,
    length,
    straightness: straightness(body),
    deviation: maxDeviation(body),
    chord: dist(body[0], body[body.length - 1]),
    jitter: jitterOf(pts),
    turns: turnsSigned,
    bend,
    wound: Math.abs(winding(q, centroid(q))) / (2 * Math.PI),
    centred: Math.abs(turnsSigned) > 0 ? Math.abs(wind) / Math.abs(turnsSigned) : 0,
    travel: extent(body) / (2 * Math.SQRT2 * loopRadius),
    retrace: retrace(body, loopRadius),
    cornerShare: cornerShare(body, Math.max(TURN_BASELINE_PX, 1.5 * medianStep(pts))),
    crossings: withCrossings ? selfIntersections(pts).length : NaN,
    reversals: sc.reversals,
    legStraightness: sc.legStraightness,
    backAndForth: sc.backAndForth,
    bodyReversals: sc.bodyReversals,
    endSweep: sc.endSweep,
  };
}

/** Thresholds of the decision (see README, "Stroke grammar"), set from the synthetic strokes. */
export const THRESHOLDS = {
  /** A scribble goes back and forth at least this many times ... */
  scribbleReversals: 4,
  /** ... spending most of its length going back and forth ... */
  scribbleBackAndForth: 0.6,
  /** ... with straight legs and sharp turns (legStraightness + cornerShare; round loops score about 1.1). */
  scribbleSharpness: 1.42,
  /** A looping stroke with this share of its turning in corners (and 2 more reversals) is a scribble too. */
  scribbleCorners: 0.62,
  /** Turning (in full turns, hooks trimmed) from which a stroke is a loop: a circle or a twirl. */
  loopTurns: 0.72,
  /** ... or this much (hooks trimmed off a closed loop) when its whole path winds loopWound turns round its centroid and comes back (straightness < 0.5). */
  loopTurnsClosed: 0.55,
  loopWound: 0.9,
  /** Loops turn about half a turn per reversal; a zigzag's turns cancel. */
  loopTurnsPerReversal: 0.35,
  /** Loops that retrace themselves (a full turn later within this fraction of the radius) are a circle ... */
  circleRetrace: 0.5,
  /** ... or within this when the stroke also winds around its centroid as often as it turns and stays in one loop's box; */
  circleRetraceCentred: 0.75,
  circleCentred: 0.9,
  circleTravel: 1.2,
  /** A straight stroke stays within this fraction of its length from its chord (plus pen noise: straightNoise x jitter) ... */
  straightDeviation: 0.07,
  straightNoise: 2.5,
  /** ... and bends at most this much (full turns) at the scale of eighths of its length. */
  straightBend: 0.26,
} as const;

/**
 * The rules of the decision (the session profile says which). 'hooks-counted', the first:
 * reversals counted with the hooks at the ends, so a curly brace or a hooked S could read as a
 * scribble. 'hooks-off': a scribble needs several alike legs once the hooks are off, so a stroke
 * with at most two reversals (however sharp) is never one, and a brace, whose serifs sweep wider
 * than its middle, is not one either.
 */
export type { RecognizerRules };

/** What 'hooks-off' adds to THRESHOLDS. */
export const THRESHOLDS_V2 = {
  /** A back-and-forth whose wider end leg sweeps this many times its median inner leg ... */
  braceSweep: 1.5,
  /** ... and that has at most this many reversals (hooks off) is a brace, not a scribble. */
  braceReversals: 6,
} as const;

export function classify(f: Features | null, rules: RecognizerRules): Gesture {
  const T = THRESHOLDS;
  if (!f || f.length === 0) return 'tap';
  const hooksOff = rules === 'hooks-off';
  const reversals = hooksOff ? f.bodyReversals : f.reversals;
  const brace = hooksOff && f.endSweep >= THRESHOLDS_V2.braceSweep && reversals <= THRESHOLDS_V2.braceReversals;
  const backAndForth = reversals >= T.scribbleReversals && f.backAndForth >= T.scribbleBackAndForth && !brace;
  // A stroke that keeps turning one way (about a full turn per two reversals) is looping,
  // however narrow its loops: it is decided below, with the loops.
  const looping =
    Math.abs(f.turns) >= T.loopTurns ||
    (Math.abs(f.turns) >= T.loopTurnsClosed && f.wound >= T.loopWound && f.straightness < 0.5);
  const oneWay = looping && Math.abs(f.turns) >= T.loopTurnsPerReversal * f.reversals;
  if (backAndForth && !oneWay && f.legStraightness + f.cornerShare >= T.scribbleSharpness) return 'scribble';
  if (looping) {
    // Loops with sharp corners are a scribble whose reversals happen to turn the same way.
    if (backAndForth && reversals >= T.scribbleReversals + 2 && f.cornerShare >= T.scribbleCorners) return 'scribble';
    // Loops around one centre (the whole stroke winds around its centroid and stays within
    // one loop's box) may drift more before they count as travelling.
    const centred = f.centred >= T.circleCentred && f.travel < T.circleTravel;
    const isCircle = Number.isFinite(f.retrace)
      ? f.retrace < T.circleRetrace || (centred && f.retrace < T.circleRetraceCentred)
      : centred || f.travel < T.circleTravel;
    return isCircle ? 'circle' : 'twirl';
  }
  // Going back and forth many times without looping: a scribble, however wobbly its legs.
  if (backAndForth && reversals >= T.scribbleReversals + 1) return 'scribble';
  if (
    f.deviation <= T.straightDeviation + (T.straightNoise * f.jitter) / Math.max(f.chord, 1) &&
    f.bend <= T.straightBend
  )
    return 'straight';
  return 'smooth';
}

export function recognizeWithScores(stroke: Stroke, rules: RecognizerRules): Recognition {
  const f = features(stroke);
  return { gesture: classify(f, rules), features: f };
}

/** The gesture of a finished stroke; 'tap' for a stroke with no usable geometry (empty, NaN, one point). */
export function recognize(stroke: Stroke, rules: RecognizerRules): Gesture {
  return classify(features(stroke, false), rules);
}
