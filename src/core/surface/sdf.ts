// Signed-distance building blocks for the procedural heads (cm, negative inside).

/** Approximate signed distance to an axis-aligned ellipsoid centred at the origin. */
export function ellipsoid(x: number, y: number, z: number, a: number, b: number, c: number): number {
  const px = x / a,
    py = y / b,
    pz = z / c;
  const k0 = Math.sqrt(px * px + py * py + pz * pz);
  const qx = px / a,
    qy = py / b,
    qz = pz / c;
  const k1 = Math.sqrt(qx * qx + qy * qy + qz * qz);
  return k1 > 1e-12 ? (k0 * (k0 - 1)) / k1 : -Math.min(a, b, c);
}

/** Polynomial smooth minimum (blends two shapes over a band of width k). */
export function smin(a: number, b: number, k: number): number {
  const h = Math.max(k - Math.abs(a - b), 0) / k;
  return Math.min(a, b) - (h * h * k) / 4;
}

/** Distance to the segment (x0,y0,z0)-(x1,y1,z1) minus a radius growing from r0 to r1. */
export function taperedCapsule(
  x: number,
  y: number,
  z: number,
  x0: number,
  y0: number,
  z0: number,
  x1: number,
  y1: number,
  z1: number,
  r0: number,
  r1: number,
): number {
  const ux = x1 - x0,
    uy = y1 - y0,
    uz = z1 - z0;
  const wx = x - x0,
    wy = y - y0,
    wz = z - z0;
  const t = Math.min(1, Math.max(0, (wx * ux + wy * uy + wz * uz) / (ux * ux + uy * uy + uz * uz)));
  const dx = wx - ux * t,
    dy = wy - uy * t,
    dz = wz - uz * t;
  return Math.sqrt(dx * dx + dy * dy + dz * dz) - (r0 + (r1 - r0) * t);
}
