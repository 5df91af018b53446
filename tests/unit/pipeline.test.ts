// The pipeline's photo stage with a fake photo runner: the first failure
// ends the run, no other photo is started and no progress is reported
// after it, and the failure is the one the caller sees.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { coreHere } from './core-here.js';
import { reconstruct, type Progress } from '../../web/core/pipeline.js';
import { TomolimbError } from '../../web/core/errors.js';
import type { OpArgs, OpName, OpResult, Runner } from '../../web/core/operations.js';

const sample = join(import.meta.dirname, '../../web/public/sample');
const bytes = readFileSync(join(sample, 'view_000.jpg'));

/** Two lanes; photo `bad` fails after a short wait, the others take longer. */
function fakePhotos(bad: number): Runner & { started: string[] } {
  const started: string[] = [];
  return {
    concurrency: 2,
    started,
    async call<K extends OpName>(op: K, args: OpArgs<K>): Promise<OpResult<K>> {
      if (op !== 'prepare') throw new Error(`unexpected ${op}`);
      const name = (args as OpArgs<'prepare'>).name;
      started.push(name);
      if (name === `p${bad}.jpg`) {
        await new Promise((r) => setTimeout(r, 5));
        throw new TomolimbError('input', 'is a truncated or damaged JPEG', { photo: name });
      }
      await new Promise((r) => setTimeout(r, 30));
      return { info: {}, thumb: { data: new Uint8Array(0), width: 0, height: 0, factor: 1 }, ms: { decode_segment: 1 } } as unknown as OpResult<K>;
    },
  };
}

describe('the photo stage', () => {
  it('ends at the first failure: nothing started or reported after it', async () => {
    await coreHere();
    const photos = Array.from({ length: 12 }, (_, i) => ({ name: `p${i}.jpg`, load: async () => new Uint8Array(bytes) }));
    const runner = fakePhotos(3);
    const progress: Progress[] = [];
    const err = await reconstruct(photos, { distance_mm: 750 }, { photos: runner, onProgress: (p) => progress.push(p) }).catch((e) => e);
    expect(err).toBeInstanceOf(TomolimbError);
    expect(err.message).toBe('p3.jpg: is a truncated or damaged JPEG');
    const reportedAt = progress.filter((p) => p.stage === 'prepare').length;
    // The other lane's photo in flight finishes after the failure: it is not reported, and no photo after it starts.
    await new Promise((r) => setTimeout(r, 100));
    expect(progress.filter((p) => p.stage === 'prepare').length).toBe(reportedAt);
    expect(runner.started).toEqual(['p0.jpg', 'p1.jpg', 'p2.jpg', 'p3.jpg']);
    expect(reportedAt).toBe(2);
  });
});
