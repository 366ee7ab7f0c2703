// The curves an export writes: every strand, or each cluster's control curve (its guide),
// flattened into one list with the cluster each came from.
import type { Colour, Hairstyle } from '../hair/hairstyle.ts';
import { strandWidthCm } from '../hair/strand-width.ts';
import type { ClusterStrands } from '../strands/types.ts';
import type { HairStrands } from '../strands/hair-strands.ts';

export type CurveMode = 'strands' | 'guides';

export interface CurveSet {
  /** Points per curve. */
  readonly counts: Int32Array;
  /** xyz per point, curve after curve, root first. */
  readonly points: Float32Array | Float64Array;
  /** Index (in style.clusters) of the cluster each curve belongs to. */
  readonly clusterIndex: Int32Array;
  readonly colours: readonly Colour[];
}

/** Guides have one width, cm; strands are as wide as the page draws them (strandWidths). */
export const GUIDE_WIDTH_CM = 0.05;
/**
 * The widths files of hairstyles made before fill version 2 carry (cm, root to tip, linear):
 * a fifth of what the page draws, so Blender renders them sparse; their files keep their bytes.
 */
export const FIRST_ROOT_WIDTH_CM = 0.008;
export const FIRST_TIP_WIDTH_CM = 0.003;

/** The widest a strand gets (its root), cm: what extents are padded by. */
export const strandRootWidth = (pageWidths: boolean): number => (pageWidths ? strandWidthCm(0) : FIRST_ROOT_WIDTH_CM);

/**
 * Widths (cm) at the n points of a strand, root to tip: what the page covers there
 * (`pageWidths`, hair made since fill version 2), or the first files' linear taper.
 */
export function strandWidths(n: number, pageWidths: boolean): Float64Array {
  const row = new Float64Array(n);
  for (let j = 0; j < n; j++)
    row[j] = pageWidths
      ? strandWidthCm(j / Math.max(1, n - 1))
      : FIRST_ROOT_WIDTH_CM + ((FIRST_TIP_WIDTH_CM - FIRST_ROOT_WIDTH_CM) * j) / Math.max(1, n - 1);
  return row;
}

/** Curves of one cluster (or fill group) that all have the same number of points. */
export interface CurveBlock {
  /** xyz per point, curve after curve, root first (a view into the strands; never written to). */
  readonly points: Float32Array | Float64Array;
  readonly curves: number;
  readonly pointsPerCurve: number;
  /** Index (in style.clusters) of the cluster the curves belong to. */
  readonly clusterIndex: number;
}

/** An export's curves block by block, in the order they are written; blocks without curves are left out. */
export interface CurveBlocks {
  readonly blocks: readonly CurveBlock[];
  readonly colours: readonly Colour[];
  readonly curveCount: number;
  readonly pointCount: number;
}

/**
 * Every strand (each cluster's, then the fill groups', each with the cluster it is nearest to,
 * coloured as it), or each cluster's control curve, without copying them.
 */
export function curveBlocks(style: Hairstyle, mode: CurveMode, strands?: HairStrands): CurveBlocks {
  const cl = style.clusters;
  const colours = cl.map((c) => c.colour);
  const blocks: CurveBlock[] = [];
  let curveCount = 0,
    pointCount = 0;
  const add = (b: CurveBlock): void => {
    if (b.curves === 0) return;
    blocks.push(b);
    curveCount += b.curves;
    pointCount += b.curves * b.pointsPerCurve;
  };
  if (mode === 'guides') {
    cl.forEach((c, i) => {
      const points = new Float64Array(c.points.length * 3);
      for (let k = 0; k < c.points.length; k++) points.set(c.points[k]!, k * 3);
      add({ points, curves: 1, pointsPerCurve: c.points.length, clusterIndex: i });
    });
    return { blocks, colours, curveCount, pointCount };
  }
  if (!strands) throw new Error('exporting strands needs the generated strands');
  const view = (s: ClusterStrands, i: number): CurveBlock => ({
    points: s.positions.subarray(0, s.strandCount * s.pointsPerStrand * 3),
    curves: s.strandCount,
    pointsPerCurve: s.pointsPerStrand,
    clusterIndex: i,
  });
  cl.forEach((c, i) => {
    const s = strands.clusters.get(c.id);
    if (!s) throw new Error(`no strands were generated for cluster ${c.id}`);
    add(view(s, i));
  });
  const byId = new Map(cl.map((c, i) => [c.id, i]));
  for (const g of strands.fill.values()) {
    const i = byId.get(g.sourceId);
    if (i !== undefined) add(view(g, i));
  }
  return { blocks, colours, curveCount, pointCount };
}

/** The same curves flattened into one list (tests compare a file against it). */
export function collectCurves(style: Hairstyle, mode: CurveMode, strands?: HairStrands): CurveSet {
  const b = curveBlocks(style, mode, strands);
  const counts = new Int32Array(b.curveCount),
    clusterIndex = new Int32Array(b.curveCount),
    points = mode === 'guides' ? new Float64Array(b.pointCount * 3) : new Float32Array(b.pointCount * 3);
  let k = 0,
    o = 0;
  for (const blk of b.blocks) {
    counts.fill(blk.pointsPerCurve, k, k + blk.curves);
    clusterIndex.fill(blk.clusterIndex, k, k + blk.curves);
    k += blk.curves;
    points.set(blk.points, o);
    o += blk.points.length;
  }
  return { counts, points, clusterIndex, colours: b.colours };
}
