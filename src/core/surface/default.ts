import type { SurfaceRef } from '../hair/hairstyle.ts';
import { createDefaultHead } from './default-head.ts';
import { buildDistanceField, type GridDistanceField } from './distance-field.ts';
import { createMannequinHead } from './mannequin-head.ts';
import type { TriMesh } from './mesh.ts';
import { Surface } from './surface.ts';

export interface DefaultSurface {
  readonly surface: Surface;
  readonly field: GridDistanceField;
  readonly mesh: TriMesh;
}

/** Default head versions: 1 is the first head (refs without a version), 2 the mannequin. */
export type HeadVersion = 1 | 2;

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
