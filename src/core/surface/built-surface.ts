// A surface ready for hair: the mesh, its BVH (ray casts, closest points) and its distance field.
import { buildDistanceField, type DistanceField } from './distance-field.ts';
import type { TriMesh } from './mesh.ts';
import { Surface } from './surface.ts';
import type { Vec3 } from '../math/vec3.ts';
import type { Camera } from '../view/camera.ts';

export interface BuiltSurface<F extends DistanceField = DistanceField> {
  readonly surface: Surface;
  readonly field: F;
  /** The mesh as the surface holds it (triangles in BVH order). */
  readonly mesh: TriMesh;
}

/**
 * Surface, BVH and distance field of a mesh. `exactMath`: the field from exact arithmetic, the
 * same bits in every engine (the profile's exactMeshMath says which a session uses).
 */
export function buildSurface(mesh: TriMesh, exactMath: boolean): BuiltSurface {
  const surface = new Surface(mesh);
  return { surface, field: buildDistanceField(surface, { exactMath }), mesh: surface.mesh };
}

/** A camera looking at the whole mesh from its front (+Z), keeping the viewport and field of view. */
export function framingCamera(mesh: TriMesh, cam: Camera): Camera {
  const P = mesh.positions;
  const lo = [Infinity, Infinity, Infinity],
    hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < P.length; i += 3)
    for (let k = 0; k < 3; k++) {
      lo[k] = Math.min(lo[k]!, P[i + k]!);
      hi[k] = Math.max(hi[k]!, P[i + k]!);
    }
  const c: Vec3 = [(lo[0]! + hi[0]!) / 2, (lo[1]! + hi[1]!) / 2, (lo[2]! + hi[2]!) / 2];
  const size = Math.max(hi[0]! - lo[0]!, hi[1]! - lo[1]!, hi[2]! - lo[2]!, 1e-3);
  const dist = (size * 0.75) / Math.tan((cam.fovY * Math.PI) / 360) + size / 2;
  return {
    ...cam,
    eye: [c[0], c[1] + size * 0.08, c[2] + dist],
    target: c,
    up: [0, 1, 0],
    near: Math.max(0.01, dist / 100),
    far: dist * 20,
  };
}
