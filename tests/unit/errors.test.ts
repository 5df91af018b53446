// Errors from the core are values: CoreError objects become TomolimbErrors
// with their kind, setting and photo; a trap is told apart by its type.
import { beforeAll, describe, expect, it } from 'vitest';
import { fromCore, isCoreError, TomolimbError } from '../../web/core/errors.js';
import type { CoreOps } from '../../web/core/operations.js';
import { coreHere } from './core-here.js';

let core: CoreOps;
beforeAll(async () => {
  core = await coreHere();
});

describe('errors across the boundary', () => {
  it('the core throws structured values, keyed by the setting', () => {
    let thrown: unknown;
    try {
      core.check({ settings: { camera_height_mm: 0 } });
    } catch (e) {
      thrown = e;
    }
    expect(thrown).toBeInstanceOf(TomolimbError);
    const e = thrown as TomolimbError;
    expect([e.kind, e.setting, e.photo]).toEqual(['usage', 'camera_height_mm', undefined]);
    expect(e.problem).toMatch(/^must be a positive height/);
  });

  it('a misspelt setting is refused, naming it', () => {
    const e = (() => {
      try {
        core.check({ settings: { distance: 750 } as never });
      } catch (x) {
        return x as TomolimbError;
      }
    })();
    expect(e?.kind).toBe('usage');
    expect(e?.message).toMatch(/unknown field `distance`/);
  });

  it('a photo error names the photo', async () => {
    const e = await core.probe({ photo: new Uint8Array([1, 2, 3]), name: 'notes.jpg' }).catch((x) => x);
    expect([e.kind, e.photo, e.problem]).toEqual(['input', 'notes.jpg', 'is not a JPEG or PNG image']);
  });

  it('tells a trap apart by its type, as fatal', () => {
    const trap = new WebAssembly.RuntimeError('unreachable');
    const e = fromCore(trap);
    expect([e.kind, e.fatal]).toEqual(['internal', true]);
    expect(e.message).toMatch(/crashed/);
    expect(fromCore(new Error('odd')).fatal).toBe(false);
    expect(isCoreError({ kind: 'usage', setting: null, photo: null, message: 'x' })).toBe(true);
    expect(isCoreError({ kind: 'weird', message: 'x' })).toBe(false);
  });

  it('crosses threads as its fields', () => {
    const e = new TomolimbError('input', 'is empty', { photo: 'a.jpg' });
    const back = TomolimbError.fromWire(structuredClone(e.toWire()));
    expect([back.kind, back.photo, back.message]).toEqual(['input', 'a.jpg', 'a.jpg: is empty']);
  });
});
