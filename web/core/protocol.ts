// Messages between a caller and a core worker. Every request carries an id;
// every reply echoes it with ok and either the operation's value or the
// error's fields.
import type { WireError } from './errors.js';
import type { OpName } from './operations.js';

export type Request =
  /** First to every worker: the page hands over the core it compiled once (Node workers load their own). */
  | { op: 'init'; module?: WebAssembly.Module }
  | { op: OpName; args: unknown }
  /** For tests: make the worker fail the way a crash does. */
  | { op: 'crash' };

export type Envelope = Request & { id: number };

export type Reply = { id: number; ok: true; value: unknown } | { id: number; ok: false; error: WireError };
