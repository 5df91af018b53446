// The one pool on real Node worker_threads running the built command line's
// core worker: operations by name, photos read by the worker from their
// path, errors as values with the setting's key, and a crashed worker
// replaced with only its task failing (as in the browser).
import { describe, expect, it } from 'vitest';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { WorkerPool } from '../../web/core/pool.js';
import { TomolimbError } from '../../web/core/errors.js';
import { nodeWorker } from '../../cli/node-worker.js';
import { root } from './helpers.js';

const workerUrl = pathToFileURL(join(root, 'build/cli/core-worker.js'));
const photo = join(root, 'web/public/sample/view_000.jpg');

describe('the worker pool on worker_threads', () => {
  it('runs the core operations and recovers from a crash', async () => {
    const pool = new WorkerPool(1, () => nodeWorker(workerUrl), { init: async () => ({ op: 'init' }) });
    try {
      const info = await pool.call('probe', { photo: { path: photo }, name: 'view_000.jpg' });
      expect(info.width).toBeGreaterThan(100);
      const plan = await pool.call('plan', { info, settings: { distance_mm: 750 } });
      const first = await pool.call('prepare', { photo: { path: photo }, name: 'view_000.jpg', plan, threshold: 'auto', keepGrey: false });
      const p = first.prepared!;
      expect(p.mask.length).toBe(p.silhouette.w * p.silhouette.h);
      expect(p.sdf).toBeInstanceOf(Float32Array);
      expect(first.thumb.data.length).toBe(first.thumb.width * first.thumb.height * 3);

      const bad = await pool.call('check', { settings: { distance_mm: -1 } }).catch((e) => e);
      expect(bad).toBeInstanceOf(TomolimbError);
      expect([bad.kind, bad.setting]).toEqual(['usage', 'distance_mm']);
      const missing = await pool.call('probe', { photo: { path: join(root, 'no-such.jpg') }, name: 'no-such.jpg' }).catch((e) => e);
      expect([missing.kind, missing.photo]).toEqual(['input', 'no-such.jpg']);

      const crash = await pool.crash().then(
        () => 'no error',
        (e) => e.message,
      );
      expect(crash).toMatch(/stopped unexpectedly.*restarted/);
      // The next task gets a new worker.
      expect((await pool.call('probe', { photo: { path: photo }, name: 'view_000.jpg' })).width).toBe(info.width);
      expect(pool.bridges[0].started).toBe(2);
    } finally {
      pool.close();
    }
  });
});
