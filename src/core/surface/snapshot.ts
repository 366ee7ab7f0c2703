// A built surface (mesh in BVH order, BVH nodes, distance-field grid) as plain typed arrays, so
// the page can keep the default head in IndexedDB and skip about a second of building on the next
// visit. Taking a snapshot up again gives a surface that answers every query exactly as the one it
// was taken from (same triangles, same nodes, same grid), so session logs replay to the same bytes.
import { buildPseudoNormals } from './pseudo-normals.ts';
import { exactSignedDistance, type FieldGrid, GridDistanceField } from './distance-field.ts';
import type { TriMesh } from './mesh.ts';
import { Surface } from './surface.ts';

export const SNAPSHOT_FORMAT = 'hairsketch-surface-snapshot';
export const SNAPSHOT_VERSION = 1;

export interface SurfaceSnapshot {
  readonly format: typeof SNAPSHOT_FORMAT;
  readonly version: typeof SNAPSHOT_VERSION;
  /** What was built (for the default head: its generator's and the field's versions). */
  readonly key: string;
  readonly positions: Float32Array;
  /** In the BVH's triangle order. */
  readonly indices: Uint32Array;
  readonly scalp: Float32Array | null;
  readonly bvhRoots: readonly ArrayBuffer[];
  readonly bvhVersion: number;
  readonly field: FieldGrid;
}

export interface BuiltSurface {
  readonly surface: Surface;
  readonly field: GridDistanceField;
  readonly mesh: TriMesh;
}

export class SnapshotError extends Error {
  override name = 'SnapshotError';
}

/** The plain data of a built surface (arrays are copied, so the snapshot is independent of it). */
export function takeSnapshot(key: string, built: BuiltSurface): SurfaceSnapshot {
  const { mesh } = built.surface;
  const bvh = built.surface.prebuiltBVH();
  const g = built.field.grid;
  return {
    format: SNAPSHOT_FORMAT,
    version: SNAPSHOT_VERSION,
    key,
    positions: mesh.positions.slice(),
    indices: mesh.indices.slice(),
    scalp: mesh.scalp ? mesh.scalp.slice() : null,
    bvhRoots: bvh.roots,
    bvhVersion: bvh.version,
    field: { origin: [...g.origin], cell: g.cell, dims: [...g.dims], values: g.values.slice() },
  };
}

const isInt = (v: unknown, min: number): v is number => typeof v === 'number' && Number.isInteger(v) && v >= min;

/**
 * The surface a snapshot holds, rebuilt without building its BVH or field. Throws SnapshotError
 * saying what is wrong when the data is not a whole snapshot made under `key`.
 */
export function restoreSnapshot(data: unknown, key: string): BuiltSurface {
  const s = data as Partial<SurfaceSnapshot> | null;
  if (typeof s !== 'object' || s === null || s.format !== SNAPSHOT_FORMAT)
    throw new SnapshotError('not a surface snapshot');
  if (s.version !== SNAPSHOT_VERSION)
    throw new SnapshotError(`snapshot version ${String(s.version)} is not ${SNAPSHOT_VERSION}`);
  if (s.key !== key) throw new SnapshotError(`snapshot of "${String(s.key)}", not of "${key}"`);
  const { positions, indices, scalp, bvhRoots, field } = s;
  if (!(positions instanceof Float32Array) || !(indices instanceof Uint32Array))
    throw new SnapshotError('snapshot mesh arrays are missing');
  if (scalp !== null && !(scalp instanceof Float32Array && scalp.length * 3 === positions.length))
    throw new SnapshotError('snapshot scalp weights do not match its vertices');
  if (!Array.isArray(bvhRoots) || bvhRoots.length === 0 || !bvhRoots.every((r) => r instanceof ArrayBuffer))
    throw new SnapshotError('snapshot BVH is missing');
  if (!isInt(s.bvhVersion, 0)) throw new SnapshotError('snapshot BVH version is missing');
  if (typeof field !== 'object' || field === null || !(field.values instanceof Float32Array))
    throw new SnapshotError('snapshot distance field is missing');
  const { dims, origin, cell, values } = field;
  if (!Array.isArray(dims) || dims.length !== 3 || !dims.every((d) => isInt(d, 2)))
    throw new SnapshotError('snapshot field grid size is malformed');
  if (dims[0] * dims[1] * dims[2] !== values.length)
    throw new SnapshotError(`snapshot field has ${values.length} values for a ${dims.join(' x ')} grid`);
  if (!Array.isArray(origin) || origin.length !== 3 || !origin.every(Number.isFinite) || !(cell > 0))
    throw new SnapshotError('snapshot field placement is malformed');
  for (let i = 0; i < values.length; i++)
    if (!Number.isFinite(values[i]!)) throw new SnapshotError('snapshot field has a non-finite value');
  const mesh: TriMesh = scalp ? { positions, indices, scalp } : { positions, indices };
  let surface: Surface;
  try {
    surface = new Surface(mesh, { roots: bvhRoots, version: s.bvhVersion });
  } catch (e) {
    throw new SnapshotError(`snapshot mesh: ${(e as Error).message}`);
  }
  const pn = buildPseudoNormals(surface.mesh);
  const grid: FieldGrid = {
    origin: [origin[0]!, origin[1]!, origin[2]!],
    cell,
    dims: [dims[0], dims[1], dims[2]],
    values,
  };
  const restored = new GridDistanceField(grid, (x, y, z, g) => exactSignedDistance(surface, pn, x, y, z, g));
  return { surface, field: restored, mesh: surface.mesh };
}
