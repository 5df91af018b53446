// The worker's side: receive operations, run them on this worker's own
// instance of the core (core.ts), reply with the value and its buffers
// transferred, or with the error's fields. A trap in the core is marked
// fatal, so the caller replaces this worker.
import { fromCore } from './errors.js';
import { createCore } from './core.js';
import { OPERATIONS, type CoreOps, type OpName } from './operations.js';
import type { Envelope, Reply } from './protocol.js';
import type { Bindings } from './wasm.js';

/** A Web Worker's `self`, or Node's parentPort behind a small adapter. */
export interface Endpoint {
  postMessage(message: unknown, transfer?: Transferable[]): void;
  onmessage: ((e: { data: unknown }) => void) | null;
}

/**
 * Serve the core's operations on `ep`. `start` loads the core, from the
 * module in the init message when there is one.
 */
export function serveCore(ep: Endpoint, start: (module?: WebAssembly.Module) => Promise<Bindings>): void {
  let core: Promise<CoreOps> | null = null;
  // The arguments came by message: they are this worker's, freed once in the core.
  const ready = (module?: WebAssembly.Module) => (core ??= start(module).then((b) => createCore(b, { ownsArguments: true })));

  async function handle(req: Envelope): Promise<[unknown, Transferable[]]> {
    if (req.op === 'init') {
      await ready(req.module);
      return [null, []];
    }
    if (req.op === 'crash') {
      // An uncaught error, as a real crash gives the caller.
      setTimeout(() => {
        throw new Error('test crash');
      });
      return new Promise(() => {});
    }
    const ops = await ready();
    const op = req.op as OpName;
    const value = await (ops[op] as (a: unknown) => unknown)(req.args);
    const transfer = (OPERATIONS[op].result as ((r: unknown) => Transferable[]) | undefined)?.(value) ?? [];
    return [value, transfer];
  }

  ep.onmessage = (e) => {
    const req = e.data as Envelope;
    handle(req).then(
      ([value, transfer]) => ep.postMessage({ id: req.id, ok: true, value } satisfies Reply, transfer),
      (err) => ep.postMessage({ id: req.id, ok: false, error: fromCore(err).toWire() } satisfies Reply),
    );
  };
}
