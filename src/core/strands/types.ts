/**
 * The strands of one cluster, in flat typed arrays ready for the GPU. Every strand has one
 * point per cluster control point (paper, Section 3); display tessellation is a separate step.
 */
export interface ClusterStrands {
  readonly clusterId: number;
  readonly strandCount: number;
  readonly pointsPerStrand: number;
  /** strandCount * pointsPerStrand * 3 floats, strand after strand, root first. */
  readonly positions: Float32Array;
}
