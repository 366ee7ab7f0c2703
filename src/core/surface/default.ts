import { createDefaultHead, DEFAULT_HEAD_VERSION } from './default-head.ts';
import { buildDistanceField, DISTANCE_FIELD_VERSION } from './distance-field.ts';
import {
  type BuiltSurface,
  restoreSnapshot,
  SNAPSHOT_VERSION,
  type SurfaceSnapshot,
  takeSnapshot,
} from './snapshot.ts';
import { Surface } from './surface.ts';

export type DefaultSurface = BuiltSurface;

/** What a cached default head must have been built by: a new generator or field invalidates it. */
export const DEFAULT_SURFACE_KEY = `default-head-${DEFAULT_HEAD_VERSION}/field-${DISTANCE_FIELD_VERSION}/snapshot-${SNAPSHOT_VERSION}`;

let cached: DefaultSurface | undefined;

/** The default head with its BVH and distance field, built once per process (about a second). */
export function defaultSurface(): DefaultSurface {
  if (!cached) {
    const mesh = createDefaultHead();
    const surface = new Surface(mesh);
    cached = { surface, field: buildDistanceField(surface), mesh: surface.mesh };
  }
  return cached;
}

/** Whether the default head is built (or restored) in this process yet. */
export const hasDefaultSurface = (): boolean => cached !== undefined;

/**
 * Takes the default head from a snapshot (a cache) instead of building it, so later calls of
 * defaultSurface() return it. Throws SnapshotError and keeps what it had when the data does not fit.
 */
export function restoreDefaultSurface(snapshot: unknown): DefaultSurface {
  cached = restoreSnapshot(snapshot, DEFAULT_SURFACE_KEY);
  return cached;
}

/** The default head as a snapshot for a cache (builds it first if need be). */
export const defaultSurfaceSnapshot = (): SurfaceSnapshot => takeSnapshot(DEFAULT_SURFACE_KEY, defaultSurface());
