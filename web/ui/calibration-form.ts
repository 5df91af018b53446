// Step 2 on the page: the camera set-up. Fields are found by their
// `data-setting` (the core setting each holds), read and checked by
// web/app/calibration.ts, kept on this device, and given the errors the
// core names by key. The focal length is pre-filled from the photos' EXIF.
import * as cal from '../app/calibration.js';
import { setupFields } from '../app/rigs.js';
import type { TomolimbError } from '../core/errors.js';
import type { Settings, SettingKey } from '../core/types.js';
import { num, onLanguageChange, t } from '../i18n/index.js';
import { $ } from './dom.js';

type Input = HTMLInputElement | HTMLSelectElement;

/** The label's own words, without its unit. */
function labelOf(el: Input): string {
  const label = el.labels?.[0];
  if (!label) return el.id;
  const copy = label.cloneNode(true) as HTMLElement;
  copy.querySelectorAll('.unit, output').forEach((u) => u.remove());
  return copy.textContent?.trim() || el.id;
}

/** The form's fields: every `[data-setting]` input, and the fixed threshold's value. */
function discover(form: HTMLFormElement): { fields: cal.FieldSpec[]; inputs: Map<string, Input> } {
  const inputs = new Map<string, Input>();
  const fields: cal.FieldSpec[] = [];
  const els = [...form.querySelectorAll<Input>('[data-setting]'), $<HTMLInputElement>(cal.FIXED_THRESHOLD.field)];
  for (const el of els) {
    inputs.set(el.id, el);
    const choices = el instanceof HTMLSelectElement ? [...el.options].map((o) => o.value) : undefined;
    // The label as the page shows it now (it follows the language).
    fields.push({
      id: el.id,
      key: (el.dataset.setting as SettingKey | undefined) || undefined,
      get label() {
        return labelOf(el);
      },
      choices,
    });
  }
  return { fields, inputs };
}

export class CalibrationForm {
  readonly fields: cal.FieldSpec[];
  private inputs: Map<string, Input>;
  private values: cal.FormValues;
  private exifFocal: number | null = null;
  private focalId: string;
  /** Whether the photos are loaded (for the focal length's hint). */
  hasPhotos = false;

  /** A saved set-up's note for the focal length (its own, measured, is used unless another is typed). */
  private rigFocal: string | null = null;

  /**
   * `objects` turns an object setting's field text (the set-up picker's
   * choice) into its value; the picker's options must be there before this
   * runs, so that the saved choice is kept.
   */
  constructor(
    form: HTMLFormElement,
    private storage: Storage | undefined,
    private objects?: (key: SettingKey, text: string) => unknown,
  ) {
    ({ fields: this.fields, inputs: this.inputs } = discover(form));
    this.focalId = this.fields.find((f) => f.key === 'focal_px')?.id ?? '';
    const defaults: cal.FormValues = { [cal.FOCAL_SOURCE]: '' };
    for (const [id, el] of this.inputs) defaults[id] = el.value;
    this.values = cal.loadSaved(storage, this.fields, defaults);
    for (const [id, el] of this.inputs) {
      const onChange = () => {
        const before = this.values[this.focalId];
        this.read();
        if (id === this.focalId && this.values[id] !== before) this.values[cal.FOCAL_SOURCE] = 'user';
        this.showError(id, null);
        this.save();
        if (id === this.focalId) this.updateFocalHint();
      };
      el.addEventListener('input', onChange);
      el.addEventListener('change', onChange);
    }
    $('focal-reset').addEventListener('click', () => {
      if (this.exifFocal == null) return;
      this.setFocalFromExif();
      this.save();
    });
    this.write();
    onLanguageChange(() => {
      this.updateFocalHint();
      for (const [id, say] of this.shown) {
        const el = document.getElementById(`${id}-error`);
        if (el) el.textContent = say();
      }
    });
  }

  private read() {
    for (const [id, el] of this.inputs) this.values[id] = el.value;
    $('threshold-fixed').hidden = this.values[cal.FIXED_THRESHOLD.select] !== cal.FIXED_THRESHOLD.choice;
  }

  private write() {
    for (const [id, el] of this.inputs) el.value = this.values[id] ?? '';
    $('threshold-fixed').hidden = this.values[cal.FIXED_THRESHOLD.select] !== cal.FIXED_THRESHOLD.choice;
  }

  private save() {
    cal.save(this.storage, this.values);
  }

  private setFocalFromExif() {
    this.values[this.focalId] = String(Number(this.exifFocal!.toFixed(1)));
    this.values[cal.FOCAL_SOURCE] = 'exif';
    this.write();
    this.updateFocalHint();
  }

  /** The photos' focal length (pixels), or null when they do not record it. */
  setExifFocal(px: number | null) {
    this.exifFocal = px;
    if (px != null) {
      if (this.values[cal.FOCAL_SOURCE] !== 'user' || this.values[this.focalId].trim() === '') {
        this.setFocalFromExif();
        this.save();
      }
    } else if (this.values[cal.FOCAL_SOURCE] === 'exif') {
      this.values[this.focalId] = '';
      this.values[cal.FOCAL_SOURCE] = '';
      this.write();
    }
    this.updateFocalHint();
  }

  private updateFocalHint() {
    const reset = $('focal-reset');
    const help = $('focal-help');
    const own = this.exifFocal == null || Math.abs(Number(this.values[this.focalId]) - this.exifFocal) < cal.SAME_FOCAL;
    if (this.rigFocal && (own || this.values[this.focalId].trim() === '')) {
      help.textContent = this.rigFocal;
      reset.hidden = true;
    } else if (this.exifFocal != null) {
      const same = Math.abs(Number(this.values[this.focalId]) - this.exifFocal) < cal.SAME_FOCAL;
      help.textContent = same ? t('form.focal_from_exif') : t('form.focal_photos_say', { px: num(this.exifFocal, 1) });
      reset.hidden = same;
    } else {
      help.textContent = this.hasPhotos ? t('form.focal_not_recorded') : t('page.read_from_the_photos_when');
      reset.hidden = true;
    }
  }

  /**
   * The settings, or the fields' errors: the form's own reading, then the
   * core's checks of each setting (`check`, the page's core).
   */
  parse(check: (s: Settings) => void): cal.Parsed {
    this.lastCheck = check;
    this.read();
    const parsed = cal.parseForm(this.values, this.fields, this.exifFocal, this.objects);
    const ranges = cal.checkEach(parsed.settings, this.fields, this.values, check);
    return { settings: parsed.settings, errors: { ...ranges, ...parsed.errors } };
  }

  private lastCheck: ((s: Settings) => void) | null = null;

  /** The form's own error for field `id` now, in the current language (the last check's words otherwise). */
  errorNow(id: string, otherwise: string): string {
    if (!this.lastCheck) return otherwise;
    const values = cal.parseForm(this.values, this.fields, this.exifFocal, this.objects);
    const ranges = cal.checkEach(values.settings, this.fields, this.values, this.lastCheck);
    return { ...ranges, ...values.errors }[id] ?? otherwise;
  }

  /** Where an error from the build belongs (a field, a photo, the photo set). */
  place(err: TomolimbError) {
    return cal.placeError(err, this.fields, this.values);
  }

  /** The errors shown, each as the function that says it (again, in another language). */
  private shown = new Map<string, () => string>();

  /** An error under field `id` (null: none); a function is asked again when the language changes. */
  showError(id: string, error: string | (() => string) | null) {
    const el = document.getElementById(`${id}-error`);
    if (!el) return;
    const say = typeof error === 'function' ? error : error === null ? null : () => error;
    if (say) this.shown.set(id, say);
    else this.shown.delete(id);
    const text = say?.() ?? null;
    el.textContent = text ?? '';
    el.hidden = !text;
    const input = this.inputs.get(id);
    input?.setAttribute('aria-invalid', text ? 'true' : 'false');
    const details = input?.closest('details');
    if (text && details) details.open = true;
  }

  clearErrors() {
    for (const id of this.inputs.keys()) this.showError(id, null);
  }

  focus(id: string) {
    this.inputs.get(id)?.focus();
  }

  /** The form's values as they stand (by field id). */
  current(): cal.FormValues {
    this.read();
    return { ...this.values };
  }

  /** Fill fields (a saved set-up's values), clear their errors, and keep them. */
  fill(values: cal.FormValues) {
    this.read();
    Object.assign(this.values, values);
    this.write();
    for (const id of Object.keys(values)) this.showError(id, null);
    this.save();
    this.updateFocalHint();
  }

  /**
   * A saved set-up's focal length: `note` says it is used (null: none).
   * Picking the set-up (`picked`) takes back a focal length typed before,
   * so that the set-up's own, measured one is used.
   */
  setRigFocal(note: string | null, picked = false) {
    this.rigFocal = note;
    if (note && picked && this.values[cal.FOCAL_SOURCE] === 'user') {
      this.values[this.focalId] = this.exifFocal != null ? String(Number(this.exifFocal.toFixed(1))) : '';
      this.values[cal.FOCAL_SOURCE] = this.exifFocal != null ? 'exif' : '';
      this.write();
      this.save();
    }
    this.updateFocalHint();
  }

  /** The sample's calibration (its focal length counts as typed unless EXIF agrees). */
  applySample(c: { distance_mm: number; camera_height_mm: number; direction?: string; focal_px: number }) {
    const byKey = (k: SettingKey) => this.fields.find((f) => f.key === k)?.id ?? '';
    // The sample is its own set-up: nothing of a saved one stays.
    for (const f of setupFields(this.fields)) this.values[f.id] = f.choices?.[0] ?? '';
    Object.assign(this.values, {
      [byKey('rig')]: '',
      [byKey('distance_mm')]: String(c.distance_mm),
      [byKey('camera_height_mm')]: String(c.camera_height_mm),
      [byKey('direction')]: c.direction ?? 'auto',
      [byKey('views')]: '',
      [this.focalId]: String(Number(c.focal_px.toFixed(1))),
      [cal.FOCAL_SOURCE]: 'user',
    });
    this.write();
    // The set-up picker follows its field.
    this.inputs.get(byKey('rig'))?.dispatchEvent(new Event('change'));
  }

  /** After the sample's photos are read: their EXIF focal length may be the one typed. */
  settleSampleFocal() {
    if (this.exifFocal != null && Math.abs(this.exifFocal - Number(this.values[this.focalId])) < cal.SAME_FOCAL) this.values[cal.FOCAL_SOURCE] = 'exif';
    this.save();
    this.updateFocalHint();
  }

  /** The inspector's "use this cut": a fixed threshold. */
  useThreshold(value: number) {
    this.read();
    this.values[cal.FIXED_THRESHOLD.select] = cal.FIXED_THRESHOLD.choice;
    this.values[cal.FIXED_THRESHOLD.field] = String(value);
    this.write();
    this.save();
    ($('more-settings') as HTMLDetailsElement).open = true;
  }
}
