// Smooth display curves through strand control points: uniform Catmull-Rom, which passes
// through every control point (paper, Section 3). End tangents come from mirrored end points.

/** Points per tessellated strand: N per segment plus the last point. */
export const tessellatedCount = (pointsPerStrand: number, subdivisions: number): number =>
  pointsPerStrand <= 1 ? pointsPerStrand : (pointsPerStrand - 1) * subdivisions + 1;

export interface StrandsLike {
  readonly strandCount: number;
  readonly pointsPerStrand: number;
  readonly positions: Float32Array | Float64Array;
}

interface Basis {
  readonly w: Float64Array; // 4 weights per sample, position
  readonly dw: Float64Array; // 4 weights per sample, derivative
}

const bases = new Map<number, Basis>();

function basisFor(n: number): Basis {
  let b = bases.get(n);
  if (!b) {
    const w = new Float64Array(n * 4),
      dw = new Float64Array(n * 4);
    for (let i = 0; i < n; i++) {
      const t = i / n,
        t2 = t * t,
        t3 = t2 * t;
      w[i * 4] = 0.5 * (-t + 2 * t2 - t3);
      w[i * 4 + 1] = 0.5 * (2 - 5 * t2 + 3 * t3);
      w[i * 4 + 2] = 0.5 * (t + 4 * t2 - 3 * t3);
      w[i * 4 + 3] = 0.5 * (-t2 + t3);
      dw[i * 4] = 0.5 * (-1 + 4 * t - 3 * t2);
      dw[i * 4 + 1] = 0.5 * (-10 * t + 9 * t2);
      dw[i * 4 + 2] = 0.5 * (1 + 8 * t - 9 * t2);
      dw[i * 4 + 3] = 0.5 * (-2 * t + 3 * t2);
    }
    b = { w, dw };
    bases.set(n, b);
  }
  return b;
}

/**
 * Tessellates every strand into a line strip of tessellatedCount(m, subdivisions) points,
 * strand after strand, into out (allocated when not given). With `tangents`, also writes the
 * unit tangent at every point there.
 */
export function tessellateStrands(
  strands: StrandsLike,
  subdivisions = 4,
  out?: Float32Array,
  tangents?: Float32Array,
): Float32Array {
  const n = Math.max(1, Math.floor(subdivisions));
  const m = strands.pointsPerStrand,
    S = strands.strandCount;
  const per = tessellatedCount(m, n);
  const dst = out ?? new Float32Array(S * per * 3);
  if (dst.length < S * per * 3)
    throw new RangeError(`tessellateStrands: out holds ${dst.length} floats, needs ${S * per * 3}`);
  if (tangents && tangents.length < S * per * 3) throw new RangeError('tessellateStrands: tangents array too small');
  const { w, dw } = basisFor(n);
  const P = strands.positions;
  for (let s = 0; s < S; s++) {
    const base = s * m * 3;
    let o = s * per * 3;
    if (m === 1) {
      dst[o] = P[base]!;
      dst[o + 1] = P[base + 1]!;
      dst[o + 2] = P[base + 2]!;
      if (tangents) {
        tangents[o] = 0;
        tangents[o + 1] = -1;
        tangents[o + 2] = 0;
      }
      continue;
    }
    for (let k = 0; k < m - 1; k++) {
      for (let d = 0; d < 3; d++) {
        const p1 = P[base + k * 3 + d]!,
          p2 = P[base + (k + 1) * 3 + d]!;
        const p0 = k > 0 ? P[base + (k - 1) * 3 + d]! : 2 * p1 - p2;
        const p3 = k + 2 < m ? P[base + (k + 2) * 3 + d]! : 2 * p2 - p1;
        for (let i = 0; i < n; i++) {
          dst[o + i * 3 + d] = w[i * 4]! * p0 + w[i * 4 + 1]! * p1 + w[i * 4 + 2]! * p2 + w[i * 4 + 3]! * p3;
          if (tangents)
            tangents[o + i * 3 + d] = dw[i * 4]! * p0 + dw[i * 4 + 1]! * p1 + dw[i * 4 + 2]! * p2 + dw[i * 4 + 3]! * p3;
        }
      }
      o += n * 3;
    }
    const last = base + (m - 1) * 3;
    dst[o] = P[last]!;
    dst[o + 1] = P[last + 1]!;
    dst[o + 2] = P[last + 2]!;
    if (tangents) {
      // end tangent: the derivative at t = 1 of the last segment, which with a mirrored end is p2 - p1
      tangents[o] = P[last]! - P[last - 3]!;
      tangents[o + 1] = P[last + 1]! - P[last - 2]!;
      tangents[o + 2] = P[last + 2]! - P[last - 1]!;
      for (let q = s * per * 3; q <= o; q += 3) {
        const x = tangents[q]!,
          y = tangents[q + 1]!,
          z = tangents[q + 2]!;
        const l = Math.sqrt(x * x + y * y + z * z);
        if (l > 1e-12) {
          tangents[q] = x / l;
          tangents[q + 1] = y / l;
          tangents[q + 2] = z / l;
        } else {
          tangents[q] = 0;
          tangents[q + 1] = -1;
          tangents[q + 2] = 0;
        }
      }
    }
  }
  return dst;
}
