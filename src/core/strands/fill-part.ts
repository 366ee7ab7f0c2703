// One share of a full fill build: some groups of a layout shaped into one buffer. The calling
// thread and a worker each take one (fill-pool.ts), so both cores shape at once; the sync build
// takes them all. Free of any worker API.
import type { DistanceField } from '../surface/distance-field.ts';
import { FILL_NEIGHBOURS, type FillLayout, type FillSource, shapeFill } from './fill.ts';
import type { FillRoots } from './fill-roots.ts';
import { sampleCluster, type Sampled } from './fill-sample.ts';
import { mostPoints, packInPlace, shapeStrands2 } from './fill2-shape.ts';
import { sampleCluster2, type Sampled2 } from './fill2-sample.ts';

/** Groups of a layout to shape: per group its cluster index, root range [start, end) and points per strand. */
export interface FillPart {
  readonly roots: Int32Array;
  readonly nb: Int32Array;
  readonly w: Float64Array;
  /** cluster, start, end, n per group (start and end index roots). */
  readonly groups: Int32Array;
  /** Fill version 2: each root's fade (FillLayout.fade); absent, the first shaping. */
  readonly fade?: Float64Array;
}

/** Float offsets of each group's strands in a part's buffer, and the buffer's length. */
export function partOffsets(part: FillPart): { offsets: Int32Array; floats: number } {
  const G = part.groups.length / 4;
  const offsets = new Int32Array(G);
  let floats = 0;
  for (let g = 0; g < G; g++) {
    offsets[g] = floats;
    floats += (part.groups[4 * g + 2]! - part.groups[4 * g + 1]!) * part.groups[4 * g + 3]! * 3;
  }
  return { offsets, floats };
}

/**
 * The groups [from, to) of a layout as a part: the layout's own arrays when it is the whole
 * layout (no copy), else copies of their roots (what a worker is sent).
 */
export function layoutPart(
  layout: FillLayout,
  pointsOf: (group: FillLayout['groups'][number]) => number,
  from: number,
  to: number,
  copy: boolean,
): FillPart {
  const K = FILL_NEIGHBOURS;
  const gs = layout.groups.slice(from, to);
  const groups = new Int32Array(gs.length * 4);
  if (!copy) {
    gs.forEach((g, i) => {
      groups.set([g.cluster, g.start, g.end, pointsOf(g)], 4 * i);
    });
    return layout.fade
      ? { roots: layout.roots, nb: layout.nb, w: layout.w, groups, fade: layout.fade }
      : { roots: layout.roots, nb: layout.nb, w: layout.w, groups };
  }
  let count = 0;
  for (const g of gs) count += g.end - g.start;
  const roots = new Int32Array(count),
    nb = new Int32Array(count * K),
    w = new Float64Array(count * K);
  const fade = layout.fade ? new Float64Array(count) : null;
  let at = 0;
  gs.forEach((g, i) => {
    roots.set(layout.roots.subarray(g.start, g.end), at);
    nb.set(layout.nb.subarray(g.start * K, g.end * K), at * K);
    w.set(layout.w.subarray(g.start * K, g.end * K), at * K);
    fade?.set(layout.fade!.subarray(g.start, g.end), at);
    groups.set([g.cluster, at, at + g.end - g.start, pointsOf(g)], 4 * i);
    at += g.end - g.start;
  });
  return fade ? { roots, nb, w, groups, fade } : { roots, nb, w, groups };
}

/**
 * Shapes every group of a part into one buffer (group after group) and its colours (per strand).
 * `sample` gives cluster i sampled at n points, `sample2` sampled for version 2 (a cache may
 * stand behind either). A part with fades is shaped by version 2: each group's point count is
 * then set from its strands' lengths (written into part.groups), and the lengths come back too.
 */
export function shapePart(
  clusters: readonly FillSource[],
  pool: Pick<FillRoots, 'positions' | 'normals'>,
  part: FillPart,
  field: DistanceField,
  sample: (cluster: number, n: number) => Sampled = (i, n) => sampleCluster(clusters[i]!, n, field),
  sample2: (cluster: number) => Sampled2 = (i) => sampleCluster2(clusters[i]!, field),
): { positions: Float32Array; colours: Float32Array; reals?: Int32Array } {
  const G = part.groups.length / 4;
  let strands = 0;
  for (let g = 0; g < G; g++) strands += part.groups[4 * g + 2]! - part.groups[4 * g + 1]!;
  if (part.fade) return shapePart2(clusters, pool, part, field, sample2, strands);
  const { offsets, floats } = partOffsets(part);
  const positions = new Float32Array(floats),
    colours = new Float32Array(strands * 3);
  let s = 0;
  for (let g = 0; g < G; g++) {
    const start = part.groups[4 * g + 1]!,
      end = part.groups[4 * g + 2]!,
      n = part.groups[4 * g + 3]!;
    const table: (Sampled | undefined)[] = [];
    shapeFill(
      clusters,
      pool,
      part,
      start,
      end,
      n,
      table,
      (i) => sample(i, n),
      field,
      positions,
      colours,
      offsets[g]!,
      s,
    );
    s += end - start;
  }
  return { positions, colours };
}

/**
 * Version 2's shapePart, group by group: its strands, each with its own points, then packed with
 * the group's point count (its longest strand's, written into part.groups). The buffer is sized
 * by the counts the part was planned with (each group's most, layoutPart), the groups packed at
 * its start as partOffsets reads them once their counts are set.
 */
function shapePart2(
  clusters: readonly FillSource[],
  pool: Pick<FillRoots, 'positions' | 'normals'>,
  part: FillPart,
  field: DistanceField,
  sample2: (cluster: number) => Sampled2,
  strands: number,
): { positions: Float32Array; colours: Float32Array; reals: Int32Array } {
  const G = part.groups.length / 4;
  // one table for every group: a cluster's samples do not depend on the point count
  const table: (Sampled2 | undefined)[] = [];
  const reals = new Int32Array(strands);
  const positions = new Float32Array(partOffsets(part).floats);
  const colours = new Float32Array(strands * 3);
  let s = 0,
    at = 0;
  for (let g = 0; g < G; g++) {
    const start = part.groups[4 * g + 1]!,
      end = part.groups[4 * g + 2]!,
      cap = part.groups[4 * g + 3]!;
    const count = end - start;
    // shaped at the planned count's stride where the group goes, then moved down to its own
    shapeStrands2(clusters, pool, part, start, end, cap, table, sample2, field, positions, at, reals, s, colours, s);
    const n = mostPoints(reals, s, s + count);
    part.groups[4 * g + 3] = n;
    packInPlace(positions, at, cap, reals, s, count, n);
    s += count;
    at += count * n * 3;
  }
  return { positions: positions.subarray(0, at), colours, reals };
}
