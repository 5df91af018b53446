// The app's cores: the .wasm compiled once, an instance on the page for the
// light operations (headers, settings checks), a pool of workers that
// decode and segment photos, and one model worker that builds the model and
// keeps it for its slices. Every worker runs web/workers/core-worker.ts.
import { createWorker, compileCore } from 'virtual:platform';
import { setWasmSource } from '../core/wasm.js';
import { localCore } from '../core/core.js';
import { WorkerBridge, WorkerPool, type WorkerLike } from '../core/pool.js';
import type { CoreOps } from '../core/operations.js';

export interface Cores {
  /** The core in this page (after the module is compiled). */
  page: Promise<CoreOps>;
  photos: WorkerPool;
  model: WorkerBridge;
}

export function startCores(): Cores {
  const module = compileCore();
  const page = module.then((m) => {
    setWasmSource(m);
    return localCore();
  });
  const init = async () => ({ op: 'init' as const, module: await module });
  const onCrash = (msg: string) => console.warn('tomolimb:', msg);
  const spawn = () => createWorker() as unknown as WorkerLike;
  const size = Math.max(1, Math.min(4, navigator.hardwareConcurrency || 2));
  return { page, photos: new WorkerPool(size, spawn, { init, onCrash }), model: new WorkerBridge(spawn, { init, onCrash }) };
}
