// Loads tomolimb's WebAssembly core once per realm (page, worker, Node
// process): the SIMD build where the engine has SIMD, the plain build
// otherwise (simd.ts; both share one glue). In browsers the .wasm beside
// the bundle is fetched; in Node the bytes are read from the file beside it.
import init, { initSync } from '../../wasm-core/pkg/tomolimb_bindings.js';
import * as bindings from '../../wasm-core/pkg/tomolimb_bindings.js';
import { chooseBuild, WASM_FILES, type WasmBuild } from './simd.js';

export type Bindings = typeof bindings;
export type { WasmBuild } from './simd.js';

let ready: Promise<Bindings> | null = null;
let source: string | URL | Uint8Array | WebAssembly.Module | null = null;
let loaded: WasmBuild | null = null;

/** Where to load the .wasm from (a URL, its bytes or a compiled module). */
export function setWasmSource(s: string | URL | Uint8Array | WebAssembly.Module): void {
  source = s;
  ready = null;
  loaded = null;
}

/** The build loadWasm chose ('simd' or 'plain'); null before, or when a source was given. */
export function wasmBuild(): WasmBuild | null {
  return loaded;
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
      const build = chooseBuild();
      const { readFile } = await import('node:fs/promises');
      const { fileURLToPath } = await import('node:url');
      const bytes = await readFile(fileURLToPath(new URL(WASM_FILES[build], import.meta.url)));
      initSync({ module: bytes });
      loaded = build;
    } else {
      const build = chooseBuild();
      // A variable, not a literal: bundlers leave it alone (the app passes its own module).
      const file = WASM_FILES[build];
      await init({ module_or_path: new URL(file, import.meta.url) });
      loaded = build;
    }
    return bindings;
  })();
  return ready;
}
