// The page's side of the core workers: request/reply with ids and
// transferred buffers, a worker replaced when it crashes, and a small pool
// whose Cancel terminates the workers (the only way to stop a WebAssembly
// call that is running).
import { TomolimbError } from '../core/errors.js';
import type { Reply, Request } from './protocol.js';

/** What the bridge needs of a Worker (tests give a fake). */
export interface WorkerLike {
  postMessage(message: unknown, transfer?: Transferable[]): void;
  terminate(): void;
  onmessage: ((e: { data: unknown }) => void) | null;
  onerror: ((e: { message?: string; preventDefault?: () => void }) => void) | null;
  onmessageerror?: ((e: unknown) => void) | null;
}

interface Pending {
  resolve: (v: Record<string, unknown>) => void;
  reject: (e: Error) => void;
  what: string;
}

export interface BridgeOptions {
  /** Sent first to every new worker (the compiled core). */
  init?: () => Promise<Request>;
  /** Told when a worker crashed and was replaced. */
  onCrash?: (message: string) => void;
}

export class WorkerBridge {
  private worker: WorkerLike | null = null;
  private pending = new Map<number, Pending>();
  private nextId = 1;
  /** How many workers this bridge has started (tests). */
  started = 0;

  constructor(private factory: () => WorkerLike, private opts: BridgeOptions = {}) {}

  get busy(): boolean {
    return this.pending.size > 0;
  }

  private starting: Promise<WorkerLike> | null = null;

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
      if (!r.ok) this.crashed(w, r.message);
      return;
    }
    const p = this.pending.get(r.id);
    if (!p) return;
    this.pending.delete(r.id);
    if (r.ok) p.resolve(r);
    else {
      p.reject(new TomolimbError(r.kind, r.message));
      if (r.fatal) this.replace(w);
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
    for (const p of this.pending.values()) p.reject(new TomolimbError('internal', text));
    this.pending.clear();
    this.replace(w);
    this.opts.onCrash?.(text);
  }

  /** Send one request; resolves with the reply's fields. */
  async request<T = Record<string, unknown>>(msg: Request, transfer: Transferable[] = [], what = ''): Promise<T> {
    const w = await this.ensure();
    if (w !== this.worker) throw new TomolimbError('cancelled', 'cancelled');
    const id = this.nextId++;
    return new Promise<T>((resolve, reject) => {
      this.pending.set(id, { resolve: resolve as (v: Record<string, unknown>) => void, reject, what });
      try {
        w.postMessage({ ...msg, id }, transfer);
      } catch (e) {
        this.pending.delete(id);
        reject(new TomolimbError('internal', `could not pass the work to a processing thread (${(e as Error).message})`));
      }
    });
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

/** A few bridges; each request goes to the next free one. */
export class WorkerPool {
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

  async run<T = Record<string, unknown>>(msg: Request, transfer: Transferable[] = [], what = ''): Promise<T> {
    const b = await this.acquire();
    try {
      return await b.request<T>(msg, transfer, what);
    } finally {
      this.release(b);
    }
  }

  warm() {
    for (const b of this.bridges) b.warm();
  }

  /** Terminate every worker (they restart on the next request). */
  cancelAll() {
    for (const w of this.waiting.splice(0)) w.reject(new TomolimbError('cancelled', 'cancelled'));
    for (const b of this.bridges) b.terminate();
  }
}
