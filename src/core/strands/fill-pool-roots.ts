/** The pool of places fill may grow from on a mesh's scalp (fill-roots.ts), in space-filling order (fill-order.ts). */
export interface FillRoots {
  readonly count: number;
  /** xyz per root, on the surface. */
  readonly positions: Float64Array;
  /** Outward unit face normal per root. */
  readonly normals: Float64Array;
  /** From which fill density on (times the local factor) the root grows a strand, in [0, 1). */
  readonly rank: Float64Array;
}
