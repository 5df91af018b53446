// The clinic table of `npm run validate` (issue 8, item 8): the clinic photo
// sets of clinic-cases.mjs run through the command line with the numbers a
// clinic would type: the tape distance and camera height a few mm off, the
// focal length from EXIF (whole millimetres, so 0.5-2 % off), and the
// turntable's diameter measured once with a ruler (to half a millimetre) as
// its rig profile holds it; where the turntable is not in view, the rig
// profile also holds the focal length measured in an earlier session with
// the turntable. Targets as for every hull case: volume, height, every
// circumference within 1 %, every area within 2 %. A second table puts what
// tomolimb estimated next to the truth.
import { existsSync, writeFileSync, mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { CLINIC_CASES, clinicRenderArgs } from './clinic-cases.mjs';
import { renderCached, runCli, compare, misses, levelsOf, fmt, table } from './lib.mjs';

/** What a clinic types for each case: tape errors, mm. */
export const TAPE = {
  'clinic-grey-wall': { distance: 2, height: -3 },
  'clinic-white-wall': { distance: -3, height: 2 },
  'clinic-blue-cloth': { distance: 3, height: 4 },
  'clinic-green-wall-no-disc': { distance: 1, height: -2 },
  'clinic-16-views-376': { distance: -2, height: 3 },
  'clinic-camouflage-376': { distance: -2, height: 3 },
  'clinic-dark-wall-window': { distance: 2, height: -4 },
  'clinic-everything': { distance: -3, height: 3 },
};

/** The rig profile a clinic would have saved for this set-up. */
export function rigFor(truth) {
  const disc = truth.render.disc;
  const cal = truth.calibration;
  const rig = { tomolimb_rig: 1, name: 'validation set-up' };
  if (disc) {
    // A ruler across the disc, read to half a millimetre.
    rig.turntable_diameter_mm = Math.round(4 * disc.radius_mm) / 2;
    rig.turntable_thickness_mm = Math.round(2 * disc.thickness_mm) / 2;
  } else {
    // Measured in an earlier session with the turntable in view: 0.1 % off.
    rig.focal_px = cal.focal_px * 1.001;
    rig.focal_photo_width = cal.width;
    rig.focal_photo_height = cal.height;
  }
  return rig;
}

export function clinicArgs(c, set, dir) {
  const cal = set.truth.calibration;
  const tape = TAPE[c.name] ?? { distance: 0, height: 0 };
  const rigPath = join(dir, `${c.name}.rig.json`);
  mkdirSync(dir, { recursive: true });
  writeFileSync(rigPath, JSON.stringify(rigFor(set.truth), null, 1) + '\n');
  return [
    '--distance-mm', String(Math.round(cal.distance_mm) + tape.distance),
    '--camera-height-mm', String(Math.round(cal.camera_height_mm) + tape.height),
    '--rig', rigPath,
    '--levels-mm', levelsOf(set.truth).join(','),
  ];
}

const deg = (x) => (Number.isFinite(x) ? x.toFixed(2) : 'n/a');

/** What was estimated against the truth, one row. */
function estimates(name, report, truth) {
  const cal = truth.calibration;
  const cam = report.camera;
  const full = cam.photo_width / cam.working_width;
  const focalErr = cam.focal_px ? (100 * (cam.focal_px - cal.focal_px)) / cal.focal_px : NaN;
  const exifErr = (100 * (cal.focal_px_from_exif - cal.focal_px)) / cal.focal_px;
  // Per-view angle errors, relative to view 0 (both are signed
  // counter-clockwise in report and truth, so a clockwise set's are
  // negative in both); the even steps go the set's own way.
  const sign = cal.direction === 'cw' ? -1 : 1;
  const trueAngles = cal.angles_deg ?? truth.photos?.map((p) => p.angle_deg) ?? [];
  const got = report.view_angles_deg ?? [];
  let angErr = NaN;
  let angBefore = NaN;
  if (trueAngles.length === got.length && got.length) {
    const wrap = (a) => ((((a + 180) % 360) + 360) % 360) - 180;
    const even = got.map((_, k) => sign * k * (360 / got.length));
    const rms = (xs) => Math.sqrt(xs.reduce((s, x) => s + x * x, 0) / xs.length);
    angErr = rms(got.map((a, k) => wrap(a - trueAngles[k])));
    angBefore = rms(even.map((a, k) => wrap(a - trueAngles[k])));
  }
  void full;
  return [
    name,
    `${deg(cam.pitch_deg)} / ${deg(cal.pitch_deg)}`,
    `${deg(cam.roll_deg)} / ${deg(cal.roll_deg)}`,
    `${fmt(focalErr)} (EXIF ${fmt(exifErr)})`,
    `${cam.distance_mm?.toFixed(0) ?? 'n/a'} / ${cal.distance_mm}`,
    `${cam.camera_height_mm.toFixed(1)} / ${cal.camera_height_mm}`,
    `${report.step_deg.toFixed(2)} / ${(cal.step_deg ?? 360 / got.length).toFixed(2)}`,
    `${deg(angErr)} (even ${deg(angBefore)})`,
    `${report.direction}/${cal.direction}`,
  ];
}

/** What a set that must be warned about lacks: its warning (by message key). */
function warningMisses(c, report) {
  const keys = (report.messages ?? []).map((m) => m.key);
  return keys.includes(c.expect_warning) ? [] : [`no warning ${c.expect_warning} (warned: ${keys.join(', ') || 'nothing'})`];
}

export async function runClinic({ log, outRoot, only }) {
  const cases = CLINIC_CASES.filter((c) => !only || only.includes(c.name));
  const rows = [['case', 'volume %', 'height %', 'max |circ| %', 'max |area| %', 'levels', 'seconds']];
  const est = [['case', 'pitch deg', 'roll deg', 'focal %', 'distance mm', 'camera height mm', 'step deg', 'angle rms deg', 'direction']];
  const results = [];
  const failures = [];
  for (const c of cases) {
    const set = renderCached(c, { log, args: clinicRenderArgs(c) });
    log(`${c.name}: hull`);
    const out = join(outRoot, `${c.name}-hull`);
    const run = runCli(set.dir, out, clinicArgs(c, set, join(outRoot, 'rigs')));
    if (!run.ok) {
      rows.push([c.name, 'failed', '', '', '', '', run.seconds.toFixed(1)]);
      failures.push({ case: c.name, misses: [`the command line failed: ${run.error}`] });
      results.push({ case: c.name, error: run.error });
      continue;
    }
    const cmp = compare(run.report, set.truth);
    rows.push([c.name, fmt(cmp.volume), fmt(cmp.height), fmt(cmp.circumference), fmt(cmp.area), `${cmp.found}/${cmp.levels.length}`, run.seconds.toFixed(1)]);
    est.push(estimates(c.name, run.report, set.truth));
    // A set no photo can measure passes by saying so; the others by their figures.
    const miss = c.expect_warning ? warningMisses(c, run.report) : misses(cmp, run.report, set.truth);
    if (c.expect_warning && !miss.length) rows[rows.length - 1][0] += ' (warned, as it must)';
    if (miss.length) failures.push({ case: c.name, misses: miss });
    results.push({ case: c.name, photos: set.dir, cmp, camera: run.report.camera, warnings: run.report.warnings, args: run.args });
  }
  process.stdout.write(`\nClinic photos (issue 8): any wall, the turntable in view, a pitched and rolled camera, barrel distortion, a hand-turned table, auto exposure; typed as a clinic would (tape distance and height a few mm off, EXIF focal length, the turntable's diameter from the rig profile)\n\n${table(rows)}\n`);
  process.stdout.write(`\nWhat was estimated (found / true)\n\n${table(est)}\n`);
  return { results, failures };
}

export { existsSync };
