// Everything derived from a hairstyle on one surface: each cluster's strands and the fill between
// them, with their caches (only what changed is made again) and, where one is given, a worker
// pool for full fill builds. One owner for picking (the engine's targets read the fill as hair),
// drawing (the page) and export (the files the page and the command line write), so what the page
// shows is what a file holds. No DOM: the page hands in how to start a worker.
import type { Hairstyle } from '../hair/hairstyle.ts';
import type { BuiltSurface } from '../surface/built-surface.ts';
import type { DistanceField, FieldGrid } from '../surface/distance-field.ts';
import type { TriMesh } from '../surface/mesh.ts';
import { StrandCache } from '../strands/cache.ts';
import { FillCache } from '../strands/fill-cache.ts';
import type { FillPool } from '../strands/fill-pool.ts';
import { generateClusterStrands } from '../strands/generate.ts';
import { keepsHairOutOf } from '../profile/profile.ts';
import type { HairStrands } from '../strands/hair-strands.ts';

/** Starts the worker pool for full fill builds on a field's grid (the page's; none in Node). */
export type FillPoolMaker = (grid: FieldGrid) => FillPool;

export class HairScene {
  private readonly strands: StrandCache;
  private readonly fillCache: FillCache;
  private pool: FillPool | null = null;
  private poolFailed = false;
  private building: Promise<unknown> | null = null;
  private shownFill: HairStrands['fill'] = new Map();

  constructor(
    readonly built: BuiltSurface,
    private readonly makePool?: FillPoolMaker,
  ) {
    this.strands = new StrandCache(built.field);
    this.fillCache = new FillCache(built.mesh, built.field);
  }

  /** Every strand of the style now: the clusters' and the whole fill (shaped here if need be). */
  of(style: Hairstyle): HairStrands {
    return { clusters: this.strands.update(style), fill: this.fill(style) };
  }

  /** The fill groups of the style (picking reads them as hair). */
  fill(style: Hairstyle): HairStrands['fill'] {
    this.shownFill = this.fillCache.update(style);
    return this.shownFill;
  }

  /**
   * The strands to draw now. A full fill build (fill turned on, a lock implanted or removed) is
   * shaped on this thread and the pool's worker at once; until it is in, the fill shown before
   * stays, and `built` is called when it lands. Edits regenerate at once.
   */
  soon(style: Hairstyle, built: () => void): HairStrands {
    const clusters = this.strands.update(style);
    const pool = this.fillCache.needsBuild(style) ? this.poolNow() : null;
    if (!pool) return { clusters, fill: this.fill(style) };
    if (!this.building)
      this.building = this.fillCache
        .build(style, pool)
        .catch(() => {
          // the worker failed: build here from now on
          this.poolFailed = true;
          this.pool?.close();
          this.pool = null;
        })
        .finally(() => {
          this.building = null;
          built();
        });
    return { clusters, fill: this.shownFill };
  }

  /** Whether a full fill build is still running on the worker (the fill shown is the one before). */
  get fillPending(): boolean {
    return this.building !== null;
  }

  /** Stops the worker; the scene still works, on this thread. */
  close(): void {
    this.pool?.close();
    this.pool = null;
    this.poolFailed = true;
  }

  private poolNow(): FillPool | null {
    if (this.pool || this.poolFailed || !this.makePool) return this.pool;
    const grid = (this.built.field as { grid?: FieldGrid }).grid;
    if (!grid) return null;
    try {
      this.pool = this.makePool(grid);
    } catch {
      this.poolFailed = true; // no workers here: every build on this thread
    }
    return this.pool;
  }
}

/** Every strand of a style at once, without caches (exports from the command line, tests). */
export function hairStrands(style: Hairstyle, field: DistanceField, mesh?: TriMesh): HairStrands {
  const clusters = new Map(
    style.clusters.map((c) => [c.id, generateClusterStrands(c, field, keepsHairOutOf(style.fill))] as const),
  );
  return { clusters, fill: mesh ? new FillCache(mesh, field).update(style) : new Map() };
}
