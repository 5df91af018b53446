// The units the page shows (mm, cm, inches): conversions, decimals, the
// language's way of writing them, and the CSV in the chosen unit.
import { describe, expect, it } from 'vitest';
import { AREA_UNIT, areaFromMm2, areaNumber, fromMm, length, lengthNumber, pickUnit } from '../../web/app/units.js';
import { levelRows, summaryItems } from '../../web/app/results.js';
import { reportCsv } from '../../web/core/report.js';
import { setLanguage } from '../../web/i18n/index.js';
import type { Report } from '../../web/core/types.js';

const report = {
  height_mm: 245.44, volume_ml: 2012.7, views: 36, direction: 'ccw', direction_source: 'auto', method: 'hull', mm_per_px: 0.5123,
  mesh: { triangles: 12345, vertices: 6000, closed: true }, warnings: [], messages: [],
  camera: { model: 'pinhole', camera_height_mm: 121.04, camera_height_source: 'user' },
  levels: [{ height_mm: 20, circumference_mm: 388.34, tape_circumference_mm: 390.5, area_mm2: 11620, width_a_mm: 122.1, width_b_mm: 125.4 }],
} as unknown as Report;

describe('units', () => {
  it('convert millimetres to centimetres and inches', () => {
    expect(fromMm(254, 'in')).toBeCloseTo(10, 12);
    expect(fromMm(388.34, 'cm')).toBeCloseTo(38.834, 12);
    expect(areaFromMm2(645.16, 'in')).toBeCloseTo(1, 12);
    expect(areaFromMm2(11620, 'cm')).toBeCloseTo(116.2, 12);
    expect(AREA_UNIT).toEqual({ mm: 'mm²', cm: 'cm²', in: 'in²' });
  });
  it('show a tenth of a millimetre, a hundredth of a centimetre or an inch, in the language', () => {
    setLanguage('en');
    expect(length(388.34, 'mm')).toBe('388.3 mm');
    expect(length(388.34, 'cm')).toBe('38.83 cm');
    expect(length(388.34, 'in')).toBe('15.29 in');
    expect(lengthNumber(null, 'cm')).toBe('–');
    expect(areaNumber(11620, 'mm')).toBe('11,620');
    expect(areaNumber(11620, 'cm')).toBe('116.20');
    setLanguage('fr');
    expect(length(388.34, 'cm')).toBe('38,83 cm');
    setLanguage('es');
    expect(lengthNumber(388.34, 'in')).toBe('15,29');
    setLanguage('en');
  });
  it('start in the stored unit, else millimetres', () => {
    expect(pickUnit('in')).toBe('in');
    expect(pickUnit('furlong')).toBe('mm');
    expect(pickUnit(null)).toBe('mm');
  });
  it('put the table and the summary in the unit chosen', () => {
    expect(levelRows(report, 'cm')[0]).toMatchObject({ height: '2.00', tape: '39.05', circumference: '38.83', area: '116.20', widthA: '12.21' });
    expect(levelRows(report, 'in')[0]).toMatchObject({ circumference: '15.29', area: '18.01' });
    const items = Object.fromEntries(summaryItems(report, undefined, 'in'));
    expect(items['Length (height)']).toBe('9.66 in');
    expect(items['Volume']).toBe('2013 ml');
    setLanguage('fr');
    expect(levelRows(report, 'cm')[0].circumference).toBe('38,83');
    expect(Object.fromEntries(summaryItems(report, undefined, 'mm'))['Longueur (hauteur)']).toBe('245,4 mm');
    setLanguage('en');
  });
  it('write the CSV in the unit chosen, its columns naming it, and in mm by default', () => {
    const mm = reportCsv(report);
    expect(mm).toContain('height_mm,245.4');
    expect(mm).toContain('level_mm,tape_circumference_mm,outline_circumference_mm,area_mm2,width_a_mm,width_b_mm\n20.0,390.5,388.3,11620,122.1,125.4');
    const cm = reportCsv(report, 'cm');
    expect(cm).toContain('height_cm,24.54');
    expect(cm).toContain('volume_ml,2012.7');
    expect(cm).toContain('level_cm,tape_circumference_cm,outline_circumference_cm,area_cm2,width_a_cm,width_b_cm\n2.00,39.05,38.83,116.20,12.21,12.54');
    const inch = reportCsv(report, 'in');
    expect(inch).toContain('level_in,tape_circumference_in,outline_circumference_in,area_in2,width_a_in,width_b_in\n0.79,15.37,15.29,18.01,4.81,4.94');
  });
});
