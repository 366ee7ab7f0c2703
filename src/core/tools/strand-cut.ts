// Cutting strands, not the curve (issue 11, session setting `strandCuts`): the eraser stroke cuts
// each strand where it crosses that strand in the image (in front of the head), so an oblique
// stroke leaves an oblique edge. Every strand the cluster could grow (all MAX_STRANDS, so raising
// the density later does not sprout uncut hair) is tested against the stroke; a strand it does
// not cross keeps its length. The control curve is then cut where the longest strand ends (so
// lengthening, combing and picking act where the hair is), and each strand's length is stored
// as the fraction of that curve it keeps (Cluster.strandLengths).
import { type Cluster, strandCount, withChanges } from '../hair/cluster.ts';
import { MAX_STRANDS } from '../hair/constants.ts';
import type { P2 } from '../sketch/gestures/geometry.ts';
import { headDepth, inFront, type View } from '../sketch/screen.ts';
import { generateClusterStrands } from '../strands/generate.ts';
import { lengthOf } from '../hair/strand-lengths.ts';
import type { Surface } from '../surface/surface.ts';
import type { DistanceField } from '../surface/distance-field.ts';
import { project } from '../view/camera.ts';
import { trimAt } from '../hair/trim.ts';

/** Stored fractions are rounded to this (files stay short; 1/10000 of a curve is under 0.1 mm of 1 m hair). */
const STEP = 1e-4;

/** Where the stroke crosses one cluster's strands: per strand the curve parameter of the first crossing (NaN: none). */
export interface StrandCrossings {
  readonly cluster: Cluster;
  readonly u: Float64Array;
  /** View depth of the nearest crossing of a strand the cluster shows (level 1 cuts the front cluster). */
  readonly depth: number;
}

/** The stroke's samples with the head's depth under each (for the in-front test of a crossing). */
export interface CutStroke {
  readonly pts: readonly P2[];
  readonly head: Float64Array;
  readonly box: readonly [number, number, number, number];
}

export function cutStroke(v: View, surface: Surface, pts: readonly P2[]): CutStroke {
  const head = new Float64Array(pts.length);
  let x0 = Infinity,
    y0 = Infinity,
    x1 = -Infinity,
    y1 = -Infinity;
  pts.forEach((p, i) => {
    head[i] = headDepth(v, surface, p[0], p[1]);
    x0 = Math.min(x0, p[0]);
    y0 = Math.min(y0, p[1]);
    x1 = Math.max(x1, p[0]);
    y1 = Math.max(y1, p[1]);
  });
  return { pts, head, box: [x0, y0, x1, y1] };
}

/** The crossings of the stroke with c's strands, or null when it crosses none of the strands c shows. */
export function strandCrossings(v: View, c: Cluster, st: CutStroke, field: DistanceField): StrandCrossings | null {
  const n = c.points.length;
  // a quick miss: the stroke's box against the control curve's, widened by the cluster's radius
  let x0 = Infinity,
    y0 = Infinity,
    x1 = -Infinity,
    y1 = -Infinity,
    near = Infinity;
  for (const p of c.points) {
    const q = project(v.cam, p, v.b);
    x0 = Math.min(x0, q.x);
    y0 = Math.min(y0, q.y);
    x1 = Math.max(x1, q.x);
    y1 = Math.max(y1, q.y);
    near = Math.min(near, q.depth);
  }
  if (!(near > v.cam.near)) return null;
  const pad = ((c.radius * 1.5 + 1) * v.b.focal) / near;
  const [sx0, sy0, sx1, sy1] = st.box;
  if (sx1 < x0 - pad || sx0 > x1 + pad || sy1 < y0 - pad || sy0 > y1 + pad) return null;
  const { strandLengths: _cuts, ...whole } = c;
  const strands = generateClusterStrands({ ...whole, density: 1 }, field).positions;
  const shown = strandCount(c.density);
  const u = new Float64Array(MAX_STRANDS).fill(Number.NaN);
  const sx = new Float64Array(n),
    sy = new Float64Array(n),
    sz = new Float64Array(n);
  const pts = st.pts;
  let depth = Infinity;
  const b = v.b,
    eye = v.cam.eye,
    half = [v.cam.width / 2, v.cam.height / 2] as const;
  for (let s = 0; s < MAX_STRANDS; s++) {
    const o = s * n * 3;
    for (let k = 0; k < n; k++) {
      const dx = strands[o + 3 * k]! - eye[0],
        dy = strands[o + 3 * k + 1]! - eye[1],
        dz = strands[o + 3 * k + 2]! - eye[2];
      const z = dx * b.forward[0] + dy * b.forward[1] + dz * b.forward[2];
      sz[k] = z;
      sx[k] = half[0] + ((dx * b.right[0] + dy * b.right[1] + dz * b.right[2]) * b.focal) / z;
      sy[k] = half[1] - ((dx * b.up[0] + dy * b.up[1] + dz * b.up[2]) * b.focal) / z;
    }
    const end = lengthOf(c.strandLengths, s) * (n - 1);
    let best = Number.NaN,
      bestDepth = Infinity;
    for (let k = 0; k + 1 < n && k < end && Number.isNaN(best); k++) {
      if (!(sz[k]! > v.cam.near) || !(sz[k + 1]! > v.cam.near)) continue;
      const ax = sx[k]!,
        ay = sy[k]!,
        bx = sx[k + 1]!,
        by = sy[k + 1]!;
      const lx = Math.min(ax, bx),
        hx = Math.max(ax, bx),
        ly = Math.min(ay, by),
        hy = Math.max(ay, by);
      let first = Infinity;
      for (let i = 0; i + 1 < pts.length; i++) {
        const p = pts[i]!,
          q = pts[i + 1]!;
        if (Math.max(p[0], q[0]) < lx || Math.min(p[0], q[0]) > hx) continue;
        if (Math.max(p[1], q[1]) < ly || Math.min(p[1], q[1]) > hy) continue;
        const rx = q[0] - p[0],
          ry = q[1] - p[1],
          ex = bx - ax,
          ey = by - ay;
        const den = rx * ey - ry * ex;
        if (Math.abs(den) < 1e-12) continue;
        const wx = ax - p[0],
          wy = ay - p[1];
        const along = (wx * ey - wy * ex) / den; // on the stroke segment
        const f = (wx * ry - wy * rx) / den; // on the strand segment, in the image
        if (along < 0 || along > 1 || f < 0 || f > 1) continue;
        // image parameter -> 3D parameter (perspective)
        const t = (f * sz[k]!) / (f * sz[k]! + (1 - f) * sz[k + 1]!);
        const zc = sz[k]! + (sz[k + 1]! - sz[k]!) * t;
        const head = Math.max(st.head[i]!, st.head[i + 1]!);
        if (!inFront(zc, head, c.radius)) continue;
        if (t < first) {
          first = t;
          bestDepth = zc;
        }
      }
      if (first <= 1 && k + first <= end) best = k + first;
    }
    u[s] = best;
    if (s < shown && !Number.isNaN(best)) depth = Math.min(depth, bestDepth);
  }
  return depth < Infinity ? { cluster: c, u, depth } : null;
}

/** The cluster with its strands cut at the crossings and its curve cut where the longest now ends. */
export function cutStrands(x: StrandCrossings, field: DistanceField): Cluster {
  const c = x.cluster;
  const n = c.points.length;
  const ends = new Float64Array(MAX_STRANDS);
  let longest = 0;
  for (let s = 0; s < MAX_STRANDS; s++) {
    const was = lengthOf(c.strandLengths, s) * (n - 1);
    const at = x.u[s]!;
    ends[s] = Number.isNaN(at) ? was : Math.min(was, at);
    longest = Math.max(longest, ends[s]!);
  }
  let curve = c;
  let k = n - 2,
    t = 1;
  if (longest < n - 1 - 1e-9) {
    k = Math.floor(longest);
    t = longest - k;
    if (t < 1e-6 && k > 0) {
      k--;
      t = 1;
    }
    curve = trimAt(c, { k, t }, field);
  }
  // each strand's end on the new curve: unchanged up to point k, stretched over the shorter tip segment
  const m = curve.points.length;
  const lengths = Array.from(ends, (e) => {
    const u = e <= k ? e : k + (t > 0 ? Math.min(1, (e - k) / t) : 1);
    return Math.min(1, Math.round(u / (m - 1) / STEP) * STEP);
  });
  return withChanges(curve, { strandLengths: lengths });
}

/** Level 1: the cluster crossed nearest the viewer; level 2: every cluster whose strands it crosses. */
export function strandCutsOf(
  v: View,
  clusters: readonly Cluster[],
  pts: readonly P2[],
  surface: Surface,
  field: DistanceField,
  level: 1 | 2,
): Map<number, Cluster> {
  const st = cutStroke(v, surface, pts);
  const hits = clusters.map((c) => strandCrossings(v, c, st, field)).filter((h) => h !== null);
  const front = level === 1 && hits.length > 1 ? [hits.reduce((a, b) => (b.depth < a.depth ? b : a))] : hits;
  return new Map(front.map((h) => [h.cluster.id, cutStrands(h, field)]));
}
