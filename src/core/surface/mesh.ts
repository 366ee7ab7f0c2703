/** A triangle mesh in centimetres, +Y up, face looking down +Z (the default head's frame). */
export interface TriMesh {
  readonly positions: Float32Array; // xyz per vertex
  readonly indices: Uint32Array; // 3 per triangle
  /** Optional per-vertex scalp weight in [0, 1]: where hair may be implanted by default (UI outline). */
  readonly scalp?: Float32Array;
}

export class MeshError extends Error {
  override name = 'MeshError';
}

/**
 * Checks that a mesh can carry hair, and says what is wrong when it cannot. Degenerate
 * (zero-area) triangles are dropped rather than rejected: real meshes have a few.
 */
export function validateMesh(mesh: TriMesh, maxTriangles = 2_000_000): TriMesh {
  const { positions, indices } = mesh;
  if (positions.length === 0 || positions.length % 3 !== 0) throw new MeshError('mesh has no vertices');
  if (indices.length === 0) throw new MeshError('mesh has no triangles');
  if (indices.length % 3 !== 0) throw new MeshError(`mesh index count ${indices.length} is not a multiple of 3`);
  if (indices.length / 3 > maxTriangles)
    throw new MeshError(`mesh has ${indices.length / 3} triangles; the limit is ${maxTriangles}`);
  const nv = positions.length / 3;
  for (let i = 0; i < positions.length; i++) {
    if (!Number.isFinite(positions[i]!)) throw new MeshError(`vertex ${Math.floor(i / 3)} has a non-finite coordinate`);
  }
  const kept: number[] = [];
  for (let t = 0; t < indices.length; t += 3) {
    const a = indices[t]!,
      b = indices[t + 1]!,
      c = indices[t + 2]!;
    if (a >= nv || b >= nv || c >= nv)
      throw new MeshError(`triangle ${t / 3} uses vertex ${Math.max(a, b, c)}, but the mesh has ${nv} vertices`);
    const ax = positions[a * 3]!,
      ay = positions[a * 3 + 1]!,
      az = positions[a * 3 + 2]!;
    const ux = positions[b * 3]! - ax,
      uy = positions[b * 3 + 1]! - ay,
      uz = positions[b * 3 + 2]! - az;
    const vx = positions[c * 3]! - ax,
      vy = positions[c * 3 + 1]! - ay,
      vz = positions[c * 3 + 2]! - az;
    const cx = uy * vz - uz * vy,
      cy = uz * vx - ux * vz,
      cz = ux * vy - uy * vx;
    if (cx * cx + cy * cy + cz * cz > 1e-20) kept.push(a, b, c);
  }
  if (kept.length === 0) throw new MeshError('every triangle of the mesh is degenerate (zero area)');
  if (kept.length === indices.length) return mesh;
  return { ...mesh, indices: Uint32Array.from(kept) };
}
