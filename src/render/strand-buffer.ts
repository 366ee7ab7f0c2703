// Packs one cluster's strands for the ribbon shader: one vec4 per control point (xyz, and w =
// strand index + 0.999 * position along the strand), padded by one point at each end so that
// four attribute views of the same buffer, one point apart, give every instance the four
// Catmull-Rom control points of its segment.
import type { ClusterStrands } from '../core/strands/types.ts';

export interface Bounds {
  min: [number, number, number];
  max: [number, number, number];
  /** False when nothing finite was seen. */
  valid: boolean;
}

export const emptyBounds = (): Bounds => ({ min: [Infinity, Infinity, Infinity], max: [-Infinity, -Infinity, -Infinity], valid: false });

/** Number of points actually usable (the array may be shorter than its header says). */
export function usablePoints(cs: ClusterStrands): number {
  const P = Math.max(0, Math.floor(cs.pointsPerStrand));
  const n = Math.max(0, Math.floor(cs.strandCount));
  if (P === 0) return 0;
  const strands = Math.min(n, Math.floor(cs.positions.length / 3 / P));
  return strands * P;
}

export const packedLength = (cs: ClusterStrands): number => (usablePoints(cs) + 2) * 4;

/** Fills `out` (length packedLength(cs)) and returns the finite bounds of the points. */
export function packStrands(cs: ClusterStrands, out: Float32Array, bounds: Bounds = emptyBounds()): Bounds {
  const P = Math.max(1, Math.floor(cs.pointsPerStrand));
  const n = usablePoints(cs);
  const src = cs.positions;
  const step = P > 1 ? 0.999 / (P - 1) : 0;
  const mn = bounds.min, mx = bounds.max;
  for (let i = 0; i < n; i++) {
    const s = Math.floor(i / P), k = i - s * P;
    const x = src[i * 3]!, y = src[i * 3 + 1]!, z = src[i * 3 + 2]!;
    const o = (i + 1) * 4;
    out[o] = x; out[o + 1] = y; out[o + 2] = z; out[o + 3] = s + k * step;
    if (Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z)) {
      if (x < mn[0]) mn[0] = x; if (x > mx[0]) mx[0] = x;
      if (y < mn[1]) mn[1] = y; if (y > mx[1]) mx[1] = y;
      if (z < mn[2]) mn[2] = z; if (z > mx[2]) mx[2] = z;
      bounds.valid = true;
    }
  }
  // Padding points belong to strand -1, so no segment ever uses them.
  out[0] = 0; out[1] = 0; out[2] = 0; out[3] = -1;
  const e = (n + 1) * 4;
  out[e] = 0; out[e + 1] = 0; out[e + 2] = 0; out[e + 3] = -1;
  return bounds;
}
