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
import { type FillRoots, fillRoots } from './fill-roots.ts';
import { sampleCluster, type Sampled } from './fill-sample.ts';

interface GroupEntry {
  readonly group: FillGroup;
  /** The cluster objects the group's strands were shaped from, by cluster index. */
  readonly deps: ReadonlyMap<number, Cluster>;
  readonly start: number;
  readonly end: number;
}

const sameKey = (a: Float64Array, b: Float64Array): boolean => {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return false;
  return true;
};

export class FillCache {
  private readonly sampledOf = new WeakMap<Cluster, Map<number, Sampled>>();
  private key: Float64Array | null = null;
  private layout: FillLayout | null = null;
  private entries = new Map<number, GroupEntry>();
  /** Group ids (minus the nearest cluster's id) reshaped by the last update. */
  changed: readonly number[] = [];
  /** Strands reshaped by the last update. */
  reshaped = 0;

  constructor(
    readonly mesh: TriMesh,
    readonly field: DistanceField,
  ) {}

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
    const key = layoutKey(style);
    const keep = this.key !== null && this.layout !== null && sameKey(key, this.key);
    if (!keep) {
      this.layout = fillLayout(style, pool);
      this.key = key;
    }
    const layout = this.layout!;
    const next = new Map<number, GroupEntry>();
    const changed: number[] = [];
    for (const g of layout.groups) {
      const src = style.clusters[g.cluster]!;
      const id = -src.id;
      const old = this.entries.get(id);
      const deps = this.depsOf(style, layout, g.start, g.end);
      let entry: GroupEntry;
      if (keep && old && old.start === g.start && old.end === g.end) {
        const stale = [...deps.entries()].filter(([i, c]) => old.deps.get(i) !== c).map(([i]) => i);
        if (stale.length === 0) entry = old;
        else if (old.deps.get(g.cluster)!.points.length === src.points.length)
          entry = this.reshapeSome(style, pool, layout, g, old, deps, new Set(stale));
        else entry = this.shapeGroup(style, pool, layout, g, deps);
      } else entry = this.shapeGroup(style, pool, layout, g, deps);
      if (entry !== old) changed.push(id);
      next.set(id, entry);
      out.set(id, entry.group);
    }
    this.entries = next;
    this.changed = changed;
    return out;
  }

  clear(): void {
    this.entries.clear();
    this.key = null;
    this.layout = null;
  }

  private depsOf(style: Hairstyle, layout: FillLayout, start: number, end: number): Map<number, Cluster> {
    const deps = new Map<number, Cluster>();
    for (let q = start * FILL_NEIGHBOURS; q < end * FILL_NEIGHBOURS; q++) {
      const i = layout.nb[q]!;
      if (i >= 0 && !deps.has(i)) deps.set(i, style.clusters[i]!);
    }
    return deps;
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

  private shapeGroup(
    style: Hairstyle,
    pool: FillRoots,
    layout: FillLayout,
    g: FillLayout['groups'][number],
    deps: Map<number, Cluster>,
  ): GroupEntry {
    const src = style.clusters[g.cluster]!;
    const n = src.points.length;
    const count = g.end - g.start;
    const positions = new Float32Array(count * n * 3);
    const colours = new Float32Array(count * 3);
    shapeFill(style, pool, layout, g.start, g.end, n, [], this.sampler(style, n), this.field, positions, colours, 0);
    this.reshaped += count;
    const group: FillGroup = {
      clusterId: -src.id,
      sourceId: src.id,
      strandCount: count,
      pointsPerStrand: n,
      positions,
      colours,
    };
    return { group, deps, start: g.start, end: g.end };
  }

  /** A copy of the group with only the strands shaped by a stale cluster shaped again. */
  private reshapeSome(
    style: Hairstyle,
    pool: FillRoots,
    layout: FillLayout,
    g: FillLayout['groups'][number],
    old: GroupEntry,
    deps: Map<number, Cluster>,
    stale: ReadonlySet<number>,
  ): GroupEntry {
    const n = old.group.pointsPerStrand;
    const positions = old.group.positions.slice();
    const colours = old.group.colours.slice();
    const sample = this.sampler(style, n);
    const table: (Sampled | undefined)[] = [];
    const K = FILL_NEIGHBOURS;
    // runs of consecutive stale roots are shaped in one call
    let q = g.start;
    while (q < g.end) {
      let hit = false;
      for (let j = 0; j < K; j++) if (stale.has(layout.nb[q * K + j]!)) hit = true;
      if (!hit) {
        q++;
        continue;
      }
      let e = q + 1;
      for (; e < g.end; e++) {
        let h = false;
        for (let j = 0; j < K; j++) if (stale.has(layout.nb[e * K + j]!)) h = true;
        if (!h) break;
      }
      shapeFill(style, pool, layout, q, e, n, table, sample, this.field, positions, colours, q - g.start);
      this.reshaped += e - q;
      q = e;
    }
    return { group: { ...old.group, positions, colours }, deps, start: g.start, end: g.end };
  }
}

/** Every fill strand of a style at once (exports, the benchmark, tests). */
export function generateFill(style: Hairstyle, mesh: TriMesh, field: DistanceField): Map<number, FillGroup> {
  return new Map(new FillCache(mesh, field).update(style));
}
