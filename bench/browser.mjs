#!/usr/bin/env node
// Drop-to-model time and peak memory in headless Chromium, on three photo
// sets rendered once with tomolimb-render into the temporary folder: 36
// photos of 12 megapixels (4000 x 3000), 36 of 24 megapixels (6000 x 4000)
// and 72 of 12 megapixels. Each set is given to the app's photo input and
// built at once; printed per run: the total, the time of each stage, and
// the peak memory of the page and its workers, each beside its target.
// Figures only: nothing is asserted.
//   node bench/browser.mjs [--runs N] [--sets 12mp,24mp,72x12mp] [--dist DIR]
// --dist serves another build (a baseline, e.g. the main checkout's dist/)
// so that two builds can be compared on a shared machine in one session.
import { chromium } from 'playwright-core';
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync, readdirSync, statSync } from 'node:fs';
import { tmpdir, cpus, loadavg } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from '../scripts/serve.mjs';
import { openlimb } from './validate/lib.mjs';
import { memorySampler } from './memory.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const argv = process.argv.slice(2);
const arg = (name) => (argv.includes(name) ? argv[argv.indexOf(name) + 1] : undefined);
const CAL = { distance: 750, height: 122.6 };
/** Targets of issue 11: drop to model for the 12 MP set; memory for every set. */
const TARGET_MS = 2000;
const TARGET_MB = 600;
const SETS = {
  '12mp': { width: 4000, height: 3000, views: 36, dir: 'tomolimb-bench-12mp', runs: 2, timed: true },
  '24mp': { width: 6000, height: 4000, views: 36, dir: 'tomolimb-bench-24mp', runs: 1 },
  '72x12mp': { width: 4000, height: 3000, views: 72, dir: 'tomolimb-bench-12mp-72', runs: 1 },
};
const chosen = (arg('--sets') ?? Object.keys(SETS).join(',')).split(',');
const runsArg = Number(arg('--runs') || 0);
const dist = resolve(arg('--dist') ?? join(root, 'dist'));

if (!existsSync(join(dist, 'index.html'))) {
  console.error(`bench: ${dist} has no index.html: run npm run build first`);
  process.exit(1);
}
for (const name of chosen) {
  if (!SETS[name]) {
    console.error(`bench: no photo set ${name} (there are ${Object.keys(SETS).join(', ')})`);
    process.exit(2);
  }
}

/** The set's photos, rendered into the temporary folder the first time. */
function photoSet(set) {
  const dir = join(tmpdir(), set.dir);
  const last = `view_${String(set.views - 1).padStart(3, '0')}.jpg`;
  if (!existsSync(join(dir, last)) || !existsSync(join(dir, 'truth.json'))) {
    console.error(`bench: rendering ${set.views} photos of ${set.width} x ${set.height} into ${dir} (once)…`);
    const r = spawnSync('cargo', ['run', '--release', '-q', '-p', 'testkit', '--bin', 'tomolimb-render', '--',
      '--stl', join(openlimb, 'Mean_Skin_Shape.stl'), '--scale-mm', '381',
      '--views', String(set.views), '--distance-mm', String(CAL.distance), '--focal-35mm', '28', '--width', String(set.width), '--height', String(set.height),
      '--camera-height-mm', String(CAL.height), '--levels-mm', '20,40,60,80,100,120,140,160,180,200,220,240', '--quality', '90', '--out', dir],
      { cwd: join(root, 'wasm-core'), stdio: 'inherit' });
    if (r.status !== 0) process.exit(1);
  }
  const photos = readdirSync(dir).filter((f) => f.endsWith('.jpg')).sort().map((f) => join(dir, f));
  return { photos, mb: photos.reduce((s, f) => s + statSync(f).size, 0) / 1e6, truth: JSON.parse(readFileSync(join(dir, 'truth.json'), 'utf8')) };
}

const s = (ms) => `${(ms / 1000).toFixed(2)} s`;
const load = () => loadavg().map((l) => l.toFixed(1)).join(' ');
const { server, url } = await serve(dist);
console.log(`browser bench: ${cpus().length} cores, load ${load()}, serving ${dist}`);
console.log(`memory: proportional set size (PSS, /proc/PID/smaps_rollup) of Chromium's renderer processes, sampled every 100 ms; the page and its workers (threads of the renderer) live there. The whole browser (every Chromium process) beside it.`);

for (const name of chosen) {
  const set = SETS[name];
  const { photos, mb, truth } = photoSet(set);
  // A browser per set: a set's peak is its own, not the one before's.
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--no-first-run', '--enable-unsafe-swiftshader'],
  });
  console.log(`\n${name}: Chromium ${browser.version()}, ${photos.length} photos of ${set.width} x ${set.height} (${mb.toFixed(1)} MB of JPEG)`);
  const page = await browser.newPage({ viewport: { width: 1366, height: 768 } });
  await page.addInitScript(() => {
    window.__long = [];
    new PerformanceObserver((l) => { for (const e of l.getEntries()) window.__long.push([e.startTime, e.duration]); }).observe({ type: 'longtask', buffered: true });
  });
  await page.goto(url);
  await page.fill('[data-testid=distance-mm]', String(CAL.distance));
  await page.fill('[data-testid=camera-height-mm]', String(CAL.height));
  await page.fill('[data-testid=levels-mm]', '');
  const memory = memorySampler(process.pid, 100);
  const idle = await memory.now();
  console.log(`  page loaded: renderer ${idle.renderer.toFixed(0)} MB, whole browser ${idle.all.toFixed(0)} MB`);

  const runs = runsArg || set.runs;
  for (let run = 1; run <= runs; run++) {
    memory.reset();
    const loadBefore = load();
    // Drop (the photo input) to finished model: the build starts at once.
    const t0 = await page.evaluate(() => performance.now());
    await page.setInputFiles('[data-testid=photos]', photos);
    await page.waitForFunction((n) => document.querySelectorAll('#photo-list li').length === n, photos.length, { timeout: 120_000 });
    await page.click('[data-testid=reconstruct]');
    let state;
    try {
      await page.waitForSelector('[data-testid=status][data-state=done], [data-testid=status][data-state=error]', { timeout: 900_000 });
      state = await page.getAttribute('[data-testid=status]', 'data-state');
    } catch (e) {
      state = `crash (${e.message.split('\n')[0]})`;
    }
    const peak = memory.peak();
    const mem = `peak memory: page and workers ${peak.renderer.toFixed(0)} MB (target < ${TARGET_MB}: ${peak.renderer < TARGET_MB ? 'met' : `${(peak.renderer - TARGET_MB).toFixed(0)} MB over`}; RSS ${peak.rendererRss.toFixed(0)} MB), whole browser ${peak.all.toFixed(0)} MB`;
    if (state !== 'done') {
      const status = state.startsWith('crash') ? '' : await page.textContent('[data-testid=status]');
      console.log(`  run ${run}: ${state} ${status}\n         ${mem}`);
      break;
    }
    const t1 = await page.evaluate(() => performance.getEntriesByType('mark').filter((m) => /^tomolimb:(done|error)$/.test(m.name)).pop()?.startTime ?? performance.now());
    const r = await page.evaluate(() => window.tomolimb.report);
    const worst = await page.evaluate(([a, b]) => Math.max(0, ...window.__long.filter(([st, d]) => st + d > a && st < b).map((x) => x[1])), [t0, t1]);
    const t = r.timings_ms;
    if (process.env.BENCH_DEBUG) {
      console.log(await page.evaluate(([a]) => JSON.stringify({ long: window.__long.filter(([st]) => st > a - 1000).map(([st, d]) => [Math.round(st - a), Math.round(d)]), measures: performance.getEntriesByType('measure').filter((m) => m.startTime > a).map((m) => [m.name, Math.round(m.startTime - a), Math.round(m.duration)]), marks: performance.getEntriesByType('mark').filter((m) => m.startTime > a).map((m) => [m.name, Math.round(m.startTime - a)]).filter((m, i, all) => i === 0 || m[0] !== all[i - 1][0]) }), [t0]));
    }
    const total = t1 - t0;
    const target = set.timed ? ` (target < ${s(TARGET_MS)}: ${total < TARGET_MS ? 'met' : `${s(total - TARGET_MS)} over`})` : ' (target: no crash: met)';
    const inner = Object.entries(t).filter(([k]) => !['read', 'decode_segment', 'decode_segment_cpu', 'learn_background', 'segment_on_background', 'reconstruct_total', 'total'].includes(k)).map(([k, v]) => `${k} ${s(v)}`).join(', ');
    console.log(`  run ${run}: drop to model ${s(total)}${target}, load ${loadBefore}`);
    console.log(`         stages: read headers ${s(t.read)}, decode+segment ${s(t.decode_segment)}, learn background ${s(t.learn_background ?? 0)}, decode+segment on it ${s(t.segment_on_background ?? 0)} (${s(t.decode_segment_cpu)} of worker time in both), reconstruct+mesh+measure ${s(t.reconstruct_total)} [${inner}]; build ${s(t.total)}`);
    console.log(`         ${mem}`);
    console.log(`         working ${r.camera.working_width} x ${r.camera.working_height}, voxel ${r.voxel_mm.toFixed(2)} mm, volume ${r.volume_ml.toFixed(1)} ml (truth ${truth.volume_ml.toFixed(1)}), longest main-thread task while processing ${worst.toFixed(0)} ms`);
  }
  memory.stop();
  await browser.close();
}
server.close();
