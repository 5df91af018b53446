// Stands in for Node's modules in the browser build: web/core/wasm.ts only
// imports them when it runs under Node.
export const readFile = () => {
  throw new Error('not available in the browser');
};
export const fileURLToPath = readFile;
