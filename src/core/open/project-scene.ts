// The mesh a loaded project's hair grows on: the default head rebuilt from its parameters,
// or the mesh embedded in the file.
import { strandTotals } from '../hair/cluster-schema.ts';
import type { Hairstyle } from '../hair/hairstyle.ts';
import { createDefaultHead, type HeadParams } from '../surface/first-head.ts';
import { defaultSurface } from '../surface/default-heads.ts';
import { createMannequinHead } from '../surface/mannequin-head.ts';
import type { TriMesh } from '../surface/mesh.ts';
import { type BuiltSurface, buildSurface } from '../surface/built-surface.ts';
import type { Project } from '../formats/project.ts';
import { headOf } from '../profile/profile.ts';

export function surfaceMesh(p: Project): TriMesh {
  const s = p.style.surface;
  if (s.kind === 'mesh') {
    if (!p.mesh) throw new Error(`the project's surface "${s.name}" is not embedded in it`);
    return p.mesh.mesh;
  }
  const params = (s.params ?? {}) as HeadParams;
  return headOf(s) === 'mannequin' ? createMannequinHead(params) : createDefaultHead(params);
}

export function describeSurface(p: Project): string {
  const s = p.style.surface;
  if (s.kind === 'mesh')
    return `mesh "${s.name}" (read as ${p.mesh?.sourceUnits ?? '?'}, ${p.mesh?.sourceUpAxis ?? '?'} up)`;
  const params = s.params && Object.keys(s.params).length ? ` ${JSON.stringify(s.params)}` : '';
  return `${headOf(s) === 'mannequin' ? 'mannequin head' : 'default head'}${params}`;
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

/** Surface, BVH and distance field for a project (the plain default head comes from the cache). */
export function projectScene(p: Project): BuiltSurface {
  const s = p.style.surface;
  if (s.kind === 'default-head' && (!s.params || Object.keys(s.params).length === 0)) return defaultSurface(headOf(s));
  // a loaded mesh: built with exact arithmetic, as new work in the page builds it
  return buildSurface(surfaceMesh(p), s.kind === 'mesh');
}
