// The core's two builds (SIMD and plain, scripts/setup.mjs builds both):
// chosen at load time, and giving the same bits. Each build runs in its own
// Node process (TOMOLIMB_WASM picks it, and the library's worker threads
// inherit it), on the thesis geometry where the SIMD loops run.
import { describe, it, expect } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { simdSupported } from '../../build/lib/index.js';

const lib = pathToFileURL(join(import.meta.dirname, '../../build/lib/index.js')).href;

// Prints which build loaded and a hash of iradon (per call) and iradonStack
// (in the calling thread and over two workers) on 13 slices of 309 x 36.
const script = `
const lib = await import(${JSON.stringify(lib)});
const { createHash } = await import('node:crypto');
const N = 309, VIEWS = 36, SLICES = 13;
const thetas = Float64Array.from({ length: VIEWS }, (_, k) => k * 10);
const sinos = new Float32Array(SLICES * N * VIEWS);
for (let z = 0; z < SLICES; z++) for (let k = 0; k < VIEWS; k++) {
  const th = (k * 10 * Math.PI) / 180, p = 18 * Math.cos(th) - 11 * Math.sin(th) + 154 + z;
  for (let d = 0; d < N; d++) sinos[(z * N + d) * VIEWS + k] = Math.abs(d - p) <= 40 + 4 * z ? 1 + 0.01 * d : 0;
}
const hash = (a) => createHash('sha256').update(new Uint8Array(a.buffer, a.byteOffset, a.byteLength)).digest('hex');
const one = await lib.iradon(Float64Array.from(sinos.subarray(0, N * VIEWS)), N, thetas);
const here = await lib.iradonStack(sinos, SLICES, N, thetas, { workers: 0 });
const spread = await lib.iradonStack(sinos, SLICES, N, thetas, { workers: 2 });
lib.closeWorkers();
console.log(JSON.stringify({ build: lib.wasmBuild(), iradon: hash(one), stack: hash(here), spread: hash(spread) }));
`;

// A file, not --eval: the library's worker threads inherit Node's flags.
const file = join(mkdtempSync(join(tmpdir(), 'tomolimb-builds-')), 'builds.mjs');
writeFileSync(file, script);

function run(build: string) {
  const r = spawnSync(process.execPath, [file], { encoding: 'utf8', env: { ...process.env, TOMOLIMB_WASM: build } });
  expect(r.status, r.stderr).toBe(0);
  return JSON.parse(r.stdout.trim().split('\n').pop()!) as { build: string; iradon: string; stack: string; spread: string };
}

describe('the SIMD and the plain build of the core', () => {
  it('Node validates SIMD, so the SIMD build is the default', () => {
    expect(simdSupported()).toBe(true);
    expect(run('').build).toBe('simd');
  });

  it('TOMOLIMB_WASM=plain loads the plain build, and both give the same bits', () => {
    const simd = run('simd');
    const plain = run('plain');
    expect([simd.build, plain.build]).toEqual(['simd', 'plain']);
    expect(plain.iradon).toBe(simd.iradon);
    expect(plain.stack).toBe(simd.stack);
    // Over workers the stack is split into pieces: the same bits again.
    expect(simd.spread).toBe(simd.stack);
    expect(plain.spread).toBe(plain.stack);
  });
});
