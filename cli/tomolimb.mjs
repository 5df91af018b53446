#!/usr/bin/env node
// `npm run --silent tomolimb -- ...`: runs the built command line, building
// it first if this checkout has not been set up yet.
import { existsSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const main = join(root, 'build/cli/main.js');
if (!existsSync(main)) {
  const r = spawnSync(process.execPath, [join(root, 'scripts/setup.mjs'), '--build', '--quiet'], { stdio: ['ignore', 'ignore', 'inherit'] });
  if (r.status !== 0) process.exit(1);
}
await import(pathToFileURL(main).href);
