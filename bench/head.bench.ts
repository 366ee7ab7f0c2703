// Default heads: meshing the first head and the mannequin (target: under a second each), and the
// mannequin's whole scene as the page builds it (mesh, BVH and distance field).
import { createDefaultHead } from '../src/core/surface/first-head.ts';
import { buildDistanceField } from '../src/core/surface/distance-field.ts';
import { createMannequinHead } from '../src/core/surface/mannequin-head.ts';
import { Surface } from '../src/core/surface/surface.ts';
import { medianMs } from './util.ts';

export async function run(): Promise<Record<string, number>> {
  return {
    head_v1_mesh_ms: await medianMs(() => createDefaultHead(), 5, 1),
    head_v2_mesh_ms: await medianMs(() => createMannequinHead(), 5, 1),
    head_v2_scene_ms: await medianMs(() => buildDistanceField(new Surface(createMannequinHead())), 3, 1),
  };
}
