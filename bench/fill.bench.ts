// Fill figures (issue 10): every fill strand of a full head (24 clusters over the scalp, about
// 100,000 strands with the clusters' own) built as the page builds it, on this thread and one
// worker (both cores), and one combed cluster's fill regenerated. The same for fill version 2
// (issue 21), as `fill2_*`.
import { DEFAULT_COLOUR, withChanges } from '../src/core/hair/cluster.ts';
import { emptyHairstyle, type FillSetting, mapClusters } from '../src/core/hair/hairstyle.ts';
import { DEFAULT_FILL2 } from '../src/core/strands/fill2.ts';
import { FillCache } from '../src/core/strands/fill-cache.ts';
import { fillRoots } from '../src/core/strands/fill-roots.ts';
import { FillPool } from '../src/core/strands/fill-pool.ts';
import { spawnNodeWorker } from '../src/core/strands/parallel.ts';
import { createDefaultHead } from '../src/core/surface/first-head.ts';
import { defaultSurface } from '../src/core/surface/default-heads.ts';
import { scalpLocks } from '../test/support/head-views.ts';
import { medianMs } from './util.ts';

/** The figures of one fill setting, named `${name}100k_ms` and so on, and `${edit}`. */
async function figures(fill: FillSetting, name: string, editName: string): Promise<Record<string, number>> {
  const { surface, field, mesh } = defaultSurface('first');
  const style = scalpLocks(
    { ...emptyHairstyle(), fill },
    { surface, field, activeColour: DEFAULT_COLOUR, followHead: true },
  );
  // both cores, as the page does it: layout here, then this thread and the worker shape half each
  const pool = new FillPool(field.grid, spawnNodeWorker);
  const full = await medianMs(() => new FillCache(mesh, field).build(style, pool), 15, 4); // warm-up starts the worker
  // CPU time of all threads of the process per build: the work itself, which on a busy machine
  // can take longer than it would on two free cores
  const cpu: number[] = [];
  for (let i = 0; i < 9; i++) {
    const u0 = process.cpuUsage();
    await new FillCache(mesh, field).build(style, pool);
    const u = process.cpuUsage(u0);
    cpu.push((u.user + u.system) / 1000);
  }
  cpu.sort((a, b) => a - b);
  pool.close();
  // one thread: what exports and the command line do
  const single = await medianMs(() => new FillCache(mesh, field).update(style), 9, 2);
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
  return {
    [`${name}100k_ms`]: full,
    [`${name}100k_cpu_ms`]: cpu[4]!,
    [`${name}100k_one_thread_ms`]: single,
    [editName]: edit,
  };
}

export async function run(): Promise<Record<string, number>> {
  const { mesh } = defaultSurface('first');
  // the roots are made once per surface (a fresh mesh object, so the cache does not answer)
  const head = createDefaultHead();
  const roots = await medianMs(() => fillRoots({ ...head }), 3, 0);
  fillRoots(mesh);
  const only = process.env.FILL_BENCH; // '1' or '2': one shaping only
  return {
    fill_roots_ms: roots,
    ...(only === '2' ? {} : await figures({ on: true, density: 0.5 }, 'fill', 'fill_edit_ms')),
    ...(only === '1' ? {} : await figures(DEFAULT_FILL2, 'fill2_', 'fill2_edit_ms')),
  };
}
