// Strands for the view: regenerated only for clusters whose value changed.
import type { Hairstyle } from '../core/hair/hairstyle.ts';
import type { ClusterStrands } from '../core/strands/types.ts';
import type { DistanceField } from '../core/surface/distance-field.ts';

export interface StrandSource {
  update(style: Hairstyle): ReadonlyMap<number, ClusterStrands>;
}

// TEMPORARY until the strand generator lands: the control curve as the cluster's only strand.
export function createStrandSource(_field: DistanceField): StrandSource {
  const byCluster = new WeakMap<object, ClusterStrands>();
  return {
    update(style) {
      const out = new Map<number, ClusterStrands>();
      for (const c of style.clusters) {
        let s = byCluster.get(c);
        if (!s) {
          const positions = new Float32Array(c.points.flatMap((p) => [p[0], p[1], p[2]]));
          s = { clusterId: c.id, strandCount: 1, pointsPerStrand: c.points.length, positions };
          byCluster.set(c, s);
        }
        out.set(c.id, s);
      }
      return out;
    },
  };
}
