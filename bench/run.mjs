#!/usr/bin/env node
// `npm run bench`: figures, not pass/fail.
//  1. The command line on 36 photos of 12 megapixels (the OpenLimbTT mean
//     limb rendered by tomolimb-render): per-stage times, total, peak memory.
//  2. The thesis-size FBP stack (232 slices, 309 detectors, 36 views over
//     360 degrees) in tomolimb's WebAssembly core, next to scikit-image's
//     iradon on the same stack in the same run when Python has scikit-image.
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

async function fbpRun() {
  const lib = await import(pathToFileURL(join(root, 'build/lib/index.js')).href);
  const core = await lib.loadWasm();
  const { SLICES, N, sinos, thetas } = thesisStack();
  core.iradonStack(sinos.subarray(0, N * thetas.length), 1, N, thetas, 'ramp', 'linear', true, 0); // warm up
  const times = [];
  let out;
  for (let i = 0; i < 3; i++) {
    const t0 = performance.now();
    out = core.iradonStack(sinos, SLICES, N, thetas, 'ramp', 'linear', true, 0);
    times.push(performance.now() - t0);
  }
  const best1 = Math.min(...times);
  // The app and the command line split slices over plain workers: two here.
  const { Worker } = await import('node:worker_threads');
  const workers = [0, 1].map(() => new Worker(join(root, 'bench/fbp-worker.mjs'), { workerData: { lib: join(root, 'build/lib/index.js') } }));
  const per = N * thetas.length;
  const half = Math.ceil(SLICES / 2);
  const runSplit = () => {
    const t0 = performance.now();
    return Promise.all(workers.map((w, i) => new Promise((resolve) => {
      const from = i * half, to = Math.min(SLICES, from + half);
      w.once('message', resolve);
      w.postMessage({ sinos: sinos.slice(from * per, to * per), slices: to - from, n: N, thetas });
    }))).then(() => performance.now() - t0);
  };
  await runSplit(); // warm up
  const split = [];
  for (let i = 0; i < 3; i++) split.push(await runSplit());
  await Promise.all(workers.map((w) => w.terminate()));
  const best = Math.min(...split);
  console.log('\n2. Thesis-size FBP stack: 232 slices x 309 detectors x 36 views over 360 degrees (ramp, linear, circle)');
  console.log(`   tomolimb, WebAssembly, one thread (best of 3)     ${fmt(best1)}`);
  console.log(`   tomolimb, WebAssembly, two workers (best of 3)    ${fmt(best)}`);
  let checksum = 0;
  for (let i = 0; i < out.length; i++) checksum += out[i];
  const py = spawnSync('python3', [join(root, 'bench/skimage_fbp.py')], { encoding: 'utf8' });
  if (py.status === 0) {
    const sk = JSON.parse(py.stdout.trim().split('\n').pop());
    console.log(`   scikit-image ${sk.skimage ?? ''} iradon loop (same run)        ${fmt(sk.seconds * 1000)}`);
    console.log(`   speed-up ${(sk.seconds * 1000 / best1).toFixed(1)}x on one thread, ${(sk.seconds * 1000 / best).toFixed(1)}x with two workers (target 20x)`);
  } else {
    console.log('   scikit-image not available (pip install scikit-image to compare)');
  }
  console.log(`   checksum of the stack ${(checksum / out.length).toExponential(6)}`);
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
