// A Node worker thread behind the pool's WorkerLike, shared by the command
// line (cli/node-worker.ts) and the library's iradonStack (stack.ts). It
// takes the thread rather than importing node:worker_threads, because
// web/core is bundled for the browser too.
import type { WorkerLike } from './pool.js';

/** The part of node:worker_threads' Worker used here. */
export interface NodeThread {
  postMessage(message: unknown, transfer?: readonly unknown[]): void;
  terminate(): Promise<number>;
  on(event: 'message', listener: (data: unknown) => void): unknown;
  on(event: 'error', listener: (e: Error) => void): unknown;
  on(event: 'exit', listener: (code: number) => void): unknown;
}

/**
 * `thread` as the pool sees a Web Worker: its errors, and an exit it did
 * not ask for (process.exit, out of memory, which give no error event), are
 * the worker's onerror. `onTerminate` runs when the pool stops it.
 */
export function threadAsWorker(thread: NodeThread, onTerminate?: () => void): WorkerLike {
  let stopped = false;
  const like: WorkerLike = {
    onmessage: null,
    onerror: null,
    postMessage: (m, transfer) => thread.postMessage(m, transfer as never),
    terminate: () => {
      stopped = true;
      onTerminate?.();
      void thread.terminate();
    },
  };
  thread.on('message', (data) => like.onmessage?.({ data }));
  thread.on('error', (e) => like.onerror?.({ message: e.message }));
  thread.on('exit', (code) => {
    if (!stopped) like.onerror?.({ message: `it exited with code ${code}` });
  });
  return like;
}
