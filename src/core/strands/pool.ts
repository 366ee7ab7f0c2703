// A pool of strand workers behind a tiny interface, so Node (worker_threads) and the browser
// (Web Workers) share the same splitting, protocol and result assembly.
import type { Cluster } from '../hair/cluster.ts';
import { clusterFields } from '../hair/cluster-schema.ts';
import type { DistanceField, FieldGrid } from '../surface/distance-field.ts';
import type { ClusterLike } from './generate.ts';
import type { ClusterStrands } from './types.ts';
import { generateBatch, strandFloats, type ResultMessage, type WorkerIn, type WorkerOut } from './worker-core.ts';

/** The little a pool needs from a worker. */
export interface WorkerLike {
  post(msg: WorkerIn, transfer?: Transferable[]): void;
  onReply(cb: (msg: WorkerOut) => void): void;
  terminate(): void;
}

/** Adapts a browser Web Worker (or anything with postMessage/addEventListener) to WorkerLike. */
export function webWorkerLike(w: {
  postMessage(m: unknown, t?: Transferable[]): void;
  addEventListener(type: 'message', cb: (e: { data: unknown }) => void): void;
  terminate(): void;
}): WorkerLike {
  return {
    post: (m, t) => w.postMessage(m, t ?? []),
    onReply: (cb) => w.addEventListener('message', (e) => cb(e.data as WorkerOut)),
    terminate: () => w.terminate(),
  };
}

/** Plain data of a cluster for a worker (drops colour and pins, which generation does not read). */
const plain = (c: ClusterLike): ClusterLike => clusterFields(c, ['colour', 'pins']);

export class StrandPool {
  private readonly workers: WorkerLike[];
  private readonly pending = new Map<number, { resolve: (m: ResultMessage) => void; reject: (e: Error) => void }>();
  private nextJob = 1;
  private readonly local: DistanceField | undefined;

  /**
   * Sends the field grid (copied) to each of `count` workers made by spawn. With `local` (the
   * same field), the calling thread takes a share of every job too, so one worker on a 2-core
   * machine keeps both cores busy without a third thread.
   */
  constructor(grid: FieldGrid, spawn: () => WorkerLike, count = 2, local?: DistanceField) {
    this.local = local;
    this.workers = Array.from({ length: Math.max(1, count) }, () => {
      const w = spawn();
      w.onReply((m) => {
        const p = this.pending.get(m.job);
        if (!p) return;
        this.pending.delete(m.job);
        if (m.type === 'result') p.resolve(m);
        else if (m.type === 'error') p.reject(new Error(m.message));
      });
      const values = grid.values.slice(); // each worker gets its own copy, moved rather than cloned
      w.post({ type: 'init', grid: { origin: grid.origin, cell: grid.cell, dims: grid.dims, values } }, [
        values.buffer,
      ]);
      return w;
    });
  }

  /** Threads sharing a job: the workers, plus the calling thread when it has a local field. */
  get size(): number {
    return this.workers.length + (this.local ? 1 : 0);
  }

  /**
   * Strands of all clusters, split over the workers in contiguous runs of about equal work;
   * results come back in the clusters' order, each a view into its worker's buffer.
   */
  async generate(clusters: readonly (Cluster | ClusterLike)[]): Promise<ClusterStrands[]> {
    const n = this.size;
    let total = 0;
    for (const c of clusters) total += strandFloats(c) + 1;
    const parts: ClusterLike[][] = Array.from({ length: n }, () => []);
    let acc = 0;
    for (const c of clusters) {
      const part = Math.min(n - 1, Math.floor((acc * n) / Math.max(1, total)));
      parts[part]!.push(plain(c));
      acc += strandFloats(c) + 1;
    }
    // workers first, so they run while this thread does its own share (the last part)
    const pending = parts.slice(0, this.workers.length).map((part, i) =>
      part.length === 0
        ? null
        : new Promise<ResultMessage | { positions: Float32Array; layout: Int32Array }>((resolve, reject) => {
            const job = this.nextJob++;
            this.pending.set(job, { resolve, reject });
            this.workers[i]!.post({ type: 'job', job, clusters: part });
          }),
    );
    if (this.local) pending.push(Promise.resolve(generateBatch(parts[n - 1]!, this.local)));
    const replies = await Promise.all(pending);
    const out: ClusterStrands[] = [];
    replies.forEach((r, i) => {
      if (!r) return;
      parts[i]!.forEach((c, j) => {
        const off = r.layout[j * 3]!,
          count = r.layout[j * 3 + 1]!,
          per = r.layout[j * 3 + 2]!;
        out.push({
          clusterId: c.id,
          strandCount: count,
          pointsPerStrand: per,
          positions: r.positions.subarray(off, off + count * per * 3),
        });
      });
    });
    return out;
  }

  close(): void {
    for (const w of this.workers) w.terminate();
    for (const p of this.pending.values()) p.reject(new Error('strand pool closed'));
    this.pending.clear();
  }
}
