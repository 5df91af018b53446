// The calibration form as values: parsing into the core's Settings with a
// message per field, and keeping the values on this device between visits.
import type { Settings } from '../core/types.js';

export interface FormValues {
  distance: string;
  cameraHeight: string;
  focal: string;
  /** Where the focal length came from: the photos' EXIF or the user. */
  focalSource: 'exif' | 'user' | '';
  referenceHeight: string;
  views: string;
  direction: 'auto' | 'ccw' | 'cw';
  method: 'hull' | 'fbp';
  voxel: string;
  levels: string;
  threshold: 'auto' | 'otsu' | 'fixed';
  thresholdValue: string;
}

export type Field = keyof FormValues | 'photos';

export const DEFAULTS: FormValues = {
  distance: '',
  cameraHeight: '',
  focal: '',
  focalSource: '',
  referenceHeight: '',
  views: '',
  direction: 'auto',
  method: 'hull',
  voxel: '',
  levels: '',
  threshold: 'auto',
  thresholdValue: '40',
};

export const STORAGE_KEY = 'tomolimb.calibration.v1';

export interface Parsed {
  settings: Settings;
  errors: Partial<Record<Field, string>>;
}

function num(v: string): number | undefined | null {
  const t = v.trim().replace(',', '.');
  if (t === '') return undefined;
  const n = Number(t);
  return Number.isFinite(n) ? n : null;
}

/** Heights in mm separated by commas (spaces and semicolons also work). */
export function parseLevels(text: string): { levels?: number[]; error?: string } {
  const parts = text.split(/[,;\s]+/).filter((s) => s !== '');
  if (parts.length === 0) return {};
  const levels: number[] = [];
  for (const p of parts) {
    const n = Number(p);
    if (!Number.isFinite(n) || n <= 0) return { error: `"${p}" is not a height in millimetres: give heights above the turntable separated by commas, e.g. 20, 40, 60` };
    levels.push(n);
  }
  return { levels };
}

/** Focal lengths closer than this (px) count as the EXIF value unchanged. */
const SAME_FOCAL = 0.06;

export function parseForm(v: FormValues, exifFocalPx?: number | null): Parsed {
  const errors: Parsed['errors'] = {};
  const s: Settings = {};
  const positive = (field: keyof FormValues, key: keyof Settings, label: string, example: string) => {
    const n = num(String(v[field]));
    if (n === undefined) return;
    if (n === null || n <= 0) errors[field] = `${label} must be a positive number of ${example}`;
    else (s as Record<string, unknown>)[key] = n;
  };
  positive('distance', 'distance_mm', 'The camera distance', 'millimetres, e.g. 750');
  positive('cameraHeight', 'camera_height_mm', 'The camera height', 'millimetres above the turntable, e.g. 120');
  positive('referenceHeight', 'reference_height_mm', 'The measured height', 'millimetres');
  positive('voxel', 'voxel_mm', 'The detail size', 'millimetres, e.g. 1');
  const f = num(v.focal);
  if (f === null || (f !== undefined && f <= 0)) errors.focal = 'The focal length must be a positive number of pixels';
  else if (f !== undefined) {
    // The photos' own value (as shown, rounded) is left to the core, as the
    // command line does without --focal-px, so both give the same report.
    const fromExif = exifFocalPx != null && Math.abs(f - exifFocalPx) < SAME_FOCAL;
    if (!fromExif) s.focal_px = f;
  }
  const views = num(v.views);
  if (views === null || (views !== undefined && (!Number.isInteger(views) || views < 1))) errors.views = 'The number of views must be a whole number, e.g. 36';
  else if (views !== undefined) s.views = views;
  if (v.direction !== 'auto' && v.direction !== 'ccw' && v.direction !== 'cw') errors.direction = 'Choose a turning direction';
  else s.direction = v.direction;
  if (v.method !== 'hull' && v.method !== 'fbp') errors.method = 'Choose a method';
  else s.method = v.method;
  const lv = parseLevels(v.levels);
  if (lv.error) errors.levels = lv.error;
  else if (lv.levels) s.levels_mm = lv.levels;
  if (v.threshold === 'fixed') {
    const t = num(v.thresholdValue);
    if (t === undefined || t === null || !Number.isInteger(t) || t < 0 || t > 255) errors.thresholdValue = 'The threshold must be a whole number from 0 to 255';
    else s.threshold = String(t);
  } else {
    s.threshold = v.threshold === 'otsu' ? 'otsu' : 'auto';
  }
  if (s.distance_mm === undefined && !errors.distance && s.reference_height_mm === undefined && !errors.referenceHeight) {
    errors.distance = 'Enter the camera distance (tape-measured from the lens to the turntable axis), or the measured height of the model under More settings';
  }
  return { settings: s, errors };
}

interface StorageLike {
  getItem(k: string): string | null;
  setItem(k: string, v: string): void;
}

export function loadSaved(storage: StorageLike | undefined): FormValues {
  try {
    const raw = storage?.getItem(STORAGE_KEY);
    if (!raw) return { ...DEFAULTS };
    const saved = JSON.parse(raw) as Partial<FormValues>;
    const out = { ...DEFAULTS };
    for (const k of Object.keys(DEFAULTS) as (keyof FormValues)[]) {
      if (typeof saved[k] === 'string') (out as Record<string, string>)[k] = saved[k] as string;
    }
    // A focal length read from the last photos' EXIF belongs to those photos.
    if (out.focalSource === 'exif') {
      out.focal = '';
      out.focalSource = '';
    }
    return parseChoices(out);
  } catch {
    return { ...DEFAULTS };
  }
}

function parseChoices(v: FormValues): FormValues {
  if (!['auto', 'ccw', 'cw'].includes(v.direction)) v.direction = 'auto';
  if (!['hull', 'fbp'].includes(v.method)) v.method = 'hull';
  if (!['auto', 'otsu', 'fixed'].includes(v.threshold)) v.threshold = 'auto';
  if (!['exif', 'user', ''].includes(v.focalSource)) v.focalSource = '';
  return v;
}

export function save(storage: StorageLike | undefined, v: FormValues) {
  try {
    storage?.setItem(STORAGE_KEY, JSON.stringify(v));
  } catch {
    // Private windows may refuse storage: the form still works.
  }
}

/** Focal length in pixels from EXIF's 35 mm equivalent (CIPA: 43.27 mm diagonal). */
export function focalFromExif(focal35mm: number | null | undefined, width: number, height: number): number | null {
  if (!focal35mm || !(focal35mm > 0)) return null;
  return (focal35mm / 43.26661530556787) * Math.hypot(width, height);
}

const FLAG_FIELDS: Record<string, Field> = {
  '--distance-mm': 'distance',
  '--camera-height-mm': 'cameraHeight',
  '--focal-px': 'focal',
  '--reference-height-mm': 'referenceHeight',
  '--views': 'views',
  '--direction': 'direction',
  '--method': 'method',
  '--voxel-mm': 'voxel',
  '--levels-mm': 'levels',
  '--threshold': 'thresholdValue',
};

const FIELD_LABELS: Partial<Record<Field, string>> = {
  distance: 'Camera distance',
  cameraHeight: 'Camera height',
  focal: 'Focal length',
  referenceHeight: 'Measured height',
  views: 'Number of views',
  direction: 'Turning direction',
  method: 'Method',
  voxel: 'Detail size',
  levels: 'Measurement levels',
  thresholdValue: 'Threshold',
};

/**
 * Where a core error belongs: a form field (the core names the command
 * line's flag), a photo (it names the file), or the photo set.
 */
export function placeError(message: string, photoNames: string[]): { field?: Field; photo?: string; text: string } {
  const m = message.match(/^(--[a-z-]+):\s*(.*)$/s);
  if (m && FLAG_FIELDS[m[1]]) {
    const field = FLAG_FIELDS[m[1]];
    return { field, text: `${FIELD_LABELS[field]}: ${m[2]}` };
  }
  const name = photoNames.find((n) => message.startsWith(`${n}:`) || message.startsWith(`${n} `));
  if (name) return { photo: name, text: message };
  if (/photos? (were|was) given|needs at least|views/.test(message) && /photo/.test(message)) return { field: 'photos', text: message };
  return { text: message };
}
