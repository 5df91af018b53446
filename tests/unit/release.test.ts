// Freeing buffers once the core has copied them (web/core/release.ts): a
// whole buffer is emptied, a view on part of a larger one is left alone,
// and the core frees its arguments only when they are its own (they came
// by message, in a worker), never the caller's arrays in-process.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { release } from '../../web/core/release.js';
import { createCore } from '../../web/core/core.js';
import { loadWasm } from '../../web/core/wasm.js';
import { coreHere } from './core-here.js';

const proto = ArrayBuffer.prototype as ArrayBuffer & { transfer?: (n?: number) => ArrayBuffer };
const had = proto.transfer;
// Node 20 has no ArrayBuffer.prototype.transfer (Chromium and Node 22 do):
// here it is emptied by a transfer as structuredClone makes one.
beforeAll(() => {
  if (!had) {
    Object.defineProperty(ArrayBuffer.prototype, 'transfer', {
      configurable: true,
      value(this: ArrayBuffer, n = this.byteLength) {
        structuredClone(this, { transfer: [this] });
        return new ArrayBuffer(n);
      },
    });
  }
});
afterAll(() => {
  if (!had) delete (ArrayBuffer.prototype as { transfer?: unknown }).transfer;
});

const photo = readFileSync(join(import.meta.dirname, '../../web/public/sample/view_000.jpg'));

describe('release', () => {
  it('empties a buffer that is all of the array, and leaves a part of a larger one', () => {
    const whole = new Float32Array(1000).fill(1);
    release(whole);
    expect(whole.length).toBe(0);
    expect(whole.buffer.byteLength).toBe(0);
    const big = new Uint8Array(100).fill(7);
    const part = big.subarray(10, 20);
    release(part);
    expect(part.length).toBe(10);
    expect(big[50]).toBe(7);
    release(null);
    release(undefined);
    release(whole);
  });
});

describe('the core frees its arguments once copied, only when they are its own', () => {
  it("in-process, the caller's photo bytes and grey image stay; in a worker, they go", async () => {
    await coreHere();
    const b = await loadWasm();
    const plan = { factor: 2, exact_width: null };
    const here = createCore(b);
    const mine = new Uint8Array(photo);
    const a = await here.prepare({ photo: mine, name: 'view_000.jpg', plan, threshold: 'auto', keepGrey: true });
    expect(mine.length).toBe(photo.length);
    const grey = a.prepared!.grey!;
    const w = a.prepared!.silhouette.width, h = a.prepared!.silhouette.height;
    const s1 = here.segment({ grey, width: w, height: h, name: 'view_000.jpg', threshold: '60' });
    expect(grey.length).toBe(w * h);

    const worker = createCore(b, { ownsArguments: true });
    const sent = new Uint8Array(photo);
    const c = await worker.prepare({ photo: sent, name: 'view_000.jpg', plan, threshold: 'auto', keepGrey: true });
    expect(sent.length).toBe(0);
    // The same silhouette either way.
    expect(c.prepared!.silhouette).toEqual(a.prepared!.silhouette);
    expect(c.prepared!.mask).toEqual(a.prepared!.mask);
    const greyCopy = grey.slice();
    const s2 = worker.segment({ grey: greyCopy, width: w, height: h, name: 'view_000.jpg', threshold: '60' });
    expect(greyCopy.length).toBe(0);
    expect(s2.silhouette).toEqual(s1.silhouette);
  });
});
