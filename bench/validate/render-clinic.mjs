#!/usr/bin/env node
// Renders the clinic photo sets of clinic-cases.mjs with tomolimb-render,
// one folder each, and says how long each took.
//   node bench/validate/render-clinic.mjs [--only name,name] [--out DIR]
// (default DIR: .tomolimb-cache/validate/clinic). Builds the tools first.
import { spawnSync } from 'node:child_process';
import { mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { CLINIC_CASES, clinicRenderArgs } from './clinic-cases.mjs';
import { bins, buildTools, cacheRoot } from './lib.mjs';

const argv = process.argv.slice(2);
const opt = (name) => {
  const i = argv.indexOf(name);
  return i >= 0 ? argv[i + 1] : undefined;
};
const only = opt('--only')?.split(',');
const out = opt('--out') ?? join(cacheRoot, 'clinic');
const cases = CLINIC_CASES.filter((c) => !only || only.includes(c.name));
if (only && cases.length !== only.length) {
  console.error(`render-clinic: unknown case in --only (the cases are ${CLINIC_CASES.map((c) => c.name).join(', ')})`);
  process.exit(2);
}
buildTools();
for (const c of cases) {
  const dir = join(out, c.name);
  rmSync(dir, { recursive: true, force: true });
  mkdirSync(dir, { recursive: true });
  const args = clinicRenderArgs(c);
  const t0 = performance.now();
  const r = spawnSync(bins.render, [...args, '--out', dir], { encoding: 'utf8' });
  const secs = (performance.now() - t0) / 1000;
  if (r.status !== 0) {
    console.error(`${c.name}: tomolimb-render failed: ${r.stderr.trim()}`);
    process.exit(1);
  }
  writeFileSync(join(dir, 'render-args.json'), JSON.stringify(args, null, 1) + '\n');
  console.log(`${c.name}: ${c.views} views in ${secs.toFixed(1)} s -> ${dir}`);
}
