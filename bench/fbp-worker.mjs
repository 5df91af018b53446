// A worker thread of the FBP benchmark: reconstructs its share of the stack.
import { parentPort, workerData } from 'node:worker_threads';
import { pathToFileURL } from 'node:url';

const lib = await import(pathToFileURL(workerData.lib).href);
const core = await lib.loadWasm();
parentPort.on('message', ({ sinos, slices, n, thetas }) => {
  const t0 = performance.now();
  const out = core.iradonStack(sinos, slices, n, thetas, 'ramp', 'linear', true, 0);
  parentPort.postMessage({ ms: performance.now() - t0, out }, [out.buffer]);
});
