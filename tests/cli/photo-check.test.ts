// The photo check on rendered photos made to have each problem it names
// (issue 12: blurred, too dark, burnt out, cut by the frame, the base out of
// view, a busy background, a turn repeated or skipped, another size or
// zoom), and none on a plain rendered set or the bundled sample: through the
// built library as the app and the command line call it, and once end to
// end through the command line into report.json.
import { describe, it, expect, beforeAll } from 'vitest';
import { copyFileSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { checkPhotoSet, type PhotoFlag } from '../../build/lib/index.js';
import { render, root, tempDir, tomolimb } from './helpers.js';

// A plaster model off the turntable's axis (its outline sways as it turns)
// on a black cloth, 36 photos: small, so every variant renders in a second.
const BASE = [
  '--shape', 'cylinder:r=40,h=220,x=25', '--views', '36', '--distance-mm', '750', '--focal-35mm', '50',
  '--width', '480', '--height', '640', '--camera-height-mm', '110', '--noise', '2', '--format', 'jpg', '--quality', '92', '--colour', 'plaster',
];
const name = (k: number) => `view_${String(k).padStart(3, '0')}.jpg`;

/** The files of a folder as the library's photo inputs. */
function photosIn(dir: string) {
  return readdirSync(dir)
    .filter((f) => /\.(jpe?g|png)$/i.test(f))
    .sort()
    .map((f) => ({ name: f, load: async () => new Uint8Array(readFileSync(join(dir, f))) }));
}

/** The plain set with photo `k` (or those listed) taken from a set rendered with `extra`. */
function withPhotos(extra: string[], ks: number[]): string {
  const odd = render([...BASE, ...extra]).dir;
  const dir = tempDir('check');
  for (const f of readdirSync(plain)) copyFileSync(join(plain, f), join(dir, f));
  for (const k of ks) copyFileSync(join(odd, name(k)), join(dir, name(k)));
  return dir;
}

const keys = (flags: PhotoFlag[]) => flags.map((f) => `${f.view}:${f.key}`);
let plain: string;

describe('photo check on rendered photos', () => {
  beforeAll(() => {
    plain = render(BASE).dir;
  });

  it('finds nothing on a plain set, nor on the bundled sample', async () => {
    expect(keys(await checkPhotoSet(photosIn(plain)))).toEqual([]);
    expect(keys(await checkPhotoSet(photosIn(join(root, 'web/public/sample'))))).toEqual([]);
  });

  it('names the one blurred photo, with its softness against the others', async () => {
    const flags = await checkPhotoSet(photosIn(withPhotos(['--blur', '3'], [12])));
    expect(keys(flags)).toEqual(['12:photo_check.blurred']);
    expect(flags[0].photo).toBe('view_012.jpg');
    expect(flags[0].values.number).toBe(13);
    expect(Number(flags[0].values.edge_px)).toBeGreaterThan(1.5 * Number(flags[0].values.typical_px));
  });

  it('finds a whole set blurred against the fixed limit', async () => {
    const flags = await checkPhotoSet(photosIn(render([...BASE, '--blur', '4']).dir));
    expect(flags.filter((f) => f.key === 'photo_check.blurred')).toHaveLength(36);
  });

  it('names a photo too dark and one burnt out', async () => {
    const dark = withPhotos(['--exposure-level', '0.25'], [5]);
    expect(keys(await checkPhotoSet(photosIn(dark)))).toEqual(['5:photo_check.too_dark']);
    const burnt = withPhotos(['--exposure-level', '2.5'], [7]);
    const flags = await checkPhotoSet(photosIn(burnt));
    expect(keys(flags)).toEqual(['7:photo_check.burnt_out']);
    expect(Number(flags[0].values.percent)).toBeGreaterThan(50);
  });

  it('names the photos where the frame cuts the model, and says which side', async () => {
    // The turntable's axis 150 mm to the right of the lens: the model
    // reaches the right edge in the first photos (it stands right of the axis).
    const flags = await checkPhotoSet(photosIn(withPhotos(['--axis-offset-mm', '150'], [1, 2])));
    expect(keys(flags).filter((k) => k.includes('cut_'))).toEqual(['1:photo_check.cut_right', '2:photo_check.cut_right']);
  });

  it('finds the base out of view when the camera is too high', async () => {
    const flags = await checkPhotoSet(photosIn(render([...BASE, '--camera-height-mm', '420']).dir));
    expect(flags.filter((f) => f.key === 'photo_check.base_not_in_view')).toHaveLength(36);
  });

  it('finds a busy background, and not a cloth with folds', async () => {
    const busy = await checkPhotoSet(photosIn(render([...BASE, '--background', '120', '--clutter', '0.6']).dir));
    expect(busy.filter((f) => f.key === 'photo_check.background_busy')).toHaveLength(36);
    const cloth = await checkPhotoSet(photosIn(render([...BASE, '--background', '60', '--cloth', '1']).dir));
    expect(keys(cloth)).toEqual([]);
  });

  it('names a photo taken twice without turning, and a turn skipped', async () => {
    const repeated = Array.from({ length: 36 }, (_, k) => 10 * (k < 13 ? k : k - 1));
    const flags = await checkPhotoSet(photosIn(render([...BASE, '--angles-deg', repeated.join(',')]).dir));
    expect(keys(flags)).toEqual(['13:photo_check.repeats']);
    expect(flags[0].values).toMatchObject({ other: 13, other_name: 'view_012.jpg' });
    // 35 photos with the turn from 80 to 100 degrees in one step (where
    // the model sways fastest: at the ends of its sway a step is a pixel).
    const skipped = Array.from({ length: 35 }, (_, k) => 10 * (k < 9 ? k : k + 1));
    const skips = await checkPhotoSet(photosIn(render([...BASE, '--views', '35', '--angles-deg', skipped.join(',')]).dir));
    expect(keys(skips)).toEqual(['9:photo_check.skips']);
  });

  it('names a photo of another size and one at another zoom', async () => {
    const size = await checkPhotoSet(photosIn(withPhotos(['--width', '640', '--height', '480'], [3])));
    expect(keys(size)).toEqual(['3:photo_check.other_size']);
    expect(size[0].values).toMatchObject({ width: 640, height: 480, set_width: 480, set_height: 640 });
    const zoom = await checkPhotoSet(photosIn(withPhotos(['--focal-35mm', '40'], [30])));
    expect(keys(zoom)).toContain('30:photo_check.other_zoom');
    expect(zoom.find((f) => f.key === 'photo_check.other_zoom')?.values).toMatchObject({ focal_mm: 40, set_focal_mm: 50 });
  });

  it('tomolimb check says what to retake, and --json gives the flags', () => {
    const dir = withPhotos(['--exposure-level', '0.25'], [4]);
    const r = tomolimb(['check', dir]);
    expect(r.status, r.stderr).toBe(0);
    expect(r.stdout).toContain('view_004.jpg: Retake photo 5: the model is too dark.');
    expect(r.stdout).toMatch(/photo check of 36 photos: 1 to look at/);
    const j = tomolimb(['check', dir, '--json', '--distance-mm', '750', '--camera-height-mm', '110']);
    expect(j.status, j.stderr).toBe(0);
    expect(JSON.parse(j.stdout).map((f: PhotoFlag) => f.key)).toEqual(['photo_check.too_dark']);
    expect(tomolimb(['check', dir, '--out', 'x']).status).toBe(2);
  });

  it('carries the flags into the command line report.json, and says them', async () => {
    const dir = withPhotos(['--blur', '3'], [12]);
    const out = tempDir('check-out');
    const r = tomolimb(['reconstruct', dir, '--out', out, '--distance-mm', '750', '--camera-height-mm', '110']);
    expect(r.status, r.stderr).toBe(0);
    const report = JSON.parse(readFileSync(join(out, 'report.json'), 'utf8'));
    expect(report.photo_check.map((f: PhotoFlag) => `${f.photo}:${f.key}`)).toEqual(['view_012.jpg:photo_check.blurred']);
    expect(r.stderr).toMatch(/photo check: view_012\.jpg: Retake photo 13: it is blurred/);
  });
});
