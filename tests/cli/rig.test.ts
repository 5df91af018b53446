// Rig profiles on the command line: --rig fills in what the run does not
// give, values given for the run win, a bad profile is one sentence naming
// the file (exit 2), and --save-rig writes a profile that reproduces the run.
import { describe, it, expect, beforeAll } from 'vitest';
import { existsSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { render, tomolimb, tempDir, pct, type Truth } from './helpers.js';

let set: { dir: string; truth: Truth };
let rigs: string;

beforeAll(() => {
  // A cylinder with a flat top seen from a camera looking down 3 degrees.
  set = render([
    '--shape', 'cylinder:r=40,h=120', '--views', '24', '--distance-mm', '700', '--focal-35mm', '50',
    '--width', '260', '--height', '520', '--camera-height-mm', '130', '--pitch-deg', '3', '--noise', '2', '--format', 'jpg', '--quality', '95',
  ]);
  rigs = tempDir('rigs');
});

function rigFile(name: string, content: unknown): string {
  const path = join(rigs, name);
  writeFileSync(path, typeof content === 'string' ? content : JSON.stringify(content, null, 2));
  return path;
}

function run(args: string[]) {
  const out = tempDir('out');
  const r = tomolimb(['reconstruct', set.dir, '--out', out, ...args]);
  const report = existsSync(join(out, 'report.json')) ? JSON.parse(readFileSync(join(out, 'report.json'), 'utf8')) : null;
  return { ...r, out, report };
}

describe('--rig', () => {
  it('fills in the distance and the camera height', () => {
    const c = set.truth.calibration;
    const rig = rigFile('room.json', { tomolimb_rig: 1, name: 'Room 2 lazy Susan', distance_mm: c.distance_mm, camera_height_mm: c.camera_height_mm });
    const r = run(['--rig', rig]);
    expect(r.status, r.stderr).toBe(0);
    expect(r.report.camera.distance_mm).toBe(c.distance_mm);
    // The rig's height is checked against the base like a typed one.
    expect(r.report.camera.camera_height_given_mm).toBe(c.camera_height_mm);
    expect(Math.abs(pct(r.report.volume_ml, set.truth.volume_ml))).toBeLessThan(1.5);
    expect(r.report.rig.name).toBe('Room 2 lazy Susan');
  });

  it('gives way to a value given for the run', () => {
    const c = set.truth.calibration;
    const rig = rigFile('wrong-distance.json', { distance_mm: c.distance_mm - 80, camera_height_mm: c.camera_height_mm, step_deg: 20 });
    const r = run(['--rig', rig, '--distance-mm', String(c.distance_mm), '--step-deg', String(360 / c.views)]);
    expect(r.status, r.stderr).toBe(0);
    expect(r.report.camera.distance_mm).toBe(c.distance_mm);
    expect(r.report.step_deg).toBeCloseTo(360 / c.views, 9);
    expect(r.report.camera.camera_height_given_mm).toBe(c.camera_height_mm);
    expect(Math.abs(pct(r.report.volume_ml, set.truth.volume_ml))).toBeLessThan(1.5);
  });

  it("scales the rig's focal length to photos of the same shape at another size", () => {
    const c = set.truth.calibration;
    const rig = rigFile('focal.json', { distance_mm: c.distance_mm, camera_height_mm: c.camera_height_mm, focal_px: 2 * c.focal_px, focal_photo_width: 2 * c.width, focal_photo_height: 2 * c.height });
    const r = run(['--rig', rig]);
    expect(r.status, r.stderr).toBe(0);
    expect(r.report.camera.focal_source).toBe('rig');
    expect(r.report.camera.focal_px).toBeCloseTo(c.focal_px, 6);
  });
});

describe('a bad rig file is one sentence naming it, exit 2, nothing written', () => {
  function expectRefused(file: string, pattern: RegExp) {
    const r = run(['--rig', file]);
    const lines = r.stderr.trim().split('\n');
    expect(r.status, r.stderr).toBe(2);
    expect(lines, r.stderr).toHaveLength(1);
    expect(lines[0].startsWith(`tomolimb: --rig ${file}: `), lines[0]).toBe(true);
    expect(lines[0]).toMatch(pattern);
    expect(r.stderr).not.toMatch(/\bat .+:\d+:\d+|panicked|RuntimeError|unreachable|undefined|\[object/);
    expect(r.stdout).toBe('');
    expect(readdirSync(r.out)).toEqual([]);
  }
  it('a missing file', () => expectRefused(join(rigs, 'no-such-rig.json'), /no such file/));
  it('a folder', () => expectRefused(rigs, /is a folder/));
  it('an empty file', () => expectRefused(rigFile('empty.json', ''), /is empty/));
  it('broken JSON, with the line', () => expectRefused(rigFile('broken.json', '{\n  "distance_mm": 700,\n  "k1": 0,\n}\n'), /not valid JSON \(near line 4\)/));
  it('JSON that is not an object', () => expectRefused(rigFile('list.json', '[700, 130]'), /does not hold a set-up/));
  it('a misspelt field', () => expectRefused(rigFile('typo.json', { distnce_mm: 700 }), /has no field "distnce_mm" \(its fields are .*distance_mm/));
  it('a number in quotes', () => expectRefused(rigFile('quoted.json', { distance_mm: '700' }), /distance_mm must be a number, not the text "700"/));
  it('a value the core refuses', () => expectRefused(rigFile('negative.json', { turntable_diameter_mm: -300 }), /turntable_diameter_mm must be a positive number/));
  it('a value out of range once it fills in the run', () => expectRefused(rigFile('pitch.json', { pitch_deg: 50 }), /pitch_deg must be between -30 and 30 degrees, not 50/));
  it('a newer format', () => expectRefused(rigFile('v2.json', { tomolimb_rig: 2 }), /version 2 profile/));
  it('a focal length measured on photos of another shape', () => {
    const c = set.truth.calibration;
    expectRefused(rigFile('other-camera.json', { distance_mm: 700, camera_height_mm: 130, focal_px: c.focal_px, focal_photo_width: 4000, focal_photo_height: 3000 }), /measured on \d+ x \d+ photos, but these are 260 x 520/);
  });
});

describe('--save-rig', () => {
  it('writes a profile that, read back with --rig, reproduces the run', () => {
    const c = set.truth.calibration;
    const saved = join(rigs, 'new', 'room.json');
    const first = run(['--distance-mm', String(c.distance_mm), '--camera-height-mm', String(c.camera_height_mm), '--save-rig', saved]);
    expect(first.status, first.stderr).toBe(0);
    expect(first.stdout.trim().split('\n')).toHaveLength(1);
    expect(readdirSync(join(rigs, 'new'))).toEqual(['room.json']);
    const rig = JSON.parse(readFileSync(saved, 'utf8'));
    expect(rig.tomolimb_rig).toBe(1);
    // The set-up as used: the camera height as the base corrected it.
    expect(rig.distance_mm).toBe(first.report.camera.distance_mm);
    expect(rig.camera_height_mm).toBe(first.report.camera.camera_height_mm);
    expect([rig.focal_px, rig.focal_photo_width, rig.focal_photo_height]).toEqual([first.report.camera.focal_px, c.width, c.height]);
    expect(Object.values(rig)).not.toContain(null);

    const again = run(['--rig', saved]);
    expect(again.status, again.stderr).toBe(0);
    expect(again.report.camera.focal_source).toBe('rig');
    expect(again.report.direction).toBe(first.report.direction);
    expect(Math.abs(again.report.camera.camera_height_mm - first.report.camera.camera_height_mm)).toBeLessThan(0.1);
    expect(Math.abs(again.report.camera.pitch_deg - first.report.camera.pitch_deg)).toBeLessThan(0.05);
    expect(Math.abs(pct(again.report.volume_ml, first.report.volume_ml))).toBeLessThan(0.1);
    expect(Math.abs(again.report.height_mm - first.report.height_mm)).toBeLessThan(0.1);
    again.report.levels.forEach((l: { circumference_mm: number }, i: number) => {
      expect(Math.abs(pct(l.circumference_mm, first.report.levels[i].circumference_mm))).toBeLessThan(0.1);
    });
  });

  it('writes nothing when the build fails', () => {
    const saved = join(rigs, 'never.json');
    const r = run(['--distance-mm', '-700', '--save-rig', saved]);
    expect(r.status).toBe(2);
    expect(existsSync(saved)).toBe(false);
  });

  it('needs a file name', () => {
    const r = tomolimb(['reconstruct', set.dir, '--out', tempDir('out'), '--distance-mm', '700', '--save-rig']);
    expect(r.status).toBe(2);
    expect(r.stderr.trim().split('\n')).toHaveLength(1);
    expect(r.stderr).toMatch(/--save-rig: needs a value/);
  });
});

describe('--help', () => {
  it('says what each set-up flag means', () => {
    const r = tomolimb(['reconstruct', '--help']);
    expect(r.status).toBe(0);
    for (const flag of ['--rig', '--save-rig', '--turntable-diameter-mm', '--pitch-deg', '--roll-deg', '--k1', '--k2', '--step-deg']) {
      // Each flag on a line of its own, with words after it.
      expect(r.stdout, flag).toMatch(new RegExp(`^  ${flag}\\b.*\\s[a-z]{3,}`, 'm'));
    }
    expect(r.stdout).toMatch(/ruler/);
  });
});
