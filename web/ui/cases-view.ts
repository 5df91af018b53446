// Saved cases on the page: "Save as a case" beside the case name (the
// photos only if the box is ticked), the list of cases on this device with
// Open, Export and Delete (with Undo), Import of a .tomolimb-case file, and
// the storage used. The logic is web/app/cases.ts; the file format
// web/app/case-file.ts; the storage web/app/case-db.ts.
import { CaseError, CaseStore, caseFileName, caseModelStl, shownModel, sizeText, storageText, type CasePhoto, type CaseRecord, type CaseSummary, type ShownModel } from '../app/cases.js';
import { caseFile, readCaseFile } from '../app/case-file.js';
import type { Settings } from '../core/types.js';
import { dateTime, num, onLanguageChange, t, tn } from '../i18n/index.js';
import { length, onUnitChange, unit } from '../app/units.js';
import { downloadFile } from './download.js';
import { $ } from './dom.js';
import { compareWith } from './compare-view.js';

/** What is shown on the page now and can be saved: a build, or a case reopened. */
export interface ShownCase {
  model: ShownModel;
  settings: Settings;
  /** The photos it was made from, with their names (kept only if the box is ticked). */
  photos: { name: string; file: Blob }[];
}

export interface CasesDeps {
  store: CaseStore;
  version: string;
  /** A build is running: a case is not opened over it. */
  busy(): boolean;
  /** Show a reopened case's numbers and model, without building. */
  show(rec: CaseRecord): void;
  /** Put a reopened case's photos back in the photo list. */
  takePhotos(files: { name: string; path: string; file: File }[]): Promise<void>;
}

/** A sentence that can be said again in another language. */
type Words = () => string;

export class CasesView {
  private shown: ShownCase | null = null;
  private cases: CaseSummary[] = [];
  /** The case just deleted, for Undo. */
  private deleted: CaseRecord | null = null;
  private noteWords: Words | null = null;
  private errorWords: Words | null = null;
  private saveWords: Words | null = null;
  private saveErrorWords: Words | null = null;
  /** The save was refused for its name (not for a full disk): the name field is marked. */
  private nameRefused = false;
  private estimate: { usage?: number; quota?: number } | null = null;
  private persisted: boolean | null = null;

  constructor(private deps: CasesDeps) {
    $('case-save').addEventListener('click', () => void this.save());
    $('case-name').addEventListener('keydown', (e) => {
      if (e.key === 'Enter' && !$<HTMLButtonElement>('case-save').disabled) {
        e.preventDefault();
        void this.save();
      }
    });
    $<HTMLInputElement>('case-import').addEventListener('change', (e) => void this.importFile(e.target as HTMLInputElement));
    const again = () => {
      this.renderList();
      this.renderPhotosBox();
      this.sayAgain();
    };
    onLanguageChange(again);
    onUnitChange(() => this.renderList());
    this.renderPhotosBox();
    void this.refresh();
  }

  /** A build (or a reopened case) is on the page: it can be saved. */
  setShown(s: ShownCase | null) {
    this.shown = s;
    $<HTMLButtonElement>('case-save').disabled = !s;
    this.renderPhotosBox();
  }

  private renderPhotosBox() {
    const n = this.shown?.photos.length ?? 0;
    const box = $<HTMLInputElement>('case-photos');
    box.disabled = n === 0;
    if (n === 0) box.checked = false;
    const bytes = this.shown?.photos.reduce((s, p) => s + p.file.size, 0) ?? 0;
    $('case-photos-text').textContent = n ? t('cases.with_photos', { count: n, size: sizeText(bytes) }) : t('cases.with_photos_none');
  }

  private sayAgain() {
    this.setNote(this.noteWords, !!this.deleted);
    this.setError(this.errorWords);
    $('case-save-msg').textContent = this.saveWords?.() ?? '';
    this.setSaveError(this.saveErrorWords);
  }

  private setNote(words: Words | null, undo = false) {
    this.noteWords = words;
    const el = $('cases-note');
    el.textContent = words?.() ?? '';
    if (undo && this.deleted) {
      const b = Object.assign(document.createElement('button'), { type: 'button', className: 'linkish', textContent: t('cases.undo') });
      b.dataset.testid = 'undo-delete-case';
      b.addEventListener('click', () => void this.undoDelete());
      el.append(' ', b);
    }
  }

  private setError(words: Words | null) {
    this.errorWords = words;
    const el = $('cases-error');
    el.textContent = words?.() ?? '';
    el.hidden = !words;
  }

  private setSaveError(words: Words | null, nameRefused = this.nameRefused) {
    this.saveErrorWords = words;
    this.nameRefused = !!words && nameRefused;
    const el = $('case-save-error');
    el.textContent = words?.() ?? '';
    el.hidden = !words;
    $('case-name').toggleAttribute('aria-invalid', this.nameRefused);
  }

  /** A CaseError's sentence, said again in another language; anything else is a bug and goes on. */
  private words(e: unknown): Words {
    if (e instanceof CaseError) return () => e.text();
    throw e;
  }

  /** The list and the storage line, read again from the store. */
  async refresh() {
    try {
      this.cases = await this.deps.store.list();
    } catch (e) {
      this.cases = [];
      this.setError(this.words(e));
    }
    const storage = (globalThis.navigator as Navigator | undefined)?.storage;
    try {
      this.estimate = storage?.estimate ? await storage.estimate() : null;
      this.persisted = storage?.persisted ? await storage.persisted() : null;
    } catch {
      this.estimate = null;
    }
    this.renderList();
  }

  private renderList() {
    $('cases-storage').textContent = storageText(this.cases, this.estimate, this.persisted);
    const list = $('cases-list');
    list.hidden = this.cases.length === 0;
    const u = unit();
    list.replaceChildren(
      ...this.cases.map((c) => {
        const li = document.createElement('li');
        li.dataset.caseId = c.id;
        const name = Object.assign(document.createElement('span'), { className: 'case-title', textContent: c.name });
        const bits = [t('cases.details', { date: dateTime(new Date(c.saved_at)), size: sizeText(c.bytes) })];
        if (c.photos) bits.push(tn('cases.photos', c.photos));
        bits.push(t('cases.numbers', { length: length(c.height_mm, u), volume: num(c.volume_ml, 1) }));
        const about = Object.assign(document.createElement('span'), { className: 'note case-about', textContent: bits.join(' · ') });
        const tools = Object.assign(document.createElement('span'), { className: 'row case-tools' });
        const button = (key: string, testid: string, act: () => void) => {
          const b = Object.assign(document.createElement('button'), { type: 'button', textContent: t(`cases.${key}`) });
          b.setAttribute('aria-label', t(`cases.${key}_named`, { name: c.name }));
          b.dataset.testid = testid;
          b.addEventListener('click', act);
          return b;
        };
        tools.append(
          button('open', 'open-case', () => void this.open(c.id)),
          button('compare', 'compare-case', () => void this.compare(c.id, c.name)),
          button('export', 'export-case', () => void this.exportCase(c.id)),
          button('delete', 'delete-case', () => void this.remove(c.id)),
        );
        li.append(name, ' ', about, tools);
        return li;
      }),
    );
  }

  private async save() {
    const s = this.shown;
    if (!s) return;
    this.setSaveError(null);
    this.saveWords = null;
    $('case-save-msg').textContent = '';
    const withPhotos = $<HTMLInputElement>('case-photos').checked;
    const photos: CasePhoto[] = withPhotos ? s.photos.map((p) => ({ name: p.name, type: p.file.type, data: p.file })) : [];
    const button = $<HTMLButtonElement>('case-save');
    button.disabled = true;
    try {
      const rec = await this.deps.store.save({ name: $<HTMLInputElement>('case-name').value, settings: s.settings, model: s.model, photos, version: this.deps.version });
      // Ask the browser not to clear the cases when the disk runs short (it may say no).
      await (globalThis.navigator as Navigator | undefined)?.storage?.persist?.().catch(() => false);
      await this.refresh();
      const bytes = this.cases.find((c) => c.id === rec.id)?.bytes ?? 0;
      const name = rec.name;
      this.saveWords = () => t(photos.length ? 'cases.saved_photos' : 'cases.saved', { name, size: sizeText(bytes) });
      $('case-save-msg').textContent = this.saveWords();
    } catch (e) {
      this.setSaveError(this.words(e), e instanceof CaseError && /^cases\.error\.(no_name|long_name|name_taken)$/.test(e.key));
      await this.refresh();
    } finally {
      button.disabled = !this.shown;
    }
  }

  private async open(id: string) {
    this.setError(null);
    if (this.deps.busy()) return this.setError(() => t('cases.busy'));
    let rec: CaseRecord;
    try {
      rec = await this.deps.store.open(id);
    } catch (e) {
      this.setError(this.words(e));
      return void this.refresh();
    }
    this.deps.show(rec);
    $<HTMLInputElement>('case-name').value = rec.name;
    const photos = rec.photos.map((p) => ({ name: p.name, file: new File([p.data], p.name, { type: p.type }) }));
    this.setShown({ model: shownModel(rec), settings: rec.settings, photos });
    $<HTMLInputElement>('case-photos').checked = photos.length > 0;
    // The status line says it was reopened (the page's one place for what was just done).
    this.deleted = null;
    this.setNote(null);
    if (photos.length) await this.deps.takePhotos(photos.map((p) => ({ ...p, path: p.name })));
  }

  private async exportCase(id: string) {
    this.setError(null);
    try {
      const rec = await this.deps.store.open(id);
      downloadFile(caseFileName(rec), await caseFile(rec), 'application/octet-stream');
    } catch (e) {
      this.setError(this.words(e));
    }
  }

  private async remove(id: string) {
    this.setError(null);
    try {
      this.deleted = await this.deps.store.remove(id);
    } catch (e) {
      this.setError(this.words(e));
      return void this.refresh();
    }
    const name = this.deleted.name;
    await this.refresh();
    this.setNote(() => t('cases.deleted', { name }), true);
    // The keyboard's place: the Undo button, where the deleted row was.
    $('cases-note').querySelector<HTMLButtonElement>('button')?.focus();
  }

  private async undoDelete() {
    const d = this.deleted;
    if (!d) return;
    this.deleted = null;
    try {
      await this.deps.store.restore(d);
      this.setNote(() => t('cases.restored', { name: d.name }));
    } catch (e) {
      this.setNote(null);
      this.setError(this.words(e));
    }
    await this.refresh();
    $('cases-list').querySelector<HTMLButtonElement>(`li[data-case-id="${CSS.escape(d.id)}"] button`)?.focus();
  }

  private async importFile(input: HTMLInputElement) {
    const file = input.files?.[0];
    input.value = '';
    if (!file) return;
    this.setError(null);
    try {
      const bytes = await file.arrayBuffer().catch(() => {
        throw new CaseError('cases.file.unreadable', { file: file.name });
      });
      const rec = readCaseFile(new Uint8Array(bytes), file.name);
      const { rec: kept, already } = await this.deps.store.importCase(rec);
      this.deleted = null;
      await this.refresh();
      this.setNote(() => t(already ? 'cases.already' : 'cases.imported', { name: kept.name, file: file.name }));
    } catch (e) {
      this.setError(this.words(e));
      await this.refresh();
    }
  }

  /**
   * "Compare": the case's model as the earlier one against the model shown
   * (the comparison card says the rest, or why it could not).
   */
  private async compare(id: string, name: string) {
    this.setError(null);
    this.setNote(null);
    if (!this.shown) {
      this.setError(() => t('cases.compare_nothing', { name }));
      return;
    }
    try {
      const m = await this.modelOf(id);
      if (await compareWith({ name: m.name, bytes: m.stl })) document.getElementById('compare')?.scrollIntoView({ block: 'nearest' });
    } catch (e) {
      this.setError(this.words(e));
    }
  }

  /** A saved case's model as STL bytes and its name (for "compare with this case"). */
  modelOf(id: string) {
    return caseModelStl(this.deps.store, id);
  }

  /** The cases listed (test hook). */
  get listed(): readonly CaseSummary[] {
    return this.cases;
  }
}
