// Loads tomolimb's WebAssembly core once per realm (page, worker, Node
// process). In browsers the glue fetches the .wasm beside it (Vite rewrites
// the URL); in Node the bytes are read from the file beside this bundle.
import init, { initSync } from '../../wasm-core/pkg/tomolimb_bindings.js';
import * as bindings from '../../wasm-core/pkg/tomolimb_bindings.js';

export type Bindings = typeof bindings;

let ready: Promise<Bindings> | null = null;
let source: string | URL | Uint8Array | WebAssembly.Module | null = null;

/** Where to load the .wasm from (a URL, its bytes or a compiled module). */
export function setWasmSource(s: string | URL | Uint8Array | WebAssembly.Module): void {
  source = s;
  ready = null;
}

const isNode = typeof process !== 'undefined' && !!process.versions?.node && typeof window === 'undefined';

export function loadWasm(): Promise<Bindings> {
  if (ready) return ready;
  ready = (async () => {
    if (source instanceof WebAssembly.Module || source instanceof Uint8Array) {
      initSync({ module: source });
    } else if (source) {
      await init({ module_or_path: source });
    } else if (isNode) {
      const { readFile } = await import('node:fs/promises');
      const { fileURLToPath } = await import('node:url');
      const bytes = await readFile(fileURLToPath(new URL('./tomolimb_bindings_bg.wasm', import.meta.url)));
      initSync({ module: bytes });
    } else {
      await init();
    }
    return bindings;
  })();
  return ready;
}
