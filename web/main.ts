// tomolimb's page: photos in, calibration, build in workers, results out.
import './styles.css';
import { edition, createWorker, compileCore } from 'virtual:platform';
import { setWasmSource, loadWasm, type Bindings } from './core/wasm.js';
import { reconstruct, type PhotoProcessor, type FinishJob, type Result, type Stage } from './core/pipeline.js';
import { TomolimbError } from './core/errors.js';
import type { PhotoInput, Prepared, Report, SilhouetteMeta } from './core/types.js';
import { PhotoList, type PhotoEntry } from './app/photos.js';
import * as cal from './app/calibration.js';
import { levelRows, reportJson, reportCsvText, circumferencePlot } from './app/results.js';
import { WorkerPool, WorkerBridge, type WorkerLike } from './workers/bridge.js';
import type { FinishReply, SliceGrid } from './workers/protocol.js';
import { Inspector } from './ui/inspector.js';
import { ModelView } from './viewer/scene.js';

const $ = <T extends HTMLElement = HTMLElement>(id: string) => document.getElementById(id) as T;

// ---- the core and its workers -------------------------------------------
const coreModule = compileCore();
const mainCore: Promise<Bindings> = coreModule.then((m) => {
  setWasmSource(m);
  return loadWasm();
});
const init = async () => ({ type: 'init' as const, module: await coreModule });
const onCrash = (msg: string) => console.warn('tomolimb:', msg);
const poolSize = Math.max(1, Math.min(4, navigator.hardwareConcurrency || 2));
const spawn = () => createWorker() as unknown as WorkerLike;
const pool = new WorkerPool(poolSize, spawn, { init, onCrash });
const jobWorker = new WorkerBridge(spawn, { init, onCrash });

// ---- state ----------------------------------------------------------------
const photos = new PhotoList();
let form: cal.FormValues = cal.loadSaved(globalThis.localStorage);
let exifFocal: number | null = null;
let running: { abort: AbortController } | null = null;
let last: (Result & { sliceGrid: SliceGrid; normals: Float32Array }) | null = null;
let lastNames: string[] = [];
let lastInputs: { files: Blob[]; threshold: string } | null = null;
const thumbs = new Map<number, HTMLCanvasElement>();

// ---- status and errors ------------------------------------------------------
function setStatus(state: 'idle' | 'running' | 'done' | 'error' | 'cancelled', text: string) {
  const s = $('status');
  s.dataset.state = state;
  s.textContent = text;
  s.className = `status-${state}`;
  performance.mark(`tomolimb:${state}`);
}

const FIELDS: (keyof cal.FormValues)[] = ['distance', 'cameraHeight', 'focal', 'referenceHeight', 'views', 'direction', 'method', 'voxel', 'levels', 'threshold', 'thresholdValue'];

function fieldError(field: cal.Field, text: string | null) {
  const el = field === 'photos' ? $('photos-error') : document.getElementById(`${field}-error`);
  if (!el) return;
  el.textContent = text ?? '';
  el.hidden = !text;
  if (field !== 'photos') {
    const input = $(field) as HTMLInputElement;
    input?.setAttribute('aria-invalid', text ? 'true' : 'false');
    if (text && ['views', 'direction', 'method', 'voxel', 'referenceHeight', 'thresholdValue'].includes(field)) ($('more-settings') as HTMLDetailsElement).open = true;
  }
}

function clearErrors() {
  for (const f of FIELDS) fieldError(f, null);
  fieldError('photos', null);
  photoErrors.clear();
  renderPhotos();
}

const photoErrors = new Map<string, string>();

// ---- photos ----------------------------------------------------------------
interface Picked {
  name: string;
  path: string;
  file: File;
}

async function filesFromDrop(dt: DataTransfer): Promise<Picked[]> {
  const entries = [...dt.items].filter((i) => i.kind === 'file').map((i) => i.webkitGetAsEntry?.() ?? null);
  if (!entries.length || entries.some((e) => !e)) return [...dt.files].map((f) => ({ name: f.name, path: f.name, file: f }));
  const out: Picked[] = [];
  const walk = async (entry: FileSystemEntry, prefix: string): Promise<void> => {
    if (entry.isFile) {
      const f = await new Promise<File>((res, rej) => (entry as FileSystemFileEntry).file(res, rej));
      out.push({ name: f.name, path: prefix + f.name, file: f });
    } else if (entry.isDirectory) {
      const reader = (entry as FileSystemDirectoryEntry).createReader();
      for (;;) {
        const batch = await new Promise<FileSystemEntry[]>((res, rej) => reader.readEntries(res, rej));
        if (!batch.length) break;
        for (const e of batch) await walk(e, `${prefix}${entry.name}/`);
      }
    }
  };
  for (const e of entries) await walk(e!, '');
  return out;
}

async function takeFiles(files: Picked[], source: string) {
  if (running) return;
  const r = photos.set(files);
  clearErrors();
  thumbs.clear();
  const bits: string[] = [];
  if (r.added) bits.push(`${r.added} photo${r.added > 1 ? 's' : ''} loaded from ${source}, in filename order.`);
  else bits.push(`No photos found in ${source}.`);
  if (r.ignored) bits.push(`${r.ignored} other file${r.ignored > 1 ? 's were' : ' was'} skipped.`);
  $('photos-msg').textContent = bits.join(' ');
  if (r.rejected.length) {
    const n = r.rejected.length;
    fieldError('photos', n === 1 ? r.rejected[0].message : `${n} files cannot be read: ${r.rejected.slice(0, 3).map((x) => x.name).join(', ')}${n > 3 ? ', …' : ''}. ${r.rejected[0].message.replace(/^\S+ /, 'The first ')}`);
  }
  renderPhotos();
  queueThumbnails();
  await readExif();
  // Start the workers and their cores now, while the user types.
  pool.warm();
  jobWorker.warm();
}

async function readExif() {
  exifFocal = null;
  const first = photos.items[0];
  if (!first) return;
  try {
    const core = await mainCore;
    const info = JSON.parse(core.probePhoto(new Uint8Array(await first.file.arrayBuffer()), first.name));
    exifFocal = cal.focalFromExif(info.focal_35mm, info.width, info.height);
  } catch {
    exifFocal = null; // the build names the problem next to the photo
  }
  if (exifFocal != null) {
    const shown = Number(exifFocal.toFixed(1));
    if (form.focalSource !== 'user' || form.focal.trim() === '') {
      form.focal = String(shown);
      form.focalSource = 'exif';
      writeForm();
      saveForm();
    }
  } else if (form.focalSource === 'exif') {
    form.focal = '';
    form.focalSource = '';
    writeForm();
  }
  updateFocalHint();
}

function updateFocalHint() {
  const reset = $('focal-reset');
  const help = $('focal-help');
  if (exifFocal != null) {
    const same = Math.abs(Number(form.focal) - exifFocal) < 0.06;
    help.textContent = same ? 'Read from the photos (EXIF).' : `The photos say ${exifFocal.toFixed(1)} px.`;
    reset.hidden = same;
  } else {
    help.textContent = photos.length ? 'The photos do not record it: enter it (pixels), or ask for help with your camera model.' : 'Read from the photos when the camera records it.';
    reset.hidden = true;
  }
}

function renderPhotos() {
  const list = $('photo-list');
  const n = photos.length;
  $('photo-tools').hidden = n === 0;
  $('photo-count').textContent = `${n} photo${n === 1 ? '' : 's'}${n && !photos.isNaturalOrder() ? ' (order changed by hand)' : ''}`;
  const items = photos.items.map((p, i) => photoItem(p, i, n));
  list.replaceChildren(...items);
}

function photoItem(p: PhotoEntry, i: number, n: number): HTMLLIElement {
  const li = document.createElement('li');
  li.dataset.id = String(p.id);
  let c = thumbs.get(p.id);
  if (!c) {
    c = document.createElement('canvas');
    c.width = 96;
    c.height = 72;
    c.className = 'thumb';
    c.setAttribute('aria-hidden', 'true');
    thumbs.set(p.id, c);
  }
  const label = document.createElement('button');
  label.type = 'button';
  label.className = 'pname linkish';
  label.textContent = `${i + 1}. ${p.name}`;
  label.title = `${p.path}: show what the app saw in this photo`;
  label.addEventListener('click', () => {
    const k = lastNames.indexOf(p.name);
    if (k < 0) return;
    inspector.select(k);
    $('inspector').scrollIntoView({ block: 'start', behavior: 'smooth' });
  });
  const angle = document.createElement('span');
  angle.className = 'angle';
  angle.textContent = `${Math.round((i * 360) / n)}°`;
  const tools = document.createElement('span');
  tools.className = 'ptools';
  const btn = (text: string, aria: string, fn: () => void, disabled = false) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = text;
    b.setAttribute('aria-label', aria);
    b.title = aria;
    b.disabled = disabled || !!running;
    b.addEventListener('click', fn);
    return b;
  };
  const refocus = (id: number, which: number) => {
    renderPhotos();
    const el = $('photo-list').querySelector(`li[data-id="${id}"] .ptools button:nth-child(${which})`) as HTMLButtonElement | null;
    (el && !el.disabled ? el : ($('photo-list').querySelector(`li[data-id="${id}"] button`) as HTMLButtonElement | null))?.focus();
  };
  tools.append(
    btn('↑', `Move ${p.name} earlier`, () => (photos.move(i, -1), refocus(p.id, 1)), i === 0),
    btn('↓', `Move ${p.name} later`, () => (photos.move(i, 1), refocus(p.id, 2)), i === n - 1),
    btn('✕', `Remove ${p.name}`, () => {
      photos.remove(i);
      renderPhotos();
      const next = $('photo-list').querySelectorAll('li')[Math.min(i, photos.length - 1)]?.querySelector('button') as HTMLButtonElement | undefined;
      (next ?? $('photos-input').previousElementSibling as HTMLElement)?.focus();
    }),
  );
  li.append(c, label, angle, tools);
  const err = photoErrors.get(p.name);
  if (err) {
    li.classList.add('has-error');
    const e = document.createElement('p');
    e.className = 'field-error';
    e.textContent = err;
    li.append(e);
  }
  return li;
}

let thumbQueue: PhotoEntry[] = [];
let thumbBusy = false;
function queueThumbnails() {
  thumbQueue = [...photos.items];
  if (!thumbBusy) void pumpThumbnails();
}
async function pumpThumbnails() {
  thumbBusy = true;
  while (thumbQueue.length && !running) {
    const p = thumbQueue.shift()!;
    const c = thumbs.get(p.id);
    if (!c || !('createImageBitmap' in window)) continue;
    try {
      const bmp = await createImageBitmap(p.file, { resizeWidth: 96, resizeQuality: 'low' });
      c.height = Math.max(1, Math.round((bmp.height * 96) / bmp.width));
      c.getContext('2d')!.drawImage(bmp, 0, 0, c.width, c.height);
      c.dataset.done = '1';
      bmp.close();
    } catch {
      // Unreadable here too: the build will say why.
    }
  }
  thumbBusy = false;
}

$('photos-input').addEventListener('change', (e) => {
  const input = e.target as HTMLInputElement;
  const files = [...(input.files ?? [])].map((f) => ({ name: f.name, path: f.name, file: f }));
  void takeFiles(files, 'the files chosen');
  input.value = '';
});
$('folder-input').addEventListener('change', (e) => {
  const input = e.target as HTMLInputElement;
  const files = [...(input.files ?? [])].map((f) => ({ name: f.name, path: f.webkitRelativePath || f.name, file: f }));
  void takeFiles(files, 'the folder');
  input.value = '';
});
const drop = $('drop');
for (const ev of ['dragenter', 'dragover']) {
  document.addEventListener(ev, (e) => {
    e.preventDefault();
    drop.classList.add('over');
  });
}
document.addEventListener('dragleave', (e) => {
  if (!(e as DragEvent).relatedTarget) drop.classList.remove('over');
});
document.addEventListener('drop', async (e) => {
  e.preventDefault();
  drop.classList.remove('over');
  const dt = (e as DragEvent).dataTransfer;
  if (dt) void takeFiles(await filesFromDrop(dt), 'the drop');
});
$('sort-name').addEventListener('click', () => (photos.sortByName(), renderPhotos()));
$('reverse').addEventListener('click', () => (photos.reverse(), renderPhotos()));
$('clear-photos').addEventListener('click', () => {
  photos.clear();
  thumbs.clear();
  $('photos-msg').textContent = '';
  renderPhotos();
});

$('load-sample').addEventListener('click', async () => {
  if (running) return;
  const btn = $<HTMLButtonElement>('load-sample');
  btn.disabled = true;
  $('photos-msg').textContent = 'Loading the sample…';
  try {
    const meta = await (await fetch('./sample/sample.json')).json();
    const n = meta.calibration.views as number;
    const names = Array.from({ length: n }, (_, i) => `view_${String(i).padStart(3, '0')}.jpg`);
    const files = await Promise.all(
      names.map(async (name) => {
        const res = await fetch(`./sample/${name}`);
        if (!res.ok) throw new Error(`${name} is missing (${res.status})`);
        return { name, path: name, file: new File([await res.blob()], name, { type: 'image/jpeg' }) };
      }),
    );
    const c = meta.calibration;
    form = { ...form, distance: String(c.distance_mm), cameraHeight: String(c.camera_height_mm), direction: c.direction ?? 'auto', views: '', focal: String(Number(c.focal_px.toFixed(1))), focalSource: 'user' };
    writeForm();
    await takeFiles(files, 'the sample');
    if (exifFocal != null && Math.abs(exifFocal - Number(form.focal)) < 0.06) form.focalSource = 'exif';
    saveForm();
    updateFocalHint();
    $('attribution').textContent = meta.attribution ?? '';
  } catch (e) {
    fieldError('photos', `The sample could not be loaded (${(e as Error).message}).`);
    $('photos-msg').textContent = '';
  } finally {
    btn.disabled = false;
  }
});

// ---- calibration form -------------------------------------------------------
function readForm(): cal.FormValues {
  const v = { ...form };
  for (const f of FIELDS) (v as Record<string, string>)[f] = ($(f) as HTMLInputElement).value;
  return v;
}
function writeForm() {
  for (const f of FIELDS) ($(f) as HTMLInputElement).value = String(form[f]);
  $('threshold-fixed').hidden = form.threshold !== 'fixed';
}
function saveForm() {
  cal.save(globalThis.localStorage, form);
}
for (const f of FIELDS) {
  const el = $(f);
  const onChange = () => {
    const before = form.focal;
    form = readForm();
    if (f === 'focal' && form.focal !== before) form.focalSource = 'user';
    $('threshold-fixed').hidden = form.threshold !== 'fixed';
    fieldError(f, null);
    saveForm();
    if (f === 'focal') updateFocalHint();
  };
  el.addEventListener('input', onChange);
  el.addEventListener('change', onChange);
}
$('focal-reset').addEventListener('click', () => {
  if (exifFocal == null) return;
  form.focal = String(Number(exifFocal.toFixed(1)));
  form.focalSource = 'exif';
  writeForm();
  saveForm();
  updateFocalHint();
});
$('calibration').addEventListener('submit', (e) => {
  e.preventDefault();
  void build();
});
writeForm();

// ---- building -----------------------------------------------------------------
const STAGES: Stage[] = ['read', 'prepare', 'reconstruct'];

function setBusy(busy: boolean) {
  $<HTMLButtonElement>('build').disabled = busy;
  $('cancel').hidden = !busy;
  $<HTMLButtonElement>('load-sample').disabled = busy;
  for (const id of ['photos-input', 'folder-input', 'sort-name', 'reverse', 'clear-photos']) $<HTMLInputElement>(id).disabled = busy;
  renderPhotos();
}

interface AppPhoto extends PhotoInput {
  file: Blob;
}

async function build() {
  if (running) return;
  clearErrors();
  form = readForm();
  if (photos.length === 0) {
    fieldError('photos', 'Load the photos first: drop them here or choose them.');
    setStatus('error', 'Load the photos first: drop them here or choose them.');
    return;
  }
  const parsed = cal.parseForm(form, exifFocal);
  const bad = Object.entries(parsed.errors) as [cal.Field, string][];
  if (bad.length) {
    for (const [f, msg] of bad) fieldError(f, msg);
    setStatus('error', `Please check the camera set-up: ${bad[0][1]}.`);
    ($(bad[0][0]) as HTMLElement | null)?.focus();
    return;
  }
  const abort = new AbortController();
  running = { abort };
  setBusy(true);
  $('progress').hidden = false;
  const started: Partial<Record<Stage, number>> = {};
  for (const s of STAGES) {
    $<HTMLProgressElement>(`p-${s}`).value = 0;
    $(`t-${s}`).textContent = '';
  }
  setStatus('running', 'Working…');
  const t0 = performance.now();
  const names = photos.items.map((p) => p.name);
  const inputs: AppPhoto[] = photos.items.map((p) => ({ name: p.name, file: p.file, load: async () => new Uint8Array(await p.file.arrayBuffer()) }));
  const processor: PhotoProcessor = {
    concurrency: pool.size,
    prepare: async (photo, plan, threshold, keepGrey) => {
      const r = await pool.run<{ prepared: Prepared }>({ type: 'prepare', photo: (photo as AppPhoto).file, name: photo.name, plan, threshold, keepGrey }, [], photo.name);
      return r.prepared;
    },
  };
  const finish = async (job: FinishJob) => {
    const silhouettes = job.prepared.map((p) => ({ silhouette: p.silhouette, mask: p.mask, sdf: p.sdf }));
    const r = await jobWorker.request<FinishReply>({ type: 'finish', silhouettes, info: job.info, plan: job.plan, settings: job.settings }, silhouettes.map((s) => s.sdf.buffer as ArrayBuffer));
    return r;
  };
  try {
    const result = (await reconstruct(inputs, parsed.settings, {
      processor,
      finish,
      // No grey images kept: 36 of them are ~100 MB at 12 megapixels; the
      // inspector decodes the one it shows again.
      keepGrey: false,
      signal: abort.signal,
      onProgress: ({ stage, done, total }) => {
        const now = performance.now();
        started[stage] ??= now;
        const bar = $<HTMLProgressElement>(`p-${stage}`);
        bar.max = total;
        bar.value = done;
        $(`t-${stage}`).textContent = `${done}/${total}${done === total ? ` · ${((now - started[stage]!) / 1000).toFixed(1)} s` : ''}`;
        setStatus('running', stage === 'read' ? 'Reading the photos…' : stage === 'prepare' ? `Finding the model in photo ${done} of ${total}…` : 'Building and measuring the 3D model…');
      },
    })) as Result & { sliceGrid: SliceGrid; normals: Float32Array };
    result.report.timings_ms.total = performance.now() - t0;
    last = result;
    lastNames = names;
    lastInputs = { files: inputs.map((p) => p.file), threshold: parsed.settings.threshold ?? 'auto' };
    showResults(result);
    const w = result.report.warnings.length;
    setStatus('done', `Done in ${((performance.now() - t0) / 1000).toFixed(1)} s: length ${result.report.height_mm.toFixed(1)} mm, volume ${result.report.volume_ml.toFixed(0)} ml${w ? `, ${w} warning${w > 1 ? 's' : ''} below` : ''}.`);
    // The 3D view and inspector after the status, each in its own task.
    const step = (name: string, fn: () => void) =>
      setTimeout(() => {
        const t = performance.now();
        fn();
        performance.measure(`tomolimb:${name}`, { start: t, end: performance.now() });
      }, 0);
    step('model', () => showModel(result));
    step('inspector', () => inspector.show(result.prepared, names, result.report, result.sliceGrid));

  } catch (e) {
    const err = e instanceof TomolimbError ? e : new TomolimbError('internal', (e as Error)?.message ?? String(e));
    if (err.kind === 'cancelled') setStatus('cancelled', 'Cancelled. The photos and settings are kept: build again when ready.');
    else {
      const place = cal.placeError(err.message, names);
      if (place.field) fieldError(place.field, place.text);
      if (place.photo) {
        photoErrors.set(place.photo, place.text);
      }
      setStatus('error', err.message);
    }
  } finally {
    running = null;
    setBusy(false);
    void pumpThumbnails();
  }
}

$('build').addEventListener('click', () => void build());
$('cancel').addEventListener('click', () => {
  if (!running) return;
  running.abort.abort();
  pool.cancelAll();
  jobWorker.terminate();
});

// ---- results -------------------------------------------------------------------
let view: ModelView | null = null;
let viewFailed = false;

function ensureView() {
  if (!view && !viewFailed) {
    try {
      view = new ModelView($('viewer'), (level, clicked) => highlightRow(level, clicked));
    } catch {
      viewFailed = true;
      $('viewer').innerHTML = '<p class="empty">The 3D view needs WebGL, which this browser has turned off. The measurements and files are not affected.</p>';
    }
  }
}
// The 3D view is set up while the page is idle, before any model exists.
const idle = (fn: () => void) => ('requestIdleCallback' in window ? requestIdleCallback(fn, { timeout: 2000 }) : setTimeout(fn, 500));
idle(() => {
  if (view || running) return;
  const t = performance.now();
  ensureView();
  performance.measure('tomolimb:view-setup', { start: t, end: performance.now() });
});

function showModel(r: Result & { normals: Float32Array }) {
  ensureView();
  view?.setModel({
    positions: r.positions,
    indices: r.indices,
    normals: r.normals,
    heightMm: r.report.height_mm,
    levels: r.report.levels.map((l) => l.height_mm),
    outlines: r.outlines,
  });
}

function highlightRow(level: number | null, clicked: boolean) {
  const rows = $('levels-table').querySelectorAll('tbody tr');
  rows.forEach((tr, i) => tr.classList.toggle('hi', i === level));
  if (clicked && level !== null) {
    const tr = rows[level] as HTMLElement | undefined;
    tr?.scrollIntoView({ block: 'nearest' });
    tr?.focus();
  }
}

/** The camera height used, and where it came from (typed, or corrected from the base). */
function cameraHeightText(c: Result['report']['camera']): string {
  const h = `${c.camera_height_mm.toFixed(1)} mm`;
  if (c.camera_height_source === 'refined from the base' && c.camera_height_given_mm != null) {
    return `${h} (typed ${c.camera_height_given_mm} mm, corrected from the base in the photos)`;
  }
  if (c.camera_height_source === 'estimated from the base') return `${h} (found from the base in the photos)`;
  return c.model === 'orthographic' ? 'not used (orthographic)' : h;
}

function showResults(r: Result) {
  const rep = r.report;
  const sum = $('summary');
  const dl = (k: string, v: string) => {
    const d = document.createElement('div');
    const dt = document.createElement('dt');
    dt.textContent = k;
    const dd = document.createElement('dd');
    dd.textContent = v;
    d.append(dt, dd);
    return d;
  };
  const list = document.createElement('dl');
  list.append(
    dl('Length (height)', `${rep.height_mm.toFixed(1)} mm`),
    dl('Volume', `${rep.volume_ml.toFixed(0)} ml`),
    dl('Views', `${rep.views}, turning ${rep.direction === 'ccw' ? 'anticlockwise' : 'clockwise'}${rep.direction_source === 'auto' ? ' (found from the photos)' : ''}`),
    dl('Camera height', cameraHeightText(rep.camera)),
    dl('Method', rep.method === 'hull' ? 'outline carving' : 'Radon transform (thesis)'),
    dl('Photo scale', `${rep.mm_per_px.toFixed(3)} mm per pixel at the axis`),
    dl('Model', `${rep.mesh.triangles.toLocaleString('en')} triangles, ${rep.mesh.closed ? 'closed' : 'NOT closed'}`),
  );
  sum.replaceChildren(list);
  const tbody = $('levels-table').querySelector('tbody')!;
  tbody.replaceChildren(
    ...levelRows(rep).map((row, i) => {
      const tr = document.createElement('tr');
      tr.tabIndex = 0;
      for (const v of [row.height, row.circumference, row.area, row.widthA, row.widthB]) {
        const td = document.createElement(tr.children.length ? 'td' : 'th');
        if (!tr.children.length) td.setAttribute('scope', 'row');
        td.textContent = v;
        tr.append(td);
      }
      const on = () => {
        view?.highlight(i);
        highlightRow(i, false);
      };
      tr.addEventListener('mouseenter', on);
      tr.addEventListener('focus', on);
      tr.addEventListener('mouseleave', () => view?.highlight(null));
      tr.addEventListener('blur', () => view?.highlight(null));
      return tr;
    }),
  );
  $('levels-table').hidden = rep.levels.length === 0;
  drawPlot(rep);
  const warn = $('warnings');
  warn.replaceChildren(...rep.warnings.map((w) => Object.assign(document.createElement('li'), { textContent: w })));
  warn.hidden = rep.warnings.length === 0;
  for (const id of ['dl-stl', 'dl-report', 'dl-csv']) $<HTMLButtonElement>(id).disabled = false;
}

function drawPlot(rep: Report) {
  const fig = $('plot');
  fig.hidden = rep.levels.length === 0;
  if (fig.hidden) return;
  const p = circumferencePlot(rep);
  const NS = 'http://www.w3.org/2000/svg';
  const svg = $('plot-svg') as unknown as SVGSVGElement;
  svg.setAttribute('viewBox', `0 0 ${p.width} ${p.height}`);
  const el = (tag: string, attrs: Record<string, string | number>, text?: string) => {
    const e = document.createElementNS(NS, tag);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
    if (text != null) e.textContent = text;
    return e;
  };
  const kids: Element[] = [];
  for (const t of p.xTicks) {
    kids.push(el('line', { x1: t.x, x2: t.x, y1: p.top, y2: p.bottom, class: 'gridline' }));
    kids.push(el('text', { x: t.x, y: p.bottom + 14, 'text-anchor': 'middle', class: 'tick' }, String(t.v)));
  }
  for (const t of p.yTicks) {
    kids.push(el('line', { x1: p.left, x2: p.right, y1: t.y, y2: t.y, class: 'gridline' }));
    kids.push(el('text', { x: p.left - 6, y: t.y + 4, 'text-anchor': 'end', class: 'tick' }, String(t.v)));
  }
  kids.push(el('path', { d: p.path, class: 'curve' }));
  for (const pt of p.points) {
    const c = el('circle', { cx: pt.x, cy: pt.y, r: 4, class: 'pt' });
    c.appendChild(el('title', {}, `${rep.levels[pt.level].height_mm} mm: ${rep.levels[pt.level].circumference_mm.toFixed(1)} mm`));
    kids.push(c);
  }
  kids.push(el('text', { x: (p.left + p.right) / 2, y: p.height - 6, 'text-anchor': 'middle', class: 'axis-label' }, 'circumference (mm)'));
  kids.push(el('text', { x: 12, y: (p.top + p.bottom) / 2, transform: `rotate(-90 12 ${(p.top + p.bottom) / 2})`, 'text-anchor': 'middle', class: 'axis-label' }, 'height (mm)'));
  svg.replaceChildren(...kids);
}

function save(name: string, data: BlobPart, type: string) {
  const url = URL.createObjectURL(new Blob([data], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}
$('dl-stl').addEventListener('click', () => last && save('model.stl', last.stl as Uint8Array<ArrayBuffer>, 'model/stl'));
$('dl-report').addEventListener('click', () => last && save('report.json', reportJson(last.report), 'application/json'));
$('dl-csv').addEventListener('click', () => last && save('report.csv', reportCsvText(last.report), 'text/csv'));

// ---- inspector ---------------------------------------------------------------------
const inspector = new Inspector({
  segment: (grey, width, height, name, threshold) => pool.run<{ silhouette: SilhouetteMeta; mask: Uint8Array }>({ type: 'segment', grey, width, height, name, threshold }),
  slice: async (iy) => (await jobWorker.request<{ slice: Float32Array }>({ type: 'slice', iy })).slice,
  grey: async (i) => {
    if (!last || !lastInputs) throw new Error('no build yet');
    const r = await pool.run<{ prepared: Prepared }>({ type: 'prepare', photo: lastInputs.files[i], name: lastNames[i], plan: last.plan, threshold: lastInputs.threshold, keepGrey: true });
    if (!r.prepared.grey) throw new Error('no grey image');
    return r.prepared.grey;
  },
  useThreshold: (value) => {
    form = { ...readForm(), threshold: 'fixed', thresholdValue: String(value) };
    writeForm();
    saveForm();
    ($('more-settings') as HTMLDetailsElement).open = true;
    void build();
  },
});

// ---- edition, offline, updates ------------------------------------------------------
$('edition').textContent = edition === 'single' ? 'One-file edition: runs from this file, no installation, no network.' : 'Works offline after the first visit.';
if (edition === 'single') {
  $('load-sample').hidden = true;
} else {
  $('single-link').hidden = false;
}
if (edition === 'hosted' && import.meta.env.PROD && 'serviceWorker' in navigator && location.protocol !== 'file:') {
  let reloading = false;
  navigator.serviceWorker.addEventListener('controllerchange', () => {
    if (reloading) location.reload();
  });
  navigator.serviceWorker
    .register('./sw.js')
    .then((reg) => {
      const offer = (w: ServiceWorker | null) => {
        if (!w || !navigator.serviceWorker.controller) return;
        $('update').hidden = false;
        $('update-now').onclick = () => {
          reloading = true;
          w.postMessage('skip-waiting');
        };
      };
      const track = (w: ServiceWorker | null) =>
        w?.addEventListener('statechange', () => {
          if (w.state === 'installed') offer(w);
        });
      offer(reg.waiting);
      track(reg.installing);
      reg.addEventListener('updatefound', () => track(reg.installing));
      // Look for a new version now and then while the page stays open.
      setInterval(() => void reg.update().catch(() => {}), 60 * 60 * 1000);
    })
    .catch(() => {});
}

// Tests and curious users: the app's state, read-only.
Object.assign(globalThis, {
  tomolimb: {
    get report() {
      return last?.report ?? null;
    },
    get names() {
      return lastNames;
    },
    crashWorker: () => pool.run({ type: 'crash' }),
    version: __APP_VERSION__,
  },
});
void mainCore.catch((e) => setStatus('error', `The app could not start its calculation core (${(e as Error).message}). Try another up-to-date browser.`));
