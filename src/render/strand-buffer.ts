// Packs one cluster's strands for the ribbon shader: a float texture, one RGBA texel per control
// point, P texels wide (a row per strand), xyz = the point.
import type { ClusterStrands } from '../core/strands/types.ts';

export interface Bounds {
  min: [number, number, number];
  max: [number, number, number];
  /** False when nothing finite was seen. */
  valid: boolean;
}

export const emptyBounds = (): Bounds => ({
  min: [Infinity, Infinity, Infinity],
  max: [-Infinity, -Infinity, -Infinity],
  valid: false,
});

/** Strands actually present (the array may be shorter than its header says), at most maxRows. */
export function usableStrands(cs: ClusterStrands, maxRows = 1 << 14): number {
  const P = Math.floor(cs.pointsPerStrand);
  const n = Math.max(0, Math.floor(cs.strandCount));
  if (!(P > 0)) return 0;
  return Math.min(n, Math.floor(cs.positions.length / 3 / P), maxRows);
}

/** Fills `out` (4 floats per point of the first `strands` strands) and returns the finite bounds. */
export function packStrands(cs: ClusterStrands, strands: number, out: Float32Array): Bounds {
  const bounds = emptyBounds();
  const n = strands * Math.floor(cs.pointsPerStrand);
  const src = cs.positions;
  const mn = bounds.min,
    mx = bounds.max;
  for (let i = 0; i < n; i++) {
    const x = src[i * 3]!,
      y = src[i * 3 + 1]!,
      z = src[i * 3 + 2]!;
    const o = i * 4;
    out[o] = x;
    out[o + 1] = y;
    out[o + 2] = z;
    out[o + 3] = 1;
    if (Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z)) {
      if (x < mn[0]) mn[0] = x;
      if (x > mx[0]) mx[0] = x;
      if (y < mn[1]) mn[1] = y;
      if (y > mx[1]) mx[1] = y;
      if (z < mn[2]) mn[2] = z;
      if (z > mx[2]) mx[2] = z;
      bounds.valid = true;
    }
  }
  return bounds;
}
