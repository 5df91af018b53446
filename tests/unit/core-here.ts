// The real WebAssembly core in a unit test (built by npm test's set-up).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { setWasmSource } from '../../web/core/wasm.js';
import { localCore } from '../../web/core/core.js';

export function coreHere() {
  setWasmSource(readFileSync(join(import.meta.dirname, '../../wasm-core/pkg/tomolimb_bindings_bg.wasm')));
  return localCore();
}
