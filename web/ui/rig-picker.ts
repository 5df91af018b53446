// Saved set-ups on the page: the picker in the camera set-up (a profile
// fills the form's set-up fields and goes with the build), rename, delete
// (with undo), export and import as .json (the command line's --rig
// format), and "Save this set-up" after a build, from the report's rig.
import { checkRig, parseRigText, rigText } from '../core/rig.js';
import { TomolimbError } from '../core/errors.js';
import type { Rig, Settings } from '../core/types.js';
import { RigError, RigStore, exportName, formFromRig, formMatchesRig, importName, rigForRun, setupFields, type SavedRig } from '../app/rigs.js';
import { rigSentence } from '../app/camera-check.js';
import type { CalibrationForm } from './calibration-form.js';
import { downloadFile } from './download.js';
import { onLanguageChange, t } from '../i18n/index.js';
import { problemText } from '../app/core-text.js';
import { $ } from './dom.js';

/** The focal length note for a profile that has its own. */
const focalNote = (rig: Rig) =>
  rig.focal_px != null ? t('rigs.focal_note', { width: String(rig.focal_photo_width ?? '?'), height: String(rig.focal_photo_height ?? '?') }) : null;

export class RigPicker {
  private form: CalibrationForm | null = null;
  /** The set-up the last build measured (report.rig), to save. */
  private measured: Rig | null = null;
  /** The last deleted profile, for Undo. */
  private deleted: SavedRig | null = null;
  private select = $<HTMLSelectElement>('rig');

  /** `check` is the page core's settings check (for imported files). */
  constructor(
    private store: RigStore,
    private check: () => Promise<(s: Settings) => void>,
  ) {
    // The options first: the form keeps a saved choice only if it is one of them.
    this.renderOptions();
  }

  /** The form is built; from now on picking fills it. */
  connect(form: CalibrationForm) {
    this.form = form;
    if (this.select.value && !this.store.get(this.select.value)) this.choose('');
    this.select.addEventListener('change', () => this.picked());
    $('calibration').addEventListener('input', () => this.updateNote());
    $('calibration').addEventListener('change', () => this.updateNote());
    $('rig-rename').addEventListener('click', () => this.startRename());
    $('rig-rename-ok').addEventListener('click', () => this.finishRename());
    $('rig-rename-cancel').addEventListener('click', () => this.stopRename());
    $('rig-new-name').addEventListener('keydown', (e) => {
      // Enter in the form would build; here it means "save the name".
      if (e.key === 'Enter') {
        e.preventDefault();
        this.finishRename();
      } else if (e.key === 'Escape') this.stopRename();
    });
    $('rig-delete').addEventListener('click', () => this.remove());
    $('rig-export').addEventListener('click', () => this.exportPicked());
    $<HTMLInputElement>('rig-import').addEventListener('change', (e) => void this.importFile(e.target as HTMLInputElement));
    $('save-rig').addEventListener('click', () => this.saveMeasured());
    $('rig-name').addEventListener('keydown', (e) => {
      if (e.key === 'Enter') {
        e.preventDefault();
        this.saveMeasured();
      }
    });
    const current = this.current();
    form.setRigFocal(current ? focalNote(current.rig) : null);
    this.updateTools();
    this.updateNote();
    onLanguageChange(() => {
      const r = this.current();
      form.setRigFocal(r ? focalNote(r.rig) : null);
      if (!this.deleted) this.updateNote();
      if (this.measured && !$('save-rig-box').hidden) $('save-rig-what').textContent = rigSentence(this.measured);
    });
  }

  /** The profile to send for the picker's choice `id` (undefined: no longer saved). */
  forRun(id: string): Rig | undefined {
    const r = this.store.get(id);
    return r && this.form ? rigForRun(r.rig, this.form.fields) : undefined;
  }

  private current(): SavedRig | undefined {
    return this.select.value ? this.store.get(this.select.value) : undefined;
  }

  private renderOptions() {
    const keep = this.select.value;
    const none = this.select.options[0];
    this.select.replaceChildren(none, ...this.store.list().map((r) => new Option(r.rig.name!, r.id)));
    this.select.value = this.store.get(keep) ? keep : '';
  }

  /** Choose a profile as if the user had (the form keeps the choice; the picker fills the form). */
  private choose(id: string) {
    this.renderOptions();
    this.select.value = id;
    this.select.dispatchEvent(new Event('change'));
  }

  private picked() {
    const form = this.form!;
    const r = this.current();
    this.stopRename();
    form.showError('rig', null);
    if (r) {
      this.deleted = null;
      form.fill(formFromRig(r.rig, form.fields));
      form.setRigFocal(focalNote(r.rig), true);
    } else form.setRigFocal(null);
    this.updateTools();
    this.updateNote();
  }

  private updateTools() {
    const none = !this.current();
    for (const id of ['rig-rename', 'rig-delete', 'rig-export']) $<HTMLButtonElement>(id).disabled = none;
  }

  private note(text: string, undo = false) {
    const el = $('rig-note');
    el.textContent = text;
    if (undo) {
      const b = Object.assign(document.createElement('button'), { type: 'button', className: 'linkish', textContent: t('rigs.undo') });
      b.dataset.testid = 'undo-delete-rig';
      b.addEventListener('click', () => this.undoDelete());
      el.append(' ', b);
    }
  }

  /** What the picker's note says after `done` (a sentence about what was just done, if anything). */
  private updateNote(done = '') {
    if (this.deleted) return;
    const r = this.current();
    if (!r || !this.form) return this.note(done);
    const values = this.form.current();
    const same = formMatchesRig(r.rig, this.form.fields, values);
    // Values it put under the closed "More settings" are named, so none is a surprise.
    const more = setupFields(this.form.fields)
      .filter((f) => document.getElementById(f.id)?.closest('#more-settings') && (values[f.id] ?? '') !== (f.choices?.[0] ?? ''))
      .map((f) => f.label.toLowerCase());
    const name = r.rig.name ?? '';
    const state = !same ? t('rigs.changed', { name }) : more.length ? t('rigs.same_also', { name, fields: more.join(', ') }) : t('rigs.same', { name });
    this.note(done ? `${done} ${state}` : state);
  }

  private fail(id: string, e: unknown) {
    if (!(e instanceof RigError || e instanceof TomolimbError)) throw e;
    this.form!.showError(id, e instanceof TomolimbError ? () => problemText(e) : e.message);
  }

  private startRename() {
    const r = this.current();
    if (!r) return;
    $('rig-rename-box').hidden = false;
    const input = $<HTMLInputElement>('rig-new-name');
    input.value = r.rig.name ?? '';
    input.focus();
    input.select();
  }

  private stopRename() {
    $('rig-rename-box').hidden = true;
  }

  private finishRename() {
    const r = this.current();
    if (!r) return this.stopRename();
    try {
      this.store.rename(r.id, $<HTMLInputElement>('rig-new-name').value);
    } catch (e) {
      return this.fail('rig', e);
    }
    this.form!.showError('rig', null);
    this.stopRename();
    this.renderOptions();
    this.updateNote(t('rigs.renamed', { name: this.store.get(r.id)!.rig.name ?? '' }));
    this.select.focus();
  }

  private remove() {
    const r = this.current();
    if (!r) return;
    try {
      this.store.remove(r.id);
    } catch (e) {
      return this.fail('rig', e);
    }
    this.deleted = r;
    this.choose('');
    this.note(t('rigs.deleted', { name: r.rig.name ?? '' }), true);
  }

  private undoDelete() {
    const d = this.deleted;
    if (!d) return;
    this.deleted = null;
    try {
      this.choose(this.store.save(d.rig, d.rig.name!).id);
    } catch (e) {
      this.fail('rig', e);
    }
  }

  private exportPicked() {
    const r = this.current();
    if (r) downloadFile(exportName(r.rig), rigText(r.rig), 'application/json');
  }

  private async importFile(input: HTMLInputElement) {
    const file = input.files?.[0];
    input.value = '';
    if (!file) return;
    this.form!.showError('rig', null);
    try {
      const rig = parseRigText(await file.text());
      checkRig(rig, await this.check());
      const name = importName(rig, file.name);
      const { id, replaced } = this.store.save(rig, name);
      this.deleted = null;
      this.choose(id);
      this.updateNote(t(replaced ? 'rigs.imported_replacing' : 'rigs.imported', { name, file: file.name }));
    } catch (e) {
      if (e instanceof TomolimbError) this.form!.showError('rig', () => t('app.subject_problem', { subject: file.name, problem: problemText(e) }));
      else this.fail('rig', e);
    }
  }

  /** After a build: offer to keep the set-up as the photos measured it. */
  offerSave(measured: Rig) {
    this.measured = measured;
    $('save-rig-box').hidden = false;
    $('save-rig-what').textContent = rigSentence(measured);
    $('save-rig-msg').textContent = '';
    const name = $<HTMLInputElement>('rig-name');
    // Saving under the picked name updates that set-up.
    if (!name.value.trim()) name.value = this.current()?.rig.name ?? '';
  }

  hideSave() {
    $('save-rig-box').hidden = true;
  }

  private saveMeasured() {
    if (!this.measured) return;
    this.form!.showError('rig-name', null);
    try {
      const { id, replaced } = this.store.save(this.measured, $<HTMLInputElement>('rig-name').value);
      this.deleted = null;
      this.choose(id);
      const name = this.store.get(id)!.rig.name;
      $('save-rig-msg').textContent = t(replaced ? 'rigs.saved_replacing' : 'rigs.saved', { name: name ?? '' });
    } catch (e) {
      this.fail('rig-name', e);
    }
  }
}
