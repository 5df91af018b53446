// Step 3 on the page: Build and Cancel. Reads the form, runs the pipeline
// with the photos decoded in the worker pool and the model built in the
// model worker, shows progress per stage, and puts each error where it
// belongs (a field, a photo, the photo set) as well as in the status line.
import { reconstruct, type Result, type Stage } from '../core/pipeline.js';
import { reportCsv } from '../core/report.js';
import { MEASURING_KEYS, withMeasuring } from '../app/measuring.js';
import { TomolimbError } from '../core/errors.js';
import type { PhotoInput, Settings, SettingKey } from '../core/types.js';
import { CANCELLED, NO_PHOTOS, STAGES, doneStatus, stageStatus, stageText } from '../app/progress.js';
import type { Cores } from './cores.js';
import type { CalibrationForm } from './calibration-form.js';
import type { PhotoListView } from './photo-list.js';
import type { ResultsView } from './results-view.js';
import type { Inspector } from './inspector.js';
import type { RigPicker } from './rig-picker.js';
import { onLanguageChange, t } from '../i18n/index.js';
import { length, onUnitChange, unit } from '../app/units.js';
import { errorText } from '../app/core-text.js';
import type { PhotoCheckView } from './photo-check.js';
import type { ShownModel } from '../app/cases.js';
import { $ } from './dom.js';

export type Status = 'idle' | 'running' | 'done' | 'error' | 'cancelled';

/** The status line's words, made again when the language or unit changes. */
let statusWords: () => string = () => t('page.load_photos_and_enter_the');

/**
 * The status line, its state for the tests, and a mark for the timing
 * tests. `text` is a function when the words can be said again in another
 * language (most are); a fixed string stays as it is.
 */
export function setStatus(state: Status, text: string | (() => string)) {
  const s = $('status');
  statusWords = typeof text === 'string' ? () => text : text;
  s.dataset.state = state;
  s.textContent = statusWords();
  s.className = `status-${state}`;
  performance.mark(`tomolimb:${state}`);
}

/** The status line in the current language (the page's first words, then whatever it says since). */
export function sayStatusAgain() {
  $('status').textContent = statusWords();
}
onLanguageChange(sayStatusAgain);
onUnitChange(sayStatusAgain);

/** What the last build was made from (the inspector decodes its photos again). */
export interface Built {
  result: Result;
  names: string[];
  files: Blob[];
  threshold: string;
  /** The settings it was built with (the form's, and the saved set-up's rest). */
  settings: Settings;
}

export interface BuildParts {
  cores: Cores;
  photos: PhotoListView;
  form: CalibrationForm;
  results: ResultsView;
  inspector: Inspector;
  rigs: RigPicker;
  /** The photo check: its segmented photos for the build, the build's flags for it. */
  check?: PhotoCheckView;
  /** Told of each build (and each measuring again) shown: the saved cases can keep it. */
  onBuilt?: (b: Built) => void;
}

export class BuildController {
  private abort: AbortController | null = null;
  last: Built | null = null;
  /** A saved case is shown (its numbers, not a build the model worker keeps). */
  private caseShown = false;
  /** Counts the builds started: a re-measure that a build overtook is dropped. */
  private builds = 0;

  constructor(private p: BuildParts) {
    $('build').addEventListener('click', () => void this.build());
    $('calibration').addEventListener('submit', (e) => {
      e.preventDefault();
      void this.build();
    });
    $('cancel').addEventListener('click', () => this.cancel());
    // A measuring field changed after a build: measure the kept model again.
    for (const el of document.querySelectorAll<HTMLInputElement | HTMLSelectElement>('[data-setting]')) {
      if (MEASURING_KEYS.includes(el.dataset.setting as SettingKey)) el.addEventListener('change', () => void this.remeasure());
    }
  }

  /** Measure the last model again with the form's measuring settings (a reference typed or clicked on the model). */
  async remeasure() {
    const built = this.last;
    if (this.caseShown && !this.running) return setStatus('idle', () => t('cases.remeasure_needs_build'));
    if (!built || this.running) return;
    const builds = this.builds;
    // A build started meanwhile owns the status and the errors now: what
    // this re-measure found (or the form's problem it met) is stale.
    const overtaken = () => this.builds !== builds || this.running;
    this.clearErrors();
    const form = await this.settings();
    if (!form || overtaken()) return;
    const settings = withMeasuring(built.settings, form);
    const { model } = this.p.cores;
    try {
      const again = await model.call('remeasure', { settings });
      if (overtaken()) return;
      const report = { ...again.report, timings_ms: built.result.report.timings_ms };
      const result: Result = { ...built.result, report, outlines: again.outlines, csv: reportCsv(report) };
      this.last = { ...built, result, settings };
      this.p.results.aopSource = () => model.call('aop', { settings });
      this.p.results.show(result);
      this.p.results.showModel(result);
      this.p.onBuilt?.(this.last);
      const ref = report.reference_mm;
      setStatus('done', () =>
        typeof ref === 'number'
          ? t('build.measured_again_from', { levels: report.levels.length, name: report.reference_name ?? 'MPT', height: length(ref, unit()) })
          : t('build.measured_again', { levels: report.levels.length }),
      );
    } catch (e) {
      if (overtaken()) return;
      const err = e instanceof TomolimbError ? e : new TomolimbError('internal', (e as Error)?.message ?? String(e));
      const place = this.p.form.place(err);
      if (place.field && place.field !== 'photos') this.p.form.showError(place.field, () => this.p.form.place(err).text);
      setStatus('error', () => this.p.form.place(err).text);
    }
  }

  /** The reference level set by a click on the model (shift+click in the 3D view). */
  setReference(heightMm: number) {
    const field = this.p.form.fields.find((f) => f.key === 'reference_mm');
    if (!field || !this.last) return;
    this.p.form.fill({ [field.id]: String(Math.round(heightMm * 10) / 10) });
    void this.remeasure();
  }

  get running() {
    return this.abort !== null;
  }

  private setBusy(busy: boolean) {
    const build = $<HTMLButtonElement>('build'), cancel = $<HTMLButtonElement>('cancel');
    // The keyboard's place follows the button: from Build (disabled while it
    // runs) to Cancel, and back when the run ends, rather than lost to the page.
    const follow = document.activeElement === (busy ? build : cancel);
    build.disabled = busy;
    cancel.hidden = !busy;
    if (follow) (busy ? cancel : build).focus();
    $<HTMLButtonElement>('load-sample').disabled = busy;
    this.p.photos.setBusy(busy);
  }

  private clearErrors() {
    this.p.form.clearErrors();
    this.p.photos.clearErrors();
  }

  /** The form's settings, or null after showing its errors. */
  private async settings(): Promise<Settings | null> {
    const page = await this.p.cores.page;
    const parsed = this.p.form.parse((settings) => page.check({ settings }));
    const bad = Object.entries(parsed.errors);
    if (!bad.length) return parsed.settings;
    for (const [id, msg] of bad) this.p.form.showError(id, () => this.p.form.errorNow(id, msg));
    const [first, firstMsg] = bad[0];
    setStatus('error', () => t('build.check_setup', { problem: this.p.form.errorNow(first, firstMsg) }));
    this.p.form.focus(bad[0][0]);
    return null;
  }

  async build() {
    if (this.running) return;
    this.builds++;
    this.clearErrors();
    const list = this.p.photos.list;
    if (list.length === 0) {
      this.p.photos.showError(() => t(NO_PHOTOS));
      setStatus('error', () => t(NO_PHOTOS));
      return;
    }
    const abort = new AbortController();
    this.abort = abort;
    // At once, in the click's own task: checking the set-up may wait on the
    // core, and the last build's error must not stand meanwhile as if it
    // were this one's.
    setStatus('running', () => t('build.working'));
    const settings = await this.settings().catch((e) => {
      setStatus('error', e instanceof TomolimbError ? () => errorText(e) : (e as Error).message);
      return null;
    });
    if (!settings) {
      this.abort = null;
      return;
    }
    this.setBusy(true);
    // The set-up to save is the next build's, not the last one's.
    this.p.rigs.hideSave();
    $('progress').hidden = false;
    const started: Partial<Record<Stage, number>> = {};
    for (const s of STAGES) {
      $<HTMLProgressElement>(`p-${s}`).value = 0;
      $(`t-${s}`).textContent = '';
    }
    setStatus('running', () => t('build.working'));
    // The page's own changes (buttons, progress, status) are laid out in
    // this task; the photos go to the workers in the next, so neither makes
    // one long task of the click.
    await new Promise((r) => setTimeout(r, 0));
    const t0 = performance.now();
    const names = list.items.map((p) => p.name);
    const ids = list.items.map((p) => p.id);
    const inputs: PhotoInput[] = list.items.map((p) => ({ name: p.name, source: p.file, load: async () => new Uint8Array(await p.file.arrayBuffer()) }));
    const { photos, model } = this.p.cores;
    try {
      const result = await reconstruct(inputs, settings, {
        photos,
        model,
        keepModel: true,
        // No grey images kept: 36 of them are ~100 MB at 12 megapixels; the
        // inspector decodes the one it shows again, but for the one it
        // shows first (3 MB), kept so that no photo worker starts again as
        // the build ends.
        keepGrey: false,
        greyOf: Math.min(this.p.inspector.shown, list.length - 1),
        marks: this.p.inspector.marks.toCore(),
        signal: abort.signal,
        segmented: this.p.check?.forBuild,
        // Photos the check did not reach get their list thumbnail now.
        onThumbnail: (i, thumb) => this.p.photos.drawThumbnail(ids[i], thumb),
        onProgress: (pr) => {
          // Nothing from a run that has ended (an error, a cancel) reaches the page.
          if (abort.signal.aborted || this.abort !== abort) return;
          const now = performance.now();
          started[pr.stage] ??= now;
          const bar = $<HTMLProgressElement>(`p-${pr.stage}`);
          bar.max = pr.total;
          bar.value = pr.done;
          $(`t-${pr.stage}`).textContent = stageText(pr, (now - started[pr.stage]!) / 1000);
          setStatus('running', () => stageStatus(pr));
        },
      });
      result.report.timings_ms.total = performance.now() - t0;
      this.last = { result, names, files: list.items.map((p) => p.file), threshold: settings.threshold ?? 'auto', settings };
      // The model worker keeps the model: the AOP is made from it when asked.
      this.p.results.aopSource = () => model.call('aop', { settings });
      this.caseShown = false;
      this.p.results.show(result);
      this.p.onBuilt?.(this.last);
      this.p.rigs.offerSave(result.report.rig);
      this.p.check?.showBuilt(result.report.photo_check);
      const seconds = (performance.now() - t0) / 1000;
      setStatus('done', () => doneStatus(result.report, seconds));
      // The 3D view and inspector after the status, each in its own task.
      const step = (name: string, fn: () => void) =>
        setTimeout(() => {
          const t = performance.now();
          fn();
          performance.measure(`tomolimb:${name}`, { start: t, end: performance.now() });
        }, 0);
      step('model', () => this.p.results.showModel(result));
      step('inspector', () => {
        this.p.inspector.show(result.prepared, names, result.report, result.sliceGrid, result.overlays, settings);
        this.p.inspector.background.show(result.background);
        this.p.inspector.setLearned(!!result.background && !result.background.meta.dark);
      });
    } catch (e) {
      const err = e instanceof TomolimbError ? e : new TomolimbError('internal', (e as Error)?.message ?? String(e));
      // The first error ends the run: the work still in the workers is stopped.
      this.stop(abort);
      if (err.kind === 'cancelled') setStatus('cancelled', () => t(CANCELLED));
      else {
        const place = this.p.form.place(err);
        const words = () => this.p.form.place(err).text;
        if (place.field === 'photos') this.p.photos.showError(words);
        else if (place.field) this.p.form.showError(place.field, words);
        if (place.photo) this.p.photos.setPhotoError(place.photo, words);
        setStatus('error', () => {
          const again = this.p.form.place(err);
          return again.field && again.field !== 'photos' ? again.text : err.fatal ? t('build.crashed') : errorText(err);
        });
      }
    } finally {
      this.abort = null;
      this.setBusy(false);
    }
  }

  /**
   * Show a saved case's numbers and model as after its build, without
   * building. What belongs to the last build goes: measuring again and the
   * AOP (the model worker keeps that build's model, not this one), "What the
   * app saw", "Save this set-up".
   */
  showCase(m: ShownModel, status: () => string): boolean {
    if (this.running) return false;
    this.last = null;
    this.caseShown = true;
    this.clearErrors();
    this.p.rigs.hideSave();
    this.p.inspector.hide();
    this.p.results.aopSource = null;
    this.p.results.show(m);
    this.p.results.showModel(m);
    setStatus('done', status);
    return true;
  }

  /** Stop at once. */
  cancel() {
    if (this.abort) this.stop(this.abort);
  }

  /** Ends a run: terminating the workers is the only way to stop a running WebAssembly call. */
  private stop(abort: AbortController) {
    if (abort.signal.aborted) return;
    abort.abort();
    const { photos, model } = this.p.cores;
    photos.cancelAll();
    // The model worker keeps the last model for its slices: stopped only when working.
    if (model.busy) model.terminate();
  }

  /** Workers with work in hand (tests: none once a run has ended). */
  get busyWorkers(): number {
    const { photos, model } = this.p.cores;
    return photos.bridges.filter((b) => b.busy).length + (model.busy ? 1 : 0);
  }
}
