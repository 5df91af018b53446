// A worker of the library (build/lib/worker.js): the core's operations on
// its own instance, in a Node worker thread or a browser module Worker.
// The library's iradonStack spreads a stack's slices over a few of these.
import { loadWasm, setWasmSource } from './wasm.js';
import { serveCore, type Endpoint } from './serve.js';

const inNode = typeof process !== 'undefined' && !!process.versions?.node && typeof (globalThis as { WorkerGlobalScope?: unknown }).WorkerGlobalScope === 'undefined';

if (inNode) {
  const { parentPort } = await import('node:worker_threads');
  if (parentPort) {
    const port = parentPort;
    const ep: Endpoint = { onmessage: null, postMessage: (m, transfer) => port.postMessage(m, transfer as never) };
    port.on('message', (data) => ep.onmessage?.({ data }));
    serveCore(ep, () => loadWasm());
  }
} else {
  serveCore(globalThis as unknown as Endpoint, (module) => {
    if (module) setWasmSource(module);
    return loadWasm();
  });
}
