// The one-file edition (dist/tomolimb.html, opened from disk): the worker's
// code and the core's .wasm are inside the page, the worker started from a
// blob URL and the core compiled from base64. Both builds of the core are
// inside; only the one this browser runs (SIMD or plain) is decoded.
import CoreWorker from '../workers/core-worker.ts?worker&inline';
import { simd, plain } from 'virtual:wasm-base64';
import { simdSupported } from '../core/simd.js';

export const edition = 'single' as const;

export function createWorker(): Worker {
  return new CoreWorker({ name: 'tomolimb core' });
}

export async function compileCore(): Promise<WebAssembly.Module> {
  const bin = atob(simdSupported() ? simd : plain);
  const bytes = new Uint8Array(bin.length);
  // In slices, so the page never blocks for long.
  for (let i = 0; i < bin.length; i += 1 << 18) {
    const end = Math.min(bin.length, i + (1 << 18));
    for (let j = i; j < end; j++) bytes[j] = bin.charCodeAt(j);
    await new Promise((r) => setTimeout(r, 0));
  }
  return WebAssembly.compile(bytes);
}
