import { BufferAttribute, BufferGeometry, Ray, Vector3 } from 'three';
import { MeshBVH, type SerializedBVH } from 'three-mesh-bvh';
import type { Vec3 } from '../math/vec3.ts';
import { normalize } from '../math/vec3.ts';
import type { TriMesh } from './mesh.ts';
import { MeshError, validateMesh } from './mesh.ts';
import { faceCross } from './triangle.ts';

/** A built BVH as plain data (for a cache): its node buffers; the triangle order is the mesh's. */
export interface PrebuiltBVH {
  readonly roots: readonly ArrayBuffer[];
  /** three-mesh-bvh's serialization format version. */
  readonly version: number;
}

export interface SurfaceHit {
  readonly point: Vec3;
  /** Outward geometric normal of the hit triangle (unit). */
  readonly normal: Vec3;
  readonly distance: number;
  readonly faceIndex: number;
}

/**
 * The mesh hair grows on: ray casts and closest points through a BVH (three-mesh-bvh),
 * which runs in Node as well as in the browser. The distance field is built separately
 * (see distance-field.ts) and attached with `withField`.
 */
export class Surface {
  /** The validated mesh, its triangles in the BVH's order (face indices refer to this). */
  readonly mesh: TriMesh;
  readonly bvh: MeshBVH;
  readonly geometry: BufferGeometry;
  private readonly ray = new Ray();
  private readonly tmp = new Vector3();

  /** With `prebuilt`, the BVH is taken as given (mesh.indices must be in its order), not built. */
  constructor(mesh: TriMesh, prebuilt?: PrebuiltBVH) {
    const valid = validateMesh(mesh);
    if (prebuilt && valid !== mesh) throw new MeshError('a prebuilt BVH needs a mesh without degenerate triangles');
    // The BVH reorders the triangles of its index buffer: give it a copy, so the caller's mesh
    // is left as it was, and keep the reordered copy so face indices agree with the BVH.
    const indices = valid.indices === mesh.indices ? valid.indices.slice() : valid.indices;
    const g = new BufferGeometry();
    g.setAttribute('position', new BufferAttribute(valid.positions, 3));
    g.setIndex(new BufferAttribute(indices, 1));
    this.geometry = g;
    this.bvh = prebuilt
      ? MeshBVH.deserialize(
          {
            roots: [...prebuilt.roots],
            index: indices,
            indirectBuffer: null,
            version: prebuilt.version,
          } as SerializedBVH,
          g,
          { setIndex: false },
        )
      : new MeshBVH(g);
    this.mesh = { ...valid, indices: g.index!.array as Uint32Array };
  }

  /** The BVH as plain data, for Surface(mesh, prebuilt) to take up again without building it. */
  prebuiltBVH(): PrebuiltBVH {
    const s = MeshBVH.serialize(this.bvh) as SerializedBVH & { version?: number };
    return { roots: s.roots, version: s.version ?? 0 };
  }

  /** First hit along origin + t*dir (dir need not be unit), both faces; null when it misses. */
  raycast(origin: Vec3, dir: Vec3, near = 0, far = Infinity): SurfaceHit | null {
    const d = normalize(dir);
    this.ray.origin.set(origin[0], origin[1], origin[2]);
    this.ray.direction.set(d[0], d[1], d[2]);
    const hit = this.bvh.raycastFirst(this.ray, 2 /* DoubleSide */, near, far);
    if (!hit || hit.faceIndex == null) return null;
    return {
      point: [hit.point.x, hit.point.y, hit.point.z],
      normal: this.faceNormal(hit.faceIndex),
      distance: hit.distance,
      faceIndex: hit.faceIndex,
    };
  }

  /** Closest point on the mesh to p. */
  closestPoint(p: Vec3): SurfaceHit {
    this.tmp.set(p[0], p[1], p[2]);
    const hit = this.bvh.closestPointToPoint(this.tmp);
    if (!hit) throw new Error('closest point query on an empty surface');
    return {
      point: [hit.point.x, hit.point.y, hit.point.z],
      normal: this.faceNormal(hit.faceIndex),
      distance: hit.distance,
      faceIndex: hit.faceIndex,
    };
  }

  faceNormal(face: number): Vec3 {
    return normalize(faceCross(this.mesh.positions, this.mesh.indices, face));
  }
}
