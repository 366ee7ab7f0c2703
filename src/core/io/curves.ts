// The curves an export writes: every strand, or each cluster's control curve (its guide),
// flattened into one list with the cluster each came from.
import type { Colour, Hairstyle } from '../hair/hairstyle.ts';
import type { ClusterStrands } from '../strands/types.ts';

export type CurveMode = 'strands' | 'guides';

export interface CurveSet {
  /** Points per curve. */
  readonly counts: Int32Array;
  /** xyz per point, curve after curve, root first. */
  readonly points: Float32Array | Float64Array;
  /** Index (in style.clusters) of the cluster each curve belongs to. */
  readonly clusterIndex: Int32Array;
  readonly colours: readonly Colour[];
  /** Ids of the clusters, by cluster index. */
}

/** Hair widths in cm: strands taper from root to tip; guides have one width. */
export const STRAND_ROOT_WIDTH_CM = 0.008;
export const STRAND_TIP_WIDTH_CM = 0.003;
export const GUIDE_WIDTH_CM = 0.05;

export function collectCurves(
  style: Hairstyle,
  mode: CurveMode,
  strands?: ReadonlyMap<number, ClusterStrands>,
): CurveSet {
  const cl = style.clusters;
  const colours = cl.map((c) => c.colour);
  if (mode === 'guides') {
    let np = 0;
    for (const c of cl) np += c.points.length;
    const counts = new Int32Array(cl.length),
      clusterIndex = new Int32Array(cl.length),
      points = new Float64Array(np * 3);
    let o = 0;
    cl.forEach((c, i) => {
      counts[i] = c.points.length;
      clusterIndex[i] = i;
      for (const p of c.points) {
        points[o++] = p[0];
        points[o++] = p[1];
        points[o++] = p[2];
      }
    });
    return { counts, points, clusterIndex, colours };
  }
  if (!strands) throw new Error('exporting strands needs the generated strands');
  let nc = 0,
    nf = 0;
  const list: ClusterStrands[] = [];
  for (const c of cl) {
    const s = strands.get(c.id);
    if (!s) throw new Error(`no strands were generated for cluster ${c.id}`);
    list.push(s);
    nc += s.strandCount;
    nf += s.strandCount * s.pointsPerStrand * 3;
  }
  // fill groups (ids below 0: minus the id of the cluster they are nearest to) follow, coloured as it
  const byId = new Map(cl.map((c, i) => [c.id, i]));
  const owner: number[] = list.map((_, i) => i);
  for (const [id, s] of strands) {
    const i = id < 0 ? byId.get(-id) : undefined;
    if (i === undefined) continue;
    list.push(s);
    owner.push(i);
    nc += s.strandCount;
    nf += s.strandCount * s.pointsPerStrand * 3;
  }
  const counts = new Int32Array(nc),
    clusterIndex = new Int32Array(nc),
    points = new Float32Array(nf);
  let k = 0,
    o = 0;
  list.forEach((s, i) => {
    counts.fill(s.pointsPerStrand, k, k + s.strandCount);
    clusterIndex.fill(owner[i]!, k, k + s.strandCount);
    k += s.strandCount;
    points.set(s.positions.subarray(0, s.strandCount * s.pointsPerStrand * 3), o);
    o += s.strandCount * s.pointsPerStrand * 3;
  });
  return { counts, points, clusterIndex, colours };
}
