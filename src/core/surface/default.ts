import { createDefaultHead } from './default-head.ts';
import { buildDistanceField, type GridDistanceField } from './distance-field.ts';
import type { TriMesh } from './mesh.ts';
import { Surface } from './surface.ts';

export interface DefaultSurface {
  readonly surface: Surface;
  readonly field: GridDistanceField;
  readonly mesh: TriMesh;
}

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
