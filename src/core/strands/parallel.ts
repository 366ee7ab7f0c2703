// Whole-head strand generation on several cores in Node, with worker_threads. The browser uses
// the same StrandPool with Web Workers (web-worker.ts).
import { createRequire } from 'node:module';
import { pathToFileURL } from 'node:url';
import { Worker } from 'node:worker_threads';
import type { DistanceField, FieldGrid } from '../surface/distance-field.ts';
import { StrandPool, type WorkerLike } from './pool.ts';
import type { ResultMessage, ErrorMessage } from './worker-core.ts';

/**
 * A pool of `count` worker threads (default 2, one per core on the target machines). With
 * `local`, the calling thread also takes a share of each job (see StrandPool).
 */
export function createNodeStrandPool(grid: FieldGrid, count = 2, local?: DistanceField): StrandPool {
  const url = new URL('./node-worker.ts', import.meta.url);
  // The worker is TypeScript. Loader hooks of the parent do not reach worker threads, so the
  // worker registers tsx itself before importing its entry.
  const tsx = pathToFileURL(createRequire(import.meta.url).resolve('tsx/esm/api')).href;
  const boot = `import(${JSON.stringify(tsx)}).then((m) => { m.register(); return import(${JSON.stringify(url.href)}); });`;
  const spawn = (): WorkerLike => {
    const w = new Worker(boot, { eval: true });
    w.unref();
    return {
      post: (m, t) => w.postMessage(m, (t ?? []) as ArrayBuffer[]),
      onReply: (cb) => w.on('message', (m: ResultMessage | ErrorMessage) => cb(m)),
      terminate: () => void w.terminate(),
    };
  };
  return new StrandPool(grid, spawn, count, local);
}
