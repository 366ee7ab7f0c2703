// Fill figures (issue 10): every fill strand of a full head (24 clusters over the scalp, about
// 100,000 strands with the clusters' own), and one combed cluster's fill regenerated.
import { DEFAULT_COLOUR, withChanges } from '../src/core/hair/cluster.ts';
import { emptyHairstyle, mapClusters } from '../src/core/hair/hairstyle.ts';
import { FillCache } from '../src/core/strands/fill-cache.ts';
import { fillRoots } from '../src/core/strands/fill-roots.ts';
import { createDefaultHead } from '../src/core/surface/default-head.ts';
import { defaultSurface } from '../src/core/surface/default.ts';
import { scalpLocks } from '../test/support/head-views.ts';
import { medianMs } from './util.ts';

export async function run(): Promise<Record<string, number>> {
  const { surface, field, mesh } = defaultSurface();
  const style = scalpLocks(
    { ...emptyHairstyle(), fill: { on: true, density: 0.5 } },
    { surface, field, activeColour: DEFAULT_COLOUR, followHead: true },
  );
  // the roots are made once per surface (a fresh mesh object, so the cache does not answer)
  const head = createDefaultHead();
  const roots = await medianMs(() => fillRoots({ ...head }), 3, 0);
  fillRoots(mesh);
  // one thread: layout (which clusters shape which root) and every fill strand, from a fresh cache
  const full = await medianMs(() => new FillCache(mesh, field).update(style), 9, 2);
  const cpu: number[] = [];
  for (let i = 0; i < 5; i++) {
    const u0 = process.cpuUsage();
    new FillCache(mesh, field).update(style);
    const u = process.cpuUsage(u0);
    cpu.push((u.user + u.system) / 1000);
  }
  cpu.sort((a, b) => a - b);
  // one cluster combed (its points move, its root stays): the fill strands it shapes, ready to draw
  const cache = new FillCache(mesh, field);
  cache.update(style);
  let current = style,
    k = 0;
  const edit = await medianMs(
    () => {
      const target = current.clusters[k++ % current.clusters.length]!;
      const dx = k % 2 ? 0.3 : -0.3;
      current = mapClusters(current, (c) =>
        c === target ? withChanges(c, { points: c.points.map((p, i) => (i ? [p[0] + dx, p[1], p[2]] : p)) }) : c,
      );
      cache.update(current);
    },
    25,
    3,
  );
  return { fill_roots_ms: roots, fill100k_ms: full, fill100k_cpu_ms: cpu[2]!, fill_edit_ms: edit };
}
