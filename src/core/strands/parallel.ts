// Whole-head strand generation on several cores in Node, with worker_threads. The browser uses
// the same StrandPool with Web Workers (web-worker.ts).
import { createRequire } from 'node:module';
import { pathToFileURL } from 'node:url';
import { Worker } from 'node:worker_threads';
import type { DistanceField, FieldGrid } from '../surface/distance-field.ts';
import { StrandPool, type WorkerLike } from './pool.ts';
import type { WorkerOut } from './worker-core.ts';

/** One strand worker thread (TypeScript: it registers tsx itself, since loader hooks of the parent do not reach it). */
export function spawnNodeWorker(): WorkerLike {
  const url = new URL('./node-worker.ts', import.meta.url);
  const tsx = pathToFileURL(createRequire(import.meta.url).resolve('tsx/esm/api')).href;
  const boot = `import(${JSON.stringify(tsx)}).then((m) => { m.register(); return import(${JSON.stringify(url.href)}); });`;
  const w = new Worker(boot, { eval: true });
  w.unref();
  return {
    post: (m, t) => w.postMessage(m, (t ?? []) as ArrayBuffer[]),
    onReply: (cb) => w.on('message', (m: WorkerOut) => cb(m)),
    terminate: () => void w.terminate(),
  };
}

/**
 * A pool of `count` worker threads (default 2, one per core on the target machines). With
 * `local`, the calling thread also takes a share of each job (see StrandPool).
 */
export function createNodeStrandPool(grid: FieldGrid, count = 2, local?: DistanceField): StrandPool {
  return new StrandPool(grid, spawnNodeWorker, count, local);
}
