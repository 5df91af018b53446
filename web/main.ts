// tomolimb's page: wiring only. Each step lives in its own module under
// web/ui/ (DOM) with its logic in web/app/ (unit-tested): the photo list,
// the calibration form, the build, the results, the inspector, offline.
import './styles.css';
// The words first: every part below renders in the language chosen.
import './i18n/catalogue.js';
import { setUpLanguage } from './ui/language.js';
import { dateTime, t } from './i18n/index.js';
import { edition } from 'virtual:platform';
import { startCores } from './ui/cores.js';
import { PhotoListView } from './ui/photo-list.js';
import { CalibrationForm } from './ui/calibration-form.js';
import { ResultsView } from './ui/results-view.js';
import { Inspector } from './ui/inspector.js';
import { BuildController, sayStatusAgain, setStatus, type Built } from './ui/build.js';
import { loadSample } from './ui/sample.js';
import { registerServiceWorker, setUpEdition } from './ui/offline.js';
import { RigPicker } from './ui/rig-picker.js';
import { PhotoCheckView } from './ui/photo-check.js';
import { setUpGuide } from './ui/guide.js';
import { setUpInstall } from './ui/install.js';
import { isLanguage, setLanguage } from './i18n/index.js';
import { RigStore } from './app/rigs.js';
import { CompareView } from './ui/compare-view.js';
import { CaseStore, shownModel } from './app/cases.js';
import { IdbCaseStorage } from './app/case-db.js';
import { CasesView } from './ui/cases-view.js';
import { $ } from './ui/dom.js';

setUpLanguage(globalThis.localStorage, navigator.languages ?? [navigator.language]);
const cores = startCores();
// The saved set-ups before the form, which keeps the one picked last time.
const rigs = new RigPicker(new RigStore(globalThis.localStorage), async () => {
  const core = await cores.page;
  return (settings) => core.check({ settings });
});
const form = new CalibrationForm($<HTMLFormElement>('calibration'), globalThis.localStorage, (key, id) => (key === 'rig' ? rigs.forRun(id) : undefined));
rigs.connect(form);
const results = new ResultsView();

const photos: PhotoListView = new PhotoListView({
  busy: (): boolean => builder.running,
  onInspect: (name) => {
    const k = builder.last?.names.indexOf(name) ?? -1;
    if (k < 0) return;
    inspector.select(k);
    $('inspector').scrollIntoView({ block: 'start', behavior: 'smooth' });
    // The keyboard follows: the photo picker, then Tab to the photo itself.
    $('photo-index').focus({ preventScroll: true });
  },
  onTaken: async () => {
    form.hasPhotos = photos.list.length > 0;
    form.setExifFocal(await exifFocal());
    // Start the workers and their cores now, while the user types, and
    // check the photos in them.
    cores.photos.warm();
    cores.model.warm();
    // The list's thumbnails come with the check; what it did not reach is drawn after.
    void check.run().then(() => {
      if (!check.running) photos.fillThumbnails();
    });
  },
  onReorder: () => void check.reorder(),
});

const check: PhotoCheckView = new PhotoCheckView({
  cores,
  photos,
  settings: async () => {
    const page = await cores.page;
    return form.parse((settings) => page.check({ settings })).settings;
  },
  shownPhoto: () => inspector.shown,
});

/** The first photo's focal length from its EXIF (the build names any problem next to the photo). */
async function exifFocal(): Promise<number | null> {
  const first = photos.list.items[0];
  if (!first) return null;
  try {
    const core = await cores.page;
    const info = await core.probe({ photo: first.file, name: first.name });
    return core.exifFocalPx({ info });
  } catch {
    return null;
  }
}

const inspector: Inspector = new Inspector({
  segment: (grey, width, height, name, threshold) => cores.photos.call('segment', { grey, width, height, name, threshold }),
  slice: (iy) => cores.model.call('slice', { iy }),
  grey: async (i): Promise<Uint8Array> => {
    const b: Built | null = builder.last;
    if (!b) throw new Error('no build yet');
    const { plan, background } = b.result;
    // The image the segmentation saw: the difference from the learned
    // background when there was one, else the photo's grey.
    const grey = background && !background.meta.dark
      ? (await cores.photos.call('prepareOn', { photo: b.files[i], name: b.names[i], plan, keepGrey: true, background, view: i })).grey
      : (await cores.photos.call('prepare', { photo: b.files[i], name: b.names[i], plan, threshold: b.threshold, keepGrey: true })).prepared?.grey;
    if (!grey) throw new Error('no grey image');
    return grey;
  },
  useThreshold: (value) => {
    form.useThreshold(value);
    void builder.build();
  },
  rebuild: () => void builder.build(),
});

const builder: BuildController = new BuildController({
  cores,
  photos,
  form,
  results,
  inspector,
  rigs,
  check,
  onBuilt: (b) => cases.setShown({ model: b.result, settings: b.settings, photos: b.names.map((name, i) => ({ name, file: b.files[i] })) }),
});

// Saved cases (IndexedDB, this device only): a build kept under its case name, reopened without building.
const cases: CasesView = new CasesView({
  store: new CaseStore(new IdbCaseStorage()),
  version: __APP_VERSION__,
  busy: () => builder.running,
  show: (rec) => {
    const date = new Date(rec.saved_at);
    builder.showCase(shownModel(rec), () => t(rec.photos.length ? 'cases.opened_photos' : 'cases.opened', { name: rec.name, date: dateTime(date) }));
  },
  takePhotos: (files) => photos.take(files, 'case'),
});
results.onHeight = (h) => builder.setReference(h);
// An earlier model against the one built, in the model worker (which is idle between builds).
const comparison = CompareView.create({ results, run: (args) => cores.model.call('compare', args), busy: () => builder.running });
// The printed report (the browser's print, nothing sent anywhere): a header, the numbers, three views.
window.addEventListener('beforeprint', () => results.preparePrint(__APP_VERSION__));
document.getElementById('print')?.addEventListener('click', () => window.print());

$('load-sample').addEventListener('click', () => {
  if (!builder.running) void loadSample(photos, form);
});

// The 3D view is set up while the page is idle, before any model exists.
const idle = (fn: () => void) => ('requestIdleCallback' in window ? requestIdleCallback(fn, { timeout: 2000 }) : setTimeout(fn, 500));
idle(() => {
  if (!results.hasView && !builder.running) results.prepareView();
});

setUpEdition(edition);
sayStatusAgain();
setUpGuide();
setUpInstall(edition);
if (edition === 'hosted' && import.meta.env.PROD) registerServiceWorker();

// Tests and curious users: the app's state, read-only.
Object.assign(globalThis, {
  tomolimb: {
    get report() {
      return builder.last?.result.report ?? null;
    },
    get names() {
      return builder.last?.names ?? [];
    },
    get overlays() {
      return builder.last?.result.overlays ?? null;
    },
    get settings() {
      return builder.last?.settings ?? null;
    },
    /** The last build took the photo check's decoded photos. */
    get segmentedEarlier() {
      return builder.last?.result.segmentedEarlier ?? false;
    },
    crashWorker: () => cores.photos.crash(),
    /** The page's words in another language (the language switch does this too). */
    setLanguage: (lang: string) => {
      if (isLanguage(lang)) setLanguage(lang);
    },
    /** The 3D view's camera: position, the point it turns about, and the distance between them (mm). */
    get camera() {
      return results.camera;
    },
    /** What the app saw: the photo shown (0-based), the keyboard cursor on it, the marks. */
    get inspector() {
      return { photo: inspector.shown, cursor: inspector.cursorAt, marks: inspector.marks.toCore() };
    },
    /** The comparison shown: compare.json's object, the map (mm per vertex of `positions`), its scale; null before one. */
    get comparison() {
      return comparison.state;
    },
    /** The model shown: its STL and the mesh the 3D view draws. */
    get model() {
      const m = results.model;
      return m ? { stl: m.stl, positions: m.positions, indices: m.indices } : null;
    },
    /** The numbers shown now: the last build's, or a reopened case's. */
    get shownReport() {
      return results.shownReport;
    },
    /** Saved cases: those listed, and a case's model as STL and name. */
    cases: {
      get listed() {
        return cases.listed;
      },
      modelOf: (id: string) => cases.modelOf(id),
    },
    get busyWorkers() {
      return builder.busyWorkers;
    },
    version: __APP_VERSION__,
  },
});
void cores.page.catch((e) => setStatus('error', () => t('build.core_failed', { detail: (e as Error).message })));
