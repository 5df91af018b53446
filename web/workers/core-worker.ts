// A core worker in the browser: its own instance of the WebAssembly core,
// compiled once by the page and handed over in the init message, serving
// the core's operations (web/core/operations.ts).
import { setWasmSource, loadWasm } from '../core/wasm.js';
import { serveCore, type Endpoint } from '../core/serve.js';

serveCore(self as unknown as Endpoint, (module) => {
  if (module) setWasmSource(module);
  return loadWasm();
});
