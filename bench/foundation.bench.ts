// Foundation figures: strand generation, the distance field, ray casts, cached regeneration.
import { withChanges } from '../src/core/hair/cluster.ts';
import { mapClusters } from '../src/core/hair/hairstyle.ts';
import { sampleHairstyle } from '../src/core/hair/sample-style.ts';
import { createRandom } from '../src/core/math/random.ts';
import type { Vec3 } from '../src/core/math/vec3.ts';
import { StrandCache } from '../src/core/strands/cache.ts';
import { generateClusterStrands } from '../src/core/strands/generate.ts';
import { createNodeStrandPool } from '../src/core/strands/parallel.ts';
import { defaultSurface } from '../src/core/surface/default-heads.ts';
import { buildDistanceField } from '../src/core/surface/distance-field.ts';
import { medianMs } from './util.ts';

export async function run(): Promise<Record<string, number>> {
  const { surface, field } = defaultSurface('first');
  // 196 full clusters of 15 control points over the scalp: 100,352 strands
  const style = sampleHairstyle(surface, field, 196, { frizz: 0.3, twist: 10 });
  const one = style.clusters[98]!;

  // The pools first: garbage the main thread piles up later (the one-thread runs below) makes
  // its collector compete with the workers for the two cores.
  const pool = createNodeStrandPool(field.grid, 2);
  const head100k = await medianMs(() => pool.generate(style.clusters), 21, 6); // warm-up includes the workers' start
  // CPU time of all threads of the process (workers included) per head: the work itself, which
  // on a busy machine can take longer than it would on two free cores
  const cpu: number[] = [];
  for (let i = 0; i < 9; i++) {
    const u0 = process.cpuUsage();
    await pool.generate(style.clusters);
    const u = process.cpuUsage(u0);
    cpu.push((u.user + u.system) / 1000);
  }
  cpu.sort((a, b) => a - b);
  pool.close();
  // one worker plus the calling thread: both cores, no third thread
  const shared = createNodeStrandPool(field.grid, 1, field);
  const head100kShared = await medianMs(() => shared.generate(style.clusters), 21, 6);
  shared.close();

  const cluster512 = await medianMs(() => generateClusterStrands(one, field), 301, 50);
  const single = await medianMs(
    () => {
      for (const c of style.clusters) generateClusterStrands(c, field);
    },
    9,
    2,
  );

  const cache = new StrandCache(field);
  cache.update(style);
  let current = style,
    k = 0;
  const regen = await medianMs(
    () => {
      const id = style.clusters[k++ % style.clusters.length]!.id;
      current = mapClusters(current, (c) =>
        c.id === id ? withChanges(c, { frizz: (c.frizz + 0.05) % 1 }) : undefined,
      );
      cache.update(current);
    },
    51,
    5,
  );

  const df = await medianMs(() => buildDistanceField(surface), 5, 1);

  // rays from all around, aimed at points near the head's centre
  const rnd = createRandom(7);
  const times: number[] = [];
  for (let i = 0; i < 4000; i++) {
    const z = 2 * rnd.next() - 1,
      a = 2 * Math.PI * rnd.next(),
      s = Math.sqrt(1 - z * z);
    const o: Vec3 = [60 * s * Math.cos(a), 6 + 60 * z, 60 * s * Math.sin(a)];
    const t: Vec3 = [8 * (rnd.next() - 0.5), 6 + 16 * (rnd.next() - 0.5), 8 * (rnd.next() - 0.5)];
    const d: Vec3 = [t[0] - o[0], t[1] - o[1], t[2] - o[2]];
    const t0 = performance.now();
    surface.raycast(o, d);
    times.push(performance.now() - t0);
  }
  times.splice(0, 500); // warm-up
  times.sort((a, b) => a - b);
  const raycastUs = times[times.length >> 1]! * 1000;

  return {
    cluster512_ms: cluster512,
    head100k_ms: head100k,
    head100k_cpu_ms: cpu[4]!,
    head100k_one_thread_ms: single,
    head100k_worker_plus_main_ms: head100kShared,
    regen_one_cluster_ms: regen,
    distance_field_ms: df,
    raycast_us: raycastUs,
  };
}
