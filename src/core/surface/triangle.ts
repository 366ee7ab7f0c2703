// Closest point on a triangle, with the feature (face, edge or vertex) it lies on. The feature
// matters for the sign of a distance: the angle-weighted pseudo-normal of that feature says
// which side of the surface a point is on (Baerentzen and Aanaes), also for open meshes.

/** Feature codes written to out[3]. */
export const FEATURE_FACE = 0;
export const FEATURE_A = 1;
export const FEATURE_B = 2;
export const FEATURE_C = 3;
export const FEATURE_AB = 4;
export const FEATURE_BC = 5;
export const FEATURE_CA = 6;

/**
 * Writes the closest point of triangle abc to p into out[0..2], its feature code into out[3]
 * and the squared distance into out[4]. Voronoi-region walk. Nothing is returned: a returned
 * double would be boxed on every call that the compiler does not inline.
 */
export function closestOnTriangle(
  px: number,
  py: number,
  pz: number,
  ax: number,
  ay: number,
  az: number,
  bx: number,
  by: number,
  bz: number,
  cx: number,
  cy: number,
  cz: number,
  out: Float64Array,
): void {
  const abx = bx - ax,
    aby = by - ay,
    abz = bz - az;
  const acx = cx - ax,
    acy = cy - ay,
    acz = cz - az;
  const apx = px - ax,
    apy = py - ay,
    apz = pz - az;
  const d1 = abx * apx + aby * apy + abz * apz;
  const d2 = acx * apx + acy * apy + acz * apz;
  let qx: number, qy: number, qz: number, f: number;
  if (d1 <= 0 && d2 <= 0) {
    qx = ax;
    qy = ay;
    qz = az;
    f = FEATURE_A;
  } else {
    const bpx = px - bx,
      bpy = py - by,
      bpz = pz - bz;
    const d3 = abx * bpx + aby * bpy + abz * bpz;
    const d4 = acx * bpx + acy * bpy + acz * bpz;
    if (d3 >= 0 && d4 <= d3) {
      qx = bx;
      qy = by;
      qz = bz;
      f = FEATURE_B;
    } else {
      const vc = d1 * d4 - d3 * d2;
      if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const v = d1 / (d1 - d3);
        qx = ax + abx * v;
        qy = ay + aby * v;
        qz = az + abz * v;
        f = FEATURE_AB;
      } else {
        const cpx = px - cx,
          cpy = py - cy,
          cpz = pz - cz;
        const d5 = abx * cpx + aby * cpy + abz * cpz;
        const d6 = acx * cpx + acy * cpy + acz * cpz;
        if (d6 >= 0 && d5 <= d6) {
          qx = cx;
          qy = cy;
          qz = cz;
          f = FEATURE_C;
        } else {
          const vb = d5 * d2 - d1 * d6;
          if (vb <= 0 && d2 >= 0 && d6 <= 0) {
            const w = d2 / (d2 - d6);
            qx = ax + acx * w;
            qy = ay + acy * w;
            qz = az + acz * w;
            f = FEATURE_CA;
          } else {
            const va = d3 * d6 - d5 * d4;
            if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
              const w = (d4 - d3) / (d4 - d3 + (d5 - d6));
              qx = bx + (cx - bx) * w;
              qy = by + (cy - by) * w;
              qz = bz + (cz - bz) * w;
              f = FEATURE_BC;
            } else {
              const den = 1 / (va + vb + vc);
              const v = vb * den,
                w = vc * den;
              qx = ax + abx * v + acx * w;
              qy = ay + aby * v + acy * w;
              qz = az + abz * v + acz * w;
              f = FEATURE_FACE;
            }
          }
        }
      }
    }
  }
  const dx = px - qx,
    dy = py - qy,
    dz = pz - qz;
  out[0] = qx;
  out[1] = qy;
  out[2] = qz;
  out[3] = f;
  out[4] = dx * dx + dy * dy + dz * dz;
}

/** The cross product (b - a) x (c - a) of triangle `face`: its normal, twice its area long. */
export function faceCross(P: ArrayLike<number>, I: ArrayLike<number>, face: number): [number, number, number] {
  const a = I[face * 3]! * 3,
    b = I[face * 3 + 1]! * 3,
    c = I[face * 3 + 2]! * 3;
  const ux = P[b]! - P[a]!,
    uy = P[b + 1]! - P[a + 1]!,
    uz = P[b + 2]! - P[a + 2]!;
  const vx = P[c]! - P[a]!,
    vy = P[c + 1]! - P[a + 1]!,
    vz = P[c + 2]! - P[a + 2]!;
  return [uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx];
}
