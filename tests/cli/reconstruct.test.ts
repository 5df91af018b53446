// The command line end to end: a rendered set in, model.stl + report.json +
// report.csv out, measured against the renderer's exact truth.
import { describe, it, expect, beforeAll } from 'vitest';
import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { render, tomolimb, tempDir, pct, type Truth } from './helpers.js';
// The built package, as a user of the library would load it.
import { loadWasm } from '../../build/lib/index.js';

let set: { dir: string; truth: Truth };

beforeAll(() => {
  // A cylinder seen level with its flat top (so the top is carved), the
  // turntable axis 5 mm off the image centre, 0.5 mm per pixel at the axis.
  set = render([
    '--shape', 'cylinder:r=45,h=200', '--views', '36', '--distance-mm', '700', '--focal-35mm', '60',
    '--width', '300', '--height', '900', '--camera-height-mm', '200', '--axis-offset-mm', '5',
    '--levels-mm', '40,100,160', '--noise', '2', '--format', 'jpg', '--quality', '95',
  ]);
});

describe('tomolimb reconstruct', () => {
  it('writes a closed STL and a report within 1% of the truth', async () => {
    const out = tempDir('out');
    const c = set.truth.calibration;
    const r = tomolimb(['reconstruct', set.dir, '--out', out, '--distance-mm', String(c.distance_mm), '--camera-height-mm', String(c.camera_height_mm), '--levels-mm', '40,100,160']);
    expect(r.stderr).not.toMatch(/Error|at .*\.js/);
    expect(r.status).toBe(0);
    expect(r.stdout.trim().split('\n')).toHaveLength(1);
    expect(r.stdout).toMatch(/^tomolimb: 36 views, hull, height [\d.]+ mm, volume [\d.]+ ml/);
    for (const f of ['model.stl', 'report.json', 'report.csv']) expect(existsSync(join(out, f))).toBe(true);
    // No temporary files left behind.
    expect(readdirSync(out).filter((f) => f.endsWith('.tmp'))).toEqual([]);

    const report = JSON.parse(readFileSync(join(out, 'report.json'), 'utf8'));
    for (const key of ['height_mm', 'volume_ml', 'levels', 'views', 'method', 'direction', 'axis', 'mm_per_px', 'thresholds', 'warnings', 'timings_ms']) {
      expect(report).toHaveProperty(key);
    }
    expect(report.views).toBe(36);
    expect(report.method).toBe('hull');
    expect(report.thresholds).toHaveLength(36);
    expect(report.camera.focal_source).toBe('exif');
    expect(Math.abs(pct(report.volume_ml, set.truth.volume_ml))).toBeLessThan(1);
    expect(Math.abs(pct(report.height_mm, set.truth.height_mm))).toBeLessThan(1);
    expect(report.levels).toHaveLength(3);
    report.levels.forEach((l: { circumference_mm: number; area_mm2: number; width_a_mm: number }, i: number) => {
      const t = set.truth.levels[i];
      expect(Math.abs(pct(l.circumference_mm, t.circumference_mm))).toBeLessThan(1);
      expect(Math.abs(pct(l.area_mm2, t.area_mm2))).toBeLessThan(2);
      expect(Math.abs(pct(l.width_a_mm, t.width_a_mm))).toBeLessThan(1.5);
    });
    expect(Math.abs(report.axis.offset_mm - 5)).toBeLessThan(0.5);

    // Binary STL in millimetres, and a closed mesh whose volume matches.
    const stl = readFileSync(join(out, 'model.stl'));
    const n = stl.readUInt32LE(80);
    expect(stl.length).toBe(84 + 50 * n);
    const core = await loadWasm();
    const mesh = core.readStl(new Uint8Array(stl), 'model.stl');
    expect(mesh.closed).toBe(true);
    expect(Math.abs(pct(mesh.volumeMl, report.volume_ml))).toBeLessThan(0.01);
    mesh.free();

    const csv = readFileSync(join(out, 'report.csv'), 'utf8').trim().split('\n');
    expect(csv[0]).toMatch(/^height_mm,/);
    expect(csv).toContain('level_mm,tape_circumference_mm,outline_circumference_mm,area_mm2,width_a_mm,width_b_mm');
    expect(csv.filter((l) => /^\d/.test(l))).toHaveLength(3);
  });

  it('measures from a reference level towards the distal end and writes an AOP file that reads back', async () => {
    const out = tempDir('ref');
    const c = set.truth.calibration;
    // Otsu: a cylinder looks the same in every view, so the background learned from what never changes would take it in.
    const r = tomolimb(['reconstruct', set.dir, '--out', out, '--distance-mm', String(c.distance_mm), '--camera-height-mm', String(c.camera_height_mm), '--threshold', 'otsu', '--reference-mm', '60', '--distal-end', 'top', '--aop', '--side', 'left']);
    expect(r.stderr).not.toMatch(/Error|at .*\.js/);
    expect(r.status, r.stderr).toBe(0);
    expect(r.stdout).toMatch(/MPT to distal end [\d.]+ mm/);
    const report = JSON.parse(readFileSync(join(out, 'report.json'), 'utf8'));
    expect([report.reference_name, report.reference_mm, report.level_step_mm, report.distal_end, report.distal_end_source, report.side]).toEqual(['MPT', 60, 30, 'top', 'given', 'left']);
    expect(Math.abs(report.length_mm - (report.height_mm - 60))).toBeLessThan(1e-6);
    // Every 30 mm from the reference to 10 mm short of the end, and each tenth of the length.
    const below = report.levels.map((l: { below_reference_mm: number }) => l.below_reference_mm);
    for (const d of [0, 30, 60, 90, 120]) expect(below).toContain(d);
    expect(report.levels.filter((l: { percent_of_length: number | null }) => l.percent_of_length !== null)).toHaveLength(9);
    // (Against the truth these are the segmentation's errors; the rendered limb's are in testkit's clinic_limb.)
    for (const l of report.levels) {
      expect(Math.abs(l.height_mm - 60 - l.below_reference_mm)).toBeLessThan(1e-6);
      // A round section: the tape reads the outline.
      expect(Math.abs(pct(l.tape_circumference_mm, l.circumference_mm))).toBeLessThan(0.5);
    }
    // Below the reference the model is a cylinder of the levels' area, up to its carved top.
    const mid = report.levels.filter((l: { height_mm: number }) => l.height_mm < 180);
    const area = mid.reduce((s: number, l: { area_mm2: number }) => s + l.area_mm2, 0) / mid.length;
    expect(Math.abs(pct(report.volume_below_reference_ml, (area * report.length_mm) / 1000))).toBeLessThan(2);
    const bandSum = report.bands.reduce((s: number, b: { volume_ml: number }) => s + b.volume_ml, 0);
    expect(Math.abs(bandSum - report.volume_below_reference_ml)).toBeLessThan(1e-6 * report.volume_below_reference_ml);
    const csv = readFileSync(join(out, 'report.csv'), 'utf8');
    expect(csv).toContain('reference_mm,60.0');
    expect(csv).toContain('level_mm,below_reference_mm,percent_of_length,tape_circumference_mm,outline_circumference_mm,area_mm2,width_a_mm,width_b_mm');

    // The AOP: the samples' layout, and a closed cylinder of the model's radius when read back.
    const aop = readFileSync(join(out, 'model.aop'), 'latin1');
    const lines = aop.split('\r\n');
    expect(lines[0]).toBe('AAOP1');
    const end = lines.indexOf('END COMMENTS');
    expect(lines.slice(end + 1, end + 6)).toEqual(['CYLINDRICAL', 'LEFT', '0', '72', '5']);
    expect(lines.some((l) => l.startsWith('reference MPT: 60.0 mm above the turntable'))).toBe(true);
    const core = await loadWasm();
    const mesh = core.readAop(new TextEncoder().encode(aop), 'model.aop');
    expect(mesh.closed).toBe(true);
    const ys = mesh.positions().filter((_: number, i: number) => i % 3 === 1);
    const length = Math.max(...ys) - Math.min(...ys);
    // The same sections, on 72 spokes: the 72-gon's area is 0.13% under the circle's.
    const polygon = (72 / (2 * Math.PI)) * Math.sin((2 * Math.PI) / 72);
    expect(Math.abs(pct(mesh.volumeMl, (area * length * polygon) / 1000))).toBeLessThan(1);
    expect(length).toBeGreaterThan(report.height_mm - 15);
    mesh.free();
  });

  it('compares a scan with a later one grown by 2 mm (tomolimb compare)', () => {
    const c = set.truth.calibration;
    const build = (dir: string, name: string) => {
      const out = tempDir(name);
      // Otsu, as above: a cylinder looks the same in every view.
      const r = tomolimb(['reconstruct', dir, '--out', out, '--distance-mm', String(c.distance_mm), '--camera-height-mm', String(c.camera_height_mm), '--threshold', 'otsu']);
      expect(r.status, r.stderr).toBe(0);
      return out;
    };
    const grown = render([
      '--shape', 'cylinder:r=47,h=200', '--views', '36', '--distance-mm', '700', '--focal-35mm', '60',
      '--width', '300', '--height', '900', '--camera-height-mm', '200', '--axis-offset-mm', '5',
      '--noise', '2', '--format', 'jpg', '--quality', '95',
    ]);
    const [a, b] = [build(set.dir, 'before'), build(grown.dir, 'after')];
    const out = tempDir('compare');
    const r = tomolimb(['compare', a, join(b, 'model.stl'), '--out', out]);
    expect(r.status, r.stderr).toBe(0);
    expect(r.stdout).toMatch(/^tomolimb: model\.stl against model\.stl: volume \+[\d.]+ ml \(\+[\d.]+%\), radial difference \+[\d.]+ mm/);
    const cmp = JSON.parse(readFileSync(join(out, 'compare.json'), 'utf8'));
    for (const key of ['volume_a_ml', 'volume_b_ml', 'volume_change_ml', 'volume_change_pct', 'levels', 'mean_mm', 'min_mm', 'max_mm']) expect(cmp).toHaveProperty(key);
    // The same segmentation's errors on both: the change is the cylinders'.
    expect(Math.abs(cmp.mean_mm - 2)).toBeLessThan(0.25);
    expect(Math.abs(cmp.volume_change_pct - 100 * (47 ** 2 / 45 ** 2 - 1))).toBeLessThan(1);
    for (const l of cmp.levels) {
      expect(Object.keys(l)).toEqual(expect.arrayContaining(['height_mm', 'tape_circumference_change_mm', 'area_change_mm2']));
      expect(Math.abs(l.tape_circumference_change_mm - 4 * Math.PI)).toBeLessThan(2);
    }
    // A model compared with itself has not changed.
    const self = tomolimb(['compare', a, a, '--out', out]);
    expect(self.status, self.stderr).toBe(0);
    expect(JSON.parse(readFileSync(join(out, 'compare.json'), 'utf8')).volume_change_ml).toBe(0);
    // Usage and unreadable models: one line, exit 2 and 3.
    const usage = tomolimb(['compare', a, '--out', out]);
    expect([usage.status, usage.stderr.trim().split('\n').length]).toEqual([2, 1]);
    const bad = tomolimb(['compare', a, join(a, 'report.json'), '--out', out]);
    expect(bad.status).toBe(3);
    expect(bad.stderr).toMatch(/^tomolimb: report\.json: /);
  });

  it('reproduces the thesis method with fbp and reports its larger error', () => {
    const out = tempDir('fbp');
    const c = set.truth.calibration;
    const r = tomolimb(['reconstruct', set.dir, '--out', out, '--method', 'fbp', '--threshold', 'otsu', '--distance-mm', String(c.distance_mm), '--camera-height-mm', String(c.camera_height_mm)]);
    expect(r.status).toBe(0);
    const report = JSON.parse(readFileSync(join(out, 'report.json'), 'utf8'));
    expect(report.method).toBe('fbp');
    expect(report.threshold_mode).toBe('otsu');
    expect(Number.isFinite(report.volume_ml)).toBe(true);
    expect(report.mesh.closed).toBe(true);
  });

  it('falls back to the orthographic thesis camera scaled by a reference height', () => {
    // The thesis set-up: a rounded shape, the camera level with its middle.
    const mid = render([
      '--shape', 'ellipsoid:rx=45,ry=100,rz=50', '--views', '36', '--distance-mm', '750', '--focal-35mm', '60',
      '--width', '300', '--height', '600', '--camera-height-mm', '100', '--format', 'jpg', '--quality', '95',
    ]);
    const out = tempDir('ortho');
    const r = tomolimb(['reconstruct', mid.dir, '--out', out, '--reference-height-mm', String(mid.truth.height_mm), '--direction', 'auto']);
    expect(r.status, r.stderr).toBe(0);
    const report = JSON.parse(readFileSync(join(out, 'report.json'), 'utf8'));
    expect(report.camera.model).toBe('orthographic');
    // An ellipsoid looks the same turned either way: the direction is
    // assumed, and the report says so.
    expect(report.direction_source).toBe('assumed');
    expect(report.warnings.join('\n')).toMatch(/cannot tell which way the turntable turned/);
    expect(report.warnings.join('\n')).toMatch(/orthographic/);
    expect(Math.abs(pct(report.height_mm, mid.truth.height_mm))).toBeLessThan(1);
    // Parallel rays misjudge a perspective photo: a few percent, not more.
    expect(Math.abs(pct(report.volume_ml, mid.truth.volume_ml))).toBeLessThan(5);
  });
});
