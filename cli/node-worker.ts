// Node's worker_threads behind the two small interfaces the shared pool
// (web/core/pool.ts) and worker host (web/core/serve.ts) use, so the
// command line recovers from a crashed worker exactly as the app does.
import { Worker, type MessagePort } from 'node:worker_threads';
import type { WorkerLike } from '../web/core/pool.js';
import type { Endpoint } from '../web/core/serve.js';

/** A worker thread as the pool sees a Web Worker. */
export function nodeWorker(url: URL): WorkerLike {
  const w = new Worker(url);
  let stopped = false;
  const like: WorkerLike = {
    onmessage: null,
    onerror: null,
    postMessage: (m, transfer) => w.postMessage(m, transfer as never),
    terminate: () => {
      stopped = true;
      void w.terminate();
    },
  };
  w.on('message', (data) => like.onmessage?.({ data }));
  w.on('error', (e) => like.onerror?.({ message: e.message }));
  // A worker that ends by itself (process.exit, out of memory) without an error event.
  w.on('exit', (code) => {
    if (!stopped) like.onerror?.({ message: `it exited with code ${code}` });
  });
  return like;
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
