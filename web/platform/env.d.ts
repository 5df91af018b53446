/// <reference types="vite/client" />
declare module 'virtual:platform' {
  export const edition: 'hosted' | 'single';
  export function createWorker(): Worker;
  export function compileCore(): Promise<WebAssembly.Module>;
}
declare module 'virtual:wasm-base64' {
  /** The SIMD build's .wasm, base64. */
  export const simd: string;
  /** The plain build's .wasm, base64. */
  export const plain: string;
}
declare const __APP_VERSION__: string;
