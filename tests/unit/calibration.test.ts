// The calibration form's logic: text to the core's settings by each
// setting's kind, the core's own range checks placed per field, errors the
// core names by key placed on their field, and keeping the form on the
// device. The fields are the page's (index.html), read from it.
import { beforeAll, describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { FIXED_THRESHOLD, STORAGE_KEY, checkEach, loadSaved, parseForm, parseList, placeError, save, type FieldSpec, type FormValues } from '../../web/app/calibration.js';
import { TomolimbError } from '../../web/core/errors.js';
import type { CoreOps } from '../../web/core/operations.js';
import { SETTING_KINDS, type SettingKey } from '../../web/core/types.js';
import { coreHere } from './core-here.js';
import { MemoryStorage } from './memory-storage.js';

// The form's fields as index.html declares them (id, data-setting, label).
const html = readFileSync(join(import.meta.dirname, '../../index.html'), 'utf8');
const FIELDS: FieldSpec[] = [...html.matchAll(/<(?:input|select) id="(\w+)"([^>]*)>/g)]
  .map((m) => ({ id: m[1], key: m[2].match(/data-setting="(\w+)"/)?.[1] as SettingKey | undefined, label: m[1] }))
  .filter((f) => f.key || f.id === FIXED_THRESHOLD.field);
const DEFAULTS: FormValues = Object.fromEntries([...FIELDS.map((f) => [f.id, '']), ['direction', 'auto'], ['method', 'hull'], ['threshold', 'auto'], ['thresholdValue', '40']]);
const v = (o: FormValues): FormValues => ({ ...DEFAULTS, ...o });

let core: CoreOps;
beforeAll(async () => {
  core = await coreHere();
});
const check = (settings: object) => core.check({ settings });


describe('the page declares its setting fields', () => {
  it('every field names a setting of the core, each once; the tape-measured ones are there', () => {
    const keys = FIELDS.map((f) => f.key).filter((k): k is SettingKey => !!k);
    for (const k of keys) expect(SETTING_KINDS).toHaveProperty(k);
    expect(new Set(keys).size).toBe(keys.length);
    expect(keys).toEqual(expect.arrayContaining(['distance_mm', 'camera_height_mm', 'focal_px', 'levels_mm', 'reference_height_mm', 'threshold']));
    for (const f of FIELDS) expect(html).toContain(`id="${f.id}-error"`);
  });
});

describe('parseForm', () => {
  it('turns the form into the core settings by each setting\'s kind', () => {
    const { settings, errors } = parseForm(v({ distance: '750', cameraHeight: '122,6', focal: '1000', levels: '20, 40 60;80', views: '36', direction: 'cw', method: 'fbp', voxel: '1.5' }), FIELDS);
    expect(errors).toEqual({});
    expect(settings).toEqual({ distance_mm: 750, camera_height_mm: 122.6, focal_px: 1000, levels_mm: [20, 40, 60, 80], views: 36, direction: 'cw', method: 'fbp', voxel_mm: 1.5, threshold: 'auto' });
  });

  it('defaults: direction auto, hull, automatic threshold, optional fields left out', () => {
    const { settings, errors } = parseForm(v({ distance: '700' }), FIELDS);
    expect(errors).toEqual({});
    expect(settings).toEqual({ distance_mm: 700, direction: 'auto', method: 'hull', threshold: 'auto' });
  });

  it('leaves the photos own focal length to the core (as the command line does)', () => {
    expect(parseForm(v({ distance: '750', focal: '970.7' }), FIELDS, 970.725343).settings.focal_px).toBeUndefined();
    expect(parseForm(v({ distance: '750', focal: '970.725343' }), FIELDS, 970.725343).settings.focal_px).toBeUndefined();
    expect(parseForm(v({ distance: '750', focal: '980' }), FIELDS, 970.725343).settings.focal_px).toBe(980);
    expect(parseForm(v({ distance: '750', focal: '980' }), FIELDS, null).settings.focal_px).toBe(980);
  });

  it('names the field of text that is not a number', () => {
    const { errors } = parseForm(v({ distance: '750', cameraHeight: 'abc', levels: '20, forty' }), FIELDS);
    expect(Object.keys(errors).sort()).toEqual(['cameraHeight', 'levels']);
    expect(errors.levels).toMatch(/forty/);
  });

  it('needs a distance or a measured height', () => {
    expect(parseForm(v({}), FIELDS).errors.distance).toMatch(/distance/);
    const { settings, errors } = parseForm(v({ referenceHeight: '245' }), FIELDS);
    expect(errors).toEqual({});
    expect(settings.reference_height_mm).toBe(245);
  });

  it('fixed and Otsu thresholds', () => {
    expect(parseForm(v({ distance: '1', threshold: 'fixed', thresholdValue: '40' }), FIELDS).settings.threshold).toBe('40');
    expect(parseForm(v({ distance: '1', threshold: 'otsu' }), FIELDS).settings.threshold).toBe('otsu');
  });
});

describe('checkEach (the core checks each setting)', () => {
  it('names the field of each mistake, all at once, in the core\'s words', () => {
    const form = v({ distance: '-3', cameraHeight: '120', focal: '0', levels: '20, -5', views: '3.5', threshold: 'fixed', thresholdValue: '300' });
    const { settings, errors } = parseForm(form, FIELDS);
    expect(errors).toEqual({});
    const bad = checkEach(settings, FIELDS, form, check);
    expect(Object.keys(bad).sort()).toEqual(['distance', 'focal', 'levels', 'thresholdValue', 'views']);
    expect(bad.distance).toBe('distance: must be a positive distance in millimetres, not -3');
    expect(bad.levels).toMatch(/-5/);
    expect(bad.thresholdValue).toMatch(/300/);
  });
  it('passes good settings', () => {
    const form = v({ distance: '750', cameraHeight: '120', levels: '20, 40' });
    expect(checkEach(parseForm(form, FIELDS).settings, FIELDS, form, check)).toEqual({});
  });
});

describe('parseList', () => {
  it('takes commas, spaces and semicolons; empty means none', () => {
    expect(parseList(' 20,40 ,, 60 ')).toEqual({ values: [20, 40, 60] });
    expect(parseList('')).toEqual({});
    expect(parseList('20,x').bad).toBe('x');
  });
});

describe('placeError', () => {
  it('puts a setting\'s error next to its field by key, photo errors next to the photo, set errors by the photos', () => {
    const form = v({});
    expect(placeError(new TomolimbError('usage', 'must be a positive distance in millimetres, not -1', { setting: 'distance_mm' }), FIELDS, form)).toEqual({ field: 'distance', text: 'distance: must be a positive distance in millimetres, not -1' });
    expect(placeError(new TomolimbError('usage', 'heights must be positive millimetres, not 0', { setting: 'levels_mm' }), FIELDS, form).field).toBe('levels');
    expect(placeError(new TomolimbError('usage', 'bad', { setting: 'threshold' }), FIELDS, v({ threshold: 'fixed' })).field).toBe('thresholdValue');
    expect(placeError(new TomolimbError('input', 'is 640 x 480 pixels, unlike the first photo', { photo: 'view_003.jpg' }), FIELDS, form)).toEqual({ photo: 'view_003.jpg', text: 'view_003.jpg: is 640 x 480 pixels, unlike the first photo' });
    expect(placeError(new TomolimbError('input', 'only 3 photos were given; tomolimb needs at least 8 views of a full turn'), FIELDS, form).field).toBe('photos');
    expect(placeError(new TomolimbError('reconstruction', 'something else went wrong'), FIELDS, form)).toEqual({ text: 'something else went wrong' });
  });

  it('places the core\'s own errors (the photo count) the same way', async () => {
    const e = await Promise.resolve()
      .then(() => core.check({ settings: {}, photoCount: 3 }))
      .catch((x) => x);
    expect(placeError(e, FIELDS, v({})).field).toBe('photos');
    const s = await Promise.resolve()
      .then(() => core.check({ settings: { views: 0 } }))
      .catch((x) => x);
    expect(placeError(s, FIELDS, v({})).field).toBe('views');
  });
});

describe('persistence', () => {
  it('saves and loads the form; a focal length read from EXIF is not kept', () => {
    const s = new MemoryStorage();
    save(s, v({ distance: '750', cameraHeight: '120', focal: '970.7', focalSource: 'exif', method: 'fbp' }));
    const back = loadSaved(s, FIELDS, DEFAULTS);
    expect(back.distance).toBe('750');
    expect(back.method).toBe('fbp');
    expect(back.focal).toBe('');
    save(s, v({ focal: '1234', focalSource: 'user' }));
    expect(loadSaved(s, FIELDS, DEFAULTS).focal).toBe('1234');
  });

  it('survives missing, broken and odd storage', () => {
    const fields = FIELDS.map((f) => (f.id === 'method' ? { ...f, choices: ['hull', 'fbp'] } : f.id === 'direction' ? { ...f, choices: ['auto', 'ccw', 'cw'] } : f));
    expect(loadSaved(undefined, fields, DEFAULTS)).toEqual(DEFAULTS);
    const s = new MemoryStorage();
    s.setItem(STORAGE_KEY, '{not json');
    expect(loadSaved(s, fields, DEFAULTS)).toEqual(DEFAULTS);
    s.setItem(STORAGE_KEY, JSON.stringify({ method: 'magic', distance: 5, direction: 'cw' }));
    const back = loadSaved(s, fields, DEFAULTS);
    expect(back.method).toBe('hull');
    expect(back.distance).toBe('');
    expect(back.direction).toBe('cw');
    const full = { getItem: () => null, setItem: () => { throw new Error('quota'); } };
    expect(() => save(full, DEFAULTS)).not.toThrow();
  });
});
