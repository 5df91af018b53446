#!/usr/bin/env node
// npm run validate [-- --thesis | --thesis-only] [--only name,name] [--no-fbp] [--no-tape]
//
// Issue 3, item 4: render real residual-limb shapes (OpenLimbTT 2025-04) with
// the project's turntable renderer, run each set through the command line
// exactly as a clinic would (distance and camera height rounded to the mm,
// focal length from EXIF), compare report.json with the renderer's exact
// truth.json, and print one table. Then the thesis reproduction (309 px
// wide working images, Otsu, fbp, orthographic, 36 views) on the same shapes,
// side by side with hull. Exits 1 when a hull case misses a target (volume,
// height, every circumference within 1 %, every area within 2 %), naming it.
//
// --thesis adds item 8, the thesis's own analyses (bench/validate/thesis.mjs);
// --thesis-only runs just those. Rendered photo sets are cached under
// .tomolimb-cache/validate/ keyed by their parameters and the renderer's
// source, so reruns only run the command line. Results also go to
// .tomolimb-cache/validate/results.json.
import { join } from 'node:path';
import { CASES, thesisSets, FBP_WORKING_WIDTH, THESIS_WORKING_WIDTH } from './validate/cases.mjs';
import { buildTools, renderCached, runCli, compare, misses, clinicCalibration, levelsOf, fmt, table, cacheRoot, writeJson } from './validate/lib.mjs';
import { runThesis } from './validate/thesis.mjs';
import { runClinic } from './validate/clinic.mjs';

const argv = process.argv.slice(2);
const has = (f) => argv.includes(f);
const onlyArg = argv.find((a) => a.startsWith('--only'));
const only = onlyArg ? (onlyArg.includes('=') ? onlyArg.split('=')[1] : argv[argv.indexOf(onlyArg) + 1]).split(',') : null;
const log = (m) => process.stderr.write(`validate: ${m}\n`);
const outRoot = join(cacheRoot, 'out');

/** hull with the defaults (threshold auto), calibration as typed in a clinic. */
// The direction is found from the photos (--direction auto), and checked.
const hullArgs = (truth) => [...clinicCalibration(truth), '--direction', 'auto', '--levels-mm', levelsOf(truth).join(',')];
/** tomolimb's fbp with the same calibration, at about 1 mm/px. */
const fbpArgs = (truth) => [...hullArgs(truth), '--method', 'fbp', '--working-width', String(FBP_WORKING_WIDTH)];
/** The thesis as published: 309 px wide, Otsu, fbp, orthographic, scale from the height. */
export const thesisArgs = (truth) => [
  '--method', 'fbp', '--threshold', 'otsu', '--working-width', String(THESIS_WORKING_WIDTH),
  '--reference-height-mm', truth.height_mm.toFixed(1), '--levels-mm', levelsOf(truth).join(','),
];

function row(name, method, run, truth) {
  if (!run.ok) return { row: [name, method, 'failed', '', '', '', '', run.seconds.toFixed(1)], cmp: null, error: run.error };
  const cmp = compare(run.report, truth);
  const levels = `${cmp.found}/${cmp.levels.length}`;
  return { row: [name, method, fmt(cmp.volume), fmt(cmp.height), fmt(cmp.circumference), fmt(cmp.area), levels, run.seconds.toFixed(1)], cmp, report: run.report };
}

/** Cases re-run with the calibration typed wrong, and the errors: [label, camera height mm, distance mm]. */
const TAPE_CASES = ['mean-381', '1m20-360'];
const TAPE_ERRORS = [
  ['height -5 mm', -5, 0],
  ['height -2 mm', -2, 0],
  ['height +2 mm', 2, 0],
  ['height +5 mm', 5, 0],
  ['distance -5 mm', 0, -5],
  ['distance +5 mm', 0, 5],
];

const HEADER = ['case', 'method', 'volume %', 'height %', 'max |circ| %', 'max |area| %', 'levels', 'seconds'];

async function main() {
  buildTools();
  const results = { cases: [], thesis_reproduction: [], tape: [], failures: [] };
  let failed = false;
  if (!has('--thesis-only')) {
    const cases = CASES.filter((c) => !only || only.includes(c.name));
    const clinicOnly = has('--clinic-only');
    if (clinicOnly) cases.length = 0;
    const rows = [HEADER];
    for (const c of cases) {
      const set = renderCached(c, { log });
      log(`${c.name}: hull`);
      const hull = runCli(set.dir, join(outRoot, `${c.name}-hull`), hullArgs(set.truth));
      const h = row(c.name, 'hull', hull, set.truth);
      rows.push(h.row);
      const miss = h.cmp ? misses(h.cmp, h.report, set.truth) : [`the command line failed: ${h.error}`];
      if (miss.length) {
        failed = true;
        results.failures.push({ case: c.name, misses: miss });
      }
      let f = null;
      if (!has('--no-fbp')) {
        log(`${c.name}: fbp`);
        const fbp = runCli(set.dir, join(outRoot, `${c.name}-fbp`), fbpArgs(set.truth));
        f = row(c.name, `fbp (${FBP_WORKING_WIDTH} px)`, fbp, set.truth);
        rows.push(f.row);
      }
      results.cases.push({ case: c, photos: set.dir, hull: h.cmp, hull_args: hull.args, hull_seconds: hull.seconds, hull_direction: h.report?.direction, hull_axis: h.report?.axis, hull_warnings: h.report?.warnings, fbp: f?.cmp ?? null });
    }
    const notes = cases.map((c) => `  ${c.name}: ${c.shape} x ${c.scale_mm} mm, ${c.distance_mm} mm, ${c.views} views ${c.direction}, axis ${c.axis_offset_mm} mm / ${c.tilt_deg} deg, ${c.light} light, noise ${c.noise}, blur ${c.blur} px, JPEG q${c.quality}, ${c.width}x${c.height} f35 ${c.focal_35mm} mm`);
    process.stdout.write(`\nValidation: tomolimb reconstruct vs the renderer's exact truth (signed errors, %; largest over the measured levels, every 20 mm from 20 mm to below the top; levels = measured/asked)\n\n${table(rows)}\n\n${notes.join('\n')}\n`);

    // Thesis reproduction on the same shapes.
    const trows = [HEADER];
    for (const c of thesisSets().filter((t) => !clinicOnly && (!only || only.some((n) => t.name.endsWith(n))))) {
      const set = renderCached(c, { log });
      log(`${c.name}: thesis fbp and hull`);
      const th = runCli(set.dir, join(outRoot, `${c.name}-thesis`), thesisArgs(set.truth));
      const hu = runCli(set.dir, join(outRoot, `${c.name}-hull`), hullArgs(set.truth));
      const a = row(c.name.replace(/^thesis-/, ''), 'thesis fbp', th, set.truth);
      const b = row(c.name.replace(/^thesis-/, ''), 'hull', hu, set.truth);
      trows.push(a.row, b.row);
      results.thesis_reproduction.push({ case: c, thesis: a.cmp, hull: b.cmp });
    }
    process.stdout.write(
      `\nThesis reproduction: 36 views, 750 mm, front light, axis centred; thesis = --method fbp --threshold otsu --working-width ${THESIS_WORKING_WIDTH}, orthographic (--reference-height-mm = true height); hull = defaults, clinic calibration\n\n${table(trows)}\n`,
    );
    // Tape errors: the same photos with the calibration typed a few mm off.
    // The camera height is checked against the base in the photos and must
    // still meet the targets; a distance error scales everything (about
    // 0.13 % of length per mm at 750 mm) and is shown, not held to them.
    if (!has('--no-tape') && !clinicOnly) {
      const rowsT = [['case', 'typed', 'camera used', 'volume %', 'height %', 'max |circ| %', 'max |area| %', 'seconds']];
      for (const c of CASES.filter((c) => TAPE_CASES.includes(c.name) && (!only || only.includes(c.name)))) {
        const set = renderCached(c, { log });
        const cal = set.truth.calibration;
        for (const [what, dh, dd] of TAPE_ERRORS) {
          const args = ['--distance-mm', String(Math.round(cal.distance_mm) + dd), '--camera-height-mm', String(Math.round(cal.camera_height_mm) + dh), '--direction', 'auto', '--levels-mm', levelsOf(set.truth).join(',')];
          log(`${c.name}: hull, ${what}`);
          const run = runCli(set.dir, join(outRoot, `${c.name}-tape`), args);
          const r = row(c.name, 'hull', run, set.truth);
          const used = run.ok ? `${run.report.camera.camera_height_mm.toFixed(2)} (true ${cal.camera_height_mm.toFixed(2)})` : '';
          rowsT.push([c.name, what, used, ...r.row.slice(2, 6), r.row[7]]);
          if (dd === 0) {
            const miss = r.cmp ? misses(r.cmp, r.report, set.truth) : [`the command line failed: ${r.error}`];
            if (miss.length) {
              failed = true;
              results.failures.push({ case: `${c.name} (${what})`, misses: miss });
            }
          }
          results.tape.push({ case: c.name, typed: what, hull: r.cmp, camera_height_mm: run.report?.camera?.camera_height_mm, true_camera_height_mm: cal.camera_height_mm });
        }
      }
      process.stdout.write(`\nTape errors: the same photos, camera height or distance typed off by a few mm (camera height: checked against the base and held to the targets; distance: scales everything, shown only)\n\n${table(rowsT)}\n`);
    }
    if (!has('--no-clinic')) {
      const clinic = await runClinic({ log, outRoot, only });
      results.clinic = clinic.results;
      if (clinic.failures.length) {
        failed = true;
        results.failures.push(...clinic.failures);
      }
    }
    if (results.failures.length) {
      process.stdout.write(`\nhull misses the targets (volume, height, every circumference within 1 %, every area within 2 %):\n`);
      for (const f of results.failures) process.stdout.write(`  ${f.case}: ${f.misses.join('; ')}\n`);
    } else {
      process.stdout.write(`\nevery hull case is within the targets\n`);
    }
  }
  if (has('--thesis') || has('--thesis-only')) {
    results.thesis = await runThesis({ log, outRoot, hullArgs, thesisArgs });
  }
  writeJson(join(cacheRoot, 'results.json'), results);
  return failed ? 1 : 0;
}

main().then(
  (code) => process.exit(code),
  (e) => {
    process.stderr.write(`validate: ${e.stack ?? e}\n`);
    process.exit(2);
  },
);
