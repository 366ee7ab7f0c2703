// Export inputs that depend on nothing but this file: a small mesh, clusters made by hand and
// strands from a formula (not the generator), so a pinned digest of an export's bytes changes
// only when the writer does.
import { createHash } from 'node:crypto';
import { makeCluster } from '../../src/core/hair/cluster.ts';
import type { Hairstyle } from '../../src/core/hair/hairstyle.ts';
import type { Vec3 } from '../../src/core/math/vec3.ts';
import type { ClusterStrands } from '../../src/core/strands/types.ts';
import type { HairStrands } from '../../src/core/strands/hair-strands.ts';
import type { FillGroup } from '../../src/core/strands/fill.ts';
import type { TriMesh } from '../../src/core/surface/mesh.ts';

/** A closed five-vertex solid. */
/** A 32-bit LCG of its own, so these inputs never follow a change to the core's generator. */
function lcg(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
    return s / 4294967296;
  };
}

export const SMALL_MESH: TriMesh = {
  positions: new Float32Array([0, 0, 0, 10, 0, 0, 0, 10, 0, 0, 0, 10, 5, 5, 5]),
  indices: new Uint32Array([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 4, 2, 3, 4, 1, 4, 3]),
};

/**
 * `n` clusters of 2..9 control points with different colours, and their strands (some clusters
 * with none, one fill group with a negative id) drawn from `seed`. Coordinates span tiny to
 * large values so every number path of the text writers is taken.
 */
export function handMadeExport(n: number, seed: number): { style: Hairstyle; strands: HairStrands; mesh: TriMesh } {
  const rnd = lcg(seed);
  const clusters = [];
  const strands = new Map<number, ClusterStrands>();
  for (let i = 0; i < n; i++) {
    const id = i + 1;
    const np = 2 + Math.floor(rnd() * 8);
    const points: Vec3[] = [];
    for (let k = 0; k < np; k++) points.push([rnd() * 40 - 20, 20 - k * 2, rnd() * 1e-3]);
    const colour: [number, number, number] = [rnd(), rnd(), rnd()];
    clusters.push(makeCluster({ id, points, colour, density: rnd() }));
    const count = i % 4 === 3 ? 0 : 1 + Math.floor(rnd() * 6);
    const positions = new Float32Array(count * np * 3);
    for (let j = 0; j < positions.length; j++) positions[j] = (rnd() - 0.5) * (j % 7 === 0 ? 4e5 : 60);
    strands.set(id, { clusterId: id, strandCount: count, pointsPerStrand: np, positions });
  }
  const fill = new Map<number, FillGroup>();
  if (n > 0) {
    const np = clusters[0]!.points.length;
    const positions = new Float32Array(3 * np * 3).map(() => rnd() * 30);
    const colours = new Float32Array(9).fill(0.5);
    fill.set(-1, { clusterId: -1, sourceId: 1, strandCount: 3, pointsPerStrand: np, positions, colours });
  }
  return {
    style: { surface: { kind: 'default-head' }, clusters, nextId: n + 1 },
    strands: { clusters: strands, fill },
    mesh: SMALL_MESH,
  };
}

export const sha256 = (bytes: Uint8Array): string => createHash('sha256').update(bytes).digest('hex');
