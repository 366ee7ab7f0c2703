// The mesh a loaded project's hair grows on: the default head rebuilt from its parameters,
// or the mesh embedded in the file.
import { strandCount } from '../hair/cluster.ts';
import type { Hairstyle } from '../hair/hairstyle.ts';
import { createDefaultHead, type HeadParams } from '../surface/default-head.ts';
import { defaultSurface } from '../surface/default.ts';
import { buildDistanceField, type DistanceField } from '../surface/distance-field.ts';
import type { TriMesh } from '../surface/mesh.ts';
import { Surface } from '../surface/surface.ts';
import type { Project } from './project.ts';

export function surfaceMesh(p: Project): TriMesh {
  const s = p.style.surface;
  if (s.kind === 'mesh') {
    if (!p.mesh) throw new Error(`the project's surface "${s.name}" is not embedded in it`);
    return p.mesh.mesh;
  }
  return createDefaultHead((s.params ?? {}) as HeadParams);
}

export function describeSurface(p: Project): string {
  const s = p.style.surface;
  if (s.kind === 'mesh') return `mesh "${s.name}" (read as ${p.mesh?.sourceUnits ?? '?'}, ${p.mesh?.sourceUpAxis ?? '?'} up)`;
  const params = s.params && Object.keys(s.params).length ? ` ${JSON.stringify(s.params)}` : '';
  return `default head${params}`;
}

/** Strands and points a hairstyle has (one point per control point per strand). */
export function hairCounts(style: Hairstyle): { clusters: number; strands: number; points: number; controlPoints: number } {
  let strands = 0, points = 0, controlPoints = 0;
  for (const c of style.clusters) {
    const n = strandCount(c.density);
    strands += n;
    points += n * c.points.length;
    controlPoints += c.points.length;
  }
  return { clusters: style.clusters.length, strands, points, controlPoints };
}

/** The distance field strands are generated against (the default head's is built once and cached). */
export function surfaceField(p: Project): DistanceField {
  const s = p.style.surface;
  if (s.kind === 'default-head' && (!s.params || Object.keys(s.params).length === 0)) return defaultSurface().field;
  return buildDistanceField(new Surface(surfaceMesh(p)));
}
