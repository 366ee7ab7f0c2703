// The scalp region of a mesh (per-vertex weights in mesh.scalp): its outline for the page to
// draw, and the weight under a hit, for implanting only where hair grows.
import type { TriMesh } from './mesh.ts';

/**
 * Line segments (x0 y0 z0 x1 y1 z1 each) where the scalp weight crosses `level`, one per
 * triangle the level passes through. Empty when the mesh has no scalp weights.
 */
export function scalpOutline(mesh: TriMesh, level = 0.5): Float32Array {
  const w = mesh.scalp;
  if (!w) return new Float32Array(0);
  const P = mesh.positions,
    I = mesh.indices;
  const out: number[] = [];
  const cut = (a: number, b: number): void => {
    const t = (level - w[a]!) / (w[b]! - w[a]!);
    out.push(
      P[a * 3]! + (P[b * 3]! - P[a * 3]!) * t,
      P[a * 3 + 1]! + (P[b * 3 + 1]! - P[a * 3 + 1]!) * t,
      P[a * 3 + 2]! + (P[b * 3 + 2]! - P[a * 3 + 2]!) * t,
    );
  };
  for (let t = 0; t < I.length; t += 3) {
    const v = [I[t]!, I[t + 1]!, I[t + 2]!];
    const above = v.map((i) => w[i]! >= level);
    const n = above.filter(Boolean).length;
    if (n === 0 || n === 3) continue;
    // the lone vertex on its side; the level crosses its two edges
    const lone = above.findIndex((x) => (n === 1 ? x : !x));
    const a = v[lone]!,
      b = v[(lone + 1) % 3]!,
      c = v[(lone + 2) % 3]!;
    cut(a, b);
    cut(a, c);
  }
  return Float32Array.from(out);
}

/** Scalp weight at a point of a triangle (barycentric mix of its vertices' weights); 1 without weights. */
export function scalpWeightOnFace(mesh: TriMesh, face: number, point?: readonly [number, number, number]): number {
  const w = mesh.scalp;
  if (!w) return 1;
  const I = mesh.indices,
    P = mesh.positions;
  const a = I[face * 3]!,
    b = I[face * 3 + 1]!,
    c = I[face * 3 + 2]!;
  if (!point) return (w[a]! + w[b]! + w[c]!) / 3;
  const ax = P[a * 3]!,
    ay = P[a * 3 + 1]!,
    az = P[a * 3 + 2]!;
  const e1 = [P[b * 3]! - ax, P[b * 3 + 1]! - ay, P[b * 3 + 2]! - az];
  const e2 = [P[c * 3]! - ax, P[c * 3 + 1]! - ay, P[c * 3 + 2]! - az];
  const q = [point[0] - ax, point[1] - ay, point[2] - az];
  const d11 = e1[0]! * e1[0]! + e1[1]! * e1[1]! + e1[2]! * e1[2]!,
    d12 = e1[0]! * e2[0]! + e1[1]! * e2[1]! + e1[2]! * e2[2]!;
  const d22 = e2[0]! * e2[0]! + e2[1]! * e2[1]! + e2[2]! * e2[2]!;
  const q1 = q[0]! * e1[0]! + q[1]! * e1[1]! + q[2]! * e1[2]!,
    q2 = q[0]! * e2[0]! + q[1]! * e2[1]! + q[2]! * e2[2]!;
  const den = d11 * d22 - d12 * d12;
  if (!(Math.abs(den) > 1e-20)) return (w[a]! + w[b]! + w[c]!) / 3;
  const v = Math.min(1, Math.max(0, (d22 * q1 - d12 * q2) / den)),
    u = Math.min(1 - v, Math.max(0, (d11 * q2 - d12 * q1) / den));
  return w[a]! * (1 - u - v) + w[b]! * v + w[c]! * u;
}
