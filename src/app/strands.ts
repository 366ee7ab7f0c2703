// Strands for the view: regenerated only for clusters whose value changed (clusters are
// immutable, so a cluster object seen before has the same strands).
import type { Hairstyle } from '../core/hair/hairstyle.ts';
import type { ClusterStrands } from '../core/strands/types.ts';
import type { DistanceField } from '../core/surface/distance-field.ts';
import { generateClusterStrands } from '../core/strands/generate.ts';

export interface StrandSource {
  update(style: Hairstyle): ReadonlyMap<number, ClusterStrands>;
}

export function createStrandSource(field: DistanceField): StrandSource {
  const byCluster = new WeakMap<object, ClusterStrands>();
  return {
    update(style) {
      const out = new Map<number, ClusterStrands>();
      for (const c of style.clusters) {
        let s = byCluster.get(c);
        if (!s) {
          s = generateClusterStrands(c, field);
          byCluster.set(c, s);
        }
        out.set(c.id, s);
      }
      return out;
    },
  };
}
