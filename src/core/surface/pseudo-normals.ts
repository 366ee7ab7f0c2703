import type { TriMesh } from './mesh.ts';
import { FEATURE_A, FEATURE_AB, FEATURE_B, FEATURE_BC, FEATURE_C, FEATURE_CA } from './triangle.ts';
import { exactAcos } from '../math/exact.ts';

/**
 * Angle-weighted pseudo-normals of every face, edge and vertex of a mesh, in one table indexed by
 * "feature id": faces [0, F), edges [F, F + E), vertices [F + E, F + E + V). Vertices are welded
 * by position first, so unwelded seams do not count as holes.
 *
 * Features on an open boundary (a hole: neck, eyes, mouth) are flagged: a point whose closest
 * point lies on a hole's rim is outside the surface. That keeps the space below an open neck
 * "outside", where hair hangs, instead of a cone of false "inside" that the pseudo-normal of
 * the rim alone would give.
 */
export interface PseudoNormals {
  /** xyz per feature id (not necessarily unit). */
  readonly normals: Float32Array;
  /** 1 where the feature lies on an open boundary. */
  readonly open: Uint8Array;
  /** Three edge ids per triangle: ab, bc, ca. */
  readonly triEdges: Int32Array;
  /** Welded vertex id per triangle corner. */
  readonly triVerts: Int32Array;
  readonly faceCount: number;
  readonly edgeCount: number;
}

/** `exact`: corner angles from math/exact.ts, the same bits in every engine (session setting meshMath 2). */
export function buildPseudoNormals(mesh: TriMesh, exact = false): PseudoNormals {
  const angle = exact ? exactAcos : Math.acos;
  const P = mesh.positions,
    I = mesh.indices;
  const F = I.length / 3,
    nv = P.length / 3;
  // weld vertices by quantized position
  let lo = Infinity,
    hi = -Infinity;
  for (let i = 0; i < P.length; i++) {
    lo = Math.min(lo, P[i]!);
    hi = Math.max(hi, P[i]!);
  }
  // 1e5 steps per axis keeps the key below 2^53
  const q = Math.max(hi - lo, 1e-9) * 1e-5;
  const weld = new Int32Array(nv);
  const byKey = new Map<number, number>();
  let welded = 0;
  for (let v = 0; v < nv; v++) {
    const key =
      (Math.round((P[v * 3]! - lo) / q) * 100003 + Math.round((P[v * 3 + 1]! - lo) / q)) * 100003 +
      Math.round((P[v * 3 + 2]! - lo) / q);
    let id = byKey.get(key);
    if (id === undefined) byKey.set(key, (id = welded++));
    weld[v] = id;
  }
  const triVerts = new Int32Array(F * 3);
  for (let i = 0; i < F * 3; i++) triVerts[i] = weld[I[i]!]!;

  // edges
  const triEdges = new Int32Array(F * 3);
  const edgeOf = new Map<number, number>();
  const edgeFaces: number[] = [];
  for (let t = 0; t < F; t++) {
    for (let e = 0; e < 3; e++) {
      const a = triVerts[t * 3 + e]!,
        b = triVerts[t * 3 + ((e + 1) % 3)]!;
      const key = a < b ? a * welded + b : b * welded + a;
      let id = edgeOf.get(key);
      if (id === undefined) {
        id = edgeFaces.length;
        edgeOf.set(key, id);
        edgeFaces.push(0);
      }
      edgeFaces[id]!++;
      triEdges[t * 3 + e] = id;
    }
  }
  const E = edgeFaces.length;
  const normals = new Float32Array((F + E + welded) * 3);
  const open = new Uint8Array(F + E + welded);
  const vBase = F + E;
  for (let t = 0; t < F; t++) {
    const ia = I[t * 3]! * 3,
      ib = I[t * 3 + 1]! * 3,
      ic = I[t * 3 + 2]! * 3;
    const ax = P[ia]!,
      ay = P[ia + 1]!,
      az = P[ia + 2]!;
    const bx = P[ib]!,
      by = P[ib + 1]!,
      bz = P[ib + 2]!;
    const cx = P[ic]!,
      cy = P[ic + 1]!,
      cz = P[ic + 2]!;
    const ux = bx - ax,
      uy = by - ay,
      uz = bz - az;
    const vx = cx - ax,
      vy = cy - ay,
      vz = cz - az;
    let nx = uy * vz - uz * vy,
      ny = uz * vx - ux * vz,
      nz = ux * vy - uy * vx;
    const nl = Math.sqrt(nx * nx + ny * ny + nz * nz);
    if (nl === 0) continue;
    nx /= nl;
    ny /= nl;
    nz /= nl;
    normals[t * 3] = nx;
    normals[t * 3 + 1] = ny;
    normals[t * 3 + 2] = nz;
    for (let e = 0; e < 3; e++) {
      const o = (F + triEdges[t * 3 + e]!) * 3;
      normals[o] += nx;
      normals[o + 1] += ny;
      normals[o + 2] += nz;
    }
    // corner angles weight the vertex normals
    const lab = Math.sqrt(ux * ux + uy * uy + uz * uz),
      lac = Math.sqrt(vx * vx + vy * vy + vz * vz);
    const wx = cx - bx,
      wy = cy - by,
      wz = cz - bz;
    const lbc = Math.sqrt(wx * wx + wy * wy + wz * wz);
    const angA = cornerAngle(ux * vx + uy * vy + uz * vz, lab * lac, angle);
    const angB = cornerAngle(-(ux * wx + uy * wy + uz * wz), lab * lbc, angle);
    const angC = Math.max(0, Math.PI - angA - angB);
    const ang = [angA, angB, angC];
    for (let k = 0; k < 3; k++) {
      const o = (vBase + triVerts[t * 3 + k]!) * 3,
        w = ang[k]!;
      normals[o] += nx * w;
      normals[o + 1] += ny * w;
      normals[o + 2] += nz * w;
    }
  }
  for (let t = 0; t < F; t++) {
    for (let e = 0; e < 3; e++) {
      const id = triEdges[t * 3 + e]!;
      if (edgeFaces[id] === 1) {
        open[F + id] = 1;
        open[vBase + triVerts[t * 3 + e]!] = 1;
        open[vBase + triVerts[t * 3 + ((e + 1) % 3)]!] = 1;
      }
    }
  }
  return { normals, open, triEdges, triVerts, faceCount: F, edgeCount: E };
}

function cornerAngle(dot: number, lengths: number, acos: (x: number) => number): number {
  return lengths > 0 ? acos(Math.min(1, Math.max(-1, dot / lengths))) : 0;
}

/** Feature id of a triangle feature code (see triangle.ts). */
export function featureId(pn: PseudoNormals, tri: number, code: number): number {
  const vBase = pn.faceCount + pn.edgeCount;
  switch (code) {
    case FEATURE_A:
      return vBase + pn.triVerts[tri * 3]!;
    case FEATURE_B:
      return vBase + pn.triVerts[tri * 3 + 1]!;
    case FEATURE_C:
      return vBase + pn.triVerts[tri * 3 + 2]!;
    case FEATURE_AB:
      return pn.faceCount + pn.triEdges[tri * 3]!;
    case FEATURE_BC:
      return pn.faceCount + pn.triEdges[tri * 3 + 1]!;
    case FEATURE_CA:
      return pn.faceCount + pn.triEdges[tri * 3 + 2]!;
    default:
      return tri;
  }
}

/** -1 when p is inside the surface as seen from its closest point q on feature id f, else 1. */
export function sideOf(
  pn: PseudoNormals,
  f: number,
  px: number,
  py: number,
  pz: number,
  qx: number,
  qy: number,
  qz: number,
): number {
  if (pn.open[f]) return 1;
  const n = pn.normals;
  return (px - qx) * n[f * 3]! + (py - qy) * n[f * 3 + 1]! + (pz - qz) * n[f * 3 + 2]! < 0 ? -1 : 1;
}
