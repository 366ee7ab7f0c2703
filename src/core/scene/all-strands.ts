// Every cluster's strands for an export or a load (the same generator the app draws with).
import type { Hairstyle } from '../hair/hairstyle.ts';
import { generateClusterStrands } from '../strands/generate.ts';
import type { ClusterStrands } from '../strands/types.ts';
import type { DistanceField } from '../surface/distance-field.ts';
import type { TriMesh } from '../surface/mesh.ts';
import { generateFill } from '../strands/fill-cache.ts';

/** With the mesh, fill strands too (when the style's fill is on), under their group ids (below 0). */
export function generateAllStrands(
  style: Hairstyle,
  field: DistanceField,
  mesh?: TriMesh,
): Map<number, ClusterStrands> {
  const out = new Map<number, ClusterStrands>();
  for (const c of style.clusters) out.set(c.id, generateClusterStrands(c, field));
  if (mesh) for (const [id, g] of generateFill(style, mesh, field)) out.set(id, g);
  return out;
}
