// TypeScript units: filename order, report CSV and summary, argument parsing.
import { describe, it, expect } from 'vitest';
import { naturalSort, looksLikePhoto } from '../../web/core/order.js';
import { reportCsv, summaryLine } from '../../web/core/report.js';
import { SETTING_FLAGS, USAGE, flagFor, parseArgs, UsageError } from '../../cli/args.js';
import { SETTING_KINDS } from '../../web/core/types.js';
import { TomolimbError } from '../../web/core/errors.js';
import type { Report } from '../../web/core/types.js';

describe('natural order', () => {
  it('puts IMG_2 before IMG_10 and ignores case', () => {
    const names = ['IMG_10.jpg', 'img_2.JPG', 'IMG_1.jpg', 'IMG_100.jpg', 'IMG_20.jpg'];
    expect(naturalSort(names, (n) => n)).toEqual(['IMG_1.jpg', 'img_2.JPG', 'IMG_10.jpg', 'IMG_20.jpg', 'IMG_100.jpg']);
  });
  it('keeps photos and drops notes and hidden files', () => {
    expect(['a.jpg', 'b.JPEG', 'c.png', 'd.heic', 'truth.json', '.DS_Store', '._a.jpg', 'notes.txt'].filter(looksLikePhoto)).toEqual(['a.jpg', 'b.JPEG', 'c.png', 'd.heic']);
  });
});

const report = {
  tomolimb: '0.1.0', method: 'hull', views: 36, direction: 'ccw', height_mm: 245.44, volume_ml: 2012.71,
  levels: [
    { height_mm: 20, circumference_mm: 389.84, tape_circumference_mm: 385.12, area_mm2: 11754.2, width_a_mm: 122.31, width_b_mm: 125.49 },
    { height_mm: 40, circumference_mm: 380.02, tape_circumference_mm: 380.02, area_mm2: 11253.7, width_a_mm: 119.9, width_b_mm: 123.0 },
  ],
  warnings: ['only 12 views'],
} as unknown as Report;

/** The same measured from a reference level at 20 mm, distal end up. */
const fromReference = {
  ...report,
  distal_end: 'top',
  reference_name: 'MPT',
  reference_mm: 20,
  length_mm: 225.44,
  volume_below_reference_ml: 1801.25,
  levels: [
    { ...report.levels[0], below_reference_mm: 0, percent_of_length: null },
    { ...report.levels[1], below_reference_mm: 20, percent_of_length: null },
    { ...report.levels[1], height_mm: 42.544, below_reference_mm: 22.544, percent_of_length: 10 },
  ],
  bands: [
    { from_below_reference_mm: 0, to_below_reference_mm: 20, volume_ml: 230.04 },
    { from_below_reference_mm: 20, to_below_reference_mm: 22.544, volume_ml: 28.6 },
    { from_below_reference_mm: 22.544, to_below_reference_mm: 225.44, volume_ml: 1542.61 },
  ],
} as unknown as Report;

describe('report', () => {
  it('writes the table as CSV with units in the headers', () => {
    const lines = reportCsv(report).trim().split('\n');
    expect(lines[0]).toBe('height_mm,245.4');
    expect(lines[1]).toBe('volume_ml,2012.7');
    expect(lines[3]).toBe('level_mm,tape_circumference_mm,outline_circumference_mm,area_mm2,width_a_mm,width_b_mm');
    expect(lines[4]).toBe('20.0,385.1,389.8,11754,122.3,125.5');
    expect(lines).toHaveLength(6);
  });
  it('with a reference level: the length, the volume below it, each level below it, and the bands', () => {
    const lines = reportCsv(fromReference).trim().split('\n');
    expect(lines.slice(0, 7)).toEqual(['height_mm,245.4', 'volume_ml,2012.7', 'distal_end,top', 'reference,MPT', 'reference_mm,20.0', 'length_mm,225.4', 'volume_below_reference_ml,1801.3']);
    expect(lines[8]).toBe('level_mm,below_reference_mm,percent_of_length,tape_circumference_mm,outline_circumference_mm,area_mm2,width_a_mm,width_b_mm');
    expect(lines[9]).toBe('20.0,0.0,,385.1,389.8,11754,122.3,125.5');
    expect(lines[11]).toBe('42.5,22.5,10,380.0,380.0,11254,119.9,123.0');
    expect(lines[13]).toBe('band_from_below_reference_mm,band_to_below_reference_mm,volume_ml');
    expect(lines.slice(14)).toEqual(['0.0,20.0,230.0', '20.0,22.5,28.6', '22.5,225.4,1542.6']);
    expect(summaryLine(fromReference)).toBe('tomolimb: 36 views, hull, height 245.4 mm, volume 2012.7 ml, MPT to distal end 225.4 mm, 3 levels, 1 warning');
  });
  it('summarises in one line', () => {
    expect(summaryLine(report, 'out/model.stl')).toBe('tomolimb: 36 views, hull, height 245.4 mm, volume 2012.7 ml, 2 levels, 1 warning -> out/model.stl');
  });
});

describe('arguments', () => {
  it('maps flags to settings', () => {
    const p = parseArgs(['reconstruct', 'photos', '--out', 'o', '--distance-mm', '750', '--camera-height-mm=120', '--levels-mm', '20,40,,60', '--method', 'fbp', '--threshold', 'otsu']);
    expect(p.inputs).toEqual(['photos']);
    expect(p.out).toBe('o');
    expect(p.settings).toEqual({ distance_mm: 750, camera_height_mm: 120, levels_mm: [20, 40, 60], method: 'fbp', threshold: 'otsu' });
  });
  it('takes an object setting (the rig) as a file to read, and --save-rig as an output', () => {
    const p = parseArgs(['reconstruct', 'p', '--out', 'o', '--rig', 'rigs/room 2.json', '--save-rig=new.json', '--pitch-deg', '2.5']);
    expect(p.files).toEqual({ rig: 'rigs/room 2.json' });
    expect(p.settings).toEqual({ pitch_deg: 2.5 });
    expect(p.saveRig).toBe('new.json');
    expect(() => parseArgs(['reconstruct', 'p', '--out', 'o', '--rig', ''])).toThrow(/--rig: give the file's name/);
    expect(() => parseArgs(['reconstruct', 'p', '--out', 'o', '--rig'])).toThrow(/--rig: needs a value/);
    expect(USAGE).toMatch(/--rig FILE\.json/);
  });
  it('takes the measuring settings as flags, and --aop alone', () => {
    const p = parseArgs(['reconstruct', 'p', '--out', 'o', '--reference-mm', '310', '--level-step-mm', '40', '--distal-end', 'top', '--side', 'right', '--aop', '--aop-spokes', '120']);
    expect(p.settings).toEqual({ reference_mm: 310, level_step_mm: 40, distal_end: 'top', side: 'right', aop_spokes: 120 });
    expect(p.aop).toBe(true);
    expect(parseArgs(['reconstruct', 'p', '--out', 'o']).aop).toBe(false);
    expect(() => parseArgs(['reconstruct', 'p', '--out', 'o', '--aop=yes'])).toThrow(/--aop: takes no value/);
    for (const flag of ['--reference-mm H', '--aop]', '--side left|right|none']) expect(USAGE).toContain(flag);
  });
  it('rejects what it does not know, naming it', () => {
    expect(() => parseArgs(['reconstruct', 'p', '--out', 'o', '--distance', '7'])).toThrow(/unknown option --distance/);
    expect(() => parseArgs(['reconstruct', 'p', '--out', 'o', '--views', 'many'])).toThrow(/--views: 'many' is not a number/);
    expect(() => parseArgs(['rebuild', 'p'])).toThrow(UsageError);
    expect(() => parseArgs(['reconstruct', '--out', 'o'])).toThrow(/no photos given/);
    expect(() => parseArgs(['reconstruct', 'p', '--distance-mm'])).toThrow(/--distance-mm: needs a value/);
  });
});

describe('flags from the core\'s settings', () => {
  it('every setting is a flag, named by one rule, and in the help', () => {
    for (const key of Object.keys(SETTING_KINDS)) {
      expect(SETTING_FLAGS[key as keyof typeof SETTING_FLAGS]).toBe(`--${key.replaceAll('_', '-')}`);
      expect(USAGE).toContain(`${SETTING_FLAGS[key as keyof typeof SETTING_FLAGS]} `);
    }
    expect(parseArgs(['reconstruct', 'p', '--out', 'o', '--working-mm-per-px', '0.4', '--filter', 'hann']).settings).toEqual({ working_mm_per_px: 0.4, filter: 'hann' });
  });
  it('a core error about a setting reads as its flag', () => {
    const e = new TomolimbError('usage', 'must be a positive distance in millimetres, not -700', { setting: 'distance_mm' });
    expect(e.message).toBe('distance_mm: must be a positive distance in millimetres, not -700');
    expect(e.describe(flagFor)).toBe('--distance-mm: must be a positive distance in millimetres, not -700');
    expect(new TomolimbError('usage', 'x', { setting: 'thetas' }).describe(flagFor)).toBe('thetas: x');
    expect(new TomolimbError('input', 'is empty', { photo: 'a.jpg' }).describe(flagFor)).toBe('a.jpg: is empty');
  });
});
