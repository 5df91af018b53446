// The core's entry points, as the library and the workers call them, given
// wrong lengths, empty arrays, NaN, huge and negative numbers and random
// bytes from a seeded generator: every call returns or throws the core's
// error with a sentence, never a trap (a WebAssembly.RuntimeError is a
// panic in the core). TOMOLIMB_FUZZ_CASES sets the random rounds
// (default 60; npm run fuzz runs more and prints the count).
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { loadWasm } from '../../build/lib/index.js';
import { root } from './helpers.js';

let seed = 0x2026;
const rnd = () => {
  // Mulberry32.
  seed = (seed + 0x6d2b79f5) | 0;
  let t = seed;
  t = Math.imul(t ^ (t >>> 15), t | 1);
  t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
};
const pick = <T>(xs: readonly T[]): T => xs[Math.floor(rnd() * xs.length)];
const NUMBERS = [0, 1, 2, 3, 7, 64, 309, -1, -1e9, 1e9, 2 ** 31, 2 ** 32 - 1, NaN, Infinity, -Infinity, 0.5] as const;
const count = () => pick([0, 1, 2, 3, 5, 17, 64, 100, 1000]);
const floats = (n: number) => Float64Array.from({ length: n }, () => (rnd() < 0.1 ? pick([NaN, Infinity, -Infinity, 1e308]) : rnd() * 4 - 1));
const bytes = (n: number) => Uint8Array.from({ length: n }, () => Math.floor(rnd() * 256));

/** Runs `f`; a throw must be the core's error (kind and sentence), never a trap. */
function survives(what: string, f: () => unknown) {
  try {
    const v = f();
    (v as { free?: () => void } | undefined)?.free?.();
  } catch (e) {
    expect(e, `${what}: trapped: ${e}`).not.toBeInstanceOf(WebAssembly.RuntimeError);
    const err = e as { kind?: string; message?: string };
    expect(typeof err.message, `${what}: ${String(e)}`).toBe('string');
    expect(err.message!.length, `${what}: no sentence`).toBeGreaterThan(5);
  }
}

describe('the core under hostile arguments', () => {
  it('never traps', async () => {
    const core = await loadWasm();
    const photo = new Uint8Array(readFileSync(join(root, 'web/public/sample/view_000.jpg')));
    const rounds = Number(process.env.TOMOLIMB_FUZZ_CASES ?? 60);
    const meta = { name: 'p.jpg', width: 8, height: 8, x0: 0, y0: 0, w: 8, h: 8, threshold: 50, low_threshold: null, touches_edge: false, area_px: 10 };
    for (let r = 0; r < rounds; r++) {
      const n = pick(NUMBERS);
      const m = pick(NUMBERS);
      const thetas = floats(count());
      survives(`radon ${r}`, () => core.radon(floats(count()), n, thetas, rnd() < 0.5));
      survives(`iradon ${r}`, () => core.iradon(floats(count()), n, thetas, pick(['ramp', 'hann', '', 'x']), pick(['linear', 'cubic', 'nearest', '']), rnd() < 0.5, pick([0, 0, 3, 2 ** 20, -1])));
      survives(`iradonStack ${r}`, () => core.iradonStack(Float32Array.from(floats(count())), m, n, thetas, 'ramp', 'linear', rnd() < 0.5, pick([0, 5, 2 ** 20])));
      survives(`otsu ${r}`, () => core.otsuThreshold(bytes(count())));
      survives(`segmentGrey ${r}`, () => core.segmentGrey(bytes(count()), n, m, 'p.jpg', pick(['auto', 'otsu', '128', '-3', 'x'])));
      survives(`probe ${r}`, () => core.probePhoto(rnd() < 0.5 ? bytes(count()) : photo.subarray(0, Math.floor(rnd() * photo.length)), 'p.jpg'));
      survives(`checkPhotoCount ${r}`, () => core.checkPhotoCount(n));
      // The photo check's measures, as a worker could send them: wrong lengths, NaN, huge sizes, missing fields.
      const measures = () => ({
        name: 'p.jpg', width: n, height: m, camera: pick([null, 'A', '']), focal_35mm: pick([null, n]), work_width: m, work_height: pick([0, 3, 8, n]),
        edge_px: pick([null, n, m]), model_p95: n, model_clipped: m, background_busy: n, cut: pick([[true, false, true, false], [false, false, false, false]]),
        left: Array.from(floats(count())), right: Array.from(floats(count())),
      });
      survives(`checkPhotos ${r}`, () => core.checkPhotos(pick([[], [null], Array.from({ length: count() }, () => (rnd() < 0.2 ? null : measures())), [{ name: 3 }], 'x']) as never));
      survives(`checkSettings ${r}`, () => core.checkSettings({ distance_mm: n, views: m, levels_mm: [n, m], direction: pick(['ccw', '', 'up']) } as never));
      survives(`learnBackground ${r}`, () => core.learnBackground(bytes(count()), n, m, pick([1, 2, 0, 7]), pick([[], ['a.jpg'], ['a.jpg', 'b.jpg']])));
      survives(`Background.fromParts ${r}`, () => core.Background.fromParts({ width: n, height: m, dark: false } as never, Float32Array.from(floats(count())), bytes(count()), null));
      survives(`Job ${r}`, () => {
        const job = new core.Job();
        try {
          job.addSilhouette({ ...meta, width: n, height: m } as never, bytes(count()), Float32Array.from(floats(count())));
          job.setTurntable({} as never, floats(count()), m);
        } finally {
          job.free();
        }
      });
      survives(`readStl ${r}`, () => core.readStl(bytes(count() * 50 + 84), 'x.stl'));
    }
    console.log(`fuzz: ${rounds} rounds of 12 entry points with hostile arguments, no trap`);
  });
});
