// The library's iradonStack: a stack of sinograms with one geometry (the
// thesis's 232 rows of a turntable set) reconstructed by the core's f32
// plan, its slices spread over a few workers (Node worker threads or
// browser module Workers running build/lib/worker.js), which are kept for
// the next call and never keep a Node process alive on their own.
import { loadWasm } from './wasm.js';
import { fromCore, TomolimbError } from './errors.js';
import { WorkerPool, type WorkerLike } from './pool.js';
import { threadAsWorker } from './node-thread.js';
import type { IradonOptions } from './index.js';

export interface IradonStackOptions extends IradonOptions {
  /**
   * Workers to spread the slices over: 0 runs in this thread. Default: the
   * machine's threads, at most 4 (and at most one per 8 slices).
   */
  workers?: number;
}

type NumArray = ArrayLike<number>;

/** Slices the core back-projects together (recon::radon::BATCH). */
const CORE_BATCH = 4;

interface NodeWorker {
  ref(): void;
  unref(): void;
}

let shared: { pool: WorkerPool; threads: NodeWorker[] } | null = null;
let inFlight = 0;

const inNode = typeof process !== 'undefined' && !!process.versions?.node && typeof window === 'undefined';

async function threadsHere(): Promise<number> {
  if (inNode) {
    const os = await import('node:os');
    return os.availableParallelism?.() ?? os.cpus().length;
  }
  return globalThis.navigator?.hardwareConcurrency || 2;
}

/** The library's workers, `size` of them (made again when the size changes). */
async function workers(size: number): Promise<{ pool: WorkerPool; threads: NodeWorker[] }> {
  if (shared && shared.pool.size === size) return shared;
  closeWorkers();
  const url = new URL('./worker.js', import.meta.url);
  const threads: NodeWorker[] = [];
  let factory: () => WorkerLike;
  if (inNode) {
    const { Worker } = await import('node:worker_threads');
    factory = () => {
      const w = new Worker(url);
      threads.push(w);
      if (inFlight === 0) w.unref();
      return threadAsWorker(w, () => threads.splice(threads.indexOf(w), 1));
    };
  } else {
    factory = () => new Worker(url, { type: 'module', name: 'tomolimb iradonStack' }) as unknown as WorkerLike;
  }
  shared = { pool: new WorkerPool(size, factory), threads };
  return shared;
}

/** Stops the library's workers (they start again on the next call that needs them). */
export function closeWorkers(): void {
  shared?.pool.close();
  shared = null;
}

/**
 * Filtered back-projection of `nSlices` sinograms of `nDetectors` x
 * `thetasDeg.length` each (one after the other, each row-major as
 * scikit-image's), all with one geometry: `nSlices` slices of
 * `size` x `size` (scikit-image's `output_size`) in one Float32Array. Equal
 * to `iradon` on each slice to f32 precision.
 */
export async function iradonStack(sinograms: NumArray, nSlices: number, nDetectors: number, thetasDeg: NumArray, options: IradonStackOptions = {}): Promise<Float32Array> {
  const sinos = sinograms instanceof Float32Array ? sinograms : Float32Array.from(sinograms);
  const thetas = thetasDeg instanceof Float64Array ? thetasDeg : Float64Array.from(thetasDeg);
  const args = {
    filter: options.filter ?? 'ramp',
    interpolation: options.interpolation ?? 'linear',
    circle: options.circle ?? true,
    outputSize: options.outputSize ?? 0,
  };
  const wanted = options.workers ?? Math.min(4, await threadsHere(), Math.ceil(nSlices / 8));
  if (options.workers !== undefined && !(Number.isInteger(wanted) && wanted >= 0 && wanted <= 64)) {
    throw new TomolimbError('usage', `workers must be a whole number from 0 to 64, not ${options.workers}`, { setting: 'workers' });
  }
  const per = nDetectors * thetas.length;
  const whole = Number.isInteger(nSlices) && nSlices > 0 && Number.isInteger(per) && per > 0 && sinos.length === nSlices * per;
  const core = await loadWasm();
  const here = (s: Float32Array, n: number) => {
    try {
      return core.iradonStack(s, n, nDetectors, thetas, args.filter, args.interpolation, args.circle, args.outputSize);
    } catch (e) {
      throw fromCore(e);
    }
  };
  // In this thread: asked for, one slice, or a stack the core will refuse with its sentence.
  if (wanted === 0 || nSlices < 2 || !whole) return here(sinos, nSlices);
  const size = Math.min(wanted, nSlices);
  // The geometry checked here first (cheap: one slice's worth of refusals), so a bad stack fails before any worker starts.
  const first = here(sinos.subarray(0, per), 1);
  const area = first.length;
  const out = new Float32Array(nSlices * area);
  const { pool, threads } = await workers(size);
  // Two pieces per worker: a worker slowed by other work gets less of the
  // stack. Each a multiple of the core's batch (it back-projects four
  // slices at a time; a piece's leftover slices go one by one, slower).
  const pieces = Math.min(nSlices, size * 2);
  const step = Math.ceil(Math.ceil(nSlices / pieces) / CORE_BATCH) * CORE_BATCH;
  if (inFlight++ === 0) for (const t of threads) t.ref();
  try {
    await Promise.all(
      Array.from({ length: Math.ceil(nSlices / step) }, async (_, k) => {
        const from = k * step;
        const to = Math.min(nSlices, from + step);
        const slices = await pool.call('iradonStack', { sinograms: sinos.slice(from * per, to * per), nSlices: to - from, nDetectors, thetas: thetas.slice(), ...args });
        out.set(slices, from * area);
      }),
    );
  } finally {
    if (--inFlight === 0) for (const t of threads) t.unref();
  }
  return out;
}
