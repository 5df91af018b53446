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
    { height_mm: 20, circumference_mm: 389.84, area_mm2: 11754.2, width_a_mm: 122.31, width_b_mm: 125.49 },
    { height_mm: 40, circumference_mm: 380.02, area_mm2: 11253.7, width_a_mm: 119.9, width_b_mm: 123.0 },
  ],
  warnings: ['only 12 views'],
} as unknown as Report;

describe('report', () => {
  it('writes the table as CSV with units in the headers', () => {
    const lines = reportCsv(report).trim().split('\n');
    expect(lines[0]).toBe('height_mm,245.4');
    expect(lines[1]).toBe('volume_ml,2012.7');
    expect(lines[3]).toBe('level_mm,circumference_mm,area_mm2,width_a_mm,width_b_mm');
    expect(lines[4]).toBe('20.0,389.8,11754,122.3,125.5');
    expect(lines).toHaveLength(6);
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
