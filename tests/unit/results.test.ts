import { describe, expect, it } from 'vitest';
import { circumferenceNote, circumferencePlot, levelRows, modelText, niceTicks, referenceItems, reportCsvText, reportJson } from '../../web/app/results.js';
import { reportCsv } from '../../web/core/report.js';
import type { Report } from '../../web/core/types.js';

const report = {
  tomolimb: '0.1.0',
  method: 'hull',
  views: 36,
  direction: 'ccw',
  direction_source: 'auto',
  height_mm: 245.31,
  volume_ml: 2031.27,
  levels: [
    { height_mm: 20, circumference_mm: 388.34, area_mm2: 11620.4, width_a_mm: 122.06, width_b_mm: 125.44 },
    { height_mm: 120, circumference_mm: 324.71, area_mm2: 8230.2, width_a_mm: 107.6, width_b_mm: 98.5 },
    { height_mm: 240, circumference_mm: 135.2, area_mm2: 1410, width_a_mm: 45.4, width_b_mm: 40.5 },
  ],
  axis: { column: 600, tilt_deg: 0, offset_mm: 0, residual_px: 0.1 },
  mm_per_px: 0.77,
  voxel_mm: 1.16,
  threshold_mode: 'auto',
  thresholds: [97],
  photos: ['a.jpg'],
  camera: { model: 'pinhole', distance_mm: 750, camera_height_mm: 122.6, camera_height_source: 'user', focal_px: 970.7, focal_source: 'exif', photo_width: 1200, photo_height: 900, working_width: 1200, working_height: 900 },
  mesh: { vertices: 1, triangles: 2, closed: true },
  warnings: [],
  timings_ms: { total: 1 },
} as unknown as Report;

describe('results', () => {
  it('table rows: mm with units in the header, area in mm²', () => {
    expect(levelRows(report)[0]).toEqual({ height: '20', below: '–', tape: '–', circumference: '388.3', area: '11,620', widthA: '122.1', widthB: '125.4' });
    const fromRef = {
      ...report,
      reference_mm: 20,
      reference_name: 'MPT',
      length_mm: 225.31,
      volume_below_reference_ml: 1830.4,
      distal_end: 'top',
      distal_end_source: 'from the shape',
      levels: [{ ...report.levels[1], height_mm: 42.531, tape_circumference_mm: 322.04, below_reference_mm: 22.531, percent_of_length: 10 }],
    } as unknown as Report;
    expect(levelRows(fromRef)[0]).toMatchObject({ height: '42.5', below: '22.5 (10%)', tape: '322.0', circumference: '324.7' });
    expect(referenceItems(fromRef)).toEqual([
      ['Reference (MPT)', '20.0 mm above the turntable'],
      ['Residual limb length (MPT to distal end)', '225.3 mm'],
      ['Volume below MPT', '1830 ml'],
      ['Distal end', 'at the top (the model stood on its proximal cut), found from the shape'],
    ]);
  });

  it('report.json is written exactly as the command line writes it', () => {
    const text = reportJson(report);
    expect(text).toBe(JSON.stringify(report, null, 2) + '\n');
    expect(JSON.parse(text)).toEqual(report);
  });

  it('CSV is the core report CSV', () => {
    const csv = reportCsvText(report);
    expect(csv).toBe(reportCsv(report));
    expect(csv.split('\n')[0]).toBe('height_mm,245.3');
    expect(csv.split('\n')[3]).toBe('level_mm,tape_circumference_mm,outline_circumference_mm,area_mm2,width_a_mm,width_b_mm');
    expect(csv.split('\n')[4]).toBe('20.0,,388.3,11620,122.1,125.4');
  });

  it('plot: one point per level, height upwards, inside the plot area', () => {
    const p = circumferencePlot(report, 360, 260);
    expect(p.points).toHaveLength(3);
    for (const pt of p.points) {
      expect(pt.x).toBeGreaterThanOrEqual(p.left);
      expect(pt.x).toBeLessThanOrEqual(p.right);
      expect(pt.y).toBeGreaterThanOrEqual(p.top);
      expect(pt.y).toBeLessThanOrEqual(p.bottom);
    }
    expect(p.points[0].y).toBeGreaterThan(p.points[2].y); // 20 mm is below 240 mm
    expect(p.path.startsWith('M')).toBe(true);
  });

  it("the thesis method's circumferences are explained; the default method's need no note", () => {
    expect(circumferenceNote(report)).toBeNull();
    const note = circumferenceNote({ ...report, method: 'fbp' } as Report);
    expect(note).toMatch(/ragged/);
    expect(note).toMatch(/longer than a tape/);
  });

  it('the model line says when the 3D view draws a lighter copy', () => {
    const big = { ...report, mesh: { vertices: 3_600_000, triangles: 7_200_000, closed: true } } as Report;
    expect(modelText(big)).toBe('7,200,000 triangles, closed');
    expect(modelText(big, 7_200_000)).toBe('7,200,000 triangles, closed');
    expect(modelText(big, 480_000)).toBe('7,200,000 triangles, closed (the 3D view draws a lighter copy of 480,000; the STL is the full model)');
  });

  it('nice ticks', () => {
    expect(niceTicks(0, 250, 5)).toEqual([0, 50, 100, 150, 200, 250]);
    expect(niceTicks(113, 402, 4)).toEqual([200, 300, 400]);
    expect(niceTicks(5, 5)).toEqual([5]);
  });
});
