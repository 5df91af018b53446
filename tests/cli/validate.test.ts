// The fast subset of `npm run validate` (bench/validate.mjs): the mean
// OpenLimbTT limb rendered small (36 views, 800 x 600, about 0.6 mm/px at the
// axis), reconstructed through the command line as a clinic would (distance
// and camera height rounded to the mm, focal length from EXIF), held to the
// hull targets of issue 3; and the thesis method (fbp, Otsu, 309 px,
// orthographic) runs on the same photos.
import { describe, it, expect, beforeAll } from 'vitest';
import { existsSync } from 'node:fs';
import { join } from 'node:path';
// @ts-expect-error plain ES module without types
import { renderCached, runCli, compare, misses, clinicCalibration, levelsOf, bins, openlimb, root } from '../../bench/validate/lib.mjs';

const haveData = existsSync(join(openlimb, 'Mean_Skin_Shape.stl'));
// Under CI the shared data must be there: a missing prerequisite fails.
const mustRun = process.env.CI === 'true';
const cache = join(root, '.tomolimb-cache/validate-test');

const CASE = {
  name: 'test-mean-381', shape: 'Mean_Skin_Shape.stl', scale_mm: 381, distance_mm: 750, focal_35mm: 54,
  width: 800, height: 600, views: 36, direction: 'ccw', light: 'front', axis_offset_mm: 3, tilt_deg: 0.3,
  noise: 2, blur: 0.5, quality: 90,
};

let set: { dir: string; truth: any };

describe.skipIf(!haveData && !mustRun)('validation subset (OpenLimbTT mean limb)', () => {
  beforeAll(() => {
    if (!haveData) throw new Error(`${openlimb}/Mean_Skin_Shape.stl is missing: the OpenLimbTT shapes are needed (see ../shared/data/openlimb)`);
    if (!existsSync(bins.render)) throw new Error(`${bins.render} is missing: run npm test (it builds it)`);
    set = renderCached(CASE, { cache });
  });

  it('hull meets the targets: volume, height, every circumference within 1 %, every area within 2 %', () => {
    const run = runCli(set.dir, join(cache, 'out-hull'), [...clinicCalibration(set.truth), '--direction', 'auto', '--levels-mm', levelsOf(set.truth).join(',')]);
    expect(run.error).toBeUndefined();
    expect(run.ok).toBe(true);
    expect(run.report.method).toBe('hull');
    expect(run.report.camera.focal_source).toBe('exif');
    const cmp = compare(run.report, set.truth);
    expect(set.truth.levels.length).toBeGreaterThanOrEqual(10);
    expect(misses(cmp, run.report, set.truth)).toEqual([]);
    // The camera height was typed rounded to the mm; the base in the photos
    // corrects it (recon::base), which the top levels depend on.
    expect(run.report.camera.camera_height_source).toBe('refined from the base');
    expect(run.report.camera.camera_height_given_mm).toBe(Math.round(set.truth.calibration.camera_height_mm));
    expect(Math.abs(run.report.camera.camera_height_mm - set.truth.calibration.camera_height_mm)).toBeLessThan(0.3);
  });

  it('the thesis method (fbp, Otsu, 309 px, orthographic) runs and measures every level', () => {
    const run = runCli(set.dir, join(cache, 'out-thesis'), [
      '--method', 'fbp', '--threshold', 'otsu', '--working-width', '309',
      '--reference-height-mm', set.truth.height_mm.toFixed(1), '--levels-mm', levelsOf(set.truth).join(','),
    ]);
    expect(run.error).toBeUndefined();
    expect(run.report.method).toBe('fbp');
    expect(run.report.camera.model).toBe('orthographic');
    const cmp = compare(run.report, set.truth);
    expect(Number.isFinite(cmp.volume)).toBe(true);
    // The published method is not held to our targets; it must stay in the
    // range the thesis reported, not wildly off.
    expect(Math.abs(cmp.height)).toBeLessThan(5);
    expect(Math.abs(cmp.volume)).toBeLessThan(20);
  });
});

// The clinic table's first set (bench/validate/clinic.mjs): the mean limb on a
// white turntable in front of a grey wall, the phone 4 degrees down and
// rolled, barrel distortion, a hand-turned table, auto exposure; typed as a
// clinic would (tape distance and height a few mm off, EXIF's focal length,
// the turntable's diameter from the rig profile). Full size, as the table
// renders it, so a run here is a row of that table.
describe.skipIf(!haveData && !mustRun)('clinic subset (grey wall, turntable in view)', () => {
  let clinic: { dir: string; truth: any };
  let c: any;
  beforeAll(async () => {
    if (!haveData) throw new Error(`${openlimb}/Mean_Skin_Shape.stl is missing: the OpenLimbTT shapes are needed (see ../shared/data/openlimb)`);
    if (!existsSync(bins.render)) throw new Error(`${bins.render} is missing: run npm test (it builds it)`);
    // @ts-expect-error plain ES module without types
    const { CLINIC_CASES, clinicRenderArgs } = await import('../../bench/validate/clinic-cases.mjs');
    c = CLINIC_CASES.find((x: any) => x.name === 'clinic-grey-wall');
    clinic = renderCached(c, { args: clinicRenderArgs(c) });
  }, 600_000);

  it('meets the hull targets, with the pose, the focal length and the lens from the turntable', async () => {
    // @ts-expect-error plain ES module without types
    const { clinicArgs } = await import('../../bench/validate/clinic.mjs');
    const run = runCli(clinic.dir, join(cache, 'out-clinic'), clinicArgs(c, clinic, join(cache, 'rigs')));
    expect(run.error).toBeUndefined();
    const cam = run.report.camera;
    expect(cam.pitch_source).toBe('from the turntable');
    expect(cam.focal_source).toBe('from the turntable');
    expect(Math.abs(cam.pitch_deg - clinic.truth.calibration.pitch_deg)).toBeLessThan(0.1);
    expect(Math.abs(cam.focal_px / clinic.truth.calibration.focal_px - 1)).toBeLessThan(0.005);
    const cmp = compare(run.report, clinic.truth);
    expect(misses(cmp, run.report, clinic.truth)).toEqual([]);
  }, 300_000);

  it('needs no tape: the turntable diameter alone gives the distance and the scale', async () => {
    // @ts-expect-error plain ES module without types
    const { clinicArgs } = await import('../../bench/validate/clinic.mjs');
    const args: string[] = clinicArgs(c, clinic, join(cache, 'rigs'));
    // Drop the tape's numbers: distance and camera height.
    const noTape = args.filter((a, i) => !['--distance-mm', '--camera-height-mm'].includes(a) && !['--distance-mm', '--camera-height-mm'].includes(args[i - 1]));
    expect(noTape).not.toContain('--distance-mm');
    const run = runCli(clinic.dir, join(cache, 'out-clinic-no-tape'), noTape);
    expect(run.error).toBeUndefined();
    expect(run.report.camera.focal_source).toBe('from the turntable');
    expect(Math.abs(run.report.camera.distance_mm / clinic.truth.calibration.distance_mm - 1)).toBeLessThan(0.03);
    // The disc's size fixes the scale (focal length over distance), not
    // the two apart: EXIF's focal length, 1.2% long here, stays in the
    // perspective, which moves the narrow top by about a percent. Volume and
    // height are held to the targets, circumferences to 1.5%.
    const cmp = compare(run.report, clinic.truth);
    expect(Math.abs(cmp.volume)).toBeLessThan(1);
    expect(Math.abs(cmp.height)).toBeLessThan(1);
    expect(Math.abs(cmp.circumference)).toBeLessThan(1.5);
    expect(cmp.found).toBe(cmp.levels.length);
  }, 300_000);
});

// The clinic table's blue-cloth set: a wooden turntable before a folded blue
// cloth, the phone 8 degrees down, the room light casting the model's
// shadow on the turntable on the same side in every photo. The shadow is the
// turntable darkened, not the model (recon::segment::background): taken for
// the model it leaned the axis 0.6 degrees, put 368 degrees in the step
// search and lost 4.8% of the top circumference.
describe.skipIf(!haveData && !mustRun)('clinic subset (blue cloth, the model’s shadow on a wooden turntable)', () => {
  let clinic: { dir: string; truth: any };
  let c: any;
  beforeAll(async () => {
    if (!haveData) throw new Error(`${openlimb}/1m20.stl is missing: the OpenLimbTT shapes are needed (see ../shared/data/openlimb)`);
    if (!existsSync(bins.render)) throw new Error(`${bins.render} is missing: run npm test (it builds it)`);
    // @ts-expect-error plain ES module without types
    const { CLINIC_CASES, clinicRenderArgs } = await import('../../bench/validate/clinic-cases.mjs');
    c = CLINIC_CASES.find((x: any) => x.name === 'clinic-blue-cloth');
    clinic = renderCached(c, { args: clinicRenderArgs(c) });
  }, 600_000);

  it('meets the hull targets, with one even turn and no lean found', async () => {
    // @ts-expect-error plain ES module without types
    const { clinicArgs } = await import('../../bench/validate/clinic.mjs');
    const run = runCli(clinic.dir, join(cache, 'out-blue-cloth'), clinicArgs(c, clinic, join(cache, 'rigs')));
    expect(run.error).toBeUndefined();
    expect(run.report.camera.pitch_source).toBe('from the turntable');
    expect(run.report.step_source).toBe('one turn');
    expect(Math.abs(run.report.axis.tilt_deg)).toBeLessThan(0.25);
    const cmp = compare(run.report, clinic.truth);
    expect(misses(cmp, run.report, clinic.truth)).toEqual([]);
  }, 300_000);
});
