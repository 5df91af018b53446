#!/usr/bin/env node
// `npm run bench`: figures, not pass/fail.
//  1. The command line on 36 photos of 12 megapixels (the OpenLimbTT mean
//     limb rendered by tomolimb-render): per-stage times, total, peak memory.
//  2. The library's iradon, iradonStack and radon on the thesis-size stack
//     (232 slices, 309 detectors, 36 views over 360 degrees), on the SIMD
//     and the plain build of the core side by side, next to scikit-image's
//     on the same data in the same run when Python has it.
//  3. The browser run (bench/browser.mjs) when it exists.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, rmSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { openlimb } from './validate/lib.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const cache = join(root, '.tomolimb-cache/bench');
const render = join(root, 'wasm-core/target/release/tomolimb-render');
const limb = join(openlimb, 'Mean_Skin_Shape.stl');
const args = new Set(process.argv.slice(2));
const fmt = (ms) => `${(ms / 1000).toFixed(2)} s`;

function sh(cmd, argv, opts = {}) {
  const r = spawnSync(cmd, argv, { encoding: 'utf8', cwd: root, maxBuffer: 1 << 26, ...opts });
  if (r.status !== 0) throw new Error(`${cmd} ${argv.join(' ')} failed: ${r.stderr}`);
  return r;
}

function photos12mp() {
  const dir = join(cache, 'mean-limb-36x12mp');
  if (existsSync(join(dir, 'truth.json'))) return dir;
  if (!existsSync(limb)) throw new Error(`${limb} is missing: the benchmark renders its photos from OpenLimbTT`);
  sh('cargo', ['build', '--release', '-q', '-p', 'testkit', '--bin', 'tomolimb-render'], { cwd: join(root, 'wasm-core') });
  rmSync(dir, { recursive: true, force: true });
  mkdirSync(dir, { recursive: true });
  process.stderr.write('bench: rendering 36 photos of 4000 x 3000 (once; cached in .tomolimb-cache)\n');
  sh(render, ['--stl', limb, '--scale-mm', '381', '--views', '36', '--distance-mm', '750', '--focal-35mm', '26', '--width', '4000', '--height', '3000',
    '--camera-height-mm', '122', '--axis-offset-mm', '4', '--light', 'side', '--noise', '2', '--blur', '0.7', '--quality', '90', '--out', dir]);
  return dir;
}

function cliRun() {
  const dir = photos12mp();
  const truth = JSON.parse(readFileSync(join(dir, 'truth.json'), 'utf8'));
  const out = join(cache, 'out-12mp');
  const t0 = performance.now();
  const r = sh(process.execPath, [join(root, 'build/cli/main.js'), 'reconstruct', dir, '--out', out, '--distance-mm', '750', '--camera-height-mm', '122', '--stats']);
  const wall = performance.now() - t0;
  const report = JSON.parse(readFileSync(join(out, 'report.json'), 'utf8'));
  const stats = JSON.parse(r.stderr.split('\n').find((l) => l.startsWith('tomolimb-stats: ')).slice('tomolimb-stats: '.length));
  const t = report.timings_ms;
  console.log('\n1. Command line, 36 photos of 4000 x 3000 (12 MP), hull, 2 worker threads');
  console.log(`   working size ${report.camera.working_width} x ${report.camera.working_height} px, ${report.mm_per_px.toFixed(3)} mm/px at the axis, voxel ${report.voxel_mm.toFixed(2)} mm`);
  const rows = [
    ['read headers', t.read],
    ['decode + segment (wall, 2 workers)', t.decode_segment],
    ['  (CPU summed over photos)', t.decode_segment_cpu],
    ['geometry (axis, camera)', t.geometry],
    ['direction', t.direction],
    ['hull carving', t.reconstruct],
    ['mesh', t.mesh],
    ['measure', t.measure],
    ['whole run (process wall time)', wall],
  ];
  for (const [name, ms] of rows) console.log(`   ${name.padEnd(38)} ${fmt(ms ?? NaN)}`);
  console.log(`   peak memory (max RSS)                  ${stats.max_rss_mb.toFixed(0)} MB`);
  console.log(`   targets: whole run < 10 s, memory < 1 GB: ${wall < 10000 ? 'met' : 'MISSED'}, ${stats.max_rss_mb < 1024 ? 'met' : 'MISSED'}`);
  const pct = (a, b) => `${(100 * (a - b) / b >= 0 ? '+' : '')}${(100 * (a - b) / b).toFixed(2)}%`;
  console.log(`   accuracy against the render's truth: volume ${pct(report.volume_ml, truth.volume_ml)}, height ${pct(report.height_mm, truth.height_mm)}`);
}

// The same synthetic off-axis cylinder stack as bench/skimage_fbp.py.
function thesisStack() {
  const SLICES = 232, N = 309, VIEWS = 36;
  const sinos = new Float32Array(SLICES * N * VIEWS);
  for (let z = 0; z < SLICES; z++) {
    const r = 40 + 60 * (z / SLICES);
    for (let k = 0; k < VIEWS; k++) {
      const th = (k * 10 * Math.PI) / 180;
      const p = 18 * Math.cos(th) - 11 * Math.sin(th) + Math.floor(N / 2);
      for (let d = 0; d < N; d++) sinos[(z * N + d) * VIEWS + k] = Math.abs(d - p) <= r ? 1 : 0;
    }
  }
  return { SLICES, N, VIEWS, sinos, thetas: Float64Array.from({ length: VIEWS }, (_, k) => (k * 360) / VIEWS) };
}

// The same off-axis discs as bench/skimage_fbp.py, for radon.
function thesisDiscs(SLICES, N) {
  const c = Math.floor(N / 2);
  return Array.from({ length: SLICES }, (_, z) => {
    const r = 40 + 60 * (z / SLICES);
    const img = new Float64Array(N * N);
    for (let i = 0; i < N; i++) for (let j = 0; j < N; j++) img[i * N + j] = (j - c - 18) ** 2 + (i - c + 11) ** 2 <= r * r ? 1 : 0;
    return img;
  });
}

const best = async (runs, f) => {
  let b = Infinity;
  for (let i = 0; i < runs; i++) {
    const t0 = performance.now();
    await f();
    b = Math.min(b, performance.now() - t0);
  }
  return b;
};

// The best processor time of a run in this thread (ms): on a shared
// machine other work inflates the wall time, much less this.
const bestCpu = async (runs, f) => {
  let b = Infinity;
  for (let i = 0; i < runs; i++) {
    const c0 = process.cpuUsage();
    await f();
    const c = process.cpuUsage(c0);
    b = Math.min(b, (c.user + c.system) / 1000);
  }
  return b;
};

// The library as a user calls it (import from 'tomolimb'), on the build
// of the core that TOMOLIMB_WASM names (simd or plain): iradon and radon one
// call per slice on one thread, and iradonStack on one thread and spread
// over two workers. Run in a child process per build (--lib-times).
async function libTimes() {
  const lib = await import(pathToFileURL(join(root, 'build/lib/index.js')).href);
  const { SLICES, N, VIEWS, sinos, thetas } = thesisStack();
  const per = N * VIEWS;
  const sinos64 = Array.from({ length: SLICES }, (_, z) => Float64Array.from(sinos.subarray(z * per, (z + 1) * per)));
  const discs = thesisDiscs(SLICES, N);
  const c = Math.floor(N / 2);
  let checksum = 0;
  let radonChecksum = 0;
  await lib.iradon(sinos64[0], N, thetas); // loads the core
  const perCall = await best(5, async () => {
    checksum = 0;
    for (const s of sinos64) checksum += (await lib.iradon(s, N, thetas))[c * N + c];
  });
  const perCallCpu = await bestCpu(5, async () => {
    for (const s of sinos64) await lib.iradon(s, N, thetas);
  });
  const radonCalls = await best(2, async () => {
    radonChecksum = 0;
    for (const img of discs) for (const v of await lib.radon(img, N, thetas)) radonChecksum += v;
  });
  let out;
  const stack1 = await best(5, async () => (out = await lib.iradonStack(sinos, SLICES, N, thetas, { workers: 0 })));
  await lib.iradonStack(sinos, SLICES, N, thetas, { workers: 2 }); // starts the two workers
  const stack2 = await best(5, async () => (out = await lib.iradonStack(sinos, SLICES, N, thetas, { workers: 2 })));
  lib.closeWorkers();
  let stackChecksum = 0;
  for (let z = 0; z < SLICES; z++) stackChecksum += out[z * N * N + c * N + c];
  return { build: lib.wasmBuild(), SLICES, N, VIEWS, perCall, perCallCpu, radonCalls, stack1, stack2, checksum, radonChecksum, stackChecksum };
}

// Both builds of the core side by side, next to scikit-image in the same run.
async function fbpRun() {
  const times = {};
  for (const build of ['simd', 'plain']) {
    const r = spawnSync(process.execPath, [fileURLToPath(import.meta.url), '--lib-times'], { encoding: 'utf8', cwd: root, env: { ...process.env, TOMOLIMB_WASM: build } });
    if (r.status !== 0) throw new Error(`the library benchmark (${build}) failed: ${r.stderr}`);
    times[build] = JSON.parse(r.stdout.trim().split('\n').pop());
    if (times[build].build !== build) throw new Error(`TOMOLIMB_WASM=${build} loaded the ${times[build].build} build`);
  }
  const { SLICES, N, VIEWS } = times.simd;
  console.log(`\n2. The library on the thesis-size stack: ${SLICES} slices x ${N} detectors x ${VIEWS} views over 360 degrees (ramp, linear, circle), Node ${process.versions.node}`);
  const py = spawnSync('python3', [join(root, 'bench/skimage_fbp.py')], { encoding: 'utf8' });
  const sk = py.status === 0 ? JSON.parse(py.stdout.trim().split('\n').pop()) : null;
  const rows = [
    ['iradon, one call per slice, one thread', 'perCall', sk?.seconds, 20],
    ['iradonStack, one thread', 'stack1', sk?.seconds, null],
    ['iradonStack, two workers', 'stack2', sk?.seconds, 40],
    ['radon, one call per slice, one thread', 'radonCalls', sk?.radon_seconds, null],
  ];
  const x = (skSec, ms) => (skSec ? `${(skSec * 1000 / ms).toFixed(1)}x` : '-');
  console.log(`   ${''.padEnd(40)}     simd    plain  scikit-image ${sk?.skimage ?? ''}  speed-up simd, plain`);
  for (const [name, key, skSec, target] of rows) {
    const [a, b] = [times.simd[key], times.plain[key]];
    const vs = skSec ? `${fmt(skSec * 1000).padStart(9)}         ${x(skSec, a).padStart(6)} ${x(skSec, b).padStart(6)}` : '        -';
    const goal = skSec && target ? `  (target ${target}x: ${skSec * 1000 / a >= target ? 'met' : `MISSED, ${(a / (skSec * 1000 / target)).toFixed(1)}x too slow`})` : '';
    console.log(`   ${name.padEnd(40)} ${fmt(a).padStart(8)} ${fmt(b).padStart(8)} ${vs}${goal}`);
  }
  const ms = (t) => `${(t.perCall / SLICES).toFixed(2)} ms, radon ${(t.radonCalls / SLICES).toFixed(1)} ms`;
  console.log(`   per call: iradon simd ${ms(times.simd)}; plain ${ms(times.plain)}${sk ? `; scikit-image ${(sk.seconds * 1000 / SLICES).toFixed(1)} ms, ${(sk.radon_seconds * 1000 / SLICES).toFixed(1)} ms` : ''}`);
  if (sk?.cpu_seconds) {
    const cpu = (t) => `${(t.perCallCpu / SLICES).toFixed(2)} ms (${x(sk.cpu_seconds, t.perCallCpu)})`;
    console.log(`   processor time per iradon call, one thread: simd ${cpu(times.simd)}, plain ${cpu(times.plain)}, scikit-image ${(sk.cpu_seconds * 1000 / SLICES).toFixed(1)} ms`);
  }
  if (!sk) console.log('   scikit-image not available (pip install scikit-image to compare)');
  // The same values as scikit-image: the centre pixel summed over the slices, and the sinograms' sum.
  for (const t of [times.simd, times.plain]) {
    console.log(`   check (${t.build}): iradon centre sum ${t.checksum.toFixed(6)}${sk ? ` (scikit-image ${sk.checksum})` : ''}, iradonStack ${t.stackChecksum.toFixed(4)}, radon sum ${t.radonChecksum.toFixed(3)}${sk ? ` (scikit-image ${sk.radon_checksum})` : ''}`);
  }
}

if (args.has('--lib-times')) {
  console.log(JSON.stringify(await libTimes()));
  process.exit(0);
}

try {
  if (!args.has('--fbp-only')) cliRun();
  await fbpRun();
  if (existsSync(join(root, 'bench/browser.mjs')) && !args.has('--no-browser')) {
    const r = spawnSync(process.execPath, [join(root, 'bench/browser.mjs')], { stdio: 'inherit', cwd: root });
    if (r.status !== 0) console.log('   (browser benchmark failed)');
  }
} catch (e) {
  console.error(`bench: ${e.message}`);
  process.exit(1);
}
