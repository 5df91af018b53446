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
const cache = join(root, '.tomolimb-cache/validate-test');

const CASE = {
  name: 'test-mean-381', shape: 'Mean_Skin_Shape.stl', scale_mm: 381, distance_mm: 750, focal_35mm: 54,
  width: 800, height: 600, views: 36, direction: 'ccw', light: 'front', axis_offset_mm: 3, tilt_deg: 0.3,
  noise: 2, blur: 0.5, quality: 90,
};

let set: { dir: string; truth: any };

describe.skipIf(!haveData)('validation subset (OpenLimbTT mean limb)', () => {
  beforeAll(() => {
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
