/// <reference types="vite/client" />
declare module 'virtual:platform' {
  export const edition: 'hosted' | 'single';
  export function createWorker(): Worker;
  export function compileCore(): Promise<WebAssembly.Module>;
}
declare module 'virtual:wasm-base64' {
  const b64: string;
  export default b64;
}
declare const __APP_VERSION__: string;
