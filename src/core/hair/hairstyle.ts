import type { Cluster, Colour } from './cluster.ts';

/**
 * Which surface the hair grows on, as data (a project file stores this; the runtime Surface
 * with its BVH and distance field is built from it and kept in the context, not in the value).
 */
export type SurfaceRef =
  | {
      readonly kind: 'default-head';
      /** Which default head: absent is the first one (old projects and logs), 2 the mannequin. */
      readonly version?: 2;
      readonly params?: Readonly<Record<string, number>>;
    }
  | { readonly kind: 'mesh'; readonly name: string; readonly hash: string };

/** Hair grown between the clusters (issue 10): on or off, and how dense, 0 to 1. */
export interface FillSetting {
  readonly on: boolean;
  /** 0.5 (the default) with clusters of the default density: about 100,000 strands on the default head. */
  readonly density: number;
  /**
   * How fill strands are shaped: absent, the first shaping (every hairstyle made before 2 existed,
   * byte for byte); 2 rebuilds neighbour curves in the fill root's frame, keeps partings, follows
   * cut lines and pins and fades beyond the outermost clusters (src/core/strands/fill2.ts).
   */
  readonly version?: 2;
  /** Version 2: clusters rooted farther than this from a fill root do not shape it (cm; absent: 7). */
  readonly reach?: number;
  /** Version 2: fill beyond the outermost clusters around it shortens to nothing over this (cm; absent: 3, 0: no fade). */
  readonly fade?: number;
}
export const DEFAULT_FILL: FillSetting = { on: true, density: 0.5 };

/** An ordered set of clusters plus the surface they grow on. Immutable value. */
export interface Hairstyle {
  readonly surface: SurfaceRef;
  readonly clusters: readonly Cluster[];
  /** Next free cluster id (ids are never reused within a hairstyle). */
  readonly nextId: number;
  /** Fill between the clusters; absent (every hairstyle made before it existed): off. */
  readonly fill?: FillSetting;
}

/** The head new hairstyles grow on (the mannequin); a ref without a version is the first head. */
export const NEW_HEAD: SurfaceRef = { kind: 'default-head', version: 2 };

/** Is fill on for this hairstyle? */
export const fillOn = (s: Hairstyle): boolean => s.fill?.on === true && s.fill.density > 0;

export const emptyHairstyle = (surface: SurfaceRef = { kind: 'default-head' }): Hairstyle => ({
  surface,
  clusters: [],
  nextId: 1,
});

/** Replace clusters by id; `undefined` from fn keeps the cluster, `null` removes it. */
export function mapClusters(style: Hairstyle, fn: (c: Cluster) => Cluster | null | undefined): Hairstyle {
  let changed = false;
  const out: Cluster[] = [];
  for (const c of style.clusters) {
    const r = fn(c);
    if (r === undefined || r === c) out.push(c);
    else {
      changed = true;
      if (r !== null) out.push(r);
    }
  }
  return changed ? { ...style, clusters: out } : style;
}

export const findCluster = (style: Hairstyle, id: number): Cluster | undefined =>
  style.clusters.find((c) => c.id === id);

export type { Cluster, Colour };
