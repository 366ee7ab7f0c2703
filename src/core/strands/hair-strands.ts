import type { FillGroup } from './fill.ts';
import type { ClusterStrands } from './types.ts';

/** Every strand of a hairstyle: each cluster's by cluster id, and the fill groups by group id. */
export interface HairStrands {
  readonly clusters: ReadonlyMap<number, ClusterStrands>;
  readonly fill: ReadonlyMap<number, FillGroup>;
}
