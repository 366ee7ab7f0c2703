// The ponytail session, as pen strokes in CSS px on the 640 x 480 default view: implant four
// clusters spread over the right of the head, comb each towards one point, pin them all there
// with one hard double tap, then comb the tails below. The browser test records it.
export type Pt = readonly [number, number];
export interface PlanStroke {
  readonly what: string;
  /** A pen stroke through the points, or a double tap at points[0]. */
  readonly kind: 'pen' | 'doubleTap';
  readonly force: number;
  readonly points: readonly Pt[];
}

const seg = (a: Pt, b: Pt, n = 10): Pt[] =>
  Array.from({ length: n + 1 }, (_, i) => [a[0] + ((b[0] - a[0]) * i) / n, a[1] + ((b[1] - a[1]) * i) / n] as Pt);
const path = (...pts: Pt[]): Pt[] => pts.slice(1).flatMap((p, i) => seg(pts[i]!, p).slice(i === 0 ? 0 : 1));

/** Where the clusters are gathered and pinned. */
export const GATHER: Pt = [470, 380];

export const IMPLANTS: readonly PlanStroke[] = [
  { what: 'implant', kind: 'pen', force: 0.85, points: path([340, 110], [420, 130], [520, 250], [560, 380]) },
  { what: 'implant', kind: 'pen', force: 0.85, points: path([380, 160], [430, 190], [480, 300], [500, 420]) },
  { what: 'implant', kind: 'pen', force: 0.85, points: path([398, 230], [420, 260], [440, 350], [430, 440]) },
  { what: 'implant', kind: 'pen', force: 0.85, points: path([392, 290], [400, 320], [395, 400], [380, 460]) },
];

/** Light strokes that comb the clusters in towards the gathering point. */
export const GATHERING: readonly PlanStroke[] = [
  { what: 'comb', kind: 'pen', force: 0.2, points: path([545, 320], [500, 360], GATHER) },
  { what: 'comb', kind: 'pen', force: 0.2, points: path([398, 390], [440, 385], GATHER) },
  { what: 'comb', kind: 'pen', force: 0.2, points: path([438, 360], [455, 372], GATHER) },
  { what: 'comb', kind: 'pen', force: 0.2, points: path([495, 360], [480, 372], GATHER) },
];

/** After pinning, each tail is combed from below its pin towards this point. */
export const TAIL_END: Pt = [505, 455];

/** After pinning: the tails below the band combed together, down and to the right (level 2). */
export const TAILS: PlanStroke = {
  what: 'comb tails',
  kind: 'pen',
  force: 0.5,
  points: path([GATHER[0], GATHER[1] + 10], [490, 430], [520, 470]),
};

/**
 * Where to double-tap each cluster to pin it: its control point near the gathering point that
 * lies farthest (on screen) from every other cluster, so a light tap picks that cluster.
 */
export function pinTaps(
  clusters: readonly { readonly id: number; readonly points: readonly (readonly [number, number, number])[] }[],
  toPx: (p: readonly [number, number, number]) => Pt,
): { id: number; index: number; at: Pt }[] {
  const curves = clusters.map((c) => c.points.map(toPx));
  const distToCurve = (q: Pt, pts: readonly Pt[]): number => {
    let best = Infinity;
    for (let i = 0; i + 1 < pts.length; i++) {
      const a = pts[i]!,
        b = pts[i + 1]!;
      const dx = b[0] - a[0],
        dy = b[1] - a[1],
        l2 = dx * dx + dy * dy;
      const t = l2 > 0 ? Math.max(0, Math.min(1, ((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / l2)) : 0;
      best = Math.min(best, Math.hypot(a[0] + dx * t - q[0], a[1] + dy * t - q[1]));
    }
    return best;
  };
  return clusters.map((c, k) => {
    let pick = { index: 1, score: -Infinity };
    curves[k]!.forEach((q, j) => {
      if (j === 0 || Math.hypot(q[0] - GATHER[0], q[1] - GATHER[1]) > 60) return;
      const clear = Math.min(...curves.filter((_, m) => m !== k).map((o) => distToCurve(q, o)));
      if (clear > pick.score) pick = { index: j, score: clear };
    });
    return { id: c.id, index: pick.index, at: curves[k]![pick.index]! };
  });
}
