// The calibration form as values. Each setting field in index.html names
// the core setting it holds (`data-setting="distance_mm"`), so the form is
// read, checked and given its errors by key: adding a setting is one Rust
// field and one form field. The text is turned into a number or a list by
// the setting's kind (generated from Rust); the ranges are the core's own
// checks, asked one setting at a time so every field gets its message.
import { SETTING_KINDS, type Settings, type SettingKey } from '../core/types.js';
import type { TomolimbError } from '../core/errors.js';
import { t } from '../i18n/index.js';
import { errorText, problemText } from './core-text.js';

/** The form's text, by field id (the same ids the page and its tests use). */
export type FormValues = Record<string, string>;

export interface FieldSpec {
  /** The element's id. */
  id: string;
  /** The core setting it holds; none for a field that only helps another. */
  key?: SettingKey;
  /** Its label, for messages ("Camera distance: must be ..."), in the current language. */
  readonly label: string;
  /** A select's values. */
  choices?: string[];
}

/** The threshold select's "fixed" choice takes the grey level typed here. */
export const FIXED_THRESHOLD = { select: 'threshold', choice: 'fixed', field: 'thresholdValue' } as const;
/** Where the focal length came from: the photos' EXIF or the user (stored with the form). */
export const FOCAL_SOURCE = 'focalSource';
export const STORAGE_KEY = 'tomolimb.calibration.v1';
/** Focal lengths closer than this (px) count as the EXIF value unchanged. */
export const SAME_FOCAL = 0.06;

export type Field = string;

export interface Parsed {
  settings: Settings;
  /** By field id; `photos` for the photo set. */
  errors: Record<string, string>;
}

/** A number as people type it: a decimal comma works too. */
function num(v: string): number | undefined | null {
  const t = v.trim().replace(',', '.');
  if (t === '') return undefined;
  const n = Number(t);
  return Number.isFinite(n) ? n : null;
}

/** Numbers separated by commas (spaces and semicolons also work). */
export function parseList(text: string): { values?: number[]; bad?: string } {
  const parts = text.split(/[,;\s]+/).filter((s) => s !== '');
  if (parts.length === 0) return {};
  const values: number[] = [];
  for (const p of parts) {
    const n = Number(p);
    if (!Number.isFinite(n)) return { bad: p };
    values.push(n);
  }
  return { values };
}

const byKey = (fields: FieldSpec[], key: SettingKey) => fields.find((f) => f.key === key);

/**
 * The form's text as the core's settings, with a message per field that
 * cannot be read. `exifFocalPx` is the photos' own focal length: shown in
 * the form, it is left to the core (as the command line does without
 * --focal-px), so both give the same report. An object setting's field (the
 * set-up picker) holds a name for it, which `objects` turns into the value
 * (undefined: it is gone).
 */
export function parseForm(v: FormValues, fields: FieldSpec[], exifFocalPx?: number | null, objects?: (key: SettingKey, text: string) => unknown): Parsed {
  const errors: Record<string, string> = {};
  const s: Record<string, unknown> = {};
  for (const f of fields) {
    if (!f.key) continue;
    let text = (v[f.id] ?? '').trim();
    if (f.key === 'threshold' && text === FIXED_THRESHOLD.choice) text = (v[FIXED_THRESHOLD.field] ?? '').trim();
    if (text === '') continue;
    switch (SETTING_KINDS[f.key]) {
      case 'number': {
        const n = num(text);
        if (n == null) errors[f.id] = t('form.not_a_number', { label: f.label, text });
        else if (!(f.key === 'focal_px' && exifFocalPx != null && Math.abs(n - exifFocalPx) < SAME_FOCAL)) s[f.key] = n;
        break;
      }
      case 'numbers': {
        const l = parseList(text);
        if (l.bad !== undefined) errors[f.id] = t('form.list_not_a_number', { label: f.label, text: l.bad });
        else if (l.values) s[f.key] = l.values;
        break;
      }
      case 'text':
        s[f.key] = text;
        break;
      case 'object': {
        const value = objects?.(f.key, text);
        if (value === undefined) errors[f.id] = t('form.rig_gone', { label: f.label });
        else s[f.key] = value;
        break;
      }
    }
  }
  // The scale needs a distance, a measured height, or the turntable's diameter (the core says which it can use).
  const distance = byKey(fields, 'distance_mm');
  const others = (['reference_height_mm', 'turntable_diameter_mm'] as SettingKey[]).map((k) => byKey(fields, k));
  const otherGiven = others.some((f) => f && (s[f.key!] !== undefined || errors[f.id]));
  if (distance && s.distance_mm === undefined && !errors[distance.id] && !otherGiven) {
    errors[distance.id] = t('form.distance_needed');
  }
  return { settings: s as Settings, errors };
}

/** The form field that shows a setting's error. */
export function fieldForSetting(key: string, fields: FieldSpec[], v: FormValues): FieldSpec | undefined {
  if (key === 'threshold' && v[FIXED_THRESHOLD.select] === FIXED_THRESHOLD.choice) return fields.find((f) => f.id === FIXED_THRESHOLD.field);
  return fields.find((f) => f.key === key);
}

/**
 * The core's own range checks, one setting at a time, so that each field
 * gets its message at once. `check` is the core's checkSettings.
 */
export function checkEach(settings: Settings, fields: FieldSpec[], v: FormValues, check: (s: Settings) => void): Record<string, string> {
  const errors: Record<string, string> = {};
  for (const [key, value] of Object.entries(settings)) {
    try {
      check({ [key]: value } as Settings);
    } catch (e) {
      const f = fieldForSetting(key, fields, v);
      const err = e as TomolimbError;
      if (f) errors[f.id] = t('app.subject_problem', { subject: f.label, problem: err.problem !== undefined ? problemText(err) : err.message });
    }
  }
  return errors;
}

/**
 * Where an error belongs: the field of the setting it names, the photo it
 * names, the photo set (an input error naming no photo), or only the status.
 */
export function placeError(err: TomolimbError, fields: FieldSpec[], v: FormValues): { field?: Field; photo?: string; text: string } {
  if (err.setting) {
    const f = fieldForSetting(err.setting, fields, v);
    if (f) return { field: f.id, text: t('app.subject_problem', { subject: f.label, problem: problemText(err) }) };
  }
  if (err.photo) return { photo: err.photo, text: errorText(err) };
  if (err.kind === 'input') return { field: 'photos', text: errorText(err) };
  return { text: errorText(err) };
}

interface StorageLike {
  getItem(k: string): string | null;
  setItem(k: string, v: string): void;
}

/** The saved form (this device), over the page's defaults; unknown choices fall back. */
export function loadSaved(storage: StorageLike | undefined, fields: FieldSpec[], defaults: FormValues): FormValues {
  const out = { ...defaults };
  try {
    const raw = storage?.getItem(STORAGE_KEY);
    if (!raw) return out;
    const saved = JSON.parse(raw) as Record<string, unknown>;
    for (const f of fields) {
      const val = saved[f.id];
      if (typeof val === 'string' && (!f.choices || f.choices.includes(val))) out[f.id] = val;
    }
    // A focal length read from the last photos' EXIF belongs to those photos.
    if (saved[FOCAL_SOURCE] === 'user') out[FOCAL_SOURCE] = 'user';
    else if (saved[FOCAL_SOURCE] === 'exif') {
      const focal = byKey(fields, 'focal_px');
      if (focal) out[focal.id] = defaults[focal.id] ?? '';
    }
    return out;
  } catch {
    return { ...defaults };
  }
}

export function save(storage: StorageLike | undefined, v: FormValues) {
  try {
    storage?.setItem(STORAGE_KEY, JSON.stringify(v));
  } catch {
    // Private windows may refuse storage: the form still works.
  }
}
