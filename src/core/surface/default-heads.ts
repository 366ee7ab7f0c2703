import type { SurfaceRef } from '../hair/hairstyle.ts';
import { createDefaultHead, DEFAULT_HEAD_VERSION } from './first-head.ts';
import { buildDistanceField, DISTANCE_FIELD_VERSION } from './distance-field.ts';
import { createMannequinHead, MANNEQUIN_GENERATOR_VERSION } from './mannequin-head.ts';
import {
  type BuiltSurface,
  restoreSnapshot,
  SNAPSHOT_VERSION,
  type SurfaceSnapshot,
  takeSnapshot,
} from './snapshot.ts';
import { Surface } from './surface.ts';

export type DefaultSurface = BuiltSurface;

/** Default head versions: 1 is the first head (refs without a version), 2 the mannequin. */
export type HeadVersion = 1 | 2;

/** What a cached default head must have been built by: a new generator or field invalidates it. */
export const surfaceKey = (version: HeadVersion = 1): string =>
  `${version === 2 ? `mannequin-head-${MANNEQUIN_GENERATOR_VERSION}` : `default-head-${DEFAULT_HEAD_VERSION}`}/field-${DISTANCE_FIELD_VERSION}/snapshot-${SNAPSHOT_VERSION}`;
/** The first head's cache key. */
export const DEFAULT_SURFACE_KEY = surfaceKey(1);

const cached = new Map<HeadVersion, DefaultSurface>();

/**
 * A default head with its BVH and distance field, built once per process and version (about a
 * second). Without a version, the first head: what old projects and session logs were made on.
 */
export function defaultSurface(version: HeadVersion = 1): DefaultSurface {
  let s = cached.get(version);
  if (!s) {
    const surface = new Surface(version === 2 ? createMannequinHead() : createDefaultHead());
    s = { surface, field: buildDistanceField(surface), mesh: surface.mesh };
    cached.set(version, s);
  }
  return s;
}

/** The head version a surface ref names (only meaningful for the default head). */
export const headVersion = (ref: SurfaceRef | undefined): HeadVersion =>
  ref?.kind === 'default-head' && ref.version === 2 ? 2 : 1;

/** Whether this default head is built (or restored) in this process yet. */
export const hasDefaultSurface = (version: HeadVersion = 1): boolean => cached.has(version);

/**
 * Takes a default head from a snapshot (a cache) instead of building it, so later calls of
 * defaultSurface(version) return it. Throws SnapshotError and keeps what it had when the data does not fit.
 */
export function restoreDefaultSurface(snapshot: unknown, version: HeadVersion = 1): DefaultSurface {
  const s = restoreSnapshot(snapshot, surfaceKey(version));
  cached.set(version, s);
  return s;
}

/** A default head as a snapshot for a cache (builds it first if need be). */
export const defaultSurfaceSnapshot = (version: HeadVersion = 1): SurfaceSnapshot =>
  takeSnapshot(surfaceKey(version), defaultSurface(version));
