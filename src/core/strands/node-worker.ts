// worker_threads entry for the strand pool (see parallel.ts).
import { parentPort } from 'node:worker_threads';
import { createWorkerHandler, type WorkerIn } from './worker-core.ts';

const handle = createWorkerHandler();
parentPort!.on('message', (msg: WorkerIn) => {
  const reply = handle(msg);
  if (reply) parentPort!.postMessage(reply.message, reply.transfer);
});
