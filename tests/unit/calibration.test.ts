import { describe, expect, it } from 'vitest';
import { DEFAULTS, STORAGE_KEY, focalFromExif, loadSaved, parseForm, parseLevels, placeError, save, type FormValues } from '../../web/app/calibration.js';

const v = (o: Partial<FormValues>): FormValues => ({ ...DEFAULTS, ...o });

class MemoryStorage {
  data = new Map<string, string>();
  getItem(k: string) {
    return this.data.get(k) ?? null;
  }
  setItem(k: string, val: string) {
    this.data.set(k, val);
  }
}

describe('parseForm', () => {
  it('turns the form into the core settings', () => {
    const { settings, errors } = parseForm(v({ distance: '750', cameraHeight: '122,6', focal: '1000', focalSource: 'user', levels: '20, 40 60;80', views: '36', direction: 'cw', method: 'fbp', voxel: '1.5' }));
    expect(errors).toEqual({});
    expect(settings).toEqual({ distance_mm: 750, camera_height_mm: 122.6, focal_px: 1000, levels_mm: [20, 40, 60, 80], views: 36, direction: 'cw', method: 'fbp', voxel_mm: 1.5, threshold: 'auto' });
  });

  it('defaults: direction auto, hull, automatic threshold, optional fields left out', () => {
    const { settings, errors } = parseForm(v({ distance: '700' }));
    expect(errors).toEqual({});
    expect(settings).toEqual({ distance_mm: 700, direction: 'auto', method: 'hull', threshold: 'auto' });
  });

  it('leaves the photos own focal length to the core (as the command line does)', () => {
    expect(parseForm(v({ distance: '750', focal: '970.7', focalSource: 'exif' }), 970.725343).settings.focal_px).toBeUndefined();
    expect(parseForm(v({ distance: '750', focal: '970.725343', focalSource: 'user' }), 970.725343).settings.focal_px).toBeUndefined();
    expect(parseForm(v({ distance: '750', focal: '980', focalSource: 'user' }), 970.725343).settings.focal_px).toBe(980);
    expect(parseForm(v({ distance: '750', focal: '980', focalSource: 'user' }), null).settings.focal_px).toBe(980);
  });

  it('names the field of each mistake', () => {
    const { errors } = parseForm(v({ distance: '-3', cameraHeight: 'abc', focal: '0', levels: '20, forty', views: '3.5', threshold: 'fixed', thresholdValue: '300' }));
    expect(Object.keys(errors).sort()).toEqual(['cameraHeight', 'distance', 'focal', 'levels', 'thresholdValue', 'views']);
    expect(errors.levels).toMatch(/forty/);
  });

  it('needs a distance or a measured height', () => {
    expect(parseForm(v({})).errors.distance).toMatch(/distance/);
    const { settings, errors } = parseForm(v({ referenceHeight: '245' }));
    expect(errors).toEqual({});
    expect(settings.reference_height_mm).toBe(245);
  });

  it('fixed and Otsu thresholds', () => {
    expect(parseForm(v({ distance: '1', threshold: 'fixed', thresholdValue: '40' })).settings.threshold).toBe('40');
    expect(parseForm(v({ distance: '1', threshold: 'otsu' })).settings.threshold).toBe('otsu');
  });
});

describe('parseLevels', () => {
  it('takes commas, spaces and semicolons; empty means automatic', () => {
    expect(parseLevels(' 20,40 ,, 60 ')).toEqual({ levels: [20, 40, 60] });
    expect(parseLevels('')).toEqual({});
    expect(parseLevels('20,-5').error).toMatch(/-5/);
  });
});

describe('persistence', () => {
  it('saves and loads the form; a focal length read from EXIF is not kept', () => {
    const s = new MemoryStorage();
    save(s, v({ distance: '750', cameraHeight: '120', focal: '970.7', focalSource: 'exif', method: 'fbp' }));
    const back = loadSaved(s);
    expect(back.distance).toBe('750');
    expect(back.method).toBe('fbp');
    expect(back.focal).toBe('');
    save(s, v({ focal: '1234', focalSource: 'user' }));
    expect(loadSaved(s).focal).toBe('1234');
  });

  it('survives missing, broken and odd storage', () => {
    expect(loadSaved(undefined)).toEqual(DEFAULTS);
    const s = new MemoryStorage();
    s.setItem(STORAGE_KEY, '{not json');
    expect(loadSaved(s)).toEqual(DEFAULTS);
    s.setItem(STORAGE_KEY, JSON.stringify({ method: 'magic', distance: 5, direction: 'cw' }));
    const back = loadSaved(s);
    expect(back.method).toBe('hull');
    expect(back.distance).toBe('');
    expect(back.direction).toBe('cw');
    const full = { getItem: () => null, setItem: () => { throw new Error('quota'); } };
    expect(() => save(full, DEFAULTS)).not.toThrow();
  });
});

describe('focalFromExif', () => {
  it('uses the CIPA 43.27 mm diagonal', () => {
    expect(focalFromExif(28, 1200, 900)).toBeCloseTo(970.725343, 4);
    expect(focalFromExif(null, 1200, 900)).toBeNull();
    expect(focalFromExif(0, 1200, 900)).toBeNull();
  });
});

describe('placeError', () => {
  it('puts flag errors next to their field, photo errors next to the photo', () => {
    expect(placeError('--distance-mm: must be a positive distance in millimetres, not -1', [])).toEqual({ field: 'distance', text: 'Camera distance: must be a positive distance in millimetres, not -1' });
    expect(placeError('--levels-mm: heights must be positive millimetres, not 0', []).field).toBe('levels');
    expect(placeError('view_003.jpg: is 640 x 480 pixels, unlike the first photo', ['view_001.jpg', 'view_003.jpg'])).toEqual({ photo: 'view_003.jpg', text: 'view_003.jpg: is 640 x 480 pixels, unlike the first photo' });
    expect(placeError('only 3 photos were given; tomolimb needs at least 8 views of a full turn', []).field).toBe('photos');
    expect(placeError('something else went wrong', [])).toEqual({ text: 'something else went wrong' });
  });
});
