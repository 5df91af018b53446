// tomolimb's library entry, for Node (ESM) and the browser. Arrays are flat
// and row-major as in scikit-image: a sinogram is n_detectors x n_angles
// (one row per detector), an image is size x size.
import { loadWasm } from './wasm.js';
import { fromCore } from './errors.js';

export { setWasmSource, loadWasm, wasmBuild, type WasmBuild } from './wasm.js';
export { simdSupported } from './simd.js';
export { TomolimbError, type ErrorKind } from './errors.js';
export { reconstruct, segmentPhotos, checkPhotoSet, checkPlan } from './pipeline.js';
export type { Progress, ReconstructOptions, Result, Stage } from './pipeline.js';
export { createCore, localCore } from './core.js';
export { OPERATIONS, localRunner } from './operations.js';
export type { CoreOps, OpName, OpArgs, OpResult, Runner } from './operations.js';
export { reportCsv, summaryLine } from './report.js';
export { naturalSort, naturalCompare, looksLikePhoto } from './order.js';
export type * from './types.js';
export { iradonStack, closeWorkers, type IradonStackOptions } from './stack.js';

type NumArray = ArrayLike<number>;
const f64 = (a: NumArray) => (a instanceof Float64Array ? a : Float64Array.from(a));

/** scikit-image's `radon(image, theta, circle)`; returns n_det x n_angles. */
export async function radon(image: NumArray, size: number, thetasDeg: NumArray, options: { circle?: boolean } = {}): Promise<Float64Array> {
  const core = await loadWasm();
  try {
    return core.radon(f64(image), size, f64(thetasDeg), options.circle ?? true);
  } catch (e) {
    throw fromCore(e);
  }
}

export interface IradonOptions {
  filter?: 'ramp' | 'shepp-logan' | 'cosine' | 'hamming' | 'hann' | 'none' | null;
  interpolation?: 'linear' | 'nearest' | 'cubic';
  circle?: boolean;
  outputSize?: number;
}

/** scikit-image's `iradon` with its defaults (ramp, linear, circle). */
export async function iradon(sinogram: NumArray, nDetectors: number, thetasDeg: NumArray, options: IradonOptions = {}): Promise<Float64Array> {
  const core = await loadWasm();
  try {
    return core.iradon(f64(sinogram), nDetectors, f64(thetasDeg), options.filter ?? 'ramp', options.interpolation ?? 'linear', options.circle ?? true, options.outputSize ?? 0);
  } catch (e) {
    throw fromCore(e);
  }
}

/** scikit-image's `threshold_otsu` on 8-bit grey values (foreground > t). */
export async function otsuThreshold(grey: ArrayLike<number>): Promise<number> {
  const core = await loadWasm();
  const g = grey instanceof Uint8Array ? grey : Uint8Array.from(grey);
  try {
    return core.otsuThreshold(g);
  } catch (e) {
    throw fromCore(e);
  }
}

