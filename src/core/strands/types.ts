/**
 * The strands of one cluster, in flat typed arrays ready for the GPU. Every strand has one
 * point per cluster control point (paper, Section 3); display tessellation is a separate step.
 */
export interface ClusterStrands {
  readonly clusterId: number;
  readonly strandCount: number;
  readonly pointsPerStrand: number;
  /**
   * strandCount * pointsPerStrand * 3 floats, strand after strand, root first. May be a view
   * into a larger buffer (strands from a worker pool): mind byteOffset when uploading.
   */
  readonly positions: Float32Array;
}
