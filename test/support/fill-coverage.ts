// The coverage measure of a full head: the share of scalp points (weight >= 0.5, spread by
// area) that have a strand root, fill or cluster, within a distance.
import type { Hairstyle } from '../../src/core/hair/hairstyle.ts';
import { createRandom } from '../../src/core/math/random.ts';
import type { FillGroup } from '../../src/core/strands/fill.ts';
import { generateClusterStrands } from '../../src/core/strands/generate.ts';
import type { DistanceField } from '../../src/core/surface/distance-field.ts';
import type { TriMesh } from '../../src/core/surface/mesh.ts';

/** Roots (xyz) of every strand: the clusters' and the fill's. */
export function allRoots(style: Hairstyle, fill: ReadonlyMap<number, FillGroup>, field: DistanceField): number[] {
  const out: number[] = [];
  const add = (positions: Float32Array, count: number, n: number): void => {
    for (let s = 0; s < count; s++)
      out.push(positions[s * n * 3]!, positions[s * n * 3 + 1]!, positions[s * n * 3 + 2]!);
  };
  for (const g of fill.values()) add(g.positions, g.strandCount, g.pointsPerStrand);
  for (const c of style.clusters) {
    const cs = generateClusterStrands(c, field);
    add(cs.positions, cs.strandCount, cs.pointsPerStrand);
  }
  return out;
}

/** Share of `samples` area-spread scalp points (weight >= 0.5) with a root closer than `within` cm. */
export function scalpCoverage(
  mesh: TriMesh,
  roots: readonly number[],
  samples = 2000,
  within = 0.3,
  seed = 7,
  /** Only scalp points at or above this height count. */
  minY = -Infinity,
): number {
  const cell = within;
  const grid = new Map<string, number[]>();
  const key = (x: number, y: number, z: number): string =>
    `${Math.floor(x / cell)},${Math.floor(y / cell)},${Math.floor(z / cell)}`;
  for (let i = 0; i < roots.length; i += 3) {
    const k = key(roots[i]!, roots[i + 1]!, roots[i + 2]!);
    const b = grid.get(k);
    if (b) b.push(i);
    else grid.set(k, [i]);
  }
  const P = mesh.positions,
    I = mesh.indices,
    W = mesh.scalp!;
  // faces by area, so the samples are spread evenly over the surface
  const nt = I.length / 3;
  const cdf = new Float64Array(nt);
  let total = 0;
  for (let t = 0; t < nt; t++) {
    const a = I[3 * t]! * 3,
      b = I[3 * t + 1]! * 3,
      c = I[3 * t + 2]! * 3;
    const ux = P[b]! - P[a]!,
      uy = P[b + 1]! - P[a + 1]!,
      uz = P[b + 2]! - P[a + 2]!;
    const vx = P[c]! - P[a]!,
      vy = P[c + 1]! - P[a + 1]!,
      vz = P[c + 2]! - P[a + 2]!;
    total += Math.hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx) / 2;
    cdf[t] = total;
  }
  const rng = createRandom(seed);
  let hit = 0,
    n = 0,
    tries = 0;
  // (a bound on the tries: a height above the whole scalp finds no point)
  while (n < samples && tries++ < samples * 200) {
    const target = rng.next() * total;
    let lo = 0,
      hi = nt - 1;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (cdf[mid]! < target) lo = mid + 1;
      else hi = mid;
    }
    let s = rng.next(),
      u = rng.next();
    if (s + u > 1) {
      s = 1 - s;
      u = 1 - u;
    }
    const a = I[3 * lo]!,
      b = I[3 * lo + 1]!,
      c = I[3 * lo + 2]!;
    if (W[a]! * (1 - s - u) + W[b]! * s + W[c]! * u < 0.5) continue;
    const p = [0, 1, 2].map((k) => P[3 * a + k]! * (1 - s - u) + P[3 * b + k]! * s + P[3 * c + k]! * u) as [
      number,
      number,
      number,
    ];
    if (p[1] < minY) continue;
    n++;
    const [cx, cy, cz] = p.map((v) => Math.floor(v / cell));
    let found = false;
    for (let dx = -1; dx <= 1 && !found; dx++)
      for (let dy = -1; dy <= 1 && !found; dy++)
        for (let dz = -1; dz <= 1 && !found; dz++)
          for (const i of grid.get(`${cx! + dx},${cy! + dy},${cz! + dz}`) ?? [])
            if (Math.hypot(roots[i]! - p[0], roots[i + 1]! - p[1], roots[i + 2]! - p[2]) < within) {
              found = true;
              break;
            }
    if (found) hit++;
  }
  return n > 0 ? hit / n : 0;
}
