// Node's worker_threads behind the two small interfaces the shared pool
// (web/core/pool.ts) and worker host (web/core/serve.ts) use, so the
// command line recovers from a crashed worker exactly as the app does.
import { Worker, type MessagePort } from 'node:worker_threads';
import type { WorkerLike } from '../web/core/pool.js';
import { threadAsWorker } from '../web/core/node-thread.js';
import type { Endpoint } from '../web/core/serve.js';

/** A worker thread as the pool sees a Web Worker. */
export function nodeWorker(url: URL): WorkerLike {
  return threadAsWorker(new Worker(url));
}

/** parentPort as a worker's `self`. */
export function portEndpoint(port: MessagePort): Endpoint {
  const ep: Endpoint = {
    onmessage: null,
    postMessage: (m, transfer) => port.postMessage(m, transfer as never),
  };
  port.on('message', (data) => ep.onmessage?.({ data }));
  return ep;
}
