#!/usr/bin/env node
// Browser tests in headless Chromium (Debian's /usr/bin/chromium, driven by
// playwright-core) against the built app: dist/ served on 127.0.0.1 and
// dist/tomolimb.html opened from file://. Prints "N passed, M failed" and
// exits non-zero on failure.
import { chromium } from 'playwright-core';
import { spawnSync } from 'node:child_process';
import { cpSync, existsSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { serve } from '../../scripts/serve.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '../..');
const dist = join(root, 'dist');
const sampleDir = join(root, 'web/public/sample');
const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';
const shots = process.env.E2E_SHOTS; // a folder for screenshots, if set

if (!existsSync(CHROMIUM)) {
  // On a developer's machine without root the browser tests may be skipped;
  // in CI a missing browser must not pass as a green run.
  if (process.env.CI === 'true') {
    console.log(`browser tests: ${CHROMIUM} is missing, and CI=true does not skip them (npm test installs Debian's chromium when run as root)`);
    console.log('0 passed, 1 failed');
    process.exit(1);
  }
  console.log(`browser tests skipped: ${CHROMIUM} is missing (npm test installs it when run as root; with CI=true this fails)`);
  process.exit(0);
}
for (const f of [join(dist, 'index.html'), join(dist, 'tomolimb.html'), join(sampleDir, 'sample.json')]) {
  if (!existsSync(f)) {
    console.log(`browser tests: ${f} is missing (run npm run build; the sample lives in web/public/sample)`);
    console.log('0 passed, 1 failed');
    process.exit(1);
  }
}

const sample = JSON.parse(readFileSync(join(sampleDir, 'sample.json'), 'utf8'));
const photoFiles = readdirSync(sampleDir).filter((f) => /\.jpe?g$/i.test(f)).sort().map((f) => join(sampleDir, f));
const cal = sample.calibration;
const truth = sample.truth;
const levels = truth.levels.map((l) => l.height_mm);

// ---- a tiny runner --------------------------------------------------------------
const results = [];
const only = process.env.E2E_ONLY ? new RegExp(process.env.E2E_ONLY) : null;
async function test(name, fn) {
  if (only && !only.test(name)) return;
  const t0 = Date.now();
  try {
    await fn();
    results.push({ name, ok: true });
    console.log(`  ok   ${name} (${((Date.now() - t0) / 1000).toFixed(1)} s)`);
  } catch (e) {
    results.push({ name, ok: false });
    console.log(`  FAIL ${name}: ${e?.message ?? e}`);
  }
}
function check(cond, msg) {
  if (!cond) throw new Error(msg);
}
const rel = (a, b) => a / b - 1;
const pct = (x) => `${(x * 100).toFixed(2)}%`;

// ---- the browser, the server, counting requests ---------------------------------
// The hosted tests run on a copy of dist/ so the update test can change sw.js.
const served = mkdtempSync(join(tmpdir(), 'tomolimb-e2e-'));
cpSync(dist, served, { recursive: true });
const { server, url } = await serve(served);
const origin = new URL(url).origin;
const chromiumArgs = ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--no-first-run', '--enable-unsafe-swiftshader'];
const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: chromiumArgs });
const foreign = [];
function watch(context) {
  context.on('request', (r) => {
    const u = r.url();
    if (u.startsWith('blob:') || u.startsWith('data:') || u.startsWith('file:')) return;
    if (new URL(u).origin !== origin) foreign.push(u);
  });
}
const errorsSeen = [];
function watchPage(page) {
  page.on('pageerror', (e) => errorsSeen.push(e.message));
  page.on('console', (m) => {
    if (m.type() === 'error') errorsSeen.push(m.text());
  });
}

// Long tasks on the main thread, from the page's start.
const LONGTASKS = `
  window.__long = [];
  new PerformanceObserver((l) => { for (const e of l.getEntries()) window.__long.push([e.startTime, e.duration]); }).observe({ type: 'longtask', buffered: true });
`;

async function fillCalibration(page, withFocal = true) {
  await page.fill('[data-testid=distance-mm]', String(cal.distance_mm));
  await page.fill('[data-testid=camera-height-mm]', String(cal.camera_height_mm));
  if (withFocal) await page.fill('[data-testid=focal-px]', String(cal.focal_px));
  await page.fill('[data-testid=levels-mm]', levels.join(','));
}

async function buildAndWait(page, timeout = 180_000) {
  const t0 = await page.evaluate(() => performance.now());
  await page.click('[data-testid=reconstruct]');
  // This build's end, not the last one's: a mark set after the click.
  await page.waitForFunction((since) => performance.getEntriesByType('mark').some((m) => /^tomolimb:(done|error)$/.test(m.name) && m.startTime >= since), t0, { timeout });
  const state = await page.getAttribute('[data-testid=status]', 'data-state');
  const text = await page.textContent('[data-testid=status]');
  // Processing ends when the status says so (the 3D view is drawn after).
  const t1 = await page.evaluate(() => performance.getEntriesByType('mark').filter((m) => /^tomolimb:(done|error)$/.test(m.name)).pop()?.startTime ?? performance.now());
  return { state, text, t0, t1 };
}

async function download(page, testid) {
  const [d] = await Promise.all([page.waitForEvent('download'), page.click(`[data-testid=${testid}]`)]);
  return readFileSync(await d.path());
}

function checkAccuracy(report) {
  const bad = [];
  const h = rel(report.height_mm, truth.height_mm);
  const v = rel(report.volume_ml, truth.volume_ml);
  if (Math.abs(h) > 0.01) bad.push(`height ${pct(h)}`);
  if (Math.abs(v) > 0.01) bad.push(`volume ${pct(v)}`);
  for (const t of truth.levels) {
    const l = report.levels.find((x) => Math.abs(x.height_mm - t.height_mm) < 1e-6);
    if (!l) {
      bad.push(`level ${t.height_mm} mm missing`);
      continue;
    }
    const c = rel(l.circumference_mm, t.circumference_mm);
    const a = rel(l.area_mm2, t.area_mm2);
    if (Math.abs(c) > 0.01) bad.push(`circumference at ${t.height_mm} mm ${pct(c)}`);
    if (Math.abs(a) > 0.02) bad.push(`area at ${t.height_mm} mm ${pct(a)}`);
  }
  check(bad.length === 0, `outside the accuracy targets (hull: 1% height, volume, circumference; 2% area): ${bad.join(', ')}`);
  return { h, v };
}

const { loadWasm } = await import(pathToFileURL(join(root, 'build/lib/index.js')).href);
const core = await loadWasm();

// ---- the tests --------------------------------------------------------------------
console.log(`browser tests: Chromium ${browser.version()}, app at ${url}, ${photoFiles.length} sample photos`);
const context = await browser.newContext({ viewport: { width: 1366, height: 768 }, acceptDownloads: true });
watch(context);
await context.addInitScript(LONGTASKS);
const page = await context.newPage();
watchPage(page);
let hostedReport = null;

await test('the page loads with every test hook and labelled controls', async () => {
  await page.goto(url);
  for (const id of ['photos', 'distance-mm', 'camera-height-mm', 'focal-px', 'levels-mm', 'reconstruct', 'status', 'download-stl', 'download-report', 'rig-select', 'import-rig', 'export-rig', 'rename-rig', 'delete-rig', 'rig-name', 'save-rig', 'camera-table', 'turn-chart', 'language', 'units', 'case-name', 'save-case', 'case-photos', 'cases-list', 'import-case', 'compare-file']) {
    check((await page.locator(`[data-testid=${id}]`).count()) === 1, `[data-testid=${id}] is missing`);
  }
  check((await page.getAttribute('[data-testid=photos]', 'multiple')) !== null, 'the photo input must take several files');
  const unlabelled = await page.evaluate(() =>
    [...document.querySelectorAll('input, select, button, textarea')]
      .filter((el) => !el.closest('[hidden]') && el.type !== 'hidden')
      .filter((el) => !(el.labels?.length || el.getAttribute('aria-label') || el.getAttribute('aria-labelledby') || (el.tagName === 'BUTTON' && el.textContent.trim())))
      .map((el) => el.id || el.outerHTML.slice(0, 60)),
  );
  check(unlabelled.length === 0, `controls without a label: ${unlabelled.join(', ')}`);
  const csp = await page.getAttribute('meta[http-equiv=Content-Security-Policy]', 'content');
  check(/connect-src 'self'/.test(csp ?? ''), `CSP must restrict connections to the page's origin (got ${csp})`);
});

// The longest main-thread task is printed here and by `npm run bench:browser`
// (the target is 50 ms); asserted is only that the page never freezes (a task
// of 500 ms would be the core's work on the page's thread). The figure moves
// with the machine's load (60-125 ms on a quiet 2-core machine), and the
// project claims speed in benchmarks, not in tests that fail on a slow day.
await test('photos through [data-testid=photos] in natural order, EXIF focal length pre-filled, reconstruct, the page never frozen while processing', async () => {
  await page.setInputFiles('[data-testid=photos]', [...photoFiles].reverse());
  await page.waitForFunction(() => document.querySelectorAll('#photo-list li').length > 0);
  const first = await page.textContent('#photo-list li:first-child .pname');
  check(first.includes(photoFiles[0].split('/').pop()), `photos must be in natural filename order (first is ${first})`);
  await page.waitForFunction(() => document.querySelector('[data-testid=focal-px]').value !== '');
  const focal = Number(await page.inputValue('[data-testid=focal-px]'));
  check(Math.abs(focal - cal.focal_px) < 0.1, `focal length pre-filled from EXIF: ${focal}, expected ${cal.focal_px}`);
  await fillCalibration(page);
  const r = await buildAndWait(page);
  check(r.state === 'done', `status: ${r.state}: ${r.text}`);
  hostedReport = await page.evaluate(() => window.tomolimb.report);
  const long = await page.evaluate(([a, b]) => window.__long.filter(([s, d]) => s + d > a && s < b), [r.t0, r.t1]);
  const after = await page.evaluate((b) => Math.max(0, ...window.__long.filter(([s]) => s >= b).map((x) => x[1])), r.t1);
  const worst = Math.max(0, ...long.map((x) => x[1]));
  console.log(`       build ${((r.t1 - r.t0) / 1000).toFixed(2)} s, height ${pct(rel(hostedReport.height_mm, truth.height_mm))}, volume ${pct(rel(hostedReport.volume_ml, truth.volume_ml))}, longest main-thread task while processing ${worst.toFixed(0)} ms (over 50 ms, start and length: ${JSON.stringify(long.filter(([, d]) => d > 50).map(([st, d]) => [Math.round(st - r.t0), Math.round(d)]))}) (after, drawing the results: ${after.toFixed(0)} ms)`);
  if (worst > 500) {
    const marks = await page.evaluate((a) => performance.getEntriesByType('mark').concat(performance.getEntriesByType('measure')).filter((m) => m.startTime > a - 3000).map((m) => `${m.name}@${Math.round(m.startTime - a)}`), r.t0);
    throw new Error(`a main-thread task took ${worst.toFixed(0)} ms while processing (tasks ${JSON.stringify(long.map(([s, d]) => [Math.round(s - r.t0), Math.round(d)]))}, marks ${marks.join(' ')})`);
  }
  if (shots) await page.screenshot({ path: join(shots, 'hosted-results.png'), fullPage: true });
});

await test('the reported numbers are within the accuracy targets of the sample truth', async () => {
  check(hostedReport, 'no report');
  checkAccuracy(hostedReport);
});

await test('report.json download equals the command line report (timings aside)', async () => {
  const rep = JSON.parse((await download(page, 'download-report')).toString('utf8'));
  const out = mkdtempSync(join(tmpdir(), 'tomolimb-cli-'));
  const cli = spawnSync(process.execPath, [join(root, 'cli/tomolimb.mjs'), 'reconstruct', sampleDir, '--out', out, '--distance-mm', String(cal.distance_mm), '--camera-height-mm', String(cal.camera_height_mm), '--levels-mm', levels.join(','), '--direction', 'auto', '--quiet'], { encoding: 'utf8' });
  check(cli.status === 0, `the command line failed: ${cli.stderr}`);
  const want = JSON.parse(readFileSync(join(out, 'report.json'), 'utf8'));
  rmSync(out, { recursive: true, force: true });
  const strip = (r) => ({ ...r, timings_ms: Object.keys(r.timings_ms).sort() });
  const a = JSON.stringify(strip(rep)), b = JSON.stringify(strip(want));
  if (a !== b) {
    const diff = Object.keys(want).filter((k) => JSON.stringify(rep[k]) !== JSON.stringify(want[k]) && k !== 'timings_ms');
    throw new Error(`the reports differ in: ${diff.join(', ') || 'timing keys'} (app camera ${JSON.stringify(rep.camera)}, command line camera ${JSON.stringify(want.camera)})`);
  }
});

await test('STL download parses as a closed mesh of the reported volume; CSV download matches the report', async () => {
  const stl = await download(page, 'download-stl');
  const m = core.readStl(new Uint8Array(stl), 'model.stl');
  check(m.closed, 'the STL is not a closed mesh');
  check(Math.abs(rel(m.volumeMl, hostedReport.volume_ml)) < 0.001, `STL volume ${m.volumeMl} ml, report ${hostedReport.volume_ml} ml`);
  const tri = new DataView(stl.buffer, stl.byteOffset).getUint32(80, true);
  check(stl.length === 84 + 50 * tri, 'not a binary STL');
  m.free();
  const csv = (await download(page, 'download-csv')).toString('utf8');
  check(csv.startsWith(`height_mm,${hostedReport.height_mm.toFixed(1)}`), 'CSV does not start with the height');
  // height, volume, the distal end (when found), a blank line, the header, a row per level (no reference set here).
  const rows = 4 + (hostedReport.distal_end ? 1 : 0) + hostedReport.levels.length;
  check(csv.trim().split('\n').length === rows, `CSV has ${csv.trim().split('\n').length} rows, not ${rows}`);
});

await test('the 3D view, the table, the plot and the inspector show the model', async () => {
  check((await page.locator('#levels-table tbody tr').count()) === hostedReport.levels.length, 'one table row per level');
  check((await page.locator('#plot-svg circle').count()) === hostedReport.levels.filter((l) => Number.isFinite(l.circumference_mm)).length, 'one plot point per level');
  await page.waitForSelector('#viewer canvas', { timeout: 10_000 });
  await page.waitForFunction(() => document.getElementById('slice-canvas').width > 1, null, { timeout: 10_000 });
  await page.focus('#levels-table tbody tr:nth-child(3)');
  check(await page.evaluate(() => document.querySelector('#levels-table tbody tr:nth-child(3)').classList.contains('hi')), 'a focused row is highlighted');
  // Live threshold preview: another cut, a preview outline and its area.
  await page.fill('#live-threshold', '150');
  await page.waitForFunction(() => /Cut 150/.test(document.getElementById('live-info').textContent), null, { timeout: 10_000 });
  await page.fill('#slice', '5');
  await page.waitForFunction(() => /mm/.test(document.getElementById('slice-out').textContent));
  // The sample is on black cloth: the learned background says so, and has no picture.
  await page.waitForFunction(() => document.querySelectorAll('#background-said li').length > 0, null, { timeout: 10_000 });
  const said = await page.textContent('#background-said');
  check(/dark, plain background/.test(said), `the learned background is described: ${said}`);
  check(await page.evaluate(() => document.getElementById('background-canvas').hidden), 'no background picture for a black cloth');
  if (shots) await page.screenshot({ path: join(shots, 'inspector.png'), fullPage: true });
});

await test('Save for CAD/CAM writes an AOP of the model; shift+click on the model sets the reference level there and measures again without building', async () => {
  // The AOP: AAOP1, cylindrical, CRLF, and read back by the core as a closed shape of the model's volume
  // (72 spokes every 3 mm lose a little of it at the ends).
  const aop = (await download(page, 'download-aop')).toString('latin1');
  check(aop.startsWith('AAOP1\r\n'), `the AOP does not start with AAOP1 and CRLF: ${JSON.stringify(aop.slice(0, 20))}`);
  check(/\r\nCYLINDRICAL\r\n/.test(aop) && /\r\nEND COMMENTS\r\n/.test(aop), 'the AOP lacks its CYLINDRICAL or END COMMENTS line');
  const back = core.readAop(new TextEncoder().encode(aop), 'model.aop');
  check(back.closed, 'the AOP read back is not a closed shape');
  check(Math.abs(rel(back.volumeMl, hostedReport.volume_ml)) < 0.03, `AOP volume ${back.volumeMl.toFixed(1)} ml, report ${hostedReport.volume_ml.toFixed(1)} ml`);
  back.free();
  check((await page.textContent('#aop-msg')).trim() === '', `a saved AOP left a message: ${await page.textContent('#aop-msg')}`);
  // Shift+click on the model in the 3D view: the reference is where the click met it.
  await page.locator('#viewer canvas').scrollIntoViewIfNeeded();
  const box = await page.locator('#viewer canvas').boundingBox();
  check(box && box.width > 0, 'the 3D view has no canvas');
  await page.locator('#viewer canvas').click({ modifiers: ['Shift'], position: { x: box.width / 2, y: box.height / 2 } });
  await page
    .waitForFunction(() => typeof window.tomolimb.report?.reference_mm === 'number', null, { timeout: 20_000 })
    .catch(async () => {
      throw new Error(`shift+click on the model set no reference level (the status says: ${await page.textContent('[data-testid=status]')})`);
    });
  const ref = await page.evaluate(() => window.tomolimb.report);
  check(ref.reference_mm > 0 && ref.reference_mm < hostedReport.height_mm, `the reference ${ref.reference_mm} mm is not on the model (0-${hostedReport.height_mm.toFixed(1)} mm)`);
  check(Math.abs(Number(await page.inputValue('[data-testid=reference-mm]')) - ref.reference_mm) < 0.06, 'the reference field does not show the level clicked');
  check(ref.volume_ml === hostedReport.volume_ml, 'shift+click built a new model instead of measuring the same one');
  check(ref.levels.length > 0 && ref.levels.every((l) => typeof l.below_reference_mm === 'number'), 'the levels are not measured from the reference');
  // Cleared, the levels are the turntable's again (later tests read them).
  await page.fill('[data-testid=reference-mm]', '');
  await page.press('[data-testid=reference-mm]', 'Enter');
  await page.waitForFunction((n) => window.tomolimb.report?.reference_mm == null && window.tomolimb.report.levels.length === n, hostedReport.levels.length, { timeout: 20_000 });
});

// ---- comparing with an earlier model (issue 10, item 7) --------------------------
/** A binary STL of positions (x y z per vertex) and triangles (three indices each). */
function stlOf(positions, indices, triangles = indices.length / 3) {
  const out = Buffer.alloc(84 + 50 * triangles);
  out.writeUInt32LE(triangles, 80);
  for (let t = 0; t < triangles; t++) {
    for (let j = 0; j < 3; j++) {
      const v = indices[3 * t + j];
      for (let c = 0; c < 3; c++) out.writeFloatLE(positions[3 * v + c], 84 + 50 * t + 12 + 12 * j + 4 * c);
    }
  }
  return out;
}
/** The enclosed volume (mm³) by the divergence theorem, in doubles, from the coordinates as float32 (as an STL holds them). */
function volumeOf(positions, indices) {
  const p = (v, c) => Math.fround(positions[3 * v + c]);
  let six = 0;
  for (let t = 0; t < indices.length; t += 3) {
    const [a, b, c] = [indices[t], indices[t + 1], indices[t + 2]];
    six += p(a, 0) * (p(b, 1) * p(c, 2) - p(b, 2) * p(c, 1)) - p(a, 1) * (p(b, 0) * p(c, 2) - p(b, 2) * p(c, 0)) + p(a, 2) * (p(b, 0) * p(c, 1) - p(b, 1) * p(c, 0));
  }
  return six / 6;
}
/** The map over the middle 80% of the model's height: its median, a high percentile of |d|, and how many vertices had a number. */
const mapFigures = (page) =>
  page.evaluate(() => {
    const s = window.tomolimb.comparison;
    const P = s.positions;
    let lo = Infinity, hi = -Infinity;
    for (let i = 1; i < P.length; i += 3) (lo = Math.min(lo, P[i])), (hi = Math.max(hi, P[i]));
    const d = [];
    let n = 0;
    for (let v = 0; v < s.radial.length; v++) {
      const y = P[3 * v + 1];
      if (y < lo + 0.1 * (hi - lo) || y > lo + 0.9 * (hi - lo)) continue;
      n++;
      if (Number.isFinite(s.radial[v])) d.push(s.radial[v]);
    }
    d.sort((a, b) => a - b);
    const abs = d.map(Math.abs).sort((a, b) => a - b);
    return { name: s.name, median: d[Math.floor(d.length / 2)], p95: abs[Math.floor(0.95 * abs.length)], numbered: d.length / n, comparison: s.comparison, limit: s.limit, mapOn: s.mapOn };
  });

await test('compare with an earlier model: a copy grown 2 mm radially reads 2 mm (the map over the middle 80%) and its exact volume change, the model with itself 0; a bad or open file gets one sentence naming it and the comparison stays', async () => {
  check(await page.isVisible('#compare'), 'no "Compare with an earlier model" after a build');
  const m = await page.evaluate(() => {
    const m = window.tomolimb.model;
    // The current model's volume from its STL's own triangles (not the core's number).
    const dv = new DataView(m.stl.buffer, m.stl.byteOffset, m.stl.byteLength);
    const n = dv.getUint32(80, true);
    let six = 0;
    for (let t = 0; t < n; t++) {
      const q = (j, c) => dv.getFloat32(84 + 50 * t + 12 + 12 * j + 4 * c, true);
      six += q(0, 0) * (q(1, 1) * q(2, 2) - q(1, 2) * q(2, 1)) - q(0, 1) * (q(1, 0) * q(2, 2) - q(1, 2) * q(2, 0)) + q(0, 2) * (q(1, 0) * q(2, 1) - q(1, 1) * q(2, 0));
    }
    return { positions: Array.from(m.positions), indices: Array.from(m.indices), volume: six / 6 };
  });
  // The grown copy: each vertex 2 mm further out along the horizontal spoke from the axis at its height
  // (the mean of the vertices in its 5 mm band), so along those spokes the copy is 2 mm larger exactly.
  const P = m.positions, nv = P.length / 3;
  let ymin = Infinity;
  for (let v = 0; v < nv; v++) ymin = Math.min(ymin, P[3 * v + 1]);
  const band = (v) => Math.floor((P[3 * v + 1] - ymin) / 5);
  const axes = new Map();
  for (let v = 0; v < nv; v++) {
    const a = axes.get(band(v)) ?? [0, 0, 0];
    a[0] += P[3 * v], a[1] += P[3 * v + 2], a[2]++;
    axes.set(band(v), a);
  }
  const grown = P.slice();
  for (let v = 0; v < nv; v++) {
    const [sx, sz, k] = axes.get(band(v));
    const dx = P[3 * v] - sx / k, dz = P[3 * v + 2] - sz / k, r = Math.hypot(dx, dz);
    if (r > 1e-6) (grown[3 * v] += (2 * dx) / r), (grown[3 * v + 2] += (2 * dz) / r);
  }
  const vGrown = volumeOf(grown, m.indices);
  // The earlier model is the grown copy: the current one is 2 mm smaller all round.
  const exactPct = (100 * (m.volume - vGrown)) / vGrown;
  await page.setInputFiles('[data-testid=compare-file]', { name: 'grown-2mm.stl', mimeType: 'model/stl', buffer: stlOf(grown, m.indices) });
  await page.waitForFunction(() => window.tomolimb.comparison?.name === 'grown-2mm.stl', null, { timeout: 60_000 });
  const g = await mapFigures(page);
  console.log(`       grown 2 mm: map median ${g.median.toFixed(3)} mm over the middle 80% (${(100 * g.numbered).toFixed(1)}% of its vertices mapped), volume ${g.comparison.volume_change_pct.toFixed(3)}% (exact ${exactPct.toFixed(3)}%), turn ${g.comparison.rotation_deg.toFixed(2)} deg, shift ${g.comparison.shift_mm.map((x) => x.toFixed(2)).join(', ')} mm, scale ±${g.limit} mm`);
  check(Math.abs(g.median + 2) < 0.2, `the map's median over the middle 80% is ${g.median.toFixed(3)} mm, not -2 mm`);
  check(g.numbered > 0.99, `only ${(100 * g.numbered).toFixed(1)}% of the middle vertices have a difference`);
  check(Math.abs(g.comparison.volume_change_pct - exactPct) < 0.5, `volume change ${g.comparison.volume_change_pct.toFixed(3)}%, exact ${exactPct.toFixed(3)}%`);
  // What the page shows: the volume change in ml and %, a row per level, the legend; the plain model and back.
  const summary = await page.textContent('#compare-summary');
  check(/Volume change.*ml \(.*%\)/.test(summary) && /Height, earlier and now/.test(summary) && /turned .* about the vertical axis/.test(summary), `the summary: ${summary}`);
  check((await page.locator('#compare-table tbody tr').count()) === g.comparison.levels.length && g.comparison.levels.length > 3, 'one table row per compared level');
  // A row in the middle: the level of the results table it stands for, the radial change about -2 mm, a tape
  // about 2π·2 mm shorter round (a 2 mm offset of a convex section), the page's numbers those of the comparison.
  const rows = await page.$$eval('#compare-table tbody tr', (trs) => trs.map((tr) => Array.from(tr.children, (c) => c.textContent.trim())));
  const reportLevels = await page.evaluate(() => window.tomolimb.report.levels.map((l) => l.height_mm));
  check(rows.length === reportLevels.length, `${rows.length} rows for the ${reportLevels.length} levels of the results table`);
  const k = Math.floor(rows.length / 2), lv = g.comparison.levels[k];
  const cell = (s) => Number(s.replace('−', '-').replace(/,/g, ''));
  console.log(`       row ${k}: ${rows[k].join(' | ')}`);
  check(Math.abs(cell(rows[k][0]) - reportLevels[k]) < 0.051 && Math.abs(lv.height_mm - reportLevels[k]) < 1e-9, `row ${k} is at ${rows[k][0]} mm, the level at ${reportLevels[k]} mm`);
  check(Math.abs(cell(rows[k][5]) + 2) < 0.2 && Math.abs(cell(rows[k][5]) - lv.radial_mean_mm) < 0.051, `row ${k}'s radial change ${rows[k][5]} (the comparison's ${lv.radial_mean_mm})`);
  check(Math.abs(cell(rows[k][3]) - lv.tape_circumference_change_mm) < 0.051 && lv.tape_circumference_change_mm < -0.8 * 4 * Math.PI && lv.tape_circumference_change_mm > -1.1 * 4 * Math.PI, `row ${k}'s tape change ${rows[k][3]} mm (the comparison's ${lv.tape_circumference_change_mm}, about -4π expected)`);
  check(Math.abs(cell(rows[k][1]) - lv.tape_circumference_a_mm) < 0.051 && Math.abs(cell(rows[k][2]) - lv.tape_circumference_b_mm) < 0.051 && cell(rows[k][4]) < 0, `row ${k}'s tapes and area: ${rows[k]}`);
  check(await page.isVisible('#compare-legend'), 'no legend with the map');
  check((await page.getAttribute('#compare-scale', 'style')).includes('linear-gradient'), 'the legend has no colour bar');
  const ticks = await page.$$eval('#compare-ticks span', (s) => s.map((e) => e.textContent));
  check(ticks.length === 5 && ticks[2] === '0' && ticks[4] === `+${g.limit}`, `the legend's ticks: ${ticks}`);
  await page.click('[data-testid=compare-toggle]');
  check(!(await page.evaluate(() => window.tomolimb.comparison.mapOn)) && !(await page.isVisible('#compare-legend')), 'the plain model again hides the map and its legend');
  check((await page.textContent('[data-testid=compare-toggle]')) === 'Show the difference map', 'the button offers the map back');
  await page.click('[data-testid=compare-toggle]');
  check(await page.evaluate(() => window.tomolimb.comparison.mapOn), 'the map comes back');
  if (shots) await page.screenshot({ path: join(shots, 'compare.png'), fullPage: true });

  // Files that cannot be compared: one sentence naming each, and the comparison shown stays.
  const said = async (name, buffer) => {
    await page.setInputFiles('[data-testid=compare-file]', { name, mimeType: 'application/octet-stream', buffer });
    // The sentence about this file (the one before may still be shown while this one is read).
    await page.waitForFunction((n) => {
      const e = document.querySelector('[data-testid=compare-error]');
      return e && !e.hidden && e.textContent.startsWith(n);
    }, name, { timeout: 30_000 });
    return (await page.textContent('[data-testid=compare-error]')).trim();
  };
  const notModel = await said('notes.txt', Buffer.from('not a model at all\n'));
  check(notModel === 'notes.txt cannot be compared: it is not an STL or AOP file that tomolimb can read.', `a text file: ${notModel}`);
  const open = await said('open.stl', stlOf(grown, m.indices, m.indices.length / 3 - 1));
  check(open === 'open.stl cannot be compared: it is not a closed surface (it has holes), so it has no volume to compare.', `an open mesh: ${open}`);
  check((await page.evaluate(() => window.tomolimb.comparison.name)) === 'grown-2mm.stl' && (await page.isVisible('[data-testid=compare-result]')), 'a file that cannot be compared replaced the comparison shown');

  // The model with itself: nothing changed anywhere.
  await page.setInputFiles('[data-testid=compare-file]', { name: 'same.stl', mimeType: 'model/stl', buffer: stlOf(P, m.indices) });
  await page.waitForFunction(() => window.tomolimb.comparison?.name === 'same.stl', null, { timeout: 60_000 });
  check(await page.isHidden('[data-testid=compare-error]'), 'the error stayed after a good comparison');
  const same = await mapFigures(page);
  console.log(`       with itself: map median ${same.median.toFixed(4)} mm, 95% within ${same.p95.toFixed(4)} mm, volume ${same.comparison.volume_change_pct.toFixed(4)}%, turn ${same.comparison.rotation_deg.toFixed(3)} deg`);
  check(Math.abs(same.median) < 0.02 && same.p95 < 0.1, `the model against itself: median ${same.median} mm, 95% within ${same.p95} mm`);
  check(Math.abs(same.comparison.volume_change_pct) < 0.05, `the model against itself changed volume by ${same.comparison.volume_change_pct}%`);
});

// ---- languages and units (issue 12) ---------------------------------------------
// A few of each language's own words (web/i18n/messages/*), to know the page switched.
const WORDS = {
  en: { heading: 'Measurements', level: 'Level', volume: 'Volume', date: 'en' },
  ms: { heading: 'Ukuran', level: 'Aras', volume: 'Isi padu', date: 'ms' },
  fr: { heading: 'Mesures', level: 'Niveau', volume: 'Volume', date: 'fr' },
  es: { heading: 'Medidas', level: 'Nivel', volume: 'Volumen', date: 'es' },
};
/** A number as the table writes it (a decimal comma in French and Spanish, groups of thousands from five digits). */
const parseShown = (s, lang) => Number((lang === 'fr' || lang === 'es' ? s.replace(/[\s\u00a0\u202f.]/g, '').replace(',', '.') : s.replace(/[,\s]/g, '')).trim());
const tableRows = (page) => page.$$eval('#levels-table tbody tr', (trs) => trs.map((tr) => [...tr.children].map((c) => c.textContent.trim())));
const tableUnits = (page) => page.$$eval('#levels-table thead [data-unit]', (els) => els.map((e) => e.textContent.trim()));
/** The printed page's text: what the print stylesheet shows, after the page prepared it as for printing. */
async function printedText(page) {
  await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
  await page.emulateMedia({ media: 'print' });
  const text = await page.evaluate(() => document.body.innerText);
  await page.emulateMedia({ media: 'screen' });
  return text;
}

await test('the printed report is one A4 page from the browser\'s print to PDF, with the case name, the date, the version, the numbers and the table', async () => {
  check(hostedReport, 'no report');
  await page.fill('[data-testid=case-name]', 'Print check, left');
  // As the browser does before printing: the page prepares the three views and the header.
  await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
  // page.pdf prints with the media emulated last (the languages test leaves 'screen'): print, as the browser does.
  await page.emulateMedia({ media: 'print' });
  const pdf = await page.pdf({ format: 'A4', printBackground: true });
  await page.emulateMedia({ media: null });
  await page.evaluate(() => window.dispatchEvent(new Event('afterprint')));
  // pdf.js (Mozilla's reader) reads what the PDF says, as a reader would see it.
  const { getDocument, OPS } = await import('pdfjs-dist/legacy/build/pdf.mjs');
  const doc = await getDocument({ data: new Uint8Array(pdf), isEvalSupported: false, useSystemFonts: false, verbosity: 0 }).promise;
  check(doc.numPages === 1, `the printed report is ${doc.numPages} pages, not one`);
  const pg = await doc.getPage(1);
  const [, , w, h] = pg.view;
  check(Math.abs(w - 595.3) < 2 && Math.abs(h - 841.9) < 2, `the page is ${w} x ${h} pt, not A4`);
  const text = (await pg.getTextContent()).items.map((it) => it.str).join(' ').replace(/\s+/g, ' ');
  const version = await page.evaluate(() => window.tomolimb.version);
  const today = new Intl.DateTimeFormat('en', { dateStyle: 'long' }).format(new Date());
  check(text.includes('Print check, left'), 'the PDF lacks the case name');
  check(text.includes(today), `the PDF lacks the date ${today}`);
  check(text.includes(version), `the PDF lacks tomolimb's version ${version}`);
  const rows = await tableRows(page);
  check(rows.length > 3, 'no table rows on the page');
  for (const r of [rows[0], rows[Math.floor(rows.length / 2)], rows[rows.length - 1]]) {
    check(r.slice(0, 4).every((c) => text.includes(c)), `the PDF lacks the table row ${r.join(' | ')}`);
  }
  const volume = (await page.textContent('#summary')).match(/Volume[^0-9]*([0-9][0-9,.]*)/)?.[1];
  check(volume && text.includes(volume), `the PDF lacks the summary's volume ${volume}`);
  const paints = new Set([OPS.paintImageXObject, OPS.paintInlineImageXObject, OPS.paintImageXObjectRepeat]);
  const images = (await pg.getOperatorList()).fnArray.filter((f) => paints.has(f)).length;
  console.log(`       one A4 page, ${text.length} characters of text, ${images} images, ${(pdf.length / 1024).toFixed(0)} KiB`);
  check(images >= 3, `the PDF shows ${images} images, not the three views of the model`);
  await page.fill('[data-testid=case-name]', '');
});

await test('languages: the page, the table, the summary and the printed report in each; a decimal comma in French and Spanish; <html lang> follows', async () => {
  check(hostedReport, 'no report');
  const names = await page.$$eval('[data-testid=language] option', (os) => os.map((o) => [o.value, o.textContent, o.lang]));
  check(JSON.stringify(names.map((n) => n[0])) === JSON.stringify(['en', 'ms', 'fr', 'es']), `language values: ${JSON.stringify(names)}`);
  check(names.every(([v, , l]) => v === l) && names.some(([, t]) => t === 'Français'), `each language named in itself: ${JSON.stringify(names)}`);
  const l0 = hostedReport.levels[0];
  for (const lang of ['fr', 'es', 'ms', 'en']) {
    await page.selectOption('[data-testid=language]', lang);
    check((await page.getAttribute('html', 'lang')) === lang, `<html lang> is ${await page.getAttribute('html', 'lang')} for ${lang}`);
    const w = WORDS[lang];
    check((await page.textContent('#h-meas')).trim() === w.heading, `${lang}: the measurements heading reads ${await page.textContent('#h-meas')}`);
    const head = await page.$eval('#levels-table thead th', (th) => th.childNodes[0].textContent.trim());
    check(head === w.level, `${lang}: the table's first heading reads ${head}`);
    const [row] = await tableRows(page);
    const circ = row[3];
    check(Math.abs(parseShown(circ, lang) - Number(l0.circumference_mm.toFixed(1))) < 1e-9, `${lang}: the first outline circumference reads ${circ} for ${l0.circumference_mm} mm`);
    if (lang === 'fr' || lang === 'es') check(/^\d+,\d$/.test(circ), `${lang}: a decimal comma in ${circ}`);
    else check(/^\d+\.\d$/.test(circ), `${lang}: a decimal point in ${circ}`);
    const summary = await page.textContent('#summary');
    check(summary.includes(w.volume), `${lang}: the summary names the volume (${summary.slice(0, 120)})`);
    const printed = await printedText(page);
    const today = new Intl.DateTimeFormat(w.date, { dateStyle: 'long' }).format(new Date());
    check(printed.includes(today), `${lang}: the printed report's date is not written as ${today}`);
    check(printed.includes(w.heading) && printed.includes(circ), `${lang}: the printed report lacks the heading or the table's ${circ}`);
    if (hostedReport.warnings.length) {
      const warned = await page.$$eval('#warnings li', (li) => li.map((x) => x.textContent));
      check(warned.length === hostedReport.warnings.length, `${lang}: ${warned.length} warnings shown, the report has ${hostedReport.warnings.length}`);
      if (lang !== 'en') check(warned.every((x, i) => x !== hostedReport.warnings[i]), `${lang}: a warning is still in English: ${warned.join(' | ')}`);
    }
  }
  if (shots) await page.screenshot({ path: join(shots, 'english-again.png'), fullPage: true });
});


await test('in French, Spanish and Malay no English word is left on the visible page (every section open, after a build)', async () => {
  // Every visible text node and placeholder, with where it is, in the language shown.
  const visible = () =>
    page.evaluate(() => {
      for (const d of document.querySelectorAll('details')) d.open = true;
      const out = [];
      const walk = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
      for (let n = walk.nextNode(); n; n = walk.nextNode()) {
        const el = n.parentElement;
        const text = n.textContent.replace(/\s+/g, ' ').trim();
        if (!text || !el || !el.checkVisibility() || el.closest('script, style, #language, #attribution, #photo-list')) continue;
        out.push(text);
      }
      for (const el of document.querySelectorAll('input[placeholder]')) if (el.checkVisibility()) out.push(el.placeholder.trim());
      return out;
    });
  await page.selectOption('[data-testid=language]', 'en');
  const english = new Set(await visible());
  // What reads the same in English and the language: names, numbers and units, file names, abbreviations, shared words.
  const same = /^(tomolimb( [\w.+-]+)?|MPT|Otsu|EXIF|STL|CSV|JSON|AOP|CAD\/CAM|k1|k2|x|y|z|[\w-]+\.(jpe?g|png|json)|(?:[\d\s.,:;·/%°±()+\-–−×x]|mm²|cm²|in²|mm|cm|in|ml|px|s)*|[◀▶↑↓✕]|Radon)$/i;
  const shared = { fr: /^(Volume|Photo|Photos|\d+\. Photos|\d+ photos?|\(pixels\))$/, es: /^$/, ms: /^(Model|Import…)$/ };
  const problems = [];
  for (const lang of ['fr', 'es', 'ms']) {
    await page.selectOption('[data-testid=language]', lang);
    const shown = await visible();
    const left = shown.filter((s) => english.has(s) && !same.test(s) && !shared[lang].test(s) && /[A-Za-z]{2}/.test(s));
    const words = shown.filter((s) => /\b(the|with|from|and|photos? (of|in)|turntable|camera height)\b/i.test(s) && !same.test(s));
    if (left.length || words.length) problems.push(`${lang}: ${[...new Set([...left, ...words])].slice(0, 10).join(' | ')}`);
    if (shots) await page.screenshot({ path: join(shots, `${lang}.png`), fullPage: true });
  }
  await page.evaluate(() => {
    for (const d of document.querySelectorAll('details')) d.open = false;
  });
  await page.selectOption('[data-testid=language]', 'en');
  check(problems.length === 0, `English left: ${problems.join('; ')}`);
});

await test('units: cm and inches in the table, the summary, the plot, the camera table and the CSV (its header says the unit); STL and report.json stay in mm', async () => {
  check(hostedReport, 'no report');
  await page.selectOption('[data-testid=language]', 'en');
  const options = await page.$$eval('[data-testid=units] option', (os) => os.map((o) => o.value));
  check(JSON.stringify(options) === JSON.stringify(['mm', 'cm', 'in']), `unit values: ${options}`);
  check((await page.inputValue('[data-testid=units]')) === 'mm', 'millimetres by default');
  const mmRows = await tableRows(page);
  const mmJson = (await download(page, 'download-report')).toString('utf8');
  for (const [u, per, area] of [['cm', 10, 'cm²'], ['in', 25.4, 'in²']]) {
    await page.selectOption('[data-testid=units]', u);
    const units = await tableUnits(page);
    check(units.length === 7 && units.filter((x) => x === u).length === 6 && units.includes(area), `${u}: the table's units read ${units}`);
    const rows = await tableRows(page);
    for (const [i, l] of hostedReport.levels.entries()) {
      const shown = Number(rows[i][3]);
      check(shown.toFixed(2) === (l.circumference_mm / per).toFixed(2) && /^\d+\.\d\d$/.test(rows[i][3]), `${u}: level ${i + 1} outline ${rows[i][3]}, expected ${(l.circumference_mm / per).toFixed(2)} (${l.circumference_mm} mm)`);
      check(Number(rows[i][5]).toFixed(2) === (l.width_a_mm / per).toFixed(2), `${u}: level ${i + 1} width ${rows[i][5]} for ${l.width_a_mm} mm`);
      check(Number(rows[i][4].replace(/,/g, '')).toFixed(2) === (l.area_mm2 / per / per).toFixed(2), `${u}: level ${i + 1} area ${rows[i][4]} for ${l.area_mm2} mm²`);
    }
    const summary = await page.textContent('#summary');
    check(summary.includes(`${(hostedReport.height_mm / per).toFixed(2)} ${u}`) && summary.includes(`${hostedReport.volume_ml.toFixed(0)} ml`), `${u}: the summary reads ${summary.slice(0, 160)}`);
    const axis = await page.$$eval('#plot-svg .axis-label', (els) => els.map((e) => e.textContent));
    check(axis.every((a) => a.includes(`(${u})`)), `${u}: the plot's axes read ${axis}`);
    const camera = await page.textContent('#camera-table');
    check(camera.includes(`${(cal.distance_mm / per).toFixed(2)} ${u}`), `${u}: the camera table gives the distance in ${u}`);
    const csv = (await download(page, 'download-csv')).toString('utf8');
    check(csv.startsWith(`height_${u},${(hostedReport.height_mm / per).toFixed(2)}\n`) && csv.includes(`\nlevel_${u},tape_circumference_${u},outline_circumference_${u},area_${u}2,width_a_${u},width_b_${u}\n`), `${u}: the CSV's header: ${csv.split('\n').slice(0, 5).join(' / ')}`);
    const json = (await download(page, 'download-report')).toString('utf8');
    check(json === mmJson, `${u}: report.json changed with the unit shown`);
  }
  await page.selectOption('[data-testid=units]', 'mm');
  check(JSON.stringify(await tableRows(page)) === JSON.stringify(mmRows), 'back in mm, the table reads as before');
});

await test('an error the core finds in a setting is said in the language shown, and again in another', async () => {
  await page.selectOption('[data-testid=language]', 'fr');
  await page.fill('[data-testid=distance-mm]', '-5');
  const r = await buildAndWait(page);
  check(r.state === 'error', `expected an error, got ${r.state}: ${r.text}`);
  const fr = await page.textContent('#distance-error');
  check(/^Distance de la caméra : doit être une distance en millimètres positive, pas -5$/.test(fr), `the French error reads ${fr}`);
  check(/Vérifiez l'installation de la caméra/.test(r.text), `the French status reads ${r.text}`);
  await page.selectOption('[data-testid=language]', 'es');
  const es = await page.textContent('#distance-error');
  check(/^Distancia de la cámara: debe ser una distancia en milímetros positiva, no -5$/.test(es), `the Spanish error reads ${es}`);
  check(/Revise el montaje de la cámara/.test(await page.textContent('[data-testid=status]')), 'the status line did not follow the language');
  await page.selectOption('[data-testid=language]', 'en');
  check(/^Camera distance: must be a positive distance in millimetres, not -5$/.test(await page.textContent('#distance-error')), 'the English error');
  await page.fill('[data-testid=distance-mm]', String(cal.distance_mm));
  const again = await buildAndWait(page);
  check(again.state === 'done', `after the fix: ${again.text}`);
});

await test('the language and the unit chosen survive a reload, and the page otherwise follows the browser\'s language', async () => {
  await page.selectOption('[data-testid=language]', 'es');
  await page.selectOption('[data-testid=units]', 'in');
  const again = await context.newPage();
  watchPage(again);
  await again.goto(url);
  await again.waitForFunction(() => document.documentElement.lang === 'es', null, { timeout: 10_000 });
  check((await again.inputValue('[data-testid=language]')) === 'es' && (await again.inputValue('[data-testid=units]')) === 'in', 'the choices were not kept');
  check((await again.textContent('#h-meas')).trim() === WORDS.es.heading, 'the page is not in Spanish after a reload');
  check((await again.textContent('[data-testid=status]')).trim() !== 'Load photos and enter the camera distance to start.', 'the first status line is still in English');
  await again.close();
  await page.selectOption('[data-testid=language]', 'en');
  await page.selectOption('[data-testid=units]', 'mm');
  // A new visitor whose browser prefers French gets French.
  const fresh = await browser.newContext({ locale: 'fr-FR' });
  watch(fresh);
  const fp = await fresh.newPage();
  watchPage(fp);
  await fp.goto(url);
  await fp.waitForFunction(() => document.documentElement.lang === 'fr', null, { timeout: 10_000 });
  check((await fp.inputValue('[data-testid=language]')) === 'fr', 'the browser\'s French was not picked');
  await fresh.close();
});

await test('errors appear next to their cause, photos and settings are kept, and a rerun works', async () => {
  await page.fill('[data-testid=levels-mm]', '20, forty');
  let r = await buildAndWait(page);
  check(r.state === 'error', `expected an error, got ${r.state}`);
  check(await page.isVisible('#levels-error'), 'the level error is shown next to the levels');
  await page.fill('[data-testid=levels-mm]', levels.join(','));
  await page.fill('[data-testid=distance-mm]', '-5');
  r = await buildAndWait(page);
  check(r.state === 'error' && (await page.isVisible('#distance-error')), 'a negative distance is reported next to the distance');
  await page.fill('[data-testid=distance-mm]', String(cal.distance_mm));
  check((await page.locator('#photo-list li').count()) === photoFiles.length, 'photos kept');
  // Rerun from the keyboard.
  await page.focus('[data-testid=reconstruct]');
  await page.keyboard.press('Enter');
  await page.waitForSelector('[data-testid=status][data-state=done], [data-testid=status][data-state=error]', { timeout: 180_000 });
  r = { state: await page.getAttribute('[data-testid=status]', 'data-state'), text: await page.textContent('[data-testid=status]') };
  check(r.state === 'done', `rerun: ${r.text}`);
});

await test('a damaged photo ends the run: the error stays, the workers stop, the photo is marked, and a fixed set builds', async () => {
  // The sample with view_011.jpg cut in half (its headers intact, so it fails while decoding, among the others).
  const dir = mkdtempSync(join(tmpdir(), 'tomolimb-damaged-'));
  const files = photoFiles.map((f) => {
    const name = f.split('/').pop();
    const bytes = readFileSync(f);
    writeFileSync(join(dir, name), name === 'view_011.jpg' ? bytes.subarray(0, bytes.length >> 1) : bytes);
    return join(dir, name);
  });
  await page.setInputFiles('[data-testid=photos]', files);
  await page.waitForFunction((n) => document.querySelectorAll('#photo-list li').length === n, files.length);
  await fillCalibration(page);
  const r = await buildAndWait(page, 60_000);
  check(r.state === 'error', `expected an error, got ${r.state}: ${r.text}`);
  check(/^view_011\.jpg: .*(truncated|damaged)/.test(r.text), `status: ${r.text}`);
  check((await page.evaluate(() => window.tomolimb.busyWorkers)) === 0, 'workers still busy after the error');
  const bar = await page.evaluate(() => document.getElementById('p-prepare').value);
  // Longer than the remaining photos would take: nothing from the ended run arrives.
  await page.waitForTimeout(4000);
  const later = { state: await page.getAttribute('[data-testid=status]', 'data-state'), text: await page.textContent('[data-testid=status]') };
  check(later.state === 'error' && later.text === r.text, `the status changed after the error: ${later.state}: ${later.text}`);
  check((await page.evaluate(() => document.getElementById('p-prepare').value)) === bar, 'progress moved after the error');
  const marked = await page.$$eval('#photo-list li', (els) => els.filter((e) => /truncated|damaged/.test(e.textContent)).map((e) => e.querySelector('.pname')?.textContent ?? ''));
  check(marked.length === 1 && /view_011\.jpg/.test(marked[0]), `photos marked: ${JSON.stringify(marked)}`);
  check(!(await page.isDisabled('[data-testid=reconstruct]')), 'Build is available again');
  // Fixed without reloading: the good photo in its place, build again.
  await page.setInputFiles('[data-testid=photos]', photoFiles);
  await page.waitForFunction((n) => document.querySelectorAll('#photo-list li').length === n, photoFiles.length);
  await fillCalibration(page);
  const again = await buildAndWait(page);
  check(again.state === 'done', `after fixing the photo: ${again.text}`);
  rmSync(dir, { recursive: true, force: true });
});

await test('the thesis method: the sample builds, the 3D view gets at most 500,000 triangles (the STL all of them), the circumferences are explained', async () => {
  await page.evaluate(() => (document.getElementById('method').closest('details').open = true));
  await page.selectOption('#method', 'fbp');
  try {
    const r = await buildAndWait(page);
    check(r.state === 'done', `fbp: ${r.text}`);
    const rep = await page.evaluate(() => window.tomolimb.report);
    check(rep.method === 'fbp', `method ${rep.method}`);
    const model = await page.textContent('#summary');
    const shown = /lighter copy of ([\d,]+)/.exec(model);
    if (rep.mesh.triangles > 500_000) check(shown && Number(shown[1].replace(/,/g, '')) <= 500_000, `the view's mesh: ${model}`);
    const stl = await download(page, 'download-stl');
    check(new DataView(stl.buffer, stl.byteOffset).getUint32(80, true) === rep.mesh.triangles, 'the STL has every triangle of the model');
    check(await page.isVisible('#levels-note'), 'the circumference note is shown');
    check(/ragged/.test(await page.textContent('#levels-note')), 'the note explains the ragged outline');
    console.log(`       fbp build ${((r.t1 - r.t0) / 1000).toFixed(2)} s, model ${rep.mesh.triangles.toLocaleString('en')} triangles, view ${shown ? shown[1] : 'the model'}`);
  } finally {
    await page.selectOption('#method', 'hull');
  }
  const back = await buildAndWait(page);
  check(back.state === 'done' && !(await page.isVisible('#levels-note')), 'the default method shows no note');
});

await test('HEIC photos get a plain message', async () => {
  const heic = join(served, 'IMG_0001.HEIC');
  writeFileSync(heic, Buffer.from('not really a heic'));
  await page.setInputFiles('[data-testid=photos]', [heic]);
  await page.waitForSelector('#photos-error:not([hidden])');
  const msg = await page.textContent('#photos-error');
  check(/HEIC/.test(msg) && /JPEG/.test(msg), `message: ${msg}`);
  await page.setInputFiles('[data-testid=photos]', photoFiles);
});

await test('Cancel stops the work at once and a rerun works; a worker crash is reported and the worker replaced', async () => {
  await page.click('[data-testid=reconstruct]');
  await page.waitForFunction(() => document.getElementById('p-prepare').value >= 2, null, { timeout: 60_000 });
  const t0 = Date.now();
  await page.click('#cancel');
  await page.waitForSelector('[data-testid=status][data-state=cancelled]', { timeout: 5000 });
  check(Date.now() - t0 < 2000, 'cancel took too long');
  const crash = await page.evaluate(() => window.tomolimb.crashWorker().then(() => 'no error', (e) => e.message));
  check(/stopped unexpectedly/.test(crash) && /restarted/.test(crash), `crash message: ${crash}`);
  const r = await buildAndWait(page);
  check(r.state === 'done', `after cancel and crash: ${r.text}`);
});

await test('photos dropped on the page are taken in natural order, and the order can be fixed with the keyboard', async () => {
  // A drop of three files (built in the page: a synthetic drag has no folder entries).
  await page.evaluate(async () => {
    const dt = new DataTransfer();
    for (const n of ['shot_10.jpg', 'shot_2.jpg', 'shot_1.jpg']) {
      const blob = await (await fetch('./sample/view_000.jpg')).blob();
      dt.items.add(new File([blob], n, { type: 'image/jpeg' }));
    }
    document.getElementById('drop').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  });
  await page.waitForFunction(() => document.querySelectorAll('#photo-list li').length === 3);
  const names = () => page.$$eval('#photo-list .pname', (els) => els.map((e) => e.textContent));
  check(JSON.stringify(await names()) === JSON.stringify(['1. shot_1.jpg', '2. shot_2.jpg', '3. shot_10.jpg']), `dropped order: ${await names()}`);
  await page.focus('button[aria-label="Move shot_1.jpg later"]');
  await page.keyboard.press('Enter');
  check((await names())[1] === '2. shot_1.jpg', `after moving: ${await names()}`);
  check(await page.evaluate(() => document.activeElement?.getAttribute('aria-label') === 'Move shot_1.jpg later'), 'focus stays on the moved photo');
  check(/order changed by hand/.test(await page.textContent('#photo-count')), 'the changed order is pointed out');
  await page.click('#sort-name');
  check((await names())[0] === '1. shot_1.jpg', 'sort by name restores the order');
});

await test('Load sample loads the photos and their calibration', async () => {
  await page.click('#load-sample');
  await page.waitForFunction((n) => document.querySelectorAll('#photo-list li').length === n, cal.views, { timeout: 30_000 });
  check(Number(await page.inputValue('[data-testid=distance-mm]')) === cal.distance_mm, 'distance from the sample');
  check(Number(await page.inputValue('[data-testid=camera-height-mm]')) === cal.camera_height_mm, 'camera height from the sample');
});

await test('settings persist on the device between visits', async () => {
  await page.fill('[data-testid=camera-height-mm]', '118');
  await page.reload();
  check((await page.inputValue('[data-testid=camera-height-mm]')) === '118', 'camera height not kept');
  check((await page.inputValue('[data-testid=distance-mm]')) === String(cal.distance_mm), 'distance not kept');
  await page.fill('[data-testid=camera-height-mm]', String(cal.camera_height_mm));
});

await test('saved set-ups: import one, pick it, build with it, save the measured one, and they are still there after a reload', async () => {
  const rigPath = join(served, 'room-2.json');
  const W = hostedReport.camera.photo_width, H = hostedReport.camera.photo_height;
  writeFileSync(rigPath, JSON.stringify({ tomolimb_rig: 1, name: 'Room 2 lazy Susan', distance_mm: cal.distance_mm, camera_height_mm: cal.camera_height_mm, focal_px: cal.focal_px, focal_photo_width: W, focal_photo_height: H }));
  await page.setInputFiles('[data-testid=photos]', photoFiles);
  await page.fill('[data-testid=distance-mm]', '');
  await page.fill('[data-testid=camera-height-mm]', '');
  // Importing keeps it and picks it: the form shows its values.
  await page.setInputFiles('[data-testid=import-rig]', rigPath);
  await page.waitForFunction(() => document.querySelector('[data-testid=rig-select]').selectedOptions[0]?.textContent === 'Room 2 lazy Susan', null, { timeout: 5000 });
  check(Number(await page.inputValue('[data-testid=distance-mm]')) === cal.distance_mm, 'the set-up fills the distance');
  check(Number(await page.inputValue('[data-testid=camera-height-mm]')) === cal.camera_height_mm, 'the set-up fills the camera height');
  let r = await buildAndWait(page);
  check(r.state === 'done', `build with the set-up: ${r.text}`);
  const rep = await page.evaluate(() => window.tomolimb.report);
  check(rep.camera.focal_source === 'rig', `the set-up's focal length is used (source ${rep.camera.focal_source})`);
  check(rep.camera.distance_mm === cal.distance_mm && rep.camera.camera_height_given_mm === cal.camera_height_mm, 'the set-up gives the distance and the camera height');
  checkAccuracy(rep);
  // What the app saw: the camera as given and used, each photo's turn, the base line on the photo.
  await page.waitForFunction(() => document.querySelectorAll('#camera-table tbody tr').length >= 7 && document.querySelectorAll('#turn-svg rect').length >= 36, null, { timeout: 10_000 });
  check(/saved set-up/.test(await page.textContent('#camera-table')), 'the camera table says what came from the saved set-up');
  const cyan = await page.evaluate(() => {
    const c = document.getElementById('photo-canvas');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] < 60 && d[i + 1] > 170 && d[i + 2] > 220) n++;
    return n;
  });
  check(rep && cyan > 50, `the base line is drawn on the photo (${cyan} pixels of its colour)`);
  // Save the set-up as the photos measured it, under a new name.
  check(await page.isVisible('#save-rig-box'), '"Save this set-up" is offered after the build');
  await page.fill('[data-testid=rig-name]', 'Room 3 white lazy Susan');
  await page.click('[data-testid=save-rig]');
  await page.waitForFunction(() => document.querySelector('[data-testid=rig-select]').selectedOptions[0]?.textContent === 'Room 3 white lazy Susan', null, { timeout: 5000 });
  const exported = JSON.parse((await download(page, 'export-rig')).toString('utf8'));
  check(exported.tomolimb_rig === 1 && exported.name === 'Room 3 white lazy Susan', `exported profile: ${JSON.stringify(exported)}`);
  check(exported.camera_height_mm === rep.camera.camera_height_mm && exported.distance_mm === rep.camera.distance_mm, 'the saved set-up is the one the photos measured');
  check(!Object.values(exported).includes(null), 'no empty values in the exported profile');
  // The command line takes the exported file as it is.
  const exportedPath = join(served, 'exported.json');
  writeFileSync(exportedPath, JSON.stringify(exported));
  const out = mkdtempSync(join(tmpdir(), 'tomolimb-cli-rig-'));
  const cli = spawnSync(process.execPath, [join(root, 'cli/tomolimb.mjs'), 'reconstruct', sampleDir, '--out', out, '--rig', exportedPath, '--quiet'], { encoding: 'utf8' });
  rmSync(out, { recursive: true, force: true });
  check(cli.status === 0, `the command line refuses the exported set-up: ${cli.stderr}`);
  // Still there after a reload, still picked.
  await page.reload();
  const names = await page.$$eval('[data-testid=rig-select] option', (os) => os.map((o) => o.textContent));
  check(names.includes('Room 2 lazy Susan') && names.includes('Room 3 white lazy Susan'), `after a reload the set-ups are ${names.join(', ')}`);
  check((await page.$eval('[data-testid=rig-select]', (s) => s.selectedOptions[0].textContent)) === 'Room 3 white lazy Susan', 'the picked set-up is kept');
  // Rename one, delete the other (and undo once).
  await page.click('[data-testid=rename-rig]');
  await page.fill('[data-testid=rig-new-name]', 'Room 3');
  await page.press('[data-testid=rig-new-name]', 'Enter');
  await page.waitForFunction(() => [...document.querySelectorAll('[data-testid=rig-select] option')].some((o) => o.textContent === 'Room 3'));
  check((await page.getAttribute('[data-testid=status]', 'data-state')) !== 'running', 'Enter in the name does not start a build');
  await page.selectOption('[data-testid=rig-select]', { label: 'Room 2 lazy Susan' });
  await page.click('[data-testid=delete-rig]');
  await page.click('[data-testid=undo-delete-rig]');
  await page.waitForFunction(() => document.querySelector('[data-testid=rig-select]').selectedOptions[0]?.textContent === 'Room 2 lazy Susan');
  await page.click('[data-testid=delete-rig]');
  await page.reload();
  const left = await page.$$eval('[data-testid=rig-select] option', (os) => os.slice(1).map((o) => o.textContent));
  check(JSON.stringify(left) === JSON.stringify(['Room 3']), `after rename and delete: ${left.join(', ')}`);
  // Back to typing the measurements, as the tests after this one expect.
  await page.selectOption('[data-testid=rig-select]', '');
  await page.evaluate(() => {
    for (const id of ['turntableDiameter', 'pitch', 'roll', 'k1', 'k2', 'step']) {
      const el = document.getElementById(id);
      el.value = '';
      el.dispatchEvent(new Event('input', { bubbles: true }));
    }
    const d = document.getElementById('direction');
    d.value = 'auto';
    d.dispatchEvent(new Event('change', { bubbles: true }));
  });
  await fillCalibration(page);
  if (shots) await page.screenshot({ path: join(shots, 'set-ups.png'), fullPage: true });
});

await test('offline: after one visit the app reloads and reconstructs with the network off', async () => {
  await page.evaluate(async () => {
    await navigator.serviceWorker.ready;
    if (!navigator.serviceWorker.controller) await new Promise((r) => navigator.serviceWorker.addEventListener('controllerchange', r, { once: true }));
  });
  const cached = await page.evaluate(async () => {
    const keys = await caches.keys();
    const c = await caches.open(keys.find((k) => k.startsWith('tomolimb-')));
    return (await c.keys()).map((r) => r.url);
  });
  check(cached.some((u) => u.endsWith('.wasm')), 'the .wasm is not precached');
  await context.setOffline(true);
  try {
    await page.reload();
    await page.setInputFiles('[data-testid=photos]', photoFiles);
    await fillCalibration(page, false);
    const r = await buildAndWait(page);
    check(r.state === 'done', `offline: ${r.text}`);
    const rep = await page.evaluate(() => window.tomolimb.report);
    check(Math.abs(rep.volume_ml - hostedReport.volume_ml) < 1e-9, 'offline gives the same volume as online');
  } finally {
    await context.setOffline(false);
  }
});

await test('a new version is offered and taken on request; old caches are deleted', async () => {
  const before = await page.evaluate(async () => (await caches.keys()).filter((k) => k.startsWith('tomolimb-')));
  const sw = readFileSync(join(served, 'sw.js'), 'utf8').replace(/const VERSION = '([^']+)'/, "const VERSION = '$1-next'");
  writeFileSync(join(served, 'sw.js'), sw);
  await page.reload();
  await page.waitForSelector('#update:not([hidden])', { timeout: 20_000 });
  await Promise.all([page.waitForEvent('load'), page.click('#update-now')]);
  await page.waitForFunction(async () => (await caches.keys()).some((k) => k.endsWith('-next')), null, { timeout: 10_000 });
  const after = await page.evaluate(async () => (await caches.keys()).filter((k) => k.startsWith('tomolimb-')));
  check(after.length === 1 && after[0] !== before[0], `caches before ${before}, after ${after}`);
});
await context.close();

// ---- the photo guide, the photo check, installing (issue 12) ------------------------
const renderBin = join(root, 'wasm-core/target/release/tomolimb-render');
/** A small rendered set (36 photos, 480 x 640) with photo 13 blurred: the photo check's case in the browser. */
function renderBlurredSet() {
  if (!existsSync(renderBin)) throw new Error(`${renderBin} is missing (npm test builds it)`);
  const base = ['--shape', 'cylinder:r=40,h=220,x=25', '--views', '36', '--distance-mm', '750', '--focal-35mm', '50', '--width', '480', '--height', '640', '--camera-height-mm', '110', '--noise', '2', '--format', 'jpg', '--quality', '92', '--colour', 'plaster'];
  const dirs = ['plain', 'blurred'].map((k) => mkdtempSync(join(tmpdir(), `tomolimb-e2e-${k}-`)));
  for (const [i, extra] of [[], ['--blur', '3']].entries()) {
    const r = spawnSync(renderBin, [...base, ...extra, '--out', dirs[i]], { encoding: 'utf8' });
    if (r.status !== 0) throw new Error(`tomolimb-render failed: ${r.stderr}`);
  }
  cpSync(join(dirs[1], 'view_012.jpg'), join(dirs[0], 'view_012.jpg'));
  rmSync(dirs[1], { recursive: true, force: true });
  return { dir: dirs[0], files: readdirSync(dirs[0]).filter((f) => f.endsWith('.jpg')).sort().map((f) => join(dirs[0], f)) };
}

async function hostedPage() {
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 800 }, acceptDownloads: true });
  watch(ctx);
  const p = await ctx.newPage();
  watchPage(p);
  await p.goto(url);
  return { ctx, p };
}

await test('the photo guide opens before any photo, is drawn inline, works in another language and closes with Escape', async () => {
  const { ctx, p } = await hostedPage();
  try {
    // What the page loads by itself (icon, manifest, worker) first: then nothing for the guide.
    await p.waitForLoadState('networkidle');
    const requests = [];
    p.on('request', (r) => requests.push(r.url()));
    check((await p.locator('#photo-list li').count()) === 0, 'no photos yet');
    await p.focus('[data-testid=guide-open]');
    await p.keyboard.press('Enter');
    await p.waitForSelector('[data-testid=guide][open]');
    const steps = await p.$$eval('[data-testid=guide] .guide-steps li', (ls) => ls.map((l) => ({ svg: !!l.querySelector('svg'), title: l.querySelector('h3').textContent, text: l.querySelector('p').textContent })));
    check(steps.length === 7 && steps.every((s) => s.svg && s.title && s.text && !s.title.startsWith('guide.')), `seven drawn steps with their words: ${JSON.stringify(steps.map((s) => s.title))}`);
    const all = await p.textContent('[data-testid=guide]');
    for (const words of ['70 to 80 cm', 'centre of the turntable', 'top of the turntable', '36 photos', 'AE/AF', 'matt']) check(all.includes(words), `the guide says "${words}"`);
    check(requests.length === 0, `the guide fetched ${requests.join(', ')}`);
    check(await p.evaluate(() => document.activeElement?.closest('[data-testid=guide]') !== null), 'focus is in the guide');
    // Another language: every step's words change, none is a bare key.
    await p.evaluate(() => window.tomolimb.setLanguage('fr'));
    const fr = await p.$$eval('[data-testid=guide] .guide-steps h3', (hs) => hs.map((h) => h.textContent));
    check(fr[0] === 'Un fond uni' && fr.every((t, i) => t !== steps[i].title && !t.startsWith('guide.')), `French titles: ${fr.join(' | ')}`);
    check((await p.textContent('#guide-title')) === 'Comment prendre les photos', 'the title in French');
    await p.keyboard.press('Escape');
    await p.waitForSelector('[data-testid=guide]:not([open])', { state: 'attached' });
    check(await p.evaluate(() => document.activeElement?.dataset.testid === 'guide-open'), 'focus back on the button that opened it');
    check((await p.textContent('[data-testid=guide-open]')) === 'Comment prendre les photos', 'the button in French too');
    await p.evaluate(() => window.tomolimb.setLanguage('en'));
  } finally {
    await ctx.close();
  }
});

await test('the photo check flags a blurred photo as soon as the photos are dropped, the build goes ahead, report.json carries the flag', async () => {
  const set = renderBlurredSet();
  const { ctx, p } = await hostedPage();
  try {
    await p.setInputFiles('[data-testid=photos]', set.files);
    await p.waitForSelector('[data-testid=photo-check][data-state=done]', { timeout: 60_000 });
    const flags = await p.$$eval('[data-testid=photo-flag]', (fs) => fs.map((f) => ({ key: f.dataset.flag, text: f.textContent, photo: f.closest('li').querySelector('.pname').textContent })));
    check(flags.length === 1 && flags[0].key === 'photo_check.blurred' && flags[0].photo.includes('view_012.jpg'), `flags: ${JSON.stringify(flags)}`);
    check(/^Retake photo 13: it is blurred/.test(flags[0].text) && /Hold the camera still/.test(flags[0].text), `the flag says what to do: ${flags[0].text}`);
    check(/1 problem/.test(await p.textContent('[data-testid=photo-check]')), 'the summary counts it');
    // In French, the same flag in French words.
    await p.evaluate(() => window.tomolimb.setLanguage('fr'));
    check(/^Refaites la photo 13/.test(await p.textContent('[data-testid=photo-flag]')), 'the flag in French');
    await p.evaluate(() => window.tomolimb.setLanguage('en'));
    // Built anyway, with the set-up typed now.
    await p.fill('[data-testid=distance-mm]', '750');
    await p.fill('[data-testid=camera-height-mm]', '110');
    const r = await buildAndWait(p);
    check(r.state === 'done', `status: ${r.state}: ${r.text}`);
    const rep = JSON.parse((await download(p, 'download-report')).toString('utf8'));
    check(JSON.stringify(rep.photo_check.map((f) => [f.photo, f.key, f.values.number])) === JSON.stringify([['view_012.jpg', 'photo_check.blurred', 13]]), `report.json photo_check: ${JSON.stringify(rep.photo_check)}`);
    check((await p.locator('[data-testid=photo-flag]').count()) === 1, 'the flag stays beside the photo after the build');
    // Dropped again with the set-up typed: the build takes the checked photos as they are.
    await p.setInputFiles('[data-testid=photos]', set.files);
    await p.waitForSelector('[data-testid=photo-check][data-state=done]', { timeout: 60_000 });
    const again = await buildAndWait(p);
    check(again.state === 'done', `second build: ${again.text}`);
    const rep2 = await p.evaluate(() => window.tomolimb.report);
    check(await p.evaluate(() => window.tomolimb.segmentedEarlier), 'the second build decoded the photos again');
    check(Math.abs(rep2.volume_ml - rep.volume_ml) < 1e-9 && rep2.photo_check.length === 1, 'the same model and flags from the checked photos');
  } finally {
    await ctx.close();
    rmSync(set.dir, { recursive: true, force: true });
  }
});

await test('the photo check finds nothing to retake in the sample', async () => {
  const { ctx, p } = await hostedPage();
  try {
    await p.setInputFiles('[data-testid=photos]', photoFiles);
    await p.waitForSelector('[data-testid=photo-check][data-state=done]', { timeout: 90_000 });
    check((await p.locator('[data-testid=photo-flag]').count()) === 0, 'no flag on the sample');
    check((await p.textContent('[data-testid=photo-check]')) === 'Photo check: nothing to retake.', await p.textContent('[data-testid=photo-check]'));
  } finally {
    await ctx.close();
  }
});

await test('installable: the manifest has what Chromium asks for, and the Install button appears with beforeinstallprompt and asks its prompt', async () => {
  const { ctx, p } = await hostedPage();
  try {
    const href = await p.getAttribute('link[rel=manifest]', 'href');
    const m = await p.evaluate(async (h) => (await fetch(h)).json(), href);
    check(m.name && m.short_name && m.start_url && m.scope && m.display === 'standalone', `manifest fields: ${JSON.stringify(m)}`);
    for (const size of ['192x192', '512x512']) {
      const icon = m.icons.find((i) => i.sizes === size && i.type === 'image/png');
      check(icon, `a ${size} PNG icon`);
      const got = await p.evaluate(async (src) => {
        const r = await fetch(src);
        const b = await createImageBitmap(await r.blob());
        return { ok: r.ok, w: b.width, h: b.height };
      }, icon.src);
      check(got.ok && `${got.w}x${got.h}` === size, `${icon.src}: ${JSON.stringify(got)}`);
    }
    check(m.icons.some((i) => i.type === 'image/svg+xml' && i.sizes === 'any'), 'the SVG icon for any size');
    check(!(await p.isVisible('[data-testid=install]')), 'no Install button before the browser offers it');
    check(!(await p.isVisible('[data-testid=usb-note]')), 'the hosted edition has no USB note');
    await p.evaluate(() => {
      const e = new Event('beforeinstallprompt', { cancelable: true });
      e.prompt = () => {
        window.__prompted = (window.__prompted ?? 0) + 1;
        return Promise.resolve({ outcome: 'accepted' });
      };
      window.dispatchEvent(e);
      window.__prevented = e.defaultPrevented;
    });
    await p.waitForSelector('[data-testid=install]:visible');
    check(await p.evaluate(() => window.__prevented), 'the browser’s own prompt is held back for the button');
    check((await p.textContent('[data-testid=install]')) === 'Install tomolimb', 'the button says what it does');
    await p.click('[data-testid=install]');
    await p.waitForFunction(() => window.__prompted === 1);
    await p.evaluate(() => window.dispatchEvent(new Event('appinstalled')));
    await p.waitForSelector('#install-note:visible');
    check(!(await p.isVisible('[data-testid=install]')), 'no Install button once installed');
    // The install dialog's words follow the page's language: the link points at that language's manifest,
    // which differs from the English one only in its name, description and lang.
    for (const lang of ['ms', 'fr', 'es', 'en']) {
      await p.selectOption('[data-testid=language]', lang);
      const h = await p.getAttribute('link[rel=manifest]', 'href');
      check(h === (lang === 'en' ? './manifest.webmanifest' : `./manifest.${lang}.webmanifest`), `${lang}: the manifest link is ${h}`);
      const ml = await p.evaluate(async (u) => (await fetch(u)).json(), h);
      check(ml.lang === lang && ml.name && ml.description, `${lang}: manifest ${JSON.stringify(ml).slice(0, 200)}`);
      check(lang === 'en' ? ml.name === m.name : ml.name !== m.name && ml.description !== m.description, `${lang}: the manifest's name is not in ${lang}: ${ml.name}`);
      check(JSON.stringify({ ...ml, lang: 0, name: 0, description: 0 }) === JSON.stringify({ ...m, lang: 0, name: 0, description: 0 }), `${lang}: the manifest differs in more than its words`);
    }
  } finally {
    await ctx.close();
  }
});

await test('the one-file edition says on its first screen that it works from a USB stick, and how to open it', async () => {
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  watch(ctx);
  const p = await ctx.newPage();
  watchPage(p);
  try {
    await p.goto(pathToFileURL(join(dist, 'tomolimb.html')).href);
    await p.waitForSelector('[data-testid=usb-note]:visible');
    const text = await p.textContent('[data-testid=usb-note]');
    for (const words of ['USB', 'without internet', 'double-click', 'Ctrl+O']) check(text.includes(words), `the note says "${words}": ${text}`);
    const box = await p.locator('[data-testid=usb-note]').boundingBox();
    check(box && box.y + box.height <= 800, 'the note is on the first screen');
    check(!(await p.isVisible('[data-testid=install]')), 'no Install button in the one-file edition');
    await p.click('[data-testid=guide-open]');
    await p.waitForSelector('[data-testid=guide][open]');
    check((await p.locator('[data-testid=guide] svg').count()) === 7, 'the guide is drawn in the one-file edition too');
  } finally {
    await ctx.close();
  }
});

await test('dist/tomolimb.html opened from file:// reconstructs the sample', async () => {
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 800 }, acceptDownloads: true });
  watch(ctx);
  const p = await ctx.newPage();
  watchPage(p);
  await p.goto(pathToFileURL(join(dist, 'tomolimb.html')).href);
  await p.setInputFiles('[data-testid=photos]', photoFiles);
  await fillCalibration(p);
  const r = await buildAndWait(p);
  check(r.state === 'done', `file://: ${r.text}`);
  const rep = await p.evaluate(() => window.tomolimb.report);
  check(Math.abs(rep.volume_ml - hostedReport.volume_ml) < 1e-9, 'the one-file edition gives the same volume');
  const stl = await download(p, 'download-stl');
  check(core.readStl(new Uint8Array(stl), 'model.stl').closed, 'STL from the one-file edition is not closed');
  if (shots) await p.screenshot({ path: join(shots, 'single-file.png'), fullPage: false });
  await ctx.close();
});

await test('the library in the browser: iradonStack spread over two module Workers equals the page-thread result', async () => {
  // build/lib served beside the app, on a page of its own (a fresh context: no service worker).
  cpSync(join(root, 'build/lib'), join(served, 'lib'), { recursive: true });
  writeFileSync(join(served, 'lib/blank.html'), '<!doctype html><link rel="icon" href="data:,"><title>library</title>');
  const ctx = await browser.newContext();
  watch(ctx);
  const p = await ctx.newPage();
  watchPage(p);
  try {
    await p.goto(`${url}lib/blank.html`);
    const r = await p.evaluate(async () => {
      const lib = await import('./index.js');
      const n = 64, views = 36, slices = 6;
      const thetas = Float64Array.from({ length: views }, (_, k) => k * 10);
      const sinos = new Float32Array(slices * n * views);
      for (let z = 0; z < slices; z++) for (let d = 0; d < n; d++) for (let k = 0; k < views; k++) sinos[(z * n + d) * views + k] = Math.abs(d - 32 - 5 * Math.cos(k)) <= 10 + z ? 1 : 0;
      const here = await lib.iradonStack(sinos, slices, n, thetas, { workers: 0 });
      const spread = await lib.iradonStack(sinos, slices, n, thetas, { workers: 2 });
      lib.closeWorkers();
      let same = here.length === spread.length;
      for (let i = 0; same && i < here.length; i++) same = here[i] === spread[i];
      return { same, length: here.length, sum: here.reduce((a, b) => a + b, 0) };
    });
    check(r.same && r.length === 6 * 64 * 64 && r.sum > 0, `results: ${JSON.stringify(r)}`);
  } finally {
    await ctx.close();
  }
});

/**
 * A small rendered set on a grey wall with a white turntable (36 photos,
 * 800 x 600): a cylinder off the axis, so that it moves across the photos as
 * the table turns. The background is learned from it, so marks work on it.
 */
function renderGreyWall() {
  check(existsSync(renderBin), `${renderBin} is missing (npm test builds it)`);
  const dir = mkdtempSync(join(tmpdir(), 'tomolimb-wall-'));
  const r = spawnSync(renderBin, ['--shape', 'cylinder:r=40,h=200,x=30', '--views', '36', '--distance-mm', '750', '--focal-35mm', '28', '--width', '800', '--height', '600',
    '--camera-height-mm', '130', '--pitch-deg', '3', '--light', 'room', '--background', '150,150,148', '--disc-radius-mm', '160', '--disc-colour', 'white',
    '--colour', 'plaster', '--noise', '2', '--blur', '0.5', '--quality', '90', '--levels-mm', '40,80,120,160', '--out', dir], { encoding: 'utf8' });
  check(r.status === 0, `the renderer failed: ${r.stderr}`);
  const truth = JSON.parse(readFileSync(join(dir, 'truth.json'), 'utf8'));
  return { dir, truth, files: readdirSync(dir).filter((f) => f.endsWith('.jpg')).sort().map((f) => join(dir, f)) };
}

await test('on a grey wall the learned background is shown, and a background mark over the model’s top cuts it in every photo', async () => {
  const { dir, truth: t, files } = renderGreyWall();
  const ctx = await browser.newContext({ viewport: { width: 1366, height: 768 }, acceptDownloads: true });
  watch(ctx);
  const p = await ctx.newPage();
  watchPage(p);
  try {
    await p.goto(url);
    await p.setInputFiles('[data-testid=photos]', files);
    await p.fill('[data-testid=distance-mm]', '750');
    await p.fill('[data-testid=camera-height-mm]', String(Math.round(t.calibration.camera_height_mm)));
    await p.fill('[data-testid=focal-px]', String(t.calibration.focal_px));
    await p.fill('[data-testid=levels-mm]', '40,80,120,160');
    const first = await buildAndWait(p, 240_000);
    check(first.state === 'done', `the first build: ${first.text}`);
    const before = JSON.parse((await download(p, 'download-report')).toString('utf8'));
    await p.waitForFunction(() => !document.getElementById('background-canvas').hidden && document.getElementById('background-canvas').width > 1, null, { timeout: 10_000 });
    check(/Learned from 36 photos/.test(await p.textContent('#background-said')), 'the learned background is described');
    check(/turntable was found/.test(await p.textContent('#background-said')), 'the turntable is found in it');
    if (shots) await p.locator('#inspector-body').screenshot({ path: join(shots, 'learned-background.png') });
    // Mark the background, large, over the top of the model in the first
    // photo: the top of every photo's outline goes, and the model is shorter.
    await p.check('[data-testid=mark-background]');
    await p.selectOption('#mark-size', 'large');
    const c = p.locator('#photo-canvas');
    const box = await c.boundingBox();
    // The canvas shows the crop around the model; its top edge plus a margin is the model's top.
    const top = await p.evaluate(() => {
      const cv = document.getElementById('photo-canvas');
      const ctx = cv.getContext('2d');
      const img = ctx.getImageData(0, 0, cv.width, cv.height).data;
      for (let y = 0; y < cv.height; y++) for (let x = 0; x < cv.width; x++) {
        const o = (y * cv.width + x) * 4;
        if (img[o] === 40 && img[o + 1] === 220 && img[o + 2] === 90) return { x: x / cv.width, y: y / cv.height };
      }
      return null;
    });
    check(top !== null, 'the outline is drawn on the photo');
    await c.click({ position: { x: top.x * box.width, y: top.y * box.height } });
    check((await p.locator('#marks-list li').count()) === 1, 'the mark is listed');
    check(/every photo/.test(await p.textContent('#marks-list')), 'a background mark counts in every photo');
    await p.click('[data-testid=marks-rebuild]');
    await p.waitForSelector('[data-testid=status][data-state=running]', { timeout: 10_000 });
    await p.waitForSelector('[data-testid=status][data-state=done], [data-testid=status][data-state=error]', { timeout: 240_000 });
    const after = JSON.parse((await download(p, 'download-report')).toString('utf8'));
    console.log(`       height ${before.height_mm.toFixed(1)} mm (truth ${t.height_mm.toFixed(1)}), ${after.height_mm.toFixed(1)} mm with a background mark over the top`);
    check(after.height_mm < before.height_mm - 3, `the marked top is cut: height ${before.height_mm.toFixed(1)} -> ${after.height_mm.toFixed(1)} mm`);
    // Removing the mark and building again gives the first model back.
    await p.click('#marks-list li button');
    check((await p.locator('#marks-list li').count()) === 0, 'the mark is removed');
    await buildAndWait(p, 240_000);
    const again = JSON.parse((await download(p, 'download-report')).toString('utf8'));
    check(Math.abs(again.height_mm - before.height_mm) < 0.01, `without the mark the height is back: ${again.height_mm} vs ${before.height_mm}`);
  } finally {
    await ctx.close();
    rmSync(dir, { recursive: true, force: true });
  }
});

// ---- keyboard only (issue 12, item 5) -----------------------------------------------
/** What has the focus, for messages. */
const focusedName = (p) => p.evaluate(() => {
  const a = document.activeElement;
  return !a || a === document.body ? 'nothing' : `${a.tagName.toLowerCase()}${a.id ? `#${a.id}` : ''}${a.dataset.testid ? `[data-testid=${a.dataset.testid}]` : ''} "${(a.textContent ?? '').trim().slice(0, 30)}"`;
});
/** Whether the focus is on `selector`. */
const focusOn = (p, selector) => p.evaluate((s) => document.activeElement?.matches(s) ?? false, selector);
/**
 * Tab (Shift+Tab with `back`) until the focus is on `selector`, at most `max`
 * presses: an element the keyboard cannot reach fails the test here.
 */
async function tabTo(p, selector, { back = false, max = 30 } = {}) {
  for (let i = 0; i <= max; i++) {
    if (i > 0 || !(await focusOn(p, selector))) await p.keyboard.press(back ? 'Shift+Tab' : 'Tab');
    if (await focusOn(p, selector)) {
      // Where the focus is must show (a visually hidden file input shows it on its label).
      const shown = await p.evaluate(() => {
        const a = document.activeElement;
        const el = a.classList.contains('visually-hidden') && a.labels?.length ? a.labels[0] : a;
        return getComputedStyle(el).outlineStyle !== 'none';
      });
      check(shown, `${selector} has the focus but shows no focus outline`);
      return i + 1;
    }
  }
  throw new Error(`${selector} is not reached by ${back ? 'Shift+Tab' : 'Tab'} in ${max + 1} presses (the focus is on ${await focusedName(p)})`);
}
/** Type into the focused field, replacing what it holds. */
async function typeHere(p, text) {
  await p.keyboard.press('Control+A');
  await p.keyboard.press('Delete');
  await p.keyboard.type(text);
}

await test('keyboard only: photos chosen, set-up typed, built, the 3D view turned and zoomed, the reference level set, the inspector and its marks, the STL saved; no mouse', async () => {
  // No .click(), no mouse, no page.fill or focus() on the app's controls:
  // only keys, and the focus checked at each step.
  const { dir, truth: t, files } = renderGreyWall();
  const ctx = await browser.newContext({ viewport: { width: 1366, height: 768 }, acceptDownloads: true });
  watch(ctx);
  const p = await ctx.newPage();
  watchPage(p);
  try {
    await p.goto(url);
    // The photos: Tab to the input behind "Choose photos…", Space opens the file chooser.
    await tabTo(p, '[data-testid=photos]', { max: 8 });
    // Pressed again if no chooser opens (a keyboard user would): Chromium
    // once let a press on a page still settling go by without one.
    let chooser = null;
    for (let i = 0; i < 3 && !chooser; i++) {
      [chooser] = await Promise.all([p.waitForEvent('filechooser', { timeout: 10_000 }).catch(() => null), p.keyboard.press('Space')]);
    }
    if (!chooser) throw new Error('Space on the photo input opened no file chooser in 3 presses');
    check(chooser.isMultiple(), 'the chooser takes several photos');
    await chooser.setFiles(files);
    await p.waitForFunction((n) => document.querySelectorAll('#photo-list li').length === n, files.length);
    // Past the list (four buttons a photo) to the set-up, and its fields in order.
    await tabTo(p, '#skip-photos', { max: 8 });
    check(await p.evaluate(() => document.getElementById('skip-photos').checkVisibility() && document.getElementById('skip-photos').getBoundingClientRect().width > 20), 'the skip link shows while it has the focus');
    await p.keyboard.press('Enter');
    check(await focusOn(p, '#h-cal'), `after the skip link the set-up's heading has the focus, not ${await focusedName(p)}`);
    await p.keyboard.press('Tab');
    check(await focusOn(p, '[data-testid=rig-select]'), `then the saved set-up, not ${await focusedName(p)}`);
    for (const [sel, value] of [['[data-testid=distance-mm]', '750'], ['[data-testid=camera-height-mm]', String(Math.round(t.calibration.camera_height_mm))], ['[data-testid=focal-px]', String(t.calibration.focal_px)], ['[data-testid=levels-mm]', '40,80,120,160']]) {
      await tabTo(p, sel, { max: 8 });
      await typeHere(p, value);
      check((await p.evaluate(() => document.activeElement.value)) === value, `${sel} reads ${await p.evaluate(() => document.activeElement.value)}, typed ${value}`);
    }
    // Build with Space; the focus goes to Cancel while it runs and comes back.
    await tabTo(p, '[data-testid=reconstruct]', { max: 10 });
    await p.keyboard.press('Space');
    await p.waitForSelector('[data-testid=status][data-state=running]', { timeout: 10_000 });
    check(await focusOn(p, '#cancel'), `while building, Cancel has the focus, not ${await focusedName(p)}`);
    await p.waitForSelector('[data-testid=status][data-state=done], [data-testid=status][data-state=error]', { timeout: 240_000 });
    check((await p.getAttribute('[data-testid=status]', 'data-state')) === 'done', `the build: ${await p.textContent('[data-testid=status]')}`);
    check(await focusOn(p, '[data-testid=reconstruct]'), `after the build the focus is back on Build, not ${await focusedName(p)}`);
    const built = await p.evaluate(() => window.tomolimb.report);
    // The 3D view: the next stop after Build. Arrows turn it, + and - zoom.
    await p.waitForSelector('#viewer canvas', { timeout: 10_000 });
    await tabTo(p, '#viewer', { max: 3 });
    const cam0 = await p.evaluate(() => window.tomolimb.camera);
    check(cam0, 'the 3D view has a camera');
    for (const k of ['ArrowLeft', 'ArrowLeft', 'ArrowUp']) await p.keyboard.press(k);
    const cam1 = await p.evaluate(() => window.tomolimb.camera);
    const moved = Math.hypot(...cam1.position.map((v, i) => v - cam0.position[i]));
    check(moved > cam0.distance * 0.2 && Math.abs(cam1.distance - cam0.distance) < 1e-6 * cam0.distance, `the arrows turn the view: moved ${moved.toFixed(1)} mm, distance ${cam0.distance.toFixed(1)} -> ${cam1.distance.toFixed(1)} mm`);
    check(JSON.stringify(cam1.target) === JSON.stringify(cam0.target), 'turning keeps the point it turns about');
    await p.keyboard.press('+');
    await p.keyboard.press('+');
    const cam2 = await p.evaluate(() => window.tomolimb.camera);
    check(Math.abs(cam2.distance / cam1.distance - 0.85 ** 2) < 1e-6, `+ zooms in: ${cam1.distance.toFixed(1)} -> ${cam2.distance.toFixed(1)} mm`);
    await p.keyboard.press('-');
    const cam3 = await p.evaluate(() => window.tomolimb.camera);
    check(Math.abs(cam3.distance / cam2.distance - 1 / 0.85) < 1e-6, `- zooms out: ${cam2.distance.toFixed(1)} -> ${cam3.distance.toFixed(1)} mm`);
    // The reference level: back to its field, typed, Enter measures the same model again.
    await tabTo(p, '[data-testid=reference-mm]', { back: true, max: 12 });
    await typeHere(p, '150');
    await p.keyboard.press('Enter');
    await p.waitForFunction(() => window.tomolimb.report?.reference_mm === 150, null, { timeout: 20_000 });
    check(/measured again/i.test(await p.textContent('[data-testid=status]')), `the status says it measured again: ${await p.textContent('[data-testid=status]')}`);
    const ref = await p.evaluate(() => window.tomolimb.report);
    check(ref.volume_ml === built.volume_ml && ref.levels.some((l) => typeof l.below_reference_mm === 'number'), 'the same model, measured from the reference');
    // The inspector from the photo list: the last photo's name opens it, its photo picker has the focus.
    await tabTo(p, '#photo-list li:last-child .pname', { back: true, max: 16 });
    await p.keyboard.press('Enter');
    check(await focusOn(p, '#photo-index'), `the photo's name leads to the inspector's photo picker, not ${await focusedName(p)}`);
    check((await p.evaluate(() => window.tomolimb.inspector.photo)) === files.length - 1, 'the inspector shows the photo asked for');
    await tabTo(p, '#photo-next', { max: 2 });
    await p.keyboard.press('Enter');
    await p.keyboard.press('Space');
    check((await p.evaluate(() => window.tomolimb.inspector.photo)) === 1, `Next photo twice from the last: photo ${await p.evaluate(() => window.tomolimb.inspector.photo)}`);
    // The photo itself: a cross moved by the arrows, marks by Enter and Shift+Enter, Delete removes the nearest.
    const whites = () => p.evaluate(() => {
      const c = document.getElementById('photo-canvas');
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] === 255 && d[i + 1] === 255 && d[i + 2] === 255) n++;
      return n;
    });
    const unfocused = await whites();
    await tabTo(p, '#photo-canvas', { max: 2 });
    check((await whites()) > unfocused + 20, 'the cross shows while the photo has the focus');
    const said = () => p.textContent('[data-testid=photo-cursor]');
    const c0 = await p.evaluate(() => window.tomolimb.inspector.cursor);
    check(/^Cross at \d+, \d+, (inside|outside) the outline$/.test(await said()), `the cross is said where it is: ${await said()}`);
    await p.keyboard.press('ArrowRight');
    const c1 = await p.evaluate(() => window.tomolimb.inspector.cursor);
    await p.keyboard.press('Shift+ArrowDown');
    const c2 = await p.evaluate(() => window.tomolimb.inspector.cursor);
    const step = c1.x - c0.x;
    check(step >= 1 && c1.y === c0.y && c2.x === c1.x && c2.y - c1.y === 10 * step, `arrow and Shift+arrow move the cross: ${JSON.stringify([c0, c1, c2])}`);
    check((await said()).startsWith(`Cross at ${Math.round(c2.x)}, ${Math.round(c2.y)}, `), `the live region follows the cross: ${await said()}`);
    // To the top left corner of the part shown (a margin round the model): outside the outline.
    for (let i = 0; i < 30; i++) await p.keyboard.press('Shift+ArrowUp');
    for (let i = 0; i < 30; i++) await p.keyboard.press('Shift+ArrowLeft');
    const c3 = await p.evaluate(() => window.tomolimb.inspector.cursor);
    check(c3.x < c2.x && c3.y < c2.y && (await said()) === `Cross at ${Math.round(c3.x)}, ${Math.round(c3.y)}, outside the outline`, `in the corner, outside the outline: ${await said()}`);
    await p.keyboard.press('Enter');
    check((await said()) === `Background marked at ${Math.round(c3.x)}, ${Math.round(c3.y)} (every photo)`, `Enter marks the background: ${await said()}`);
    await p.keyboard.press('Shift+Enter');
    check(/^The model marked at \d+, \d+ \(this photo\)$/.test(await said()), `Shift+Enter marks the model: ${await said()}`);
    let marks = await p.evaluate(() => window.tomolimb.inspector.marks);
    check(marks.length === 2 && !marks[0].model && marks[1].model && marks[1].view === 1 && marks[0].x === c3.x && marks[0].y === c3.y, `the marks: ${JSON.stringify(marks)}`);
    check((await p.locator('#marks-list li').count()) === 2, 'both marks are listed');
    if (shots) await p.locator('.insp-grid').screenshot({ path: join(shots, 'keyboard-marks.png') });
    await p.keyboard.press('Delete');
    check(/^The model mark at \d+, \d+ removed$/.test(await said()), `Delete removes the nearest (the later of two at one place): ${await said()}`);
    marks = await p.evaluate(() => window.tomolimb.inspector.marks);
    check(marks.length === 1 && !marks[0].model, `one background mark left: ${JSON.stringify(marks)}`);
    // Page Down: the next photo; the background mark is drawn there too.
    await p.keyboard.press('PageDown');
    check((await p.evaluate(() => window.tomolimb.inspector.photo)) === 2 && /^Photo 3 of 36: /.test(await said()), `Page Down shows the next photo: ${await said()}`);
    // In French, the live region speaks French.
    await p.evaluate(() => window.tomolimb.setLanguage('fr'));
    await p.keyboard.press('ArrowLeft');
    check(/^Croix en \d+, \d+, hors du contour$/.test(await said()), `in French: ${await said()}`);
    await p.evaluate(() => window.tomolimb.setLanguage('en'));
    // The rebuild with the marks is reachable and on; the mark then goes with Delete.
    await tabTo(p, '[data-testid=marks-rebuild]', { max: 12 });
    check(!(await p.isDisabled('[data-testid=marks-rebuild]')), '"Build again with these marks" is on');
    await tabTo(p, '#photo-canvas', { back: true, max: 12 });
    await p.keyboard.press('Delete');
    await p.keyboard.press('Delete');
    check((await said()) === 'No mark on this photo to remove' && (await p.evaluate(() => window.tomolimb.inspector.marks.length)) === 0, `no marks left: ${await said()}`);
    // The STL, by Enter on its button.
    await tabTo(p, '[data-testid=download-stl]', { back: true, max: 30 });
    const [d] = await Promise.all([p.waitForEvent('download'), p.keyboard.press('Enter')]);
    check(d.suggestedFilename() === 'model.stl', `saved as ${d.suggestedFilename()}`);
    const stl = readFileSync(await d.path());
    const m = core.readStl(new Uint8Array(stl), 'model.stl');
    check(m.closed && Math.abs(rel(m.volumeMl, built.volume_ml)) < 0.001, `the STL saved by keyboard: closed ${m.closed}, ${m.volumeMl} ml for ${built.volume_ml} ml`);
    m.free();
    if (shots) await p.screenshot({ path: join(shots, 'keyboard-walk.png'), fullPage: true });
  } finally {
    await ctx.close();
    rmSync(dir, { recursive: true, force: true });
  }
});

await test('saved cases: save the sample build as a case, reload, reopen it (same numbers, model shown), export, delete, import it back; a damaged file gets one sentence; a full disk keeps the earlier cases', async () => {
  const ctx = await browser.newContext({ viewport: { width: 1366, height: 768 }, acceptDownloads: true });
  watch(ctx);
  const p = await ctx.newPage();
  watchPage(p);
  const dir = mkdtempSync(join(tmpdir(), 'tomolimb-cases-'));
  const count = (n, page = p) => page.waitForFunction((n) => document.querySelectorAll('[data-testid=cases-list] li').length === n, n, { timeout: 10_000 });
  // What the page shows of the numbers: the summary, the table, the plot, the warnings.
  const shownNumbers = (page = p) =>
    page.evaluate(() => ({
      report: JSON.stringify(window.tomolimb.shownReport),
      summary: document.getElementById('summary').textContent,
      table: [...document.querySelectorAll('#levels-table tbody tr')].map((tr) => tr.textContent),
      plot: [...document.querySelectorAll('#plot-svg circle')].map((c) => `${c.getAttribute('cx')},${c.getAttribute('cy')}`),
      warnings: document.getElementById('warnings').textContent,
    }));
  const sameNumbers = (a, b, when) => {
    for (const k of Object.keys(a)) check(JSON.stringify(a[k]) === JSON.stringify(b[k]), `${when}: the ${k} differs from the build's (${String(b[k]).slice(0, 120)} against ${String(a[k]).slice(0, 120)})`);
  };
  try {
    await p.goto(url);
    await p.setInputFiles('[data-testid=photos]', photoFiles);
    await fillCalibration(p);
    const b = await buildAndWait(p);
    check(b.state === 'done', `the build: ${b.text}`);
    const built = await shownNumbers();
    check(built.table.length > 0 && built.plot.length > 0, 'the build shows a table and a plot');
    const stl = await download(p, 'download-stl');
    check(await p.isDisabled('[data-testid=save-case]') === false, '"Save as a case" is offered after a build');
    // No name: one sentence, nothing saved.
    await p.fill('[data-testid=case-name]', '');
    await p.click('[data-testid=save-case]');
    await p.waitForSelector('[data-testid=case-save-error]:not([hidden])');
    check(/Type a case name/.test(await p.textContent('[data-testid=case-save-error]')), 'an unnamed case is refused with a sentence');
    check((await p.getAttribute('[data-testid=case-name]', 'aria-invalid')) !== null, 'the name field is marked when the name is refused');
    await p.fill('[data-testid=case-name]', 'Sample J, left');
    await p.check('[data-testid=case-photos]');
    await p.press('[data-testid=case-name]', 'Enter');
    await count(1);
    check(/Saved the case "Sample J, left" with its photos/.test(await p.textContent('[data-testid=case-save-msg]')), `saved: ${await p.textContent('[data-testid=case-save-msg]')}`);
    const storage = await p.textContent('[data-testid=cases-storage]');
    check(/^1 case saved on this device, using \d/.test(storage), `the storage used is shown: ${storage}`);
    console.log(`       ${storage.trim()} (the case: ${await p.textContent('[data-testid=cases-list] li .case-about')})`);
    // After a reload: listed; nothing shown until reopened; reopened, the same numbers and the model.
    await p.reload();
    await count(1);
    check((await p.evaluate(() => window.tomolimb.shownReport)) === null, 'nothing is shown after a reload');
    await p.click('[data-testid=open-case]');
    await p.waitForSelector('[data-testid=status][data-state=done]');
    check(/Reopened the case "Sample J, left"/.test(await p.textContent('[data-testid=status]')), `status: ${await p.textContent('[data-testid=status]')}`);
    sameNumbers(built, await shownNumbers(), 'reopened after a reload');
    await p.waitForSelector('#viewer canvas', { timeout: 10_000 });
    check((await p.evaluate(() => window.tomolimb.camera)) !== null, 'the 3D view shows the model');
    check(Buffer.compare(await download(p, 'download-stl'), stl) === 0, "the reopened case's STL is the build's, byte for byte");
    check(await p.isDisabled('[data-testid=download-aop]'), 'no AOP from a reopened case (the model worker holds another model)');
    await p.waitForFunction((n) => document.querySelectorAll('#photo-list li').length === n, photoFiles.length, { timeout: 10_000 });
    check((await p.inputValue('[data-testid=case-name]')) === 'Sample J, left', 'the case name is back in its field');
    const cmp = await p.evaluate(async () => {
      const id = window.tomolimb.cases.listed[0].id;
      const m = await window.tomolimb.cases.modelOf(id);
      return { name: m.name, bytes: m.stl.length };
    });
    check(cmp.name === 'Sample J, left' && cmp.bytes === stl.length, `the case's model for a comparison: ${JSON.stringify(cmp)}`);
    // "Compare" on the case: its model against the one shown (the same case reopened), so nothing changed.
    await p.click('[data-testid=compare-case]');
    await p.waitForFunction(() => window.tomolimb.comparison?.name === 'Sample J, left', null, { timeout: 60_000 });
    const self = await p.evaluate(() => window.tomolimb.comparison.comparison.volume_change_pct);
    check(Math.abs(self) < 0.05 && (await p.isVisible('[data-testid=compare-result]')), `the case compared with itself changed volume by ${self}%`);
    // Export, delete (Undo once), import the file back: the same numbers again.
    const [d] = await Promise.all([p.waitForEvent('download'), p.click('[data-testid=export-case]')]);
    check(/^sample-j-left-\d{4}-\d\d-\d\d\.tomolimb-case$/.test(d.suggestedFilename()), `exported as ${d.suggestedFilename()}`);
    const file = join(dir, d.suggestedFilename());
    await d.saveAs(file);
    await p.click('[data-testid=delete-case]');
    await count(0);
    check(await p.evaluate(() => document.activeElement?.dataset.testid === 'undo-delete-case'), 'the keyboard goes to Undo after a delete');
    await p.keyboard.press('Enter');
    await count(1);
    await p.click('[data-testid=delete-case]');
    await count(0);
    await p.reload();
    await count(0);
    await p.setInputFiles('[data-testid=import-case]', file);
    await count(1);
    check(/Imported the case "Sample J, left"/.test(await p.textContent('[data-testid=cases-note]')), `import: ${await p.textContent('[data-testid=cases-note]')}`);
    await p.click('[data-testid=open-case]');
    await p.waitForSelector('[data-testid=status][data-state=done]');
    sameNumbers(built, await shownNumbers(), 'imported and reopened');
    // A damaged file (cut short) and a foreign one: one sentence naming the file; the saved case unchanged.
    const bytes = readFileSync(file);
    const cut = join(dir, 'cut.tomolimb-case');
    writeFileSync(cut, bytes.subarray(0, bytes.length - 1000));
    await p.setInputFiles('[data-testid=import-case]', cut);
    await p.waitForSelector('[data-testid=cases-error]:not([hidden])');
    const said = (await p.textContent('[data-testid=cases-error]')).trim();
    check(/^cut\.tomolimb-case is cut short .*\.$/.test(said) && said.split(/\.\s/).length === 1, `a damaged file: ${said}`);
    await p.setInputFiles('[data-testid=import-case]', join(sampleDir, 'sample.json'));
    await p.waitForFunction(() => /sample\.json is not a tomolimb case/.test(document.querySelector('[data-testid=cases-error]').textContent));
    await count(1);
    if (shots) await p.screenshot({ path: join(shots, 'cases.png'), fullPage: true });
    // A full disk, for real: Chromium's quota for the origin set below what it
    // already uses (DevTools' Storage.overrideQuotaForOrigin), so its
    // IndexedDB refuses the save with its own QuotaExceededError. Chromium
    // asks how much room is left once and then trusts its own count for about
    // 30 s, so the quota is lowered in a browser that has not written yet: a
    // second launch on a profile where the first launch imported the case
    // (which also shows a case outlives closing the browser).
    const profile = mkdtempSync(join(tmpdir(), 'tomolimb-profile-'));
    const launch = async () => {
      const pc = await chromium.launchPersistentContext(profile, { executablePath: CHROMIUM, headless: true, args: chromiumArgs, viewport: { width: 1366, height: 768 } });
      watch(pc);
      const q = pc.pages()[0] ?? (await pc.newPage());
      watchPage(q);
      await q.goto(url);
      return { pc, q };
    };
    try {
      let { pc, q } = await launch();
      try {
        await q.setInputFiles('[data-testid=import-case]', file);
        await count(1, q);
      } finally {
        await pc.close();
      }
      ({ pc, q } = await launch());
      try {
        await count(1, q);
        const cdp = await pc.newCDPSession(q);
        await cdp.send('Storage.overrideQuotaForOrigin', { origin, quotaSize: 1000 });
        await q.click('[data-testid=open-case]');
        await q.waitForSelector('[data-testid=status][data-state=done]');
        const before = await shownNumbers(q);
        sameNumbers(built, before, 'reopened in another launch of the browser');
        await q.waitForFunction((n) => document.querySelectorAll('#photo-list li').length === n, photoFiles.length, { timeout: 10_000 });
        check(await q.isChecked('[data-testid=case-photos]'), 'a reopened case with photos offers to keep them');
        await q.fill('[data-testid=case-name]', 'Second case');
        await q.click('[data-testid=save-case]');
        await q.waitForSelector('[data-testid=case-save-error]:not([hidden]), [data-testid=case-save-msg]:not(:empty)');
        check(!(await q.textContent('[data-testid=case-save-msg]')), `saved beyond the quota: ${await q.textContent('[data-testid=case-save-msg]')}`);
        const full = (await q.textContent('[data-testid=case-save-error]')).trim();
        check(/^This device's storage for tomolimb is full, so the case "Second case" was not saved; the cases saved before are as they were\. Save it without its photos, or export and delete older cases, then save again\.$/.test(full), `a full disk: ${full}`);
        console.log(`       a full disk (the origin's quota set to 1000 bytes): ${full}`);
        // Nothing lost: the case on the page, the name typed, the case saved before.
        await count(1, q);
        sameNumbers(before, await shownNumbers(q), 'after a full disk, on the page');
        check((await q.inputValue('[data-testid=case-name]')) === 'Second case', 'the typed name stays for saving again');
        check((await q.getAttribute('[data-testid=case-name]', 'aria-invalid')) === null, 'a full disk does not mark the name as wrong');
        await q.reload();
        await count(1, q);
        check((await q.textContent('[data-testid=cases-list] li .case-title')) === 'Sample J, left', 'the earlier case is still there');
        await q.click('[data-testid=open-case]');
        await q.waitForSelector('[data-testid=status][data-state=done]');
        sameNumbers(built, await shownNumbers(q), 'the earlier case after a full disk');
        // With room again the same save goes through: it was the quota that stopped it.
        await cdp.send('Storage.overrideQuotaForOrigin', { origin });
        await q.fill('[data-testid=case-name]', 'Second case');
        await q.click('[data-testid=save-case]');
        await count(2, q);
      } finally {
        await pc.close();
      }
    } finally {
      rmSync(profile, { recursive: true, force: true });
    }
  } finally {
    await ctx.close();
    rmSync(dir, { recursive: true, force: true });
  }
});

await test('accessibility: axe-core finds no serious or critical violation on any screen (start, the guide, photos dropped, built, a case saved, compared, in French, the one-file edition)', async () => {
  // axe-core from node_modules, evaluated in the page (the app's CSP allows no
  // inline script, and nothing is fetched).
  const axeSource = readFileSync(join(root, 'node_modules/axe-core/axe.min.js'), 'utf8');
  const ctx = await browser.newContext({ viewport: { width: 1366, height: 768 }, acceptDownloads: true });
  watch(ctx);
  const p = await ctx.newPage();
  watchPage(p);
  const found = [];
  const scan = async (screen) => {
    await p.evaluate(axeSource);
    const r = await p.evaluate(async () => await window.axe.run(document, { runOnly: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa', 'best-practice'] }));
    for (const v of r.violations) if (v.impact === 'serious' || v.impact === 'critical') found.push(`${screen}: ${v.id} (${v.impact}) on ${v.nodes.map((n) => n.target.join(' ')).slice(0, 3).join(', ')}`);
    return r.violations.length;
  };
  try {
    await p.goto(url);
    await scan('start');
    await p.click('[data-testid=guide-open]');
    await scan('the photo guide');
    await p.keyboard.press('Escape');
    await p.setInputFiles('[data-testid=photos]', photoFiles);
    await fillCalibration(p);
    await p.waitForSelector('[data-testid=photo-check]:not([hidden])', { timeout: 60_000 });
    await scan('photos dropped');
    const b = await buildAndWait(p);
    check(b.state === 'done', `the build: ${b.text}`);
    await p.waitForFunction(() => document.getElementById('slice-canvas').width > 1, null, { timeout: 10_000 });
    await scan('built');
    await p.fill('[data-testid=case-name]', 'Axe case');
    await p.click('[data-testid=save-case]');
    await p.waitForFunction(() => document.querySelectorAll('[data-testid=cases-list] li').length === 1, null, { timeout: 10_000 });
    await scan('a case saved');
    // A comparison (the model with itself): its summary, table, legend and buttons.
    await p.setInputFiles('[data-testid=compare-file]', { name: 'model.stl', mimeType: 'model/stl', buffer: await download(p, 'download-stl') });
    await p.waitForSelector('[data-testid=compare-result]:not([hidden])', { timeout: 60_000 });
    await scan('built, compared');
    await p.selectOption('[data-testid=language]', 'fr');
    await p.selectOption('[data-testid=units]', 'cm');
    await scan('built, in French and centimetres');
    const single = await ctx.newPage();
    await single.goto(pathToFileURL(join(dist, 'tomolimb.html')).href);
    await single.evaluate(axeSource);
    const r = await single.evaluate(async () => await window.axe.run(document, { runOnly: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa', 'best-practice'] }));
    for (const v of r.violations) if (v.impact === 'serious' || v.impact === 'critical') found.push(`one-file edition: ${v.id} (${v.impact})`);
  } finally {
    await ctx.close();
  }
  check(found.length === 0, `axe-core: ${found.join('; ')}`);
});

await test('no request went to any other origin', async () => {
  check(foreign.length === 0, `${foreign.length} requests to other origins: ${foreign.slice(0, 5).join(', ')}`);
});

await test('no script errors on the pages', async () => {
  const real = errorsSeen.filter((e) => !/GL Driver|WebGL/.test(e));
  check(real.length === 0, real.slice(0, 3).join(' | '));
});

await browser.close();
server.close();
rmSync(served, { recursive: true, force: true });
const failed = results.filter((r) => !r.ok).length;
console.log(`${results.length - failed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
