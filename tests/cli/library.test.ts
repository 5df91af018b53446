// The package's public functions (DESIGN.md: radon, iradon, otsuThreshold
// with scikit-image's semantics and scaling), called through the built
// library exactly as a user imports it, against scikit-image's own outputs
// (tests/fixtures/skimage, written by generate.py with scikit-image 0.26).
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { radon, iradon, iradonStack, closeWorkers, otsuThreshold, TomolimbError } from '../../build/lib/index.js';

const dir = join(import.meta.dirname, '../fixtures/skimage');
const load = (name: string) => {
  const b = readFileSync(join(dir, `${name}.f64`));
  return new Float64Array(b.buffer, b.byteOffset, b.byteLength / 8).slice();
};
const cases = readFileSync(join(dir, 'cases.txt'), 'utf8')
  .split('\n')
  .filter((l) => l.trim() && !l.startsWith('#'))
  .map((l) => Object.fromEntries(l.split(/\s+/).map((kv) => kv.split('=') as [string, string])));

/** Largest |a - b| relative to the largest |reference|. */
function relErr(got: ArrayLike<number>, want: ArrayLike<number>): number {
  expect(got.length).toBe(want.length);
  let d = 0;
  let m = 0;
  for (let i = 0; i < want.length; i++) {
    d = Math.max(d, Math.abs(got[i] - want[i]));
    m = Math.max(m, Math.abs(want[i]));
  }
  return d / m;
}

describe('library: radon and iradon match scikit-image', () => {
  for (const c of cases.filter((c) => c.kind === 'radon')) {
    it(`radon ${c.output}`, async () => {
      const img = load(c.input);
      const sino = await radon(img, Number(c.size), load(c.theta), { circle: c.circle === '1' });
      expect(relErr(sino, load(c.output))).toBeLessThan(1e-12);
    });
  }
  for (const c of cases.filter((c) => c.kind === 'iradon')) {
    it(`iradon ${c.output} (${c.filter}, ${c.interpolation}, circle ${c.circle})`, async () => {
      const rec = await iradon(load(c.input), Number(c.n_det), load(c.theta), {
        filter: c.filter as 'ramp',
        interpolation: c.interpolation as 'linear',
        circle: c.circle === '1',
        outputSize: c.output_size ? Number(c.output_size) : undefined,
      });
      expect(relErr(rec, load(c.output))).toBeLessThan(1e-9);
    });
  }

  it('rejects an unknown interpolation with a sentence naming it', async () => {
    const c = cases.find((c) => c.kind === 'iradon')!;
    const err = await iradon(load(c.input), Number(c.n_det), load(c.theta), { interpolation: 'quintic' as 'cubic' }).catch((e) => e);
    expect(err).toBeInstanceOf(TomolimbError);
    expect(String(err.message)).toMatch(/interpolation.*quintic.*linear, nearest or cubic/);
  });

  it('iradon gives the same bits on a repeated call and after other geometries', async () => {
    const c = cases.find((c) => c.kind === 'iradon' && c.filter === 'ramp' && c.interpolation === 'linear')!;
    const call = () => iradon(load(c.input), Number(c.n_det), load(c.theta), { circle: c.circle === '1' });
    const a = await call();
    for (const o of cases.filter((o) => o.kind === 'iradon').slice(0, 5)) await iradon(load(o.input), Number(o.n_det), load(o.theta), { filter: o.filter as 'ramp', interpolation: o.interpolation as 'linear' });
    expect(Buffer.from((await call()).buffer).equals(Buffer.from(a.buffer))).toBe(true);
  });

  it('iradonStack equals iradon per slice to f32 precision, the same on workers as in this thread', async () => {
    const c = cases.find((c) => c.kind === 'iradon' && c.filter === 'ramp' && c.interpolation === 'linear' && c.circle === '1')!;
    const sino = load(c.input);
    const theta = load(c.theta);
    const nDet = Number(c.n_det);
    const slices = 7;
    // Slice z is the case's sinogram scaled by z + 1.
    const stack = new Float32Array(slices * sino.length);
    for (let z = 0; z < slices; z++) for (let i = 0; i < sino.length; i++) stack[z * sino.length + i] = sino[i] * (z + 1);
    const here = await iradonStack(stack, slices, nDet, theta, { workers: 0 });
    const spread = await iradonStack(stack, slices, nDet, theta, { workers: 2 });
    expect(Buffer.from(spread.buffer).equals(Buffer.from(here.buffer))).toBe(true);
    const one = await iradon(sino, nDet, theta);
    expect(here.length).toBe(slices * one.length);
    for (let z = 0; z < slices; z++) {
      const want = one.map((v) => v * (z + 1));
      expect(relErr(here.subarray(z * one.length, (z + 1) * one.length), want)).toBeLessThan(1e-5);
    }
    const bad = await iradonStack(stack.subarray(1), slices, nDet, theta, { workers: 2 }).catch((e) => e);
    expect(bad).toBeInstanceOf(TomolimbError);
    expect(String(bad.message)).toMatch(/values do not make 7 sinograms/);
    const badFilter = await iradonStack(stack, slices, nDet, theta, { workers: 2, filter: 'sharp' as 'ramp' }).catch((e) => e);
    expect(String(badFilter.message)).toMatch(/unknown filter "sharp"/);
    closeWorkers();
  });

  // tests/fixtures/segment/otsu_cases.txt: "name threshold hist c0 .. c255"
  // or "name threshold pixels w h v1 v2 ..",
  // scikit-image's threshold_otsu of each histogram's image.
  const otsu = readFileSync(join(import.meta.dirname, '../fixtures/segment/otsu_cases.txt'), 'utf8')
    .split('\n')
    .filter((l) => l.trim() && !l.startsWith('#'))
    .map((l) => l.trim().split(/\s+/))
    .filter((f) => (f[2] === 'hist' && f.length === 3 + 256) || (f[2] === 'pixels' && f.length > 3));
  it(`otsuThreshold equals scikit-image's threshold_otsu (${otsu.length} images)`, async () => {
    expect(otsu.length).toBeGreaterThan(5);
    for (const f of otsu) {
      let grey: Uint8Array;
      if (f[2] === 'pixels') {
        grey = Uint8Array.from(f.slice(5).map(Number)); // after width and height
      } else {
        const counts = f.slice(3).map(Number);
        grey = new Uint8Array(counts.reduce((a, b) => a + b, 0));
        let k = 0;
        counts.forEach((n, v) => grey.fill(v, k, (k += n)));
      }
      expect(await otsuThreshold(grey), f[0]).toBe(Number(f[1]));
    }
  });
});
