// The mesh a loaded project's hair grows on: the default head rebuilt from its parameters,
// or the mesh embedded in the file.
import { strandTotals } from '../hair/cluster-schema.ts';
import type { Hairstyle } from '../hair/hairstyle.ts';
import { createDefaultHead, type HeadParams } from '../surface/first-head.ts';
import { defaultSurface, headVersion } from '../surface/default-heads.ts';
import { createMannequinHead } from '../surface/mannequin-head.ts';
import { buildDistanceField, type DistanceField } from '../surface/distance-field.ts';
import type { TriMesh } from '../surface/mesh.ts';
import { Surface } from '../surface/surface.ts';
import type { Vec3 } from '../math/vec3.ts';
import type { Camera } from '../view/camera.ts';
import type { Project } from '../formats/project.ts';

export function surfaceMesh(p: Project): TriMesh {
  const s = p.style.surface;
  if (s.kind === 'mesh') {
    if (!p.mesh) throw new Error(`the project's surface "${s.name}" is not embedded in it`);
    return p.mesh.mesh;
  }
  const params = (s.params ?? {}) as HeadParams;
  return s.version === 2 ? createMannequinHead(params) : createDefaultHead(params);
}

export function describeSurface(p: Project): string {
  const s = p.style.surface;
  if (s.kind === 'mesh')
    return `mesh "${s.name}" (read as ${p.mesh?.sourceUnits ?? '?'}, ${p.mesh?.sourceUpAxis ?? '?'} up)`;
  const params = s.params && Object.keys(s.params).length ? ` ${JSON.stringify(s.params)}` : '';
  return `${s.version === 2 ? 'mannequin head' : 'default head'}${params}`;
}

/** Strands and points a hairstyle has (one point per control point per strand). */
export function hairCounts(style: Hairstyle): {
  clusters: number;
  strands: number;
  points: number;
  controlPoints: number;
} {
  let controlPoints = 0;
  for (const c of style.clusters) controlPoints += c.points.length;
  return { clusters: style.clusters.length, ...strandTotals(style.clusters), controlPoints };
}

export interface Scene {
  readonly surface: Surface;
  readonly field: DistanceField;
  readonly mesh: TriMesh;
}

/** Surface, BVH and distance field for a project (the plain default head comes from the cache). */
export function projectScene(p: Project): Scene {
  const s = p.style.surface;
  if (s.kind === 'default-head' && (!s.params || Object.keys(s.params).length === 0))
    return defaultSurface(headVersion(s));
  // a loaded mesh: built with exact arithmetic, as new work in the page builds it (meshMath 2)
  return meshScene(surfaceMesh(p), s.kind === 'mesh');
}

/** `exactMath`: the field from exact arithmetic, the same bits in every engine (see MeshMathVersion). */
export function meshScene(mesh: TriMesh, exactMath = false): Scene {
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
