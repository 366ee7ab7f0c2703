// A full fill build on both cores: the calling thread and one worker each shape about half the
// strand points of a layout (FillCache.build). One worker and not two, so that on a 2-core
// machine the page's own thread works instead of waiting.
import type { FieldGrid } from '../surface/distance-field.ts';
import type { FillLayout, FillSource } from './fill.ts';
import { type FillPart, layoutPart } from './fill-part.ts';
import type { FillRoots } from './fill-roots.ts';
import type { WorkerLike } from './pool.ts';
import { groupRoots2, type KeptRoots, keepRoots2, type LayoutInput2, splitRoots2 } from './fill2.ts';
import type { FillKeptMessage, FillResultMessage } from './worker-core.ts';

/** One share of a build: its groups (indices into layout.groups) and their strands. */
export interface FillShare {
  readonly from: number;
  readonly to: number;
  readonly part: FillPart;
  readonly positions: Float32Array;
  readonly colours: Float32Array;
  /** Fill version 2: each strand's own point count (the part's groups then hold their most). */
  readonly reals?: Int32Array;
}

const sourceOf = (c: FillSource): FillSource => ({
  points: c.points,
  twist: c.twist,
  radius: c.radius,
  frizz: c.frizz,
  colour: c.colour,
  rootNormal: c.rootNormal,
  seed: c.seed,
  density: c.density,
  pins: c.pins,
  ...(c.strandLengths ? { strandLengths: c.strandLengths } : {}),
});

/** Per strand, what its neighbours, weights and end cost, in points' worth (version 2). */
const STRAND_WORK = 4;

/**
 * About how long a group takes to shape: its points; with version 2's fades, each strand's
 * share of the planned count n (a faded strand is that much shorter) and its own setup.
 */
function workOf(layout: FillLayout, g: FillLayout['groups'][number], n: number): number {
  const fade = layout.fade;
  if (!fade) return (g.end - g.start) * n;
  let w = 0;
  for (let r = g.start; r < g.end; r++) w += STRAND_WORK + fade[r]! * n;
  return w;
}

export class FillPool {
  private readonly worker: WorkerLike;
  private readonly pending = new Map<
    number,
    { resolve: (m: FillResultMessage | FillKeptMessage) => void; reject: (e: Error) => void }
  >();
  private nextJob = 1;
  private sentRoots: FillRoots | null = null;

  /** Sends the field grid (copied) to one worker made by spawn (an entry of worker-core.ts). */
  constructor(grid: FieldGrid, spawn: () => WorkerLike) {
    this.worker = spawn();
    this.worker.onReply((m) => {
      const p = this.pending.get(m.job);
      if (!p) return;
      this.pending.delete(m.job);
      if (m.type === 'fill-result' || m.type === 'fill-kept') p.resolve(m);
      else if (m.type === 'error') p.reject(new Error(m.message));
    });
    const values = grid.values.slice();
    this.worker.post({ type: 'init', grid: { origin: grid.origin, cell: grid.cell, dims: grid.dims, values } }, [
      values.buffer,
    ]);
  }

  /**
   * Shapes every group of the layout: the worker takes the first groups, about half the work,
   * while `local` shapes the rest on this thread. The shares come back in the layout's order.
   */
  async shape(
    clusters: readonly FillSource[],
    roots: FillRoots,
    layout: FillLayout,
    pointsOf: (group: FillLayout['groups'][number]) => number,
    local: (part: FillPart) => { positions: Float32Array; colours: Float32Array; reals?: Int32Array },
  ): Promise<FillShare[]> {
    this.sendRoots(roots);
    const G = layout.groups.length;
    const work = Float64Array.from(layout.groups, (g) => workOf(layout, g, pointsOf(g)));
    let total = 0;
    for (let g = 0; g < G; g++) total += work[g]!;
    let split = 0,
      acc = 0;
    while (split < G && acc < total / 2) acc += work[split++]!;
    const theirs = layoutPart(layout, pointsOf, 0, split, true);
    const job = this.nextJob++;
    const reply = this.reply(job) as Promise<FillResultMessage>;
    // the part's root lists were copied for the worker: moved, not copied again (this thread keeps
    // only the group table, which says where each group lies in the worker's buffer)
    const moved = [theirs.roots.buffer as ArrayBuffer, theirs.nb.buffer as ArrayBuffer, theirs.w.buffer as ArrayBuffer];
    if (theirs.fade) moved.push(theirs.fade.buffer as ArrayBuffer);
    this.worker.post(
      { type: 'fill-job', job, clusters: clusters.map(sourceOf), part: { ...theirs, groups: theirs.groups.slice() } },
      moved,
    );
    const mine = layoutPart(layout, pointsOf, split, G, false);
    const own = local(mine);
    const r = await reply;
    // version 2: the worker set its groups' point counts from its strands' lengths
    if (r.points) for (let g = 0; g < r.points.length; g++) theirs.groups[4 * g + 3] = r.points[g]!;
    return [
      {
        from: 0,
        to: split,
        part: theirs,
        positions: r.positions,
        colours: r.colours,
        ...(r.reals ? { reals: r.reals } : {}),
      },
      { from: split, to: G, part: mine, ...own },
    ];
  }

  /**
   * Fill version 2's layout on both cores: the worker keeps the growing roots of the pool's second
   * half (by the work they take, splitRoots2) while this thread does the first; grouped here. The
   * same layout as fillLayout2.
   */
  async layout2(input: LayoutInput2, roots: FillRoots, clusters: number): Promise<FillLayout> {
    this.sendRoots(roots);
    const half = splitRoots2(input, roots);
    const job = this.nextJob++;
    const reply = this.reply(job) as Promise<FillKeptMessage>;
    this.worker.post({
      type: 'fill-layout',
      job,
      input: { ...input, clusters: input.clusters.slice() },
      from: half,
      to: roots.count,
    });
    const mine: KeptRoots = keepRoots2(input, roots, 0, half);
    const theirs = (await reply).kept;
    return groupRoots2([mine, theirs], clusters);
  }

  private sendRoots(roots: FillRoots): void {
    if (this.sentRoots === roots) return;
    // copies: the caller keeps its roots
    this.worker.post({
      type: 'fill-roots',
      positions: roots.positions.slice(),
      normals: roots.normals.slice(),
      rank: roots.rank.slice(),
    });
    this.sentRoots = roots;
  }

  private reply(job: number): Promise<FillResultMessage | FillKeptMessage> {
    return new Promise((resolve, reject) => this.pending.set(job, { resolve, reject }));
  }

  close(): void {
    this.worker.terminate();
    for (const p of this.pending.values()) p.reject(new Error('fill pool closed'));
    this.pending.clear();
  }
}
