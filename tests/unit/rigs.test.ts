// Saved set-ups: kept on the device (replaced by name, renamed, deleted,
// surviving broken storage), and how a picked one meets the form: it fills
// the set-up fields, the rest goes with the build, and together they say
// exactly what the profile says. Files in and out in the command line's
// format, checked by the real core.
import { beforeAll, describe, expect, it } from 'vitest';
import { RIGS_KEY, RigError, RigStore, exportName, formFromRig, formMatchesRig, importName, rigForRun, setupFields } from '../../web/app/rigs.js';
import { parseForm, type FormValues } from '../../web/app/calibration.js';
import { checkRig, parseRigText, rigText, savedRig } from '../../web/core/rig.js';
import { TomolimbError } from '../../web/core/errors.js';
import { RIG_KEYS, type Rig, type Settings } from '../../web/core/types.js';
import type { CoreOps } from '../../web/core/operations.js';
import { coreHere } from './core-here.js';
import { PAGE_DEFAULTS, PAGE_FIELDS } from './page-fields.js';
import { MemoryStorage } from './memory-storage.js';


let core: CoreOps;
beforeAll(async () => {
  core = await coreHere();
});
const check = (settings: Settings) => core.check({ settings });

/** A set-up with every value a clinic can measure. */
const FULL: Rig = {
  tomolimb_rig: 1, name: 'Room 2 lazy Susan', turntable_diameter_mm: 305.5, turntable_thickness_mm: 18, distance_mm: 752.25, camera_height_mm: 197.87507618809101,
  focal_px: 2631.17, focal_photo_width: 4000, focal_photo_height: 3000, k1: -0.0312345, k2: 0.004, pitch_deg: 3.25, roll_deg: -0.4, direction: 'cw', step_deg: 10, background: 'black cloth',
};

describe('RigStore', () => {
  it('keeps set-ups on the device, listed by name as people count', () => {
    const s = new MemoryStorage();
    const store = new RigStore(s);
    for (const n of ['Room 10', 'room 2', 'Annex']) store.save({ distance_mm: 700 }, n);
    expect(store.list().map((r) => r.rig.name)).toEqual(['Annex', 'room 2', 'Room 10']);
    // Another visit reads them back.
    const again = new RigStore(s);
    expect(again.list().map((r) => r.rig)).toEqual(store.list().map((r) => r.rig));
    expect(new Set(again.list().map((r) => r.id)).size).toBe(3);
  });

  it('saving under a name it has (case and spaces aside) replaces that one, keeping its id', () => {
    const store = new RigStore(new MemoryStorage());
    const a = store.save({ distance_mm: 700 }, 'Room 2');
    const b = store.save({ distance_mm: 720 }, '  room   2 ');
    expect(b).toEqual({ id: a.id, replaced: true });
    expect(store.list()).toHaveLength(1);
    expect(store.get(a.id)!.rig.distance_mm).toBe(720);
    expect(store.save({}, 'Room 3').replaced).toBe(false);
  });

  it('stores the profile as it would be exported: no empty values, the format and the name', () => {
    const store = new RigStore(new MemoryStorage());
    const fromReport = { ...FULL, name: null, pitch_deg: null, roll_deg: null } as unknown as Rig;
    const { id } = store.save(fromReport, 'Clinic A');
    const kept = store.get(id)!.rig;
    expect(kept.name).toBe('Clinic A');
    expect(kept.tomolimb_rig).toBe(1);
    expect(Object.values(kept)).not.toContain(null);
    expect(kept).not.toHaveProperty('pitch_deg');
    expect(kept.distance_mm).toBe(FULL.distance_mm);
  });

  it('renames, refusing an empty name or one already taken; deletes', () => {
    const store = new RigStore(new MemoryStorage());
    const a = store.save({}, 'A').id;
    store.save({}, 'B');
    store.rename(a, ' Room  1 ');
    expect(store.get(a)!.rig.name).toBe('Room 1');
    expect(() => store.rename(a, '   ')).toThrow(RigError);
    expect(() => store.rename(a, 'b')).toThrow(/already a set-up called "b"/);
    expect(() => store.rename('nope', 'C')).toThrow(/no longer saved/);
    store.remove(a);
    expect(store.get(a)).toBeUndefined();
    expect(store.list().map((r) => r.rig.name)).toEqual(['B']);
  });

  it('survives missing, broken and full storage', () => {
    expect(new RigStore(undefined).list()).toEqual([]);
    const s = new MemoryStorage();
    s.setItem(RIGS_KEY, '{not json');
    expect(new RigStore(s).list()).toEqual([]);
    // Entries damaged by hand are dropped, the rest kept.
    s.setItem(RIGS_KEY, JSON.stringify([{ id: '1', rig: { name: 'ok', distance_mm: 700 } }, { id: 2, rig: {} }, null, { id: '3', rig: { name: '' } }, { id: '4' }]));
    const store = new RigStore(s);
    expect(store.list().map((r) => r.id)).toEqual(['1']);
    expect(store.save({}, 'new').id).not.toBe('1');
    const full = { getItem: () => null, setItem: () => { throw new Error('quota'); } };
    expect(() => new RigStore(full).save({}, 'x')).toThrow(/would not keep the set-up/);
  });
});

describe('a picked set-up and the form', () => {
  const setup = setupFields(PAGE_FIELDS);

  it('the form has a field for every setting a set-up holds except the focal length (kept for its photo size)', () => {
    const settable = RIG_KEYS.filter((k) => PAGE_FIELDS.some((f) => f.key === k));
    expect(setup.map((f) => f.key).sort()).toEqual(settable.filter((k) => k !== 'focal_px').sort());
    expect(setup.map((f) => f.key)).toEqual(expect.arrayContaining(['distance_mm', 'camera_height_mm', 'turntable_diameter_mm', 'pitch_deg', 'roll_deg', 'k1', 'k2', 'step_deg', 'direction']));
  });

  it('form and build together say exactly what the profile says, each value once', () => {
    const form = { ...PAGE_DEFAULTS, ...formFromRig(FULL, PAGE_FIELDS) };
    const objects = (key: string, id: string) => (key === 'rig' && id === 'r1' ? rigForRun(FULL, PAGE_FIELDS) : undefined);
    const { settings, errors } = parseForm({ ...form, rig: 'r1' }, PAGE_FIELDS, null, objects);
    expect(errors).toEqual({});
    const run = settings.rig!;
    for (const key of RIG_KEYS) {
      if (key === 'tomolimb_rig') continue;
      const want = FULL[key];
      const inForm = (settings as Record<string, unknown>)[key];
      const inRig = run[key];
      // Exactly one of them says it.
      expect([inForm, inRig].filter((x) => x !== undefined), key).toHaveLength(1);
      const got = inForm ?? inRig;
      if (typeof want === 'number') expect(Math.abs((got as number) / want - 1), key).toBeLessThan(1e-5);
      else expect(got, key).toBe(want);
    }
    // And the core takes it.
    expect(() => check(settings)).not.toThrow();
  });

  it('a field the profile does not hold is emptied; a select goes back to its first choice', () => {
    const before: FormValues = { ...PAGE_DEFAULTS, distance: '800', pitch: '4', direction: 'ccw' };
    const form = { ...before, ...formFromRig({ camera_height_mm: 120 }, PAGE_FIELDS) };
    expect(form.cameraHeight).toBe('120');
    expect(form.distance).toBe('');
    expect(form.pitch).toBe('');
    expect(form.direction).toBe('auto');
    // Fields that are not the set-up's are left alone.
    expect(formFromRig(FULL, PAGE_FIELDS)).not.toHaveProperty('levels');
    expect(formFromRig(FULL, PAGE_FIELDS)).not.toHaveProperty('focal');
  });

  it('notices when the form no longer says what the profile says', () => {
    const form = { ...PAGE_DEFAULTS, ...formFromRig(FULL, PAGE_FIELDS) };
    expect(formMatchesRig(FULL, PAGE_FIELDS, form)).toBe(true);
    expect(formMatchesRig(FULL, PAGE_FIELDS, { ...form, distance: '752,25' })).toBe(true);
    expect(formMatchesRig(FULL, PAGE_FIELDS, { ...form, levels: '20, 40' })).toBe(true);
    expect(formMatchesRig(FULL, PAGE_FIELDS, { ...form, distance: '760' })).toBe(false);
    expect(formMatchesRig(FULL, PAGE_FIELDS, { ...form, pitch: '' })).toBe(false);
    expect(formMatchesRig(FULL, PAGE_FIELDS, { ...form, direction: 'auto' })).toBe(false);
  });

  it('a set-up that is no longer saved is an error on its field', () => {
    const { errors } = parseForm({ ...PAGE_DEFAULTS, distance: '700', rig: 'gone' }, PAGE_FIELDS, null, () => undefined);
    expect(errors.rig).toMatch(/no longer saved/);
  });

  it('the turntable diameter can stand for the distance (the core says whether it can use it)', () => {
    expect(parseForm({ ...PAGE_DEFAULTS }, PAGE_FIELDS).errors.distance).toBeDefined();
    expect(parseForm({ ...PAGE_DEFAULTS, turntableDiameter: '300' }, PAGE_FIELDS).errors).toEqual({});
  });
});

describe('set-up files', () => {
  it('a saved profile reads back as itself and the core takes it', () => {
    const text = rigText(savedRig(FULL));
    const back = parseRigText(text);
    expect(back).toEqual(FULL);
    expect(() => checkRig(back, check)).not.toThrow();
  });

  it('each problem is one sentence about the file, naming its field', () => {
    const cases: [string, RegExp][] = [
      ['', /is empty/],
      ['{"distance_mm": 700,}', /not valid JSON \(near line 1\)/],
      ['{\n"a": 1\n"b": 2}', /near line 3/],
      ['"Room 2"', /does not hold a set-up/],
      ['[1, 2]', /does not hold a set-up/],
      ['{"distnce_mm": 700}', /has no field "distnce_mm"/],
      ['{"distance_mm": "700"}', /^distance_mm must be a number, not the text "700"$/],
      ['{"name": 5}', /^name must be text, not 5$/],
      ['{"pitch_deg": 45}', /^pitch_deg must be between -30 and 30 degrees, not 45$/],
      ['{"direction": "up"}', /^direction must be ccw, cw or auto/],
      ['{"camera_height_mm": -120}', /camera_height_mm must be a positive number/],
      ['{"focal_px": 1000}', /focal_px needs focal_photo_width and focal_photo_height/],
      ['{"tomolimb_rig": 7}', /version 7 profile/],
    ];
    for (const [text, want] of cases) {
      let err: unknown;
      try {
        checkRig(parseRigText(text), check);
      } catch (e) {
        err = e;
      }
      expect(err, text).toBeInstanceOf(TomolimbError);
      const e = err as TomolimbError;
      expect(e.kind, text).toBe('usage');
      expect(e.problem, text).toMatch(want);
      expect(e.problem, text).not.toMatch(/undefined|\[object|settings are not valid/);
    }
  });

  it('names imported and exported files plainly', () => {
    expect(importName({ name: ' Room 2 ' }, 'x.json')).toBe('Room 2');
    expect(importName({}, 'room_2-lazy-susan.json')).toBe('room 2 lazy susan');
    expect(exportName({ name: 'Room 2: lazy Susan!' })).toBe('room-2-lazy-susan.tomolimb-rig.json');
    expect(exportName({})).toBe('set-up.tomolimb-rig.json');
  });
});
