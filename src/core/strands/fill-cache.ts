// Fill strands of a hairstyle, regenerated only where they depend on what changed (as StrandCache
// does for clusters): the layout (which clusters shape which root) is kept while no cluster's id,
// root, radius or density and not the fill density changed; a group whose clusters are all the
// same objects keeps its very FillGroup object (the renderer skips re-uploading it); in a group
// where some changed, only the strands they shape are shaped again.
import type { Cluster } from '../hair/cluster.ts';
import type { Hairstyle } from '../hair/hairstyle.ts';
import { fillOn } from '../hair/hairstyle.ts';
import type { DistanceField } from '../surface/distance-field.ts';
import type { TriMesh } from '../surface/mesh.ts';
import { type FillLayout, type FillGroup, FILL_NEIGHBOURS, fillLayout, layoutKey, shapeFill } from './fill.ts';
import { type FillPart, layoutPart, partOffsets, shapePart } from './fill-part.ts';
import type { FillPool } from './fill-pool.ts';
import { type FillRoots, fillRoots } from './fill-roots.ts';
import { sampleCluster, type Sampled } from './fill-sample.ts';
import { clusterLengths, fill2Of, fillLayout2, groupPoints2, layoutInput2, layoutKey2 } from './fill2.ts';
import { mostPoints, packInPlace, packStrands2, runScratch, shapeStrands2 } from './fill2-shape.ts';
import { sampleCluster2, type Sampled2 } from './fill2-sample.ts';

interface GroupEntry {
  readonly group: FillGroup;
  /** Fill version 2: each strand's own point count (the group's is their most). */
  readonly reals?: Int32Array;
  /** The cluster objects the group's strands were shaped from, matching the layout group's deps. */
  readonly deps: readonly Cluster[];
  readonly start: number;
  readonly end: number;
}

const sameKey = (a: Float64Array, b: Float64Array): boolean => {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return false;
  return true;
};

type Group = FillLayout['groups'][number];

/** The shaping a style's fill asks for: its layout key, layout and points per strand of a group. */
function shapingOf(style: Hairstyle) {
  const v2 = fill2Of(style);
  const key = (): Float64Array => (v2 ? layoutKey2(style, v2) : layoutKey(style));
  const layout = (pool: FillRoots): FillLayout => (v2 ? fillLayout2(style, pool, v2) : fillLayout(style, pool));
  let pointsOf: (g: Group) => number;
  if (v2) {
    const lengths = clusterLengths(style.clusters);
    const pinned = Uint8Array.from(style.clusters, (c) => (c.pins.length > 0 ? 1 : 0));
    pointsOf = (g) => groupPoints2(lengths, pinned, g.deps, v2.reach);
  } else pointsOf = (g) => style.clusters[g.cluster]!.points.length;
  return { v2, key, layout, pointsOf };
}

export class FillCache {
  private readonly sampledOf = new WeakMap<Cluster, Map<number, Sampled>>();
  private readonly sampled2Of = new WeakMap<Cluster, Sampled2>();
  private key: Float64Array | null = null;
  private layout: FillLayout | null = null;
  private entries = new Map<number, GroupEntry>();
  /** Marks of stale cluster indices while an update runs (kept to skip an allocation per edit). */
  private stale = new Uint8Array(0);
  /** Version 2: marks of a group's strands with a stale neighbour, while an update runs. */
  private only = new Uint8Array(0);
  /** Group ids (minus the nearest cluster's id) reshaped by the last update. */
  changed: readonly number[] = [];
  /** Strands reshaped by the last update. */
  reshaped = 0;

  constructor(
    readonly mesh: TriMesh,
    readonly field: DistanceField,
  ) {}

  /**
   * Whether update(style) would shape every strand (fill just turned on, a new surface, a root,
   * radius or density changed): what build() does on two cores instead.
   */
  needsBuild(style: Hairstyle): boolean {
    if (!fillOn(style) || style.clusters.length === 0) return false;
    return this.key === null || this.entries.size === 0 || !sameKey(shapingOf(style).key(), this.key);
  }

  /** The fill groups of the style, by group id; empty with fill off. */
  update(style: Hairstyle): ReadonlyMap<number, FillGroup> {
    this.changed = [];
    this.reshaped = 0;
    const out = new Map<number, FillGroup>();
    if (!fillOn(style) || style.clusters.length === 0) {
      this.entries.clear();
      return out;
    }
    const pool = fillRoots(this.mesh);
    const shaping = shapingOf(style);
    const key = shaping.key();
    const keep = this.key !== null && this.layout !== null && sameKey(key, this.key);
    if (!keep) {
      this.layout = shaping.layout(pool);
      this.key = key;
    }
    const layout = this.layout!;
    if (!keep || this.entries.size === 0) {
      const part = layoutPart(layout, shaping.pointsOf, 0, layout.groups.length, false);
      return this.install(style, layout, [
        { from: 0, to: layout.groups.length, part, ...this.shapeLocal(style, part) },
      ]);
    }
    const cs = style.clusters;
    if (this.stale.length < cs.length) this.stale = new Uint8Array(cs.length);
    const stale = this.stale;
    const next = new Map<number, GroupEntry>();
    const changed: number[] = [];
    for (const g of layout.groups) {
      const src = cs[g.cluster]!;
      const id = -src.id;
      const old = this.entries.get(id);
      let entry: GroupEntry;
      if (old && old.start === g.start && old.end === g.end) {
        let any = false;
        for (let j = 0; j < g.deps.length; j++) {
          const i = g.deps[j]!;
          if (old.deps[j] !== cs[i]) {
            stale[i] = 1;
            any = true;
          }
        }
        if (!any) entry = old;
        else if (shaping.v2) entry = this.reshapeSome2(style, pool, layout, g, old, shaping.pointsOf(g));
        else if (old.group.pointsPerStrand === src.points.length) entry = this.reshapeSome(style, pool, layout, g, old);
        else entry = this.shapeGroup(style, pool, layout, g);
        for (let j = 0; j < g.deps.length; j++) stale[g.deps[j]!] = 0;
      } else
        entry = shaping.v2
          ? this.shapeGroup2(style, pool, layout, g, shaping.pointsOf(g))
          : this.shapeGroup(style, pool, layout, g);
      if (entry !== old) changed.push(id);
      next.set(id, entry);
      out.set(id, entry.group);
    }
    this.entries = next;
    this.changed = changed;
    return out;
  }

  /**
   * Like update, but a full build (needsBuild) is shaped on this thread and the pool's worker at
   * once; the next update(style) then has nothing left to do. Same bytes as update.
   */
  async build(style: Hairstyle, pool: FillPool): Promise<ReadonlyMap<number, FillGroup>> {
    if (!this.needsBuild(style)) return this.update(style);
    this.changed = [];
    this.reshaped = 0;
    const roots = fillRoots(this.mesh);
    const shaping = shapingOf(style);
    const key = shaping.key();
    // version 2's layout is shared with the worker too (the first shaping's is made here)
    const layout = shaping.v2
      ? await pool.layout2(layoutInput2(style, shaping.v2), roots, style.clusters.length)
      : shaping.layout(roots);
    const shares = await pool.shape(style.clusters, roots, layout, shaping.pointsOf, (part) =>
      this.shapeLocal(style, part),
    );
    this.key = key;
    this.layout = layout;
    return this.install(style, layout, shares);
  }

  clear(): void {
    this.entries.clear();
    this.key = null;
    this.layout = null;
  }

  /** A part shaped on this thread, through this cache's sampled curves. */
  private shapeLocal(style: Hairstyle, part: FillPart): { positions: Float32Array; colours: Float32Array } {
    const samplers = new Map<number, (i: number) => Sampled>();
    return shapePart(
      style.clusters,
      fillRoots(this.mesh),
      part,
      this.field,
      (i, n) => {
        let f = samplers.get(n);
        if (!f) samplers.set(n, (f = this.sampler(style, n)));
        return f(i);
      },
      this.sampler2(style),
    );
  }

  /** Every group of freshly shaped shares becomes an entry (views into the shares' buffers). */
  private install(
    style: Hairstyle,
    layout: FillLayout,
    shares: readonly {
      from: number;
      to: number;
      part: FillPart;
      positions: Float32Array;
      colours: Float32Array;
      reals?: Int32Array;
    }[],
  ): ReadonlyMap<number, FillGroup> {
    const out = new Map<number, FillGroup>();
    const next = new Map<number, GroupEntry>();
    const changed: number[] = [];
    for (const sh of shares) {
      const { offsets } = partOffsets(sh.part);
      let s = 0;
      for (let k = sh.from; k < sh.to; k++) {
        const g = layout.groups[k]!;
        const src = style.clusters[g.cluster]!;
        const n = sh.part.groups[4 * (k - sh.from) + 3]!;
        const count = g.end - g.start;
        const off = offsets[k - sh.from]!;
        const group: FillGroup = {
          clusterId: -src.id,
          sourceId: src.id,
          strandCount: count,
          pointsPerStrand: n,
          positions: sh.positions.subarray(off, off + count * n * 3),
          colours: sh.colours.subarray(3 * s, 3 * (s + count)),
        };
        const reals = sh.reals?.subarray(s, s + count);
        s += count;
        this.reshaped += count;
        changed.push(group.clusterId);
        const deps = depObjects(style, g.deps);
        next.set(
          group.clusterId,
          reals ? { group, reals, deps, start: g.start, end: g.end } : { group, deps, start: g.start, end: g.end },
        );
        out.set(group.clusterId, group);
      }
    }
    this.entries = next;
    this.changed = changed;
    return out;
  }

  private sampler(style: Hairstyle, n: number): (i: number) => Sampled {
    return (i) => {
      const c = style.clusters[i]!;
      let m = this.sampledOf.get(c);
      if (!m) this.sampledOf.set(c, (m = new Map()));
      let s = m.get(n);
      if (!s) m.set(n, (s = sampleCluster(c, n, this.field)));
      return s;
    };
  }

  /** Version 2: a cluster sampled once per cluster object, for every point count. */
  private sampler2(style: Hairstyle): (i: number) => Sampled2 {
    return (i) => {
      const c = style.clusters[i]!;
      let s = this.sampled2Of.get(c);
      if (!s) this.sampled2Of.set(c, (s = sampleCluster2(c, this.field)));
      return s;
    };
  }

  private shapeGroup(
    style: Hairstyle,
    pool: FillRoots,
    layout: FillLayout,
    g: FillLayout['groups'][number],
  ): GroupEntry {
    const src = style.clusters[g.cluster]!;
    const n = src.points.length;
    const count = g.end - g.start;
    const positions = new Float32Array(count * n * 3);
    const colours = new Float32Array(count * 3);
    shapeFill(
      style.clusters,
      pool,
      layout,
      g.start,
      g.end,
      n,
      [],
      this.sampler(style, n),
      this.field,
      positions,
      colours,
      0,
      0,
    );
    this.reshaped += count;
    const group: FillGroup = {
      clusterId: -src.id,
      sourceId: src.id,
      strandCount: count,
      pointsPerStrand: n,
      positions,
      colours,
    };
    return { group, deps: depObjects(style, g.deps), start: g.start, end: g.end };
  }

  /** A copy of the group with only the strands shaped by a stale cluster (marked in this.stale) shaped again. */
  private reshapeSome(
    style: Hairstyle,
    pool: FillRoots,
    layout: FillLayout,
    g: FillLayout['groups'][number],
    old: GroupEntry,
  ): GroupEntry {
    const n = old.group.pointsPerStrand;
    const positions = old.group.positions.slice();
    const colours = old.group.colours.slice();
    const sample = this.sampler(style, n);
    const table: (Sampled | undefined)[] = [];
    const hit = this.hitOf(layout);
    // runs of consecutive stale roots are shaped in one call
    let q = g.start;
    while (q < g.end) {
      if (!hit(q)) {
        q++;
        continue;
      }
      let e = q + 1;
      while (e < g.end && hit(e)) e++;
      const at = q - g.start;
      shapeFill(style.clusters, pool, layout, q, e, n, table, sample, this.field, positions, colours, at * n * 3, at);
      this.reshaped += e - q;
      q = e;
    }
    return { group: { ...old.group, positions, colours }, deps: depObjects(style, g.deps), start: g.start, end: g.end };
  }

  /** Whether layout root q has a stale neighbour (marked in this.stale). */
  private hitOf(layout: FillLayout): (q: number) => boolean {
    const K = FILL_NEIGHBOURS;
    const stale = this.stale,
      nb = layout.nb;
    return (q) => {
      for (let j = 0; j < K; j++) {
        const i = nb[q * K + j]!;
        if (i >= 0 && stale[i] === 1) return true;
      }
      return false;
    };
  }

  /** Version 2: a group shaped whole, its point count its longest strand's. */
  private shapeGroup2(style: Hairstyle, pool: FillRoots, layout: FillLayout, g: Group, cap: number): GroupEntry {
    const src = style.clusters[g.cluster]!;
    const count = g.end - g.start;
    const reals = new Int32Array(count);
    const colours = new Float32Array(count * 3);
    const run = runScratch(3 * cap * count);
    const table: (Sampled2 | undefined)[] = [];
    shapeStrands2(
      style.clusters,
      pool,
      layout,
      g.start,
      g.end,
      cap,
      table,
      this.sampler2(style),
      this.field,
      run,
      0,
      reals,
      0,
      colours,
      0,
    );
    const n = mostPoints(reals, 0, count);
    const positions = new Float32Array(count * n * 3);
    packStrands2(run, cap, reals, 0, count, n, positions, 0);
    this.reshaped += count;
    const group: FillGroup = {
      clusterId: -src.id,
      sourceId: src.id,
      strandCount: count,
      pointsPerStrand: n,
      positions,
      colours,
    };
    return { group, reals, deps: depObjects(style, g.deps), start: g.start, end: g.end };
  }

  /**
   * Version 2: the strands with a stale neighbour shaped again, into a copy of the group; when
   * their new point counts change the group's (its longest strand's), the whole group.
   */
  private reshapeSome2(
    style: Hairstyle,
    pool: FillRoots,
    layout: FillLayout,
    g: Group,
    old: GroupEntry,
    cap: number,
  ): GroupEntry {
    const count = g.end - g.start;
    const reals = old.reals!.slice();
    const colours = old.group.colours.slice();
    const hit = this.hitOf(layout);
    if (this.only.length < count) this.only = new Uint8Array(count);
    const only = this.only;
    for (let q = g.start; q < g.end; q++) only[q - g.start] = hit(q) ? 1 : 0;
    // shaped straight into a copy of the group at its point count, in one call; a strand that now
    // needs more, or a group whose longest strand changed, is shaped whole
    const n = old.group.pointsPerStrand;
    const positions = old.group.positions.slice();
    const table: (Sampled2 | undefined)[] = [];
    const over = shapeStrands2(
      style.clusters,
      pool,
      layout,
      g.start,
      g.end,
      n,
      table,
      this.sampler2(style),
      this.field,
      positions,
      0,
      reals,
      0,
      colours,
      0,
      only,
    );
    if (over || mostPoints(reals, 0, count) !== n) return this.shapeGroup2(style, pool, layout, g, cap);
    // the reshaped strands' tails (each shaped at the group's stride already)
    for (let i = 0; i < count; i++)
      if (only[i] === 1) {
        packInPlace(positions, i * n * 3, n, reals, i, 1, n);
        this.reshaped++;
      }
    return {
      group: { ...old.group, positions, colours },
      reals,
      deps: depObjects(style, g.deps),
      start: g.start,
      end: g.end,
    };
  }
}

const depObjects = (style: Hairstyle, deps: Int32Array): Cluster[] => Array.from(deps, (i) => style.clusters[i]!);

/** Every fill strand of a style at once (exports, the benchmark, tests). */
export function generateFill(style: Hairstyle, mesh: TriMesh, field: DistanceField): Map<number, FillGroup> {
  return new Map(new FillCache(mesh, field).update(style));
}
