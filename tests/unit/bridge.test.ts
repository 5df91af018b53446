// The worker bridge with a fake worker: replies, transfer lists, errors as
// values, crashes (the worker replaced), fatal core errors, cancel, pool.
import { describe, expect, it } from 'vitest';
import { WorkerBridge, WorkerPool, type WorkerLike } from '../../web/workers/bridge.js';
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
  if (m.type === 'init') return w.reply({ id: 0, ok: true });
  if (m.type === 'slice') w.reply({ id: m.id, ok: true, slice: m.iy * 2 });
};

function factory(handler: Handler) {
  const made: FakeWorker[] = [];
  return { made, make: () => { const w = new FakeWorker(handler); made.push(w); return w; } };
}

const init = async () => ({ type: 'init' as const, module: {} as WebAssembly.Module });

describe('WorkerBridge', () => {
  it('sends init first, matches replies to requests and passes transfer lists', async () => {
    const f = factory(echo);
    const b = new WorkerBridge(f.make, { init });
    const buf = new ArrayBuffer(8);
    const [a, c] = await Promise.all([b.request<{ slice: number }>({ type: 'slice', iy: 3 }, [buf]), b.request<{ slice: number }>({ type: 'slice', iy: 5 })]);
    expect(a.slice).toBe(6);
    expect(c.slice).toBe(10);
    expect(f.made).toHaveLength(1);
    const msgs = f.made[0].received;
    expect(msgs[0].msg.type).toBe('init');
    expect(msgs[1].transfer).toEqual([buf]);
  });

  it('turns error replies into TomolimbErrors with their kind', async () => {
    const f = factory((m, w) => m.type !== 'init' && w.reply({ id: m.id, ok: false, kind: 'usage', message: '--views: must be a whole number', fatal: false }));
    const b = new WorkerBridge(f.make, { init });
    const e = await b.request({ type: 'slice', iy: 0 }).catch((x) => x);
    expect(e).toBeInstanceOf(TomolimbError);
    expect(e.kind).toBe('usage');
    expect(e.message).toBe('--views: must be a whole number');
    expect(f.made[0].terminated).toBe(false);
  });

  it('a crash fails the pending requests with a plain message, is reported, and the next request gets a new worker', async () => {
    let crashes: string[] = [];
    let first = true;
    const f = factory((m, w) => {
      if (m.type === 'init') return;
      if (first) {
        first = false;
        w.crash('out of memory');
      } else w.reply({ id: m.id, ok: true, slice: 1 });
    });
    const b = new WorkerBridge(f.make, { init, onCrash: (t) => crashes.push(t) });
    const e = await b.request({ type: 'prepare' } as any, [], 'view_007.jpg').catch((x) => x);
    expect(e.kind).toBe('internal');
    expect(e.message).toMatch(/stopped unexpectedly while working on view_007.jpg \(out of memory\)/);
    expect(e.message).toMatch(/restarted/);
    expect(crashes).toHaveLength(1);
    expect(f.made[0].terminated).toBe(true);
    const ok = await b.request<{ slice: number }>({ type: 'slice', iy: 1 });
    expect(ok.slice).toBe(1);
    expect(f.made).toHaveLength(2);
    expect(b.started).toBe(2);
  });

  it('a fatal core error (a trap) replaces the worker', async () => {
    const f = factory((m, w) => m.type !== 'init' && w.reply({ id: m.id, ok: false, kind: 'internal', message: 'the reconstruction core crashed (unreachable)', fatal: true }));
    const b = new WorkerBridge(f.make, { init });
    await expect(b.request({ type: 'slice', iy: 0 })).rejects.toThrow(/crashed/);
    expect(f.made[0].terminated).toBe(true);
    await expect(b.request({ type: 'slice', iy: 0 })).rejects.toThrow();
    expect(f.made).toHaveLength(2);
  });

  it('terminate cancels pending requests and stops the worker', async () => {
    const f = factory(() => {}); // never answers
    const b = new WorkerBridge(f.make, { init });
    const p = b.request({ type: 'slice', iy: 0 });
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
      if (m.type === 'init') return;
      inFlight++;
      most = Math.max(most, inFlight);
      setTimeout(() => {
        inFlight--;
        w.reply({ id: m.id, ok: true, slice: m.iy });
      }, 5);
    });
    const pool = new WorkerPool(2, f.make, { init });
    const out = await Promise.all(Array.from({ length: 7 }, (_, i) => pool.run<{ slice: number }>({ type: 'slice', iy: i })));
    expect(out.map((o) => o.slice)).toEqual([0, 1, 2, 3, 4, 5, 6]);
    expect(most).toBe(2);
    expect(f.made).toHaveLength(2);
  });

  it('cancelAll stops every worker, fails running and queued work, and the pool works afterwards', async () => {
    let answer = false;
    const f = factory((m, w) => {
      if (m.type !== 'init' && answer) w.reply({ id: m.id, ok: true, slice: 9 });
    });
    const pool = new WorkerPool(2, f.make, { init });
    const runs = Array.from({ length: 4 }, (_, i) => pool.run({ type: 'slice', iy: i }).catch((e) => e.kind));
    await new Promise((r) => setTimeout(r, 5));
    pool.cancelAll();
    expect(await Promise.all(runs)).toEqual(['cancelled', 'cancelled', 'cancelled', 'cancelled']);
    expect(f.made.every((w) => w.terminated)).toBe(true);
    answer = true;
    expect((await pool.run<{ slice: number }>({ type: 'slice', iy: 0 })).slice).toBe(9);
  });
});
