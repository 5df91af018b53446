#!/usr/bin/env node
// Every suite, in order: Rust natively, the same core's tests in WebAssembly
// under Node, the TypeScript typecheck and lint, Vitest (TypeScript units
// and the command line end to end), and the browser tests in headless
// Chromium (which fail, not skip, when Chromium is missing and CI=true).
import { spawnSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const wasmCore = join(root, 'wasm-core');
let failed = [];

function step(name, cmd, args, opts = {}) {
  process.stderr.write(`\n=== ${name}\n`);
  const r = spawnSync(cmd, args, { stdio: 'inherit', cwd: root, ...opts, env: { ...process.env, ...(opts.env ?? {}) } });
  if (r.status !== 0) failed.push(name);
}

step('cargo test (native)', 'cargo', ['test', '--workspace'], { cwd: wasmCore });
// The core's numeric oracles and unit tests again, compiled to WebAssembly
// and run in Node, plus the bindings' boundary tests.
const wasmTests = ['--lib', '--test', 'fbp_filter_dft', '--test', 'fbp_plan', '--test', 'fbp_skimage_properties', '--test', 'mesh_solid'];
const wasmEnv = { CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER: 'wasm-bindgen-test-runner', RUSTFLAGS: '-C target-feature=+simd128' };
step('cargo test recon (wasm32 in Node)', 'cargo', ['test', '--target', 'wasm32-unknown-unknown', '-p', 'recon', ...wasmTests], { cwd: wasmCore, env: wasmEnv });
step('cargo test bindings (wasm32 in Node)', 'cargo', ['test', '--target', 'wasm32-unknown-unknown', '-p', 'tomolimb-bindings'], { cwd: wasmCore, env: wasmEnv });
// The renderer the command-line tests make their photos with.
step('build tomolimb-render', 'cargo', ['build', '--release', '-q', '-p', 'testkit', '--bin', 'tomolimb-render'], { cwd: wasmCore });
step('typecheck (tsc)', process.execPath, [join(root, 'node_modules/typescript/bin/tsc'), '-p', join(root, 'tsconfig.json')]);
step('lint (eslint, typescript-eslint)', process.execPath, [join(root, 'node_modules/eslint/bin/eslint.js'), '.']);
step('vitest', process.execPath, [join(root, 'node_modules/vitest/vitest.mjs'), 'run']);
step('browser tests', process.execPath, [join(root, 'tests/e2e/run.mjs')]);
if (failed.length) {
  process.stderr.write(`\nFAILED: ${failed.join(', ')}\n`);
  process.exit(1);
}
process.stderr.write('\nall suites passed\n');
