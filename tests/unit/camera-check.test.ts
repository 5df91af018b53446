// "What the app saw" about the camera and the turn: given next to used,
// flagged where the photos disagree with what was given, and each photo's
// turn against an even step, by property on made-up reports.
import { describe, expect, it } from 'vitest';
import { FAR_OFF_DEG, cameraRows, rigSentence, turnChart, turnText, viewTurns } from '../../web/app/camera-check.js';
import { pitchText, summaryItems } from '../../web/app/results.js';
import type { Report } from '../../web/core/types.js';

const N = 36;
const STEP = 10;

function report(over: { offsets?: number[]; direction?: 'ccw' | 'cw'; camera?: Partial<Report['camera']>; rest?: Partial<Report> } = {}): Report {
  const sign = over.direction === 'cw' ? -1 : 1;
  const offsets = over.offsets ?? new Array(N).fill(0);
  return {
    views: N, direction: over.direction ?? 'ccw', direction_source: 'auto', step_deg: STEP, step_source: 'one turn',
    view_angles_deg: offsets.map((o, k) => sign * (k * STEP + o)), view_angles_source: over.offsets ? 'from the silhouettes' : 'even steps',
    view_angle_sigma_deg: offsets.map((_, k) => (k === 5 ? -1 : 0.2)), photos: offsets.map((_, k) => `view_${k}.jpg`), warnings: [],
    camera: {
      model: 'pinhole', distance_mm: 750, camera_height_mm: 121.3, camera_height_source: 'refined from the base', camera_height_given_mm: 120, camera_height_sigma_mm: 0.04,
      focal_px: 1294.3, focal_source: 'exif', pitch_deg: 2.5, pitch_source: 'from the base', pitch_sigma_deg: 0.08, roll_deg: 0, roll_source: 'assumed level',
      k1: 0, k2: 0, distortion_source: 'none assumed', photo_width: 1600, photo_height: 1200, working_width: 1600, working_height: 1200, ...over.camera,
    },
    height_mm: 245, volume_ml: 2000, method: 'hull', mm_per_px: 0.5, levels: [], mesh: { vertices: 1, triangles: 2, closed: true },
    ...over.rest,
  } as unknown as Report;
}

const row = (rows: ReturnType<typeof cameraRows>, what: RegExp) => rows.find((r) => what.test(r.what))!;

describe('each view against an even step', () => {
  const offsets = Array.from({ length: N }, (_, k) => (k === 7 ? 4.2 : k === 20 ? -3.5 : Math.sin(k) * 1.5));
  for (const direction of ['ccw', 'cw'] as const) {
    it(`recovers each offset and flags the far ones (${direction})`, () => {
      const t = viewTurns(report({ offsets, direction }));
      t.forEach((v, k) => expect(v.offsetDeg).toBeCloseTo(offsets[k], 9));
      expect(t.filter((v) => v.far).map((v) => v.index)).toEqual([7, 20]);
      expect(t.every((v) => v.far === Math.abs(v.offsetDeg) > FAR_OFF_DEG)).toBe(true);
      expect(t[5].sigmaDeg).toBeNull();
      expect(t[4].sigmaDeg).toBe(0.2);
    });
  }

  it('the chart keeps every bar inside, above the line for a photo turned further, far bars marked', () => {
    const c = turnChart(viewTurns(report({ offsets })));
    expect(c.bars).toHaveLength(N);
    for (const b of c.bars) {
      expect(b.x).toBeGreaterThanOrEqual(0);
      expect(b.x + b.w).toBeLessThanOrEqual(c.width);
      expect(b.y).toBeGreaterThanOrEqual(0);
      expect(b.y + b.h).toBeLessThanOrEqual(c.height);
      if (b.view.offsetDeg > 0.01) expect(b.y + b.h).toBeCloseTo(c.zero, 6);
      if (b.view.offsetDeg < -0.01) expect(b.y).toBeCloseTo(c.zero, 6);
      expect(b.far).toBe(b.view.far);
    }
    expect(c.farTop).toBeLessThan(c.zero);
    expect(c.farBottom).toBeGreaterThan(c.zero);
    // Bars go left to right in photo order.
    expect(c.bars.every((b, i) => i === 0 || b.x > c.bars[i - 1].x)).toBe(true);
  });

  it('says the step, the whole turn, and how many photos are far off', () => {
    expect(turnText(report({ offsets }))).toMatch(/^10\.00° between photos, 360° in all; .*measured from the outlines.*2 photos more than 3° off/);
    expect(turnText(report())).toMatch(/even steps/);
    expect(turnText(report({ rest: { step_deg: 10.4, step_source: 'from the silhouettes' } }))).toMatch(/10\.40° between photos, 374° in all/);
  });
});

describe('the camera, given and used', () => {
  it('puts what was typed next to what was used, with how', () => {
    const rows = cameraRows(report(), { distance_mm: 750, camera_height_mm: 120 });
    for (const r of rows) {
      expect(r.what).not.toBe('');
      expect(r.used).not.toBe('');
      expect(r.how).not.toBe('');
    }
    const h = row(rows, /Camera height/);
    expect(h.given).toMatch(/^120\.0 mm$/);
    expect(h.used).toMatch(/^121\.3 mm ± 0\.04 mm$/);
    expect(h.how).toMatch(/corrected/);
    expect(row(rows, /Focal/).how).toMatch(/EXIF.*2%/);
    expect(row(rows, /pitch/).used).toMatch(/2\.50° ± 0\.08°/);
    expect(row(rows, /pitch/).given).toBe('–');
    expect(row(rows, /Turn between/).used).toMatch(/360° in all/);
    expect(rows.some((r) => /Turntable diameter/.test(r.what))).toBe(false);
  });

  it('flags a camera height the base corrected by more than a few millimetres', () => {
    const small = row(cameraRows(report(), { camera_height_mm: 120 }), /Camera height/);
    const big = row(cameraRows(report({ camera: { camera_height_mm: 128, camera_height_given_mm: 120 } }), { camera_height_mm: 120 }), /Camera height/);
    expect(small.flag).toBe(false);
    expect(big.flag).toBe(true);
  });

  it("says which values came from the saved set-up, and its focal length's photo size", () => {
    const rows = cameraRows(report({ camera: { focal_source: 'rig', camera_height_given_mm: null } }), { rig: { camera_height_mm: 125, focal_px: 2588.6, focal_photo_width: 3200, focal_photo_height: 2400, k1: -0.02 } });
    expect(row(rows, /Camera height/).given).toMatch(/125\.0 mm \(saved set-up\)/);
    expect(row(rows, /Focal/).given).toMatch(/2588\.6 px for 3200 x 2400 photos \(saved set-up\)/);
    expect(row(rows, /Focal/).how).toMatch(/saved set-up/);
    expect(row(rows, /distortion/).given).toMatch(/k1 -0\.02.*saved set-up/);
  });

  it('a direction the photos contradict is flagged with the core\'s words', () => {
    const w = 'the photos fit the turntable turning clockwise better than counter-clockwise as given (by 3.0% of volume): check the direction';
    const d = row(cameraRows(report({ rest: { warnings: [w], direction_source: 'user' } }), { direction: 'ccw' }), /direction/);
    expect(d.flag).toBe(true);
    expect(d.how).toBe(w);
    expect(d.given).toMatch(/anticlockwise/);
  });

  it('a source the core adds later is shown in its own words', () => {
    expect(row(cameraRows(report({ camera: { pitch_source: 'from the turntable rim and the base' } }), {}), /pitch/).how).toBe('from the turntable rim and the base');
  });

  it('the turntable diameter, when given, says whether its edge was found', () => {
    expect(row(cameraRows(report(), { turntable_diameter_mm: 300 }, 0), /Turntable/).flag).toBe(true);
    const found = row(cameraRows(report(), { turntable_diameter_mm: 300 }, 30), /Turntable/);
    expect(found.flag).toBe(false);
    expect(found.how).toMatch(/30 of 36/);
  });
});

describe('the summary mentions the tilt and the turn briefly', () => {
  it('pitch and turn lines, and none for reports without them', () => {
    const items = Object.fromEntries(summaryItems(report({ offsets: new Array(N).fill(0.5) })));
    expect(items['Camera tilt']).toMatch(/looking down 2\.50° ± 0\.08° \(measured from the base\)/);
    expect(items['Turn']).toMatch(/10\.00° between photos/);
    expect(pitchText({ ...report().camera, pitch_deg: 0, pitch_source: 'level (the base shows no pitch)' })).toMatch(/^level/);
    expect(pitchText({ ...report().camera, pitch_deg: -1.5 })).toMatch(/looking up 1\.50°/);
    const old = summaryItems({ ...report(), view_angles_deg: undefined, camera: { ...report().camera, pitch_deg: undefined } } as unknown as Report).map(([k]) => k);
    expect(old).not.toContain('Camera tilt');
    expect(old).not.toContain('Turn');
  });

  it('the set-up to save, in a sentence', () => {
    expect(rigSentence({ distance_mm: 750, camera_height_mm: 121.34, focal_px: 1294.3, focal_photo_width: 1600, focal_photo_height: 1200, direction: 'ccw' })).toMatch(/^As the photos measured it: camera 750 mm .*121\.3 mm above.*1294\.3 px for 1600 x 1200 photos, turning anticlockwise\.$/);
    expect(rigSentence({})).toMatch(/no set-up/);
  });
});
