#!/usr/bin/env node
// Bundles the TypeScript library and command line for Node with esbuild and
// places the .wasm beside each bundle (they load it relative to themselves).
import { build } from 'esbuild';
import { copyFileSync, mkdirSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
// Both builds of the core (SIMD and plain); web/core/wasm.ts picks one at load time.
const wasms = ['tomolimb_bindings_bg.wasm', 'tomolimb_bindings_plain_bg.wasm'];
const common = { bundle: true, format: 'esm', target: 'es2022', sourcemap: true, logLevel: 'warning' };

await build({ ...common, entryPoints: [join(root, 'web/core/index.ts')], outfile: join(root, 'build/lib/index.js'), platform: 'neutral', external: ['node:*'] });
await build({ ...common, entryPoints: [join(root, 'web/core/lib-worker.ts')], outfile: join(root, 'build/lib/worker.js'), platform: 'neutral', external: ['node:*'] });
await build({ ...common, entryPoints: [join(root, 'cli/main.ts')], outfile: join(root, 'build/cli/main.js'), platform: 'node' });
await build({ ...common, entryPoints: [join(root, 'cli/core-worker.ts')], outfile: join(root, 'build/cli/core-worker.js'), platform: 'node' });
for (const dir of ['build/lib', 'build/cli']) {
  mkdirSync(join(root, dir), { recursive: true });
  for (const w of wasms) copyFileSync(join(root, 'wasm-core/pkg', w), join(root, dir, w));
}
// Type declarations for the package's `exports` entry.
const tsc = spawnSync(process.execPath, [join(root, 'node_modules/typescript/bin/tsc'), '-p', join(root, 'tsconfig.lib.json')], { stdio: 'inherit' });
if (tsc.status !== 0) process.exit(tsc.status ?? 1);
