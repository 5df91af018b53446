#!/usr/bin/env node
// Set-up for a fresh machine, then (with --build) the build. Installs only
// what is missing: the wasm32 target, the wasm-bindgen CLI at exactly the
// version of the wasm-bindgen crate, npm packages (binaryen's wasm-opt among
// them), and (with --test-tools) wasm-pack and Chromium for the tests. Only
// Node built-ins here: this runs before node_modules exists.
import { spawnSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { existsSync, readFileSync, statSync, mkdirSync, copyFileSync, renameSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const args = new Set(process.argv.slice(2));
const quiet = args.has('--quiet');
const log = (msg) => { if (!quiet) process.stderr.write(`setup: ${msg}\n`); };

function run(cmd, argv, opts = {}) {
  const r = spawnSync(cmd, argv, { cwd: root, stdio: quiet ? ['ignore', 'ignore', 'inherit'] : 'inherit', ...opts });
  if (r.error) throw new Error(`${cmd} could not be started (${r.error.message})`);
  if (r.status !== 0) throw new Error(`${cmd} ${argv.join(' ')} failed with exit code ${r.status}`);
}
function output(cmd, argv) {
  const r = spawnSync(cmd, argv, { cwd: root, encoding: 'utf8' });
  return r.status === 0 ? r.stdout : null;
}

// The wasm-bindgen crate is pinned with `=` in wasm-core/Cargo.toml; the CLI
// must be the same version or the generated glue does not match.
function bindgenVersion() {
  const toml = readFileSync(join(root, 'wasm-core/Cargo.toml'), 'utf8');
  const m = toml.match(/wasm-bindgen\s*=\s*"=([0-9.]+)"/);
  if (!m) throw new Error('wasm-core/Cargo.toml must pin wasm-bindgen with "=x.y.z"');
  return m[1];
}

function ensureRust() {
  if (output('cargo', ['--version']) === null) {
    throw new Error('Rust is not installed: install it with rustup (https://rustup.rs), then run this again');
  }
  const targets = output('rustup', ['target', 'list', '--installed']) ?? '';
  if (!targets.split('\n').includes('wasm32-unknown-unknown')) {
    log('adding the wasm32-unknown-unknown target');
    run('rustup', ['target', 'add', 'wasm32-unknown-unknown']);
  }
  const want = bindgenVersion();
  const have = (output('wasm-bindgen', ['--version']) ?? '').trim().split(/\s+/)[1];
  if (have !== want) {
    log(`installing wasm-bindgen-cli ${want} (found ${have ?? 'none'}; takes several minutes once)`);
    // Not --locked: the crates index served here can lag a locked dependency.
    run('cargo', ['install', 'wasm-bindgen-cli', '--version', `=${want}`, '--force']);
  }
}

// wasm-pack runs the core's tests in WebAssembly (`wasm-pack test --node`).
// Any installed version will do; a missing one is built from source (there
// is no download of prebuilt binaries here). scripts/test.mjs runs it with
// `--mode no-install`, so it uses the pinned wasm-bindgen above and never
// downloads one.
const WASM_PACK = '0.15.1';
function ensureWasmPack() {
  if (output('wasm-pack', ['--version']) !== null) return;
  log(`installing wasm-pack ${WASM_PACK} (builds from source once, 4-8 minutes)`);
  run('cargo', ['install', 'wasm-pack', '--version', `=${WASM_PACK}`]);
}

function ensureNpm() {
  const lock = join(root, 'package-lock.json');
  const marker = join(root, 'node_modules/.package-lock.json');
  const stale = !existsSync(marker) || (existsSync(lock) && statSync(lock).mtimeMs > statSync(marker).mtimeMs + 1000);
  if (stale) {
    log('installing npm packages');
    run('npm', existsSync(lock) ? ['ci', '--no-audit', '--no-fund'] : ['install', '--no-audit', '--no-fund']);
  }
}

function ensureChromium() {
  if (existsSync('/usr/bin/chromium')) return;
  if (process.getuid?.() !== 0) {
    log('Chromium is missing and this is not root: browser tests will be skipped (apt-get install chromium)');
    return;
  }
  log('installing Chromium from Debian for the browser tests');
  run('apt-get', ['update', '-q']);
  run('apt-get', ['install', '-y', '-q', 'chromium'], { env: { ...process.env, DEBIAN_FRONTEND: 'noninteractive' } });
}

// Two builds of the core: with WebAssembly SIMD (simd128: the
// back-projection's hot loops, recon/src/radon/simd.rs, and whatever LLVM
// vectorises by itself; rustfft stays scalar, so both builds give the same
// bits) and a plain one for
// engines without it (Safari before 16.4, old Node). The page, the workers
// and Node choose at load time (web/core/simd.ts). The plain build has its
// own target directory, so neither build invalidates the other's cache.
// Both come from the same Rust, so wasm-bindgen's JavaScript glue must be
// the same for both: it is checked, and only the .wasm of the plain build is kept.
function buildWasm() {
  const wasmCore = join(root, 'wasm-core');
  const pkg = join(wasmCore, 'pkg');
  const builds = [
    { name: 'simd', flags: '-C target-feature=+simd128', targetDir: join(wasmCore, 'target'), out: pkg },
    { name: 'plain', flags: '', targetDir: join(wasmCore, 'target/plain'), out: join(wasmCore, 'target/plain/pkg') },
  ];
  for (const b of builds) {
    log(`building the WebAssembly core (${b.name})`);
    run('cargo', ['build', '--release', '--target', 'wasm32-unknown-unknown', '-p', 'tomolimb-bindings', '--target-dir', b.targetDir], {
      cwd: wasmCore,
      env: { ...process.env, RUSTFLAGS: b.flags },
    });
    const wasm = join(b.targetDir, 'wasm32-unknown-unknown/release/tomolimb_bindings.wasm');
    run('wasm-bindgen', ['--target', 'web', '--out-dir', b.out, wasm]);
  }
  const glue = (dir) => readFileSync(join(dir, 'tomolimb_bindings.js'), 'utf8');
  if (glue(builds[0].out) !== glue(builds[1].out)) {
    throw new Error("wasm-bindgen's glue differs between the SIMD and the plain build; the two .wasm cannot share it");
  }
  copyFileSync(join(builds[1].out, 'tomolimb_bindings_bg.wasm'), join(pkg, 'tomolimb_bindings_plain_bg.wasm'));
  optimiseWasm(join(pkg, 'tomolimb_bindings_bg.wasm'));
  optimiseWasm(join(pkg, 'tomolimb_bindings_plain_bg.wasm'));
  // Each module's target_features section lists what it uses: a plain build
  // with SIMD in it would fail to load exactly where it is needed, which no
  // test here (Node has SIMD) would notice.
  const uses = (f) => readFileSync(join(pkg, f)).includes('simd128');
  if (!uses('tomolimb_bindings_bg.wasm') || uses('tomolimb_bindings_plain_bg.wasm')) {
    throw new Error('the SIMD build must use simd128 and the plain build must not (see the modules\' target_features sections)');
  }
}

// wasm-opt -O3 (binaryen from npm; Debian's is older) on wasm-bindgen's
// output, as wasm-pack would do. The features come from the module's own
// target_features section. Optimising takes a minute or two on two cores,
// so the result is kept under target/wasm-opt/, by the input's hash.
function optimiseWasm(file) {
  const input = readFileSync(file);
  const hash = createHash('sha256').update(input).digest('hex').slice(0, 16);
  const cacheDir = join(root, 'wasm-core/target/wasm-opt');
  const cached = join(cacheDir, `${hash}.wasm`);
  if (!existsSync(cached)) {
    log('optimising the WebAssembly core with wasm-opt -O3 (binaryen)');
    mkdirSync(cacheDir, { recursive: true });
    const tmp = `${cached}.tmp`;
    run(process.execPath, [join(root, 'node_modules/binaryen/bin/wasm-opt'), file, '-O3', '-o', tmp]);
    renameSync(tmp, cached);
  }
  copyFileSync(cached, file);
  const output = readFileSync(file);
  const kb = (n) => `${(n / 1024).toFixed(0)} KiB`;
  const gz = (b) => gzipSync(b, { level: 9 }).length;
  log(`wasm-opt: ${kb(input.length)} -> ${kb(output.length)} (gzipped ${kb(gz(input))} -> ${kb(gz(output))})`);
}

function buildJs() {
  log('building the JavaScript library and command line');
  run(process.execPath, [join(root, 'scripts/build-lib.mjs')]);
}

// The web app: dist/ for hosting (service worker, manifest) and
// dist/tomolimb.html, the one-file edition (second build, everything inlined).
function buildApp() {
  log('building the web app (dist/ and dist/tomolimb.html)');
  const vite = join(root, 'node_modules/vite/bin/vite.js');
  run(process.execPath, [vite, 'build', '--logLevel', 'error']);
  run(process.execPath, [vite, 'build', '--mode', 'single', '--logLevel', 'error']);
}

try {
  ensureRust();
  ensureNpm();
  if (args.has('--test-tools')) {
    ensureWasmPack();
    ensureChromium();
  }
  if (args.has('--build')) {
    buildWasm();
    buildJs();
    buildApp();
  }
} catch (e) {
  process.stderr.write(`setup failed: ${e.message}\n`);
  process.exit(1);
}
