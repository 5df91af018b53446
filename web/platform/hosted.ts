// The hosted edition (dist/): the core's .wasm and the worker are files
// beside the page, precached by the service worker. The SIMD build where
// the browser has SIMD, the plain one otherwise.
import simdUrl from '../../wasm-core/pkg/tomolimb_bindings_bg.wasm?url';
import plainUrl from '../../wasm-core/pkg/tomolimb_bindings_plain_bg.wasm?url';
import { simdSupported } from '../core/simd.js';

export const edition = 'hosted' as const;

export function createWorker(): Worker {
  return new Worker(new URL('../workers/core-worker.ts', import.meta.url), { type: 'module', name: 'tomolimb core' });
}

export async function compileCore(): Promise<WebAssembly.Module> {
  const wasmUrl = simdSupported() ? simdUrl : plainUrl;
  const res = await fetch(wasmUrl);
  if (!res.ok) throw new Error(`the app's core (${wasmUrl}) could not be loaded (${res.status})`);
  return WebAssembly.compileStreaming ? WebAssembly.compileStreaming(res) : WebAssembly.compile(await res.arrayBuffer());
}
