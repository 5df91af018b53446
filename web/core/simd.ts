// Which build of the core this engine can run: WebAssembly SIMD (simd128,
// in every current browser and Node) or the plain build (Safari before
// 16.4, older engines). Detected by validating a tiny module that uses a
// SIMD instruction, as wasm-feature-detect does, written out here so the
// app needs no package for it.

export type WasmBuild = 'simd' | 'plain';

// (module (func (result v128) i32.const 0 i8x16.splat i8x16.popcnt))
const SIMD_PROBE = new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 10, 1, 8, 0, 65, 0, 253, 15, 253, 98, 11]);

let simd: boolean | null = null;

/** Whether this engine validates WebAssembly SIMD. */
export function simdSupported(): boolean {
  if (simd === null) {
    try {
      simd = WebAssembly.validate(SIMD_PROBE);
    } catch {
      simd = false;
    }
  }
  return simd;
}

/**
 * The build to load: `TOMOLIMB_WASM=simd|plain` in Node's environment (the
 * benchmark and the tests run both; worker threads inherit it), otherwise
 * the SIMD build where the engine has SIMD.
 */
export function chooseBuild(): WasmBuild {
  const env = typeof process !== 'undefined' ? process.env?.TOMOLIMB_WASM : undefined;
  if (env === 'plain') return 'plain';
  if (env === 'simd' && simdSupported()) return 'simd';
  return simdSupported() ? 'simd' : 'plain';
}

/** The file of each build, beside the glue and the library's bundles. */
export const WASM_FILES: Record<WasmBuild, string> = {
  simd: 'tomolimb_bindings_bg.wasm',
  plain: 'tomolimb_bindings_plain_bg.wasm',
};
