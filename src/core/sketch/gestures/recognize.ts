// Which kind of stroke was drawn. Pure 2D: the grammar (grammar.ts) adds pen end, level and
// what lies under the start to choose a tool.
import type { Stroke } from '../sample.ts';
import { type P2, centroid, cleanPath, cumulativeLengths, dist, extent, pathLength, pointsOf, resample2d } from './geometry.ts';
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
  /** Signed turning in full turns (+ = clockwise on screen), hooks trimmed. */
  readonly turns: number;
  /** Unsigned turning in full turns, measured at a coarse spacing (wobble does not add to it). */
  readonly bend: number;
  /** |signed| / unsigned turning: near 1 when it keeps turning one way, near 0 for zigzags. */
  readonly oneWay: number;
  /** Turns swept around the centroid / |turns|: near 1 for circles, well below for a travelling twirl. */
  readonly centred: number;
  /** Extent of the looping part / (2 x its loop radius): about 1 for circles, more for a twirl. */
  readonly travel: number;
  /** Self-crossings (see selfIntersections). */
  readonly crossings: number;
  /** Back-and-forth reversals and how straight the legs between them are. */
  readonly reversals: number;
  readonly legStraightness: number;
}

export interface Recognition {
  readonly gesture: Gesture;
  readonly features: Features | null;
}

function zeroFeatures(points: number, ext: number): Features {
  return {
    points, extent: ext, length: 0, straightness: 1, deviation: 0, turns: 0, bend: 0, oneWay: 0,
    centred: 0, travel: 0, crossings: 0, reversals: 0, legStraightness: 1,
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

export function features(stroke: Stroke): Features | null {
  const pts = pointsOf(stroke);
  if (pts.length === 0) return null;
  const ext = extent(pts);
  if (pts.every((p) => dist(p, pts[0]) <= TAP_RADIUS_PX)) return zeroFeatures(pts.length, ext);
  const q = cleanPath(pts);
  const body = trimEnds(q);
  const length = pathLength(q);
  const turnsSigned = turning(body) / (2 * Math.PI);
  const coarse = resample2d(body, Math.max(1, pathLength(body) / 60), true);
  const bend = absTurning(coarse) / (2 * Math.PI);
  const unsigned = absTurning(body) / (2 * Math.PI);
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
    turns: turnsSigned,
    bend,
    oneWay: unsigned > 0 ? Math.abs(turnsSigned) / unsigned : 0,
    centred: Math.abs(turnsSigned) > 0 ? Math.abs(wind) / Math.abs(turnsSigned) : 0,
    travel: extent(body) / (2 * Math.SQRT2 * loopRadius),
    crossings: selfIntersections(pts).length,
    reversals: sc.reversals,
    legStraightness: sc.legStraightness,
  };
}

export function classify(f: Features | null): Gesture {
  if (!f || f.length === 0) return 'tap';
  const loops = Math.abs(f.turns);
  if (f.reversals >= 4 && f.oneWay < 0.45 && f.legStraightness >= 0.7) return 'scribble';
  if (loops >= 0.8) {
    if (f.centred >= 0.7 && f.travel < 1.4) return 'circle';
    return f.crossings >= 1 ? 'twirl' : 'smooth';
  }
  if (f.deviation <= 0.07 && f.bend <= 0.18) return 'straight';
  return 'smooth';
}

export function recognizeWithScores(stroke: Stroke): Recognition {
  const f = features(stroke);
  return { gesture: classify(f), features: f };
}

/** The gesture of a finished stroke; 'tap' for a stroke with no usable geometry (empty, NaN, one point). */
export function recognize(stroke: Stroke): Gesture {
  return classify(features(stroke));
}
