// The one worker pool (web/core/pool.ts) with a fake worker: replies,
// transfer lists, errors as values, crashes (the worker replaced), fatal
// core errors, cancel, queueing. pool-node.test.ts runs it on real
// worker_threads.
import { describe, expect, it } from 'vitest';
import { WorkerBridge, WorkerPool, type WorkerLike } from '../../web/core/pool.js';
import { TomolimbError } from '../../web/core/errors.js';

type Handler = (msg: any, w: FakeWorker) => void;

class FakeWorker implements WorkerLike {
  onmessage: ((e: { data: unknown }) => void) | null = null;
  onerror: ((e: { message?: string; preventDefault?: () => void }) => void) | null = null;
  onmessageerror: ((e: unknown) => void) | null = null;
  terminated = false;
  received: { msg: any; transfer?: Transferable[] }[] = [];
  constructor(private handler: Handler) {}
  postMessage(msg: any, transfer?: Transferable[]) {
    if (this.terminated) return;
    this.received.push({ msg, transfer });
    queueMicrotask(() => this.handler(msg, this));
  }
  reply(data: unknown) {
    if (!this.terminated) this.onmessage?.({ data });
  }
  crash(message: string) {
    this.onerror?.({ message, preventDefault() {} });
  }
  terminate() {
    this.terminated = true;
  }
}

const echo: Handler = (m, w) => {
  if (m.op === 'init') return w.reply({ id: 0, ok: true, value: null });
  if (m.op === 'slice') w.reply({ id: m.id, ok: true, value: new Float32Array([m.args.iy * 2]) });
};

function factory(handler: Handler) {
  const made: FakeWorker[] = [];
  return { made, make: () => { const w = new FakeWorker(handler); made.push(w); return w; } };
}

const init = async () => ({ op: 'init' as const, module: {} as WebAssembly.Module });

describe('WorkerBridge', () => {
  it('sends init first, matches replies to requests and passes the operation\'s transfer list', async () => {
    const f = factory((m, w) => {
      echo(m, w);
      if (m.op === 'reconstruct') w.reply({ id: m.id, ok: true, value: 'model' });
    });
    const b = new WorkerBridge(f.make, { init });
    const [a, c] = await Promise.all([b.call('slice', { iy: 3 }), b.call('slice', { iy: 5 })]);
    expect(a[0]).toBe(6);
    expect(c[0]).toBe(10);
    expect(f.made).toHaveLength(1);
    const msgs = f.made[0].received;
    expect(msgs[0].msg.op).toBe('init');
    expect(msgs[1].msg).toMatchObject({ op: 'slice', args: { iy: 3 } });
    // The distance maps move to the model worker; the masks stay.
    const sil = { silhouette: {} as never, mask: new Uint8Array(4), sdf: new Float32Array(4) };
    await b.call('reconstruct', { silhouettes: [sil], info: {} as never, plan: {} as never, settings: {} });
    expect(msgs[3].transfer).toEqual([sil.sdf.buffer]);
  });

  it('turns error replies into TomolimbErrors with their kind', async () => {
    const f = factory((m, w) => m.op !== 'init' && w.reply({ id: m.id, ok: false, error: { kind: 'usage', setting: 'views', problem: 'must be a whole number', fatal: false } }));
    const b = new WorkerBridge(f.make, { init });
    const e = await b.call('slice', { iy: 0 }).catch((x) => x);
    expect(e).toBeInstanceOf(TomolimbError);
    expect(e.kind).toBe('usage');
    expect(e.setting).toBe('views');
    expect(e.problem).toBe('must be a whole number');
    expect(e.describe((k: string) => `--${k}`)).toBe('--views: must be a whole number');
    expect(f.made[0].terminated).toBe(false);
  });

  it('a crash fails the pending requests with a plain message, is reported, and the next request gets a new worker', async () => {
    const crashes: string[] = [];
    let first = true;
    const f = factory((m, w) => {
      if (m.op === 'init') return;
      if (first) {
        first = false;
        w.crash('out of memory');
      } else w.reply({ id: m.id, ok: true, value: 1 });
    });
    const b = new WorkerBridge(f.make, { init, onCrash: (t) => crashes.push(t) });
    const e = await b.call('prepare', { photo: new Uint8Array(1), name: 'view_007.jpg', plan: {} as never, threshold: 'auto', keepGrey: false }, 'view_007.jpg').catch((x) => x);
    expect(e.kind).toBe('internal');
    expect(e.message).toMatch(/stopped unexpectedly while working on view_007.jpg \(out of memory\)/);
    expect(e.message).toMatch(/restarted/);
    expect(crashes).toHaveLength(1);
    expect(f.made[0].terminated).toBe(true);
    const ok = await b.call('slice', { iy: 1 });
    expect(ok).toBe(1);
    expect(f.made).toHaveLength(2);
    expect(b.started).toBe(2);
  });

  it('a fatal core error (a trap) replaces the worker', async () => {
    const f = factory((m, w) => m.op !== 'init' && w.reply({ id: m.id, ok: false, error: { kind: 'internal', problem: 'the reconstruction core crashed (RuntimeError: unreachable)', fatal: true } }));
    const b = new WorkerBridge(f.make, { init });
    await expect(b.call('slice', { iy: 0 })).rejects.toThrow(/crashed/);
    expect(f.made[0].terminated).toBe(true);
    await expect(b.call('slice', { iy: 0 })).rejects.toThrow();
    expect(f.made).toHaveLength(2);
  });

  it('terminate cancels pending requests and stops the worker', async () => {
    const f = factory(() => {}); // never answers
    const b = new WorkerBridge(f.make, { init });
    const p = b.call('slice', { iy: 0 });
    await Promise.resolve();
    await Promise.resolve();
    b.terminate();
    const e = await p.catch((x) => x);
    expect(e.kind).toBe('cancelled');
    expect(f.made[0].terminated).toBe(true);
  });
});

describe('WorkerPool', () => {
  it('runs at most one request per worker and queues the rest', async () => {
    let inFlight = 0;
    let most = 0;
    const f = factory((m, w) => {
      if (m.op === 'init') return;
      inFlight++;
      most = Math.max(most, inFlight);
      setTimeout(() => {
        inFlight--;
        w.reply({ id: m.id, ok: true, value: m.args.iy });
      }, 5);
    });
    const pool = new WorkerPool(2, f.make, { init });
    const out = await Promise.all(Array.from({ length: 7 }, (_, i) => pool.call('slice', { iy: i })));
    expect(out).toEqual([0, 1, 2, 3, 4, 5, 6]);
    expect(most).toBe(2);
    expect(f.made).toHaveLength(2);
  });

  it('cancelAll stops every worker, fails running and queued work, and the pool works afterwards', async () => {
    let answer = false;
    const f = factory((m, w) => {
      if (m.op !== 'init' && answer) w.reply({ id: m.id, ok: true, value: 9 });
    });
    const pool = new WorkerPool(2, f.make, { init });
    const runs = Array.from({ length: 4 }, (_, i) => pool.call('slice', { iy: i }).catch((e) => e.kind));
    await new Promise((r) => setTimeout(r, 5));
    pool.cancelAll();
    expect(await Promise.all(runs)).toEqual(['cancelled', 'cancelled', 'cancelled', 'cancelled']);
    expect(f.made.every((w) => w.terminated)).toBe(true);
    answer = true;
    expect(await pool.call('slice', { iy: 0 })).toBe(9);
  });

  it('rest stops the idle workers only (their memory goes), and the next request starts one again', async () => {
    let hold = true;
    const f = factory((m, w) => {
      if (m.op === 'init') return;
      if (m.args.iy === 1 && hold) setTimeout(() => w.reply({ id: m.id, ok: true, value: 1 }), 20);
      else w.reply({ id: m.id, ok: true, value: m.args.iy });
    });
    const pool = new WorkerPool(2, f.make, { init });
    expect(await Promise.all([pool.call('slice', { iy: 0 }), pool.call('slice', { iy: 2 })])).toEqual([0, 2]);
    expect(f.made).toHaveLength(2);
    const busy = pool.call('slice', { iy: 1 });
    await new Promise((r) => setTimeout(r, 1));
    pool.rest();
    // The worker with work in hand finishes it; the idle one is stopped.
    expect(f.made.filter((w) => w.terminated)).toHaveLength(1);
    expect(await busy).toBe(1);
    hold = false;
    expect(await Promise.all([pool.call('slice', { iy: 3 }), pool.call('slice', { iy: 4 })])).toEqual([3, 4]);
    expect(f.made).toHaveLength(3);
    expect(f.made[2].received[0].msg.op).toBe('init');
  });
});
