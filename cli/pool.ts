// A small pool of worker threads for decoding and segmenting photos. Each
// worker reads its photo from disk itself, so the main thread never holds
// the photos' bytes.
import { Worker } from 'node:worker_threads';
import { availableParallelism } from 'node:os';
import { TomolimbError, type ErrorKind } from '../web/core/errors.js';
import type { DecodePlan, Prepared } from '../web/core/types.js';

interface Pending {
  resolve: (p: Prepared) => void;
  reject: (e: Error) => void;
}

export class PhotoPool {
  private workers: Worker[] = [];
  private idle: Worker[] = [];
  private queue: (() => void)[] = [];
  private pending = new Map<number, Pending>();
  private nextId = 0;
  readonly size: number;

  constructor(workerUrl: URL, size = Math.max(1, Math.min(availableParallelism(), 4))) {
    this.size = size;
    for (let i = 0; i < size; i++) {
      const w = new Worker(workerUrl);
      w.on('message', (msg) => {
        const p = this.pending.get(msg.id);
        if (!p) return;
        this.pending.delete(msg.id);
        this.release(w);
        if (msg.ok) p.resolve(msg.prepared as Prepared);
        else p.reject(new TomolimbError(msg.kind as ErrorKind, msg.message));
      });
      w.on('error', (e) => {
        for (const [, p] of this.pending) p.reject(new TomolimbError('internal', `a photo worker crashed (${e.message})`));
        this.pending.clear();
      });
      this.workers.push(w);
      this.idle.push(w);
    }
  }

  private release(w: Worker) {
    const next = this.queue.shift();
    this.idle.push(w);
    if (next) next();
  }

  private acquire(): Promise<Worker> {
    return new Promise((resolve) => {
      const take = () => resolve(this.idle.pop()!);
      if (this.idle.length) take();
      else this.queue.push(take);
    });
  }

  async prepareFile(path: string, name: string, plan: DecodePlan, threshold: string): Promise<Prepared> {
    const w = await this.acquire();
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      w.postMessage({ id, path, name, plan, threshold });
    });
  }

  async close() {
    await Promise.all(this.workers.map((w) => w.terminate()));
  }
}
