#!/usr/bin/env node
// The clinic table's figures from the core alone, for working on the
// segmentation and the calibration without building the WebAssembly: each
// clinic set rendered by render-clinic.mjs is run through recon natively
// (testkit's clinic_run example: the two-pass segmentation, calibration and
// hull the command line runs) with the numbers the clinic table types (the
// tape errors and the rig profile of clinic.mjs). One line per set: volume
// and height error, the largest circumference and area errors over the
// levels (signed %). The same figures as `node bench/validate.mjs
// --clinic-only` to the hundredth, in a fraction of the time.
//   node bench/validate/render-clinic.mjs --out DIR      (once)
//   node bench/validate/clinic-native.mjs DIR [name ...]
// Environment as clinic_run's (DUMP, SLACK, SILS_FROM, ...: see
// wasm-core/testkit/examples/clinic_run.rs).
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { TAPE, rigFor } from './clinic.mjs';
import { root } from './lib.mjs';

const [dir, ...only] = process.argv.slice(2);
if (!dir || !existsSync(dir)) {
  console.error('usage: node bench/validate/clinic-native.mjs DIR [name ...] (DIR from render-clinic.mjs --out DIR)');
  process.exit(2);
}
const wasmCore = join(root, 'wasm-core');
const built = spawnSync('cargo', ['build', '--release', '-q', '-p', 'testkit', '--example', 'clinic_run'], { cwd: wasmCore, stdio: 'inherit' });
if (built.status !== 0) process.exit(1);
const targetDir = process.env.CARGO_TARGET_DIR ?? join(wasmCore, 'target');
const bin = join(targetDir, 'release/examples/clinic_run');

for (const name of (only.length ? only : readdirSync(dir)).sort()) {
  const truthFile = join(dir, name, 'truth.json');
  if (!existsSync(truthFile)) continue;
  const truth = JSON.parse(readFileSync(truthFile, 'utf8'));
  const cal = truth.calibration;
  const tape = TAPE[name] ?? { distance: 0, height: 0 };
  const rig = rigFor(truth);
  const args = [
    join(dir, name),
    `distance_mm=${Math.round(cal.distance_mm) + tape.distance}`,
    `camera_height_mm=${Math.round(cal.camera_height_mm) + tape.height}`,
    'direction="auto"',
  ];
  if (rig.turntable_diameter_mm) args.push(`turntable_diameter_mm=${rig.turntable_diameter_mm}`, `turntable_thickness_mm=${rig.turntable_thickness_mm}`);
  // A rig's focal length is for its photo size; the sets are rendered at it.
  else args.push(`focal_px=${rig.focal_px}`);
  const r = spawnSync(bin, args, { encoding: 'utf8' });
  const out = `${r.stderr}${r.stdout}`;
  const head = out.match(/^volume (\S+)\s+height (\S+)/m);
  let circ = 0;
  let area = 0;
  for (const m of out.matchAll(/^\s+\d+ mm: circ (\S+)%\s+area (\S+)%/gm)) {
    const [c, a] = [parseFloat(m[1]), parseFloat(m[2])];
    if (Math.abs(c) > Math.abs(circ)) circ = c;
    if (Math.abs(a) > Math.abs(area)) area = a;
  }
  const figures = head ? `${head[1].padStart(8)} ${head[2].padStart(8)}` : `failed: ${out.trim().split('\n').slice(-2).join(' | ')}`;
  console.log(`${name.padEnd(28)} volume, height ${figures}  circ ${circ.toFixed(2).padStart(7)}  area ${area.toFixed(2).padStart(7)}`);
}
