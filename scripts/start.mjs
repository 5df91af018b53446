#!/usr/bin/env node
// npm start: serve the built app (dist/) on http://127.0.0.1:5173/ (or the
// PORT given). The set-up and build have run before this (package.json).
import { existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from './serve.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const dist = join(root, 'dist');
if (!existsSync(join(dist, 'index.html'))) {
  process.stderr.write('start: dist/ is missing: run npm run build first\n');
  process.exit(1);
}
const port = Number(process.env.PORT ?? 5173);
const { url } = await serve(dist, { port });
process.stdout.write(`tomolimb is running at ${url}\n(the one-file edition is ${join(dist, 'tomolimb.html')}; press Ctrl+C to stop)\n`);
