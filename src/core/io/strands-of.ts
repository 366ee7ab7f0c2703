// Every cluster's strands for an export or a load (the same generator the app draws with).
import type { Hairstyle } from '../hair/hairstyle.ts';
import { generateClusterStrands } from '../strands/generate.ts';
import type { ClusterStrands } from '../strands/types.ts';
import type { DistanceField } from '../surface/distance-field.ts';

export function generateAllStrands(style: Hairstyle, field: DistanceField): Map<number, ClusterStrands> {
  const out = new Map<number, ClusterStrands>();
  for (const c of style.clusters) out.set(c.id, generateClusterStrands(c, field));
  return out;
}
