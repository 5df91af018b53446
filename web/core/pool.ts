// The caller's side of the core workers, for the browser's Web Workers and
// Node's worker_threads alike (each behind a WorkerLike adapter):
// request/reply with ids and transferred buffers, a worker replaced when it
// crashes (only the work it was doing fails, with a plain message), and a
// pool whose cancelAll terminates the workers (the only way to stop a
// WebAssembly call that is running).
import { TomolimbError } from './errors.js';
import { OPERATIONS, type OpArgs, type OpName, type OpResult, type Runner } from './operations.js';
import type { Reply, Request } from './protocol.js';

/** What the bridge needs of a worker (Worker, a worker_threads adapter, or a test fake). */
export interface WorkerLike {
  postMessage(message: unknown, transfer?: Transferable[]): void;
  terminate(): void;
  onmessage: ((e: { data: unknown }) => void) | null;
  onerror: ((e: { message?: string; preventDefault?: () => void }) => void) | null;
  onmessageerror?: ((e: unknown) => void) | null;
}

interface Pending {
  resolve: (v: unknown) => void;
  reject: (e: Error) => void;
  what: string;
}

export interface BridgeOptions {
  /** Sent first to every new worker (the page's compiled core). */
  init?: () => Promise<Request & { op: 'init' }>;
  /** Told when a worker crashed and was replaced. */
  onCrash?: (message: string) => void;
}

/** One worker, started on first use and started again after a crash. */
export class WorkerBridge implements Runner {
  private worker: WorkerLike | null = null;
  private starting: Promise<WorkerLike> | null = null;
  private pending = new Map<number, Pending>();
  private nextId = 1;
  /** How many workers this bridge has started (tests). */
  started = 0;
  readonly concurrency = 1;

  constructor(
    private factory: () => WorkerLike,
    private opts: BridgeOptions = {},
  ) {}

  get busy(): boolean {
    return this.pending.size > 0;
  }

  /** Warm up: start the worker (and its core) before the first request. */
  warm() {
    void this.ensure().catch(() => {});
  }

  private ensure(): Promise<WorkerLike> {
    if (this.worker && this.starting) return this.starting;
    const w = this.factory();
    this.started++;
    this.worker = w;
    w.onmessage = (e) => this.onReply(w, e.data as Reply);
    w.onerror = (e) => {
      e.preventDefault?.();
      this.crashed(w, e.message || 'it stopped unexpectedly');
    };
    w.onmessageerror = () => this.crashed(w, 'a message could not be read');
    // Every request waits for the init message to be posted first.
    this.starting = (async () => {
      if (this.opts.init) {
        const msg = await this.opts.init();
        // Replies to init come back with id 0 (an error there counts as a crash).
        w.postMessage({ ...msg, id: 0 });
      }
      return w;
    })();
    return this.starting;
  }

  private onReply(w: WorkerLike, r: Reply) {
    if (w !== this.worker) return;
    if (r.id === 0) {
      if (!r.ok) this.crashed(w, r.error.problem);
      return;
    }
    const p = this.pending.get(r.id);
    if (!p) return;
    this.pending.delete(r.id);
    if (r.ok) p.resolve(r.value);
    else {
      p.reject(TomolimbError.fromWire(r.error));
      if (r.error.fatal) this.replace(w);
    }
  }

  private replace(w: WorkerLike) {
    if (w !== this.worker) return;
    w.terminate();
    this.worker = null;
    this.starting = null;
  }

  private crashed(w: WorkerLike, message: string) {
    if (w !== this.worker) return;
    const whats = [...this.pending.values()].map((p) => p.what).filter(Boolean);
    const on = whats.length ? ` while working on ${whats.join(', ')}` : '';
    const text = `A processing thread stopped unexpectedly${on} (${message}). It has been restarted: please try again.`;
    const keyed = { key: 'error.worker_crashed', values: { detail: message } };
    for (const p of this.pending.values()) p.reject(new TomolimbError('internal', text, keyed));
    this.pending.clear();
    this.replace(w);
    this.opts.onCrash?.(text);
  }

  /** Send one message; resolves with the reply's value. */
  async send(msg: Request, transfer: Transferable[] = [], what = ''): Promise<unknown> {
    const w = await this.ensure();
    if (w !== this.worker) throw new TomolimbError('cancelled', 'cancelled');
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject, what });
      try {
        w.postMessage({ ...msg, id }, transfer);
      } catch (e) {
        this.pending.delete(id);
        reject(new TomolimbError('internal', `could not pass the work to a processing thread (${(e as Error).message})`));
      }
    });
  }

  /** Run one operation in the worker; `what` names it in a crash message. */
  call<K extends OpName>(op: K, args: OpArgs<K>, what = ''): Promise<OpResult<K>> {
    const transfer = OPERATIONS[op].args?.(args) ?? [];
    return this.send({ op, args }, transfer, what) as Promise<OpResult<K>>;
  }

  /** Stop the worker now; pending requests fail as cancelled. */
  terminate() {
    for (const p of this.pending.values()) p.reject(new TomolimbError('cancelled', 'cancelled'));
    this.pending.clear();
    this.worker?.terminate();
    this.worker = null;
    this.starting = null;
  }
}

/** A few bridges; each operation goes to the next free one. */
export class WorkerPool implements Runner {
  readonly bridges: WorkerBridge[];
  private idle: WorkerBridge[];
  private waiting: { resolve: (b: WorkerBridge) => void; reject: (e: Error) => void }[] = [];

  constructor(size: number, factory: () => WorkerLike, opts: BridgeOptions = {}) {
    this.bridges = Array.from({ length: Math.max(1, size) }, () => new WorkerBridge(factory, opts));
    this.idle = [...this.bridges];
  }

  get size() {
    return this.bridges.length;
  }

  get concurrency() {
    return this.bridges.length;
  }

  private acquire(): Promise<WorkerBridge> {
    const b = this.idle.pop();
    if (b) return Promise.resolve(b);
    return new Promise((resolve, reject) => this.waiting.push({ resolve, reject }));
  }

  private release(b: WorkerBridge) {
    const w = this.waiting.shift();
    if (w) w.resolve(b);
    else this.idle.push(b);
  }

  private async on<T>(f: (b: WorkerBridge) => Promise<T>): Promise<T> {
    const b = await this.acquire();
    try {
      return await f(b);
    } finally {
      this.release(b);
    }
  }

  call<K extends OpName>(op: K, args: OpArgs<K>, what = ''): Promise<OpResult<K>> {
    return this.on((b) => b.call(op, args, what));
  }

  /** For tests: crash the next free worker. */
  crash(): Promise<unknown> {
    return this.on((b) => b.send({ op: 'crash' }));
  }

  warm() {
    for (const b of this.bridges) b.warm();
  }

  /**
   * Stop the idle workers: a worker's WebAssembly memory never shrinks (it
   * keeps the size of the largest photo it decoded, ~30 MB at 12 MP), and
   * it is not needed while the model is built. The next request starts a
   * worker again (the module is compiled once: a few milliseconds).
   */
  rest() {
    for (const b of this.bridges) if (!b.busy) b.terminate();
  }

  /** Terminate every worker (they restart on the next request). */
  cancelAll() {
    for (const w of this.waiting.splice(0)) w.reject(new TomolimbError('cancelled', 'cancelled'));
    for (const b of this.bridges) b.terminate();
  }

  /** Stop every worker for good (the command line, when done). */
  close() {
    this.cancelAll();
  }
}
