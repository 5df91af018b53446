#!/usr/bin/env node
// Drop-to-model time in headless Chromium: 36 photos of 12 megapixels
// (4000 x 3000, rendered once with tomolimb-render into a temporary folder),
// given to the app's photo input, built at once; prints the total and the
// time of each stage. Figures only: nothing is asserted.
//   node bench/browser.mjs [--runs N] [--keep]
import { chromium } from 'playwright-core';
import { spawnSync } from 'node:child_process';
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { tmpdir, cpus } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from '../scripts/serve.mjs';
import { openlimb } from './validate/lib.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const argv = process.argv.slice(2);
const runs = Number(argv[argv.indexOf('--runs') + 1] || 0) || 2;
const dir = join(tmpdir(), 'tomolimb-bench-12mp');
const CAL = { distance: 750, height: 122.6 };

if (!existsSync(join(root, 'dist/index.html'))) {
  console.error('bench: dist/ is missing: run npm run build first');
  process.exit(1);
}
if (!existsSync(join(dir, 'view_035.jpg'))) {
  console.error(`bench: rendering 36 photos of 4000 x 3000 into ${dir} (once)…`);
  const r = spawnSync('cargo', ['run', '--release', '-q', '-p', 'testkit', '--bin', 'tomolimb-render', '--',
    '--stl', join(openlimb, 'Mean_Skin_Shape.stl'), '--scale-mm', '381',
    '--views', '36', '--distance-mm', String(CAL.distance), '--focal-35mm', '28', '--width', '4000', '--height', '3000',
    '--camera-height-mm', String(CAL.height), '--levels-mm', '20,40,60,80,100,120,140,160,180,200,220,240', '--quality', '90', '--out', dir],
    { cwd: join(root, 'wasm-core'), stdio: 'inherit' });
  if (r.status !== 0) process.exit(1);
}
const photos = readdirSync(dir).filter((f) => f.endsWith('.jpg')).sort().map((f) => join(dir, f));
const mb = photos.reduce((s, f) => s + statSync(f).size, 0) / 1e6;
const truth = JSON.parse(readFileSync(join(dir, 'truth.json'), 'utf8'));

const { server, url } = await serve(join(root, 'dist'));
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--no-first-run', '--enable-unsafe-swiftshader'],
});
console.log(`browser bench: Chromium ${browser.version()}, ${cpus().length} cores, ${photos.length} photos of 4000 x 3000 (${mb.toFixed(1)} MB of JPEG)`);
const page = await browser.newPage({ viewport: { width: 1366, height: 768 } });
await page.addInitScript(() => {
  window.__long = [];
  new PerformanceObserver((l) => { for (const e of l.getEntries()) window.__long.push([e.startTime, e.duration]); }).observe({ type: 'longtask', buffered: true });
});
await page.goto(url);
await page.fill('[data-testid=distance-mm]', String(CAL.distance));
await page.fill('[data-testid=camera-height-mm]', String(CAL.height));
await page.fill('[data-testid=levels-mm]', '');

for (let run = 1; run <= runs; run++) {
  // Drop (the photo input) to finished model: the build starts at once.
  const t0 = await page.evaluate(() => performance.now());
  await page.setInputFiles('[data-testid=photos]', photos);
  await page.waitForFunction((n) => document.querySelectorAll('#photo-list li').length === n, photos.length);
  await page.click('[data-testid=reconstruct]');
  await page.waitForSelector('[data-testid=status][data-state=done], [data-testid=status][data-state=error]', { timeout: 600_000 });
  const t1 = await page.evaluate(() => performance.getEntriesByType('mark').filter((m) => /^tomolimb:(done|error)$/.test(m.name)).pop()?.startTime ?? performance.now());
  const state = await page.getAttribute('[data-testid=status]', 'data-state');
  if (state !== 'done') {
    console.log(`run ${run}: ${await page.textContent('[data-testid=status]')}`);
    break;
  }
  const r = await page.evaluate(() => window.tomolimb.report);
  const worst = await page.evaluate(([a, b]) => Math.max(0, ...window.__long.filter(([s, d]) => s + d > a && s < b).map((x) => x[1])), [t0, t1]);
  const t = r.timings_ms;
  if (process.env.BENCH_DEBUG) {
    console.log(await page.evaluate(([a]) => JSON.stringify({ long: window.__long.filter(([s]) => s > a - 1000).map(([s, d]) => [Math.round(s - a), Math.round(d)]), measures: performance.getEntriesByType('measure').filter((m) => m.startTime > a).map((m) => [m.name, Math.round(m.startTime - a), Math.round(m.duration)]), marks: performance.getEntriesByType('mark').filter((m) => m.startTime > a).map((m) => [m.name, Math.round(m.startTime - a)]).filter((m, i, all) => i === 0 || m[0] !== all[i - 1][0]) }), [t0]));
  }
  const s = (ms) => `${(ms / 1000).toFixed(2)} s`;
  const inner = Object.entries(t).filter(([k]) => !['read', 'decode_segment', 'decode_segment_cpu', 'reconstruct_total', 'total'].includes(k)).map(([k, v]) => `${k} ${s(v)}`).join(', ');
  console.log(`run ${run}: drop to model ${s(t1 - t0)} (build ${s(t.total)}): read headers ${s(t.read)}, decode+segment ${s(t.decode_segment)} (${s(t.decode_segment_cpu)} of worker time), reconstruct+mesh+measure ${s(t.reconstruct_total)} [${inner}]`);
  console.log(`       working ${r.camera.working_width} x ${r.camera.working_height}, voxel ${r.voxel_mm.toFixed(2)} mm, volume ${r.volume_ml.toFixed(1)} ml (truth ${truth.volume_ml.toFixed(1)}), longest main-thread task while processing ${worst.toFixed(0)} ms`);
}
await browser.close();
server.close();
