// The strand worker's whole job, free of any worker API: Node's worker_threads entry and the
// browser's Web Worker entry both just pass messages through this.
import type { Vec3 } from '../math/vec3.ts';
import { strandCount } from '../hair/cluster.ts';
import { GridDistanceField, type DistanceField, type FieldGrid } from '../surface/distance-field.ts';
import type { FillSource } from './fill.ts';
import { type FillPart, shapePart } from './fill-part.ts';
import type { FillRoots } from './fill-roots.ts';
import { type KeptRoots, keepRoots2, type LayoutInput2 } from './fill2.ts';
import { generateInto, type ClusterLike } from './generate.ts';

/** Main -> worker: the distance field grid, once. */
export interface InitMessage {
  readonly type: 'init';
  readonly grid: FieldGrid;
}

/** Main -> worker: clusters to generate (plain data, structured-cloned). */
export interface JobMessage {
  readonly type: 'job';
  readonly job: number;
  readonly clusters: readonly ClusterLike[];
}

/** Worker -> main: all strands of the job in one transferred buffer, cluster after cluster. */
export interface ResultMessage {
  readonly type: 'result';
  readonly job: number;
  readonly positions: Float32Array;
  /** Per cluster: float offset into positions, strand count, points per strand. */
  readonly layout: Int32Array;
}

export interface ErrorMessage {
  readonly type: 'error';
  readonly job: number;
  readonly message: string;
}

/** Main -> worker: the fill roots of the surface (positions, normals and ranks), once per surface. */
export interface FillRootsMessage {
  readonly type: 'fill-roots';
  readonly positions: Float64Array;
  readonly normals: Float64Array;
  readonly rank: Float64Array;
}

/** Main -> worker: fill version 2's layout of the roots [from, to) (the worker's share of it). */
export interface FillLayoutMessage {
  readonly type: 'fill-layout';
  readonly job: number;
  readonly input: LayoutInput2;
  readonly from: number;
  readonly to: number;
}

/** Worker -> main: the share's kept roots, transferred. */
export interface FillKeptMessage {
  readonly type: 'fill-kept';
  readonly job: number;
  readonly kept: KeptRoots;
}

/** Main -> worker: groups of a fill layout to shape, with the clusters that shape them. */
export interface FillJobMessage {
  readonly type: 'fill-job';
  readonly job: number;
  readonly clusters: readonly FillSource[];
  readonly part: FillPart;
}

/** Worker -> main: the part's strands (group after group) and their colours, transferred. */
export interface FillResultMessage {
  readonly type: 'fill-result';
  readonly job: number;
  readonly positions: Float32Array;
  readonly colours: Float32Array;
  /** Fill version 2: each strand's own point count and each group's points per strand (their most). */
  readonly reals?: Int32Array;
  readonly points?: Int32Array;
}

/** Everything main sends a worker, and everything it answers. */
export type WorkerIn = InitMessage | JobMessage | FillRootsMessage | FillJobMessage | FillLayoutMessage;
export type WorkerOut = ResultMessage | ErrorMessage | FillResultMessage | FillKeptMessage;

export type WorkerReply = { readonly message: WorkerOut; readonly transfer: ArrayBuffer[] };

/** Float count of a cluster's strands. */
export const strandFloats = (c: Pick<ClusterLike, 'density' | 'points'>): number =>
  strandCount(c.density) * c.points.length * 3;

/** Generates a list of clusters into one buffer (what a worker does for a job). */
export function generateBatch(
  clusters: readonly ClusterLike[],
  field: DistanceField,
): { positions: Float32Array; layout: Int32Array } {
  let total = 0;
  for (const c of clusters) total += strandFloats(c);
  const positions = new Float32Array(total);
  const layout = new Int32Array(clusters.length * 3);
  let off = 0;
  clusters.forEach((c, i) => {
    layout[i * 3] = off;
    layout[i * 3 + 1] = strandCount(c.density);
    layout[i * 3 + 2] = c.points.length;
    off += generateInto(c, field, positions, off);
  });
  return { positions, layout };
}

/** A message handler holding the worker's field. */
export function createWorkerHandler(): (msg: WorkerIn) => WorkerReply | null {
  let field: GridDistanceField | null = null;
  let roots: FillRoots | null = null;
  return (msg) => {
    if (msg.type === 'init') {
      const g = msg.grid;
      field = new GridDistanceField({ origin: g.origin as Vec3, cell: g.cell, dims: g.dims, values: g.values });
      return null;
    }
    if (msg.type === 'fill-roots') {
      roots = { count: msg.rank.length, positions: msg.positions, normals: msg.normals, rank: msg.rank };
      return null;
    }
    if (msg.type === 'fill-layout') {
      if (!roots)
        return {
          message: { type: 'error', job: msg.job, message: 'fill worker got a layout before its roots' },
          transfer: [],
        };
      try {
        const kept = keepRoots2(msg.input, roots, msg.from, msg.to);
        return {
          message: { type: 'fill-kept', job: msg.job, kept },
          transfer: [kept.root.buffer, kept.nb.buffer, kept.w.buffer, kept.fade.buffer] as ArrayBuffer[],
        };
      } catch (e) {
        return { message: { type: 'error', job: msg.job, message: String(e) }, transfer: [] };
      }
    }
    if (msg.type === 'fill-job') {
      if (!field || !roots)
        return {
          message: { type: 'error', job: msg.job, message: 'fill worker got a job before its field and roots' },
          transfer: [],
        };
      try {
        const { positions, colours, reals } = shapePart(msg.clusters, roots, msg.part, field);
        if (!reals)
          return {
            message: { type: 'fill-result', job: msg.job, positions, colours },
            transfer: [positions.buffer as ArrayBuffer, colours.buffer as ArrayBuffer],
          };
        const G = msg.part.groups.length / 4;
        const points = Int32Array.from({ length: G }, (_, g) => msg.part.groups[4 * g + 3]!);
        return {
          message: { type: 'fill-result', job: msg.job, positions, colours, reals, points },
          transfer: [
            positions.buffer as ArrayBuffer,
            colours.buffer as ArrayBuffer,
            reals.buffer as ArrayBuffer,
            points.buffer as ArrayBuffer,
          ],
        };
      } catch (e) {
        return { message: { type: 'error', job: msg.job, message: String(e) }, transfer: [] };
      }
    }
    if (!field)
      return {
        message: { type: 'error', job: msg.job, message: 'strand worker got a job before its field' },
        transfer: [],
      };
    try {
      const { positions, layout } = generateBatch(msg.clusters, field);
      return {
        message: { type: 'result', job: msg.job, positions, layout },
        transfer: [positions.buffer as ArrayBuffer, layout.buffer as ArrayBuffer],
      };
    } catch (e) {
      return { message: { type: 'error', job: msg.job, message: String(e) }, transfer: [] };
    }
  };
}
