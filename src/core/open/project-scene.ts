// The mesh a loaded project's hair grows on: the default head rebuilt from its parameters,
// or the mesh embedded in the file; the project opened on it with its roots on it; and what
// its strands are, counted as an export writes them.
import type { Hairstyle } from '../hair/hairstyle.ts';
import { rootsNote, rootsOnSurface } from '../hair/roots.ts';
import type { HairStrands } from '../strands/hair-strands.ts';
import { curveBlocks } from '../export/curves.ts';
import type { Surface } from '../surface/surface.ts';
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

/** Surface, BVH and distance field for a project (the plain default head comes from the cache). */
export function projectScene(p: Project): BuiltSurface {
  const s = p.style.surface;
  if (s.kind === 'default-head' && (!s.params || Object.keys(s.params).length === 0)) return defaultSurface(headOf(s));
  // a loaded mesh: built with exact arithmetic, as new work in the page builds it
  return buildSurface(surfaceMesh(p), s.kind === 'mesh');
}

/** A project as it is opened: its roots on its surface, and what was done to get them there. */
export interface OpenedProject {
  readonly project: Project;
  /** For the person: what was moved (empty when nothing was). */
  readonly notes: readonly string[];
}

/**
 * The project with every root on its surface: a root more than ROOT_SLACK_CM (0.05 cm) off is
 * moved onto it with its whole cluster, and the note says how many and how far; one more than
 * MAX_ROOT_OFFSET_CM (10 cm) off throws RootsOffSurface. Nothing moved: the same project object.
 * This is checked where a project meets its surface (here, not in the file reader): the check
 * needs the surface's BVH, which loading a file does not build and opening one must.
 */
export function withRootsOnSurface(p: Project, surface: Surface): OpenedProject {
  const r = rootsOnSurface(p.style.clusters, (q) => surface.closestPoint(q));
  const note = rootsNote(r);
  if (!note) return { project: p, notes: [] };
  return { project: { ...p, style: { ...p.style, clusters: r.clusters } }, notes: [note] };
}

/** A project opened on its surface: the scene (BVH and distance field) and the project with its roots on it. */
export function openProject(p: Project): OpenedProject & { readonly scene: BuiltSurface } {
  const scene = projectScene(p);
  return { ...withRootsOnSurface(p, scene.surface), scene };
}

/** What a strands export of these strands writes (its curves and points), and how many are the clusters' and the fill's. */
export function strandsCounts(
  style: Hairstyle,
  strands: HairStrands,
): { strands: number; clusterStrands: number; fillStrands: number; points: number } {
  const all = curveBlocks(style, 'strands', strands);
  let clusterStrands = 0;
  for (const s of strands.clusters.values()) clusterStrands += s.strandCount;
  return {
    strands: all.curveCount,
    clusterStrands,
    fillStrands: all.curveCount - clusterStrands,
    points: all.pointCount,
  };
}
