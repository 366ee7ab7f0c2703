// The built-in heads, built once per process (about a second each) with their BVH and distance
// field: the first head, which old projects and logs were made on, and the mannequin new work
// grows on. A surface reference names one (profile/profile.ts `headOf` reads which).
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

/** The built-in heads: the first one (old work) and the mannequin (new work). */
export type HeadName = 'first' | 'mannequin';

/** What a cached built head must have been built by: a new generator or field invalidates it. */
export const surfaceKey = (head: HeadName): string =>
  `${head === 'mannequin' ? `mannequin-head-${MANNEQUIN_GENERATOR_VERSION}` : `default-head-${DEFAULT_HEAD_VERSION}`}/field-${DISTANCE_FIELD_VERSION}/snapshot-${SNAPSHOT_VERSION}`;

const cached = new Map<HeadName, DefaultSurface>();

/** A built-in head with its BVH and distance field, built on first use. */
export function defaultSurface(head: HeadName): DefaultSurface {
  let s = cached.get(head);
  if (!s) {
    const surface = new Surface(head === 'mannequin' ? createMannequinHead() : createDefaultHead());
    s = { surface, field: buildDistanceField(surface), mesh: surface.mesh };
    cached.set(head, s);
  }
  return s;
}

/** Whether this head is built (or restored) in this process yet. */
export const hasDefaultSurface = (head: HeadName): boolean => cached.has(head);

/**
 * Takes a built-in head from a snapshot (a cache) instead of building it, so later calls of
 * defaultSurface(head) return it. Throws SnapshotError and keeps what it had when the data does not fit.
 */
export function restoreDefaultSurface(snapshot: unknown, head: HeadName): DefaultSurface {
  const s = restoreSnapshot(snapshot, surfaceKey(head));
  cached.set(head, s);
  return s;
}

/** A built-in head as a snapshot for a cache (builds it first if need be). */
export const defaultSurfaceSnapshot = (head: HeadName): SurfaceSnapshot =>
  takeSnapshot(surfaceKey(head), defaultSurface(head));
