// Web Worker entry for the strand pool in the browser:
//   new StrandPool(field.grid, () => webWorkerLike(new Worker(new URL('./web-worker.ts', import.meta.url), { type: 'module' })))
import { createWorkerHandler, type WorkerIn, type WorkerReply } from './worker-core.ts';

interface WorkerScope {
  onmessage: ((e: { data: WorkerIn }) => void) | null;
  postMessage(m: WorkerReply['message'], transfer: ArrayBuffer[]): void;
}

const scope = globalThis as unknown as WorkerScope;
const handle = createWorkerHandler();
scope.onmessage = (e) => {
  const reply = handle(e.data);
  if (reply) scope.postMessage(reply.message, reply.transfer);
};
