#!/usr/bin/env node
// Every suite, in order: the Rust format and lints, Rust natively, the
// core's and the bindings' tests again in WebAssembly under Node
// (wasm-pack, the SIMD build), the radon tests on the plain build, the
// offline wasm-pack build, the TypeScript typecheck and
// lint, Vitest (TypeScript units and the command line end to end), and the
// browser tests in headless Chromium (which fail, not skip, when Chromium is
// missing and CI=true).
import { spawnSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const wasmCore = join(root, 'wasm-core');
let failed = [];

function step(name, cmd, args, opts = {}) {
  process.stderr.write(`\n=== ${name}\n`);
  const r = spawnSync(cmd, args, { stdio: 'inherit', cwd: root, ...opts, env: { ...process.env, ...(opts.env ?? {}) } });
  if (r.error) process.stderr.write(`${cmd} could not be started (${r.error.message})\n`);
  if (r.status !== 0) failed.push(name);
}

step('rustfmt (cargo fmt --all --check)', 'cargo', ['fmt', '--all', '--check'], { cwd: wasmCore });
step('clippy (cargo clippy --workspace --all-targets -- -D warnings)', 'cargo', ['clippy', '--workspace', '--all-targets', '-q', '--', '-D', 'warnings'], { cwd: wasmCore });
step('cargo test (native)', 'cargo', ['test', '--workspace'], { cwd: wasmCore });
// The same core's unit and integration tests, and the bindings' boundary
// tests, compiled to WebAssembly and run in Node. wasm-pack uses the
// wasm-bindgen on PATH when its version is the one Cargo.lock pins (set-up
// installs exactly that one); --mode no-install makes anything else an
// error instead of a download.
const wasmEnv = { RUSTFLAGS: '-C target-feature=+simd128' };
step('wasm-pack test --node recon (the core in WebAssembly)', 'wasm-pack', ['test', '--node', '--mode', 'no-install', 'recon'], { cwd: wasmCore, env: wasmEnv });
step('wasm-pack test --node bindings (the boundary in WebAssembly)', 'wasm-pack', ['test', '--node', '--mode', 'no-install', 'bindings'], { cwd: wasmCore, env: wasmEnv });
// The plain build (no simd128; engines without WebAssembly SIMD load it):
// the tests of the loops that have a SIMD version, compiled without it in
// its own target directory (so neither build invalidates the other's
// cache). Only these two test files: the whole core twice more would add
// about ten minutes; set-up builds the plain .wasm itself, and vitest's
// wasm-builds test holds the two builds to the same bits.
step('cargo test wasm32 plain (no simd128: fbp_plan, fbp_exact)', 'cargo', ['test', '--target', 'wasm32-unknown-unknown', '--target-dir', join(wasmCore, 'target/plain'), '-p', 'recon', '--test', 'fbp_plan', '--test', 'fbp_exact'], {
  cwd: wasmCore,
  env: { RUSTFLAGS: '', CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER: 'wasm-bindgen-test-runner', WASM_BINDGEN_TEST_ONLY_NODE: '1' },
});
// wasm-pack's own build of the bindings, offline, beside set-up's (which
// runs cargo, wasm-bindgen and wasm-opt itself to print the sizes); no
// wasm-opt here, the release build is set-up's and is reused.
step('wasm-pack build bindings (offline, no wasm-opt)', 'wasm-pack', ['build', '--mode', 'no-install', '--no-opt', '--no-pack', '--target', 'web', '--out-dir', join(wasmCore, 'target/wasm-pack-pkg'), 'bindings'], { cwd: wasmCore, env: wasmEnv });
// The renderer the command-line tests make their photos with.
step('build tomolimb-render', 'cargo', ['build', '--release', '-q', '-p', 'testkit', '--bin', 'tomolimb-render'], { cwd: wasmCore });
step('typecheck (tsc)', process.execPath, [join(root, 'node_modules/typescript/bin/tsc'), '-p', join(root, 'tsconfig.json')]);
step('lint (eslint, typescript-eslint)', process.execPath, [join(root, 'node_modules/eslint/bin/eslint.js'), '.']);
step('vitest', process.execPath, [join(root, 'node_modules/vitest/vitest.mjs'), 'run']);
// The library's scikit-image oracles again on the plain build.
step('vitest library on the plain build (TOMOLIMB_WASM=plain)', process.execPath, [join(root, 'node_modules/vitest/vitest.mjs'), 'run', 'tests/cli/library.test.ts'], { env: { TOMOLIMB_WASM: 'plain' } });
step('browser tests', process.execPath, [join(root, 'tests/e2e/run.mjs')]);
if (failed.length) {
  process.stderr.write(`\nFAILED: ${failed.join(', ')}\n`);
  process.exit(1);
}
process.stderr.write('\nall suites passed\n');
