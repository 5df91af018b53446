#!/usr/bin/env node
// npm run validate [-- --thesis | --thesis-only] [--only name,name] [--no-fbp]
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

const HEADER = ['case', 'method', 'volume %', 'height %', 'max |circ| %', 'max |area| %', 'levels', 'seconds'];

async function main() {
  buildTools();
  const results = { cases: [], thesis_reproduction: [], failures: [] };
  let failed = false;
  if (!has('--thesis-only')) {
    const cases = CASES.filter((c) => !only || only.includes(c.name));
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
    for (const c of thesisSets().filter((t) => !only || only.some((n) => t.name.endsWith(n)))) {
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
