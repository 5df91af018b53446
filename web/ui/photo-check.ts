// The photo check on the page: as soon as a set is taken, every photo is
// read, decoded and segmented in the photo workers (the build's own first
// stages, web/core/pipeline.ts segmentPhotos) and recon's photo check flags
// what to retake, beside each photo. The build takes the checked photos as
// they are when its decode plan is the check's (the camera set-up was typed
// or kept from last time), so checking costs the build nothing; else the
// check is stopped and the build segments again. The flags of the last
// build (report.photo_check) replace the check's once it is done.
import { checkPlan, segmentPhotos, type Segmented } from '../core/pipeline.js';
import { TomolimbError } from '../core/errors.js';
import type { DecodePlan, PhotoFlag, PhotoInfo, PhotoInput, Settings, Thumbnail } from '../core/types.js';
import { flagsByPhoto, summaryText } from '../app/photo-check.js';
import { onLanguageChange, t } from '../i18n/index.js';
import type { Cores } from './cores.js';
import type { PhotoListView } from './photo-list.js';
import { $ } from './dom.js';

export interface PhotoCheckDeps {
  cores: Cores;
  photos: PhotoListView;
  /** The form's settings as typed, without showing its errors (null when there are none usable). */
  settings(): Promise<Settings | null>;
  /** The photo the inspector shows first after a build (its grey image is kept for it). */
  shownPhoto?(): number;
}

type State = 'idle' | 'running' | 'done' | 'error';

export class PhotoCheckView {
  private abort: AbortController | null = null;
  /** The check in flight or done, for the set it was made on. */
  private job: { names: string[]; plan: DecodePlan; threshold: string; result: Promise<Segmented | undefined> } | null = null;
  /** Each photo's measures by name, so a new order is judged without decoding again. */
  private measures = new Map<string, Segmented['prepared'][number]['measures']>();
  private flags: PhotoFlag[] = [];
  private state: State = 'idle';
  private error = '';
  private progress = { done: 0, total: 0 };

  constructor(private deps: PhotoCheckDeps) {
    onLanguageChange(() => {
      this.render();
      // The flags' words (the list keeps the flags, and draws their text).
      this.deps.photos.render();
    });
  }

  /** A check is in flight. */
  get running(): boolean {
    return this.abort !== null;
  }

  /** Check the set now in the list (a new drop). */
  async run(): Promise<void> {
    this.stop();
    this.measures.clear();
    this.flags = [];
    const items = this.deps.photos.list.items;
    if (!items.length) return this.setState('idle');
    const abort = new AbortController();
    this.abort = abort;
    const names = items.map((p) => p.name);
    const ids = items.map((p) => p.id);
    // The list's thumbnails from the photos as the workers decode them.
    const thumbnail = (i: number, thumb: Thumbnail) => {
      if (!abort.signal.aborted) this.deps.photos.drawThumbnail(ids[i], thumb);
    };
    const inputs: PhotoInput[] = items.map((p) => ({ name: p.name, source: p.file, load: async () => new Uint8Array(await p.file.arrayBuffer()) }));
    this.progress = { done: 0, total: items.length };
    this.setState('running');
    const { photos, model } = this.deps.cores;
    let resolve!: (s: Segmented | undefined) => void;
    const result = new Promise<Segmented | undefined>((r) => (resolve = r));
    try {
      // Headers in the workers (the page never reads the photos' bytes).
      const infos: PhotoInfo[] = await Promise.all(items.map((p) => photos.call('probe', { photo: p.file, name: p.name }, p.name)));
      if (abort.signal.aborted) return resolve(undefined);
      // The set-up as typed so far (a field not yet valid is left out of the plan).
      const settings = (await this.deps.settings().catch(() => null)) ?? {};
      const threshold = settings.threshold ?? 'auto';
      const plan = await this.plan(infos[0], settings);
      if (infos.some((i) => i.width !== infos[0].width || i.height !== infos[0].height)) {
        // Photos of other sizes cannot be built together (the build says
        // so): the check measures each photo alone, to name the odd ones.
        const flags = await this.alone(inputs, plan, threshold, abort.signal, thumbnail);
        if (abort.signal.aborted) return resolve(undefined);
        this.flags = flags;
        this.setState('done');
        return resolve(undefined);
      }
      this.job = { names, plan, threshold, result };
      const seg = await segmentPhotos(inputs, plan, threshold, {
        photos,
        model,
        signal: abort.signal,
        greyOf: Math.min(this.deps.shownPhoto?.() ?? 0, items.length - 1),
        onThumbnail: thumbnail,
        onProgress: (p) => {
          if (abort.signal.aborted) return;
          this.progress = { done: p.done, total: p.total };
          this.render();
        },
      });
      if (abort.signal.aborted) return resolve(undefined);
      seg.prepared.forEach((p, i) => this.measures.set(names[i], p.measures));
      this.flags = seg.photoCheck;
      this.setState('done');
      resolve(seg);
    } catch (e) {
      resolve(undefined);
      // Stopped (a new drop, the build, a cancel): nothing to say.
      if (abort.signal.aborted || (e instanceof TomolimbError && e.kind === 'cancelled')) return this.setState('idle');
      this.error = e instanceof TomolimbError ? e.message : String((e as Error)?.message ?? e);
      this.setState('error');
    } finally {
      if (this.abort === abort) this.abort = null;
    }
  }

  /** Each photo's first pass on its own, and the check over them. */
  private async alone(inputs: PhotoInput[], plan: DecodePlan, threshold: string, signal: AbortSignal, thumbnail: (i: number, thumb: Thumbnail) => void): Promise<PhotoFlag[]> {
    const { photos } = this.deps.cores;
    let done = 0;
    const measures = await Promise.all(
      inputs.map(async (p, i) => {
        const first = await photos.call('prepare', { photo: p.source!, name: p.name, plan, threshold, keepGrey: false }, p.name);
        thumbnail(i, first.thumb);
        if (!signal.aborted) {
          this.progress = { done: ++done, total: inputs.length };
          this.render();
        }
        return first.prepared?.measures ?? null;
      }),
    );
    if (signal.aborted) return [];
    return (await this.deps.cores.page).checkPhotos({ measures });
  }

  /** The build's plan when the set-up gives one, else the check's own. */
  private async plan(info: PhotoInfo, settings: Settings): Promise<DecodePlan> {
    try {
      return await (await this.deps.cores.page).plan({ info, settings });
    } catch {
      return checkPlan(info);
    }
  }

  /**
   * For the build (pipeline's `segmented`): the checked photos when the
   * check was made at this plan on this set (waiting for it if it is still
   * running), handed over once (their distance maps move to the model);
   * otherwise the check is stopped and the build segments again.
   */
  readonly forBuild = async (plan: DecodePlan, threshold: string, names: string[]): Promise<Segmented | undefined> => {
    const job = this.job;
    const same = job && job.threshold === threshold && job.plan.factor === plan.factor && job.plan.exact_width === (plan.exact_width ?? null) && job.names.join('\n') === names.join('\n');
    if (!same) {
      this.stop();
      return undefined;
    }
    this.job = null;
    return job.result;
  };

  /** The flags of a finished build, for its set (they are the check's, measured at the build's plan). */
  showBuilt(flags: PhotoFlag[]) {
    this.stop();
    this.flags = flags;
    this.setState('done');
  }

  /** The list's order changed: judge the same measures in the new order (the core's check, on the page). */
  async reorder(): Promise<void> {
    if (this.state !== 'done' || !this.measures.size) return;
    const names = this.deps.photos.list.items.map((p) => p.name);
    if (!names.every((n) => this.measures.has(n))) return;
    try {
      this.flags = (await this.deps.cores.page).checkPhotos({ measures: names.map((n) => this.measures.get(n) ?? null) });
    } catch {
      return;
    }
    this.render();
  }

  /** Stop a check in flight (its workers are stopped: the only way to stop a WebAssembly call). */
  stop() {
    const abort = this.abort;
    if (!abort) return;
    this.abort = null;
    abort.abort();
    this.job = null;
    const { photos, model } = this.deps.cores;
    photos.cancelAll();
    if (model.busy) model.terminate();
    this.setState('idle');
  }

  private setState(s: State) {
    this.state = s;
    this.render();
  }

  private render() {
    const el = $('photo-check');
    el.dataset.state = this.state;
    el.hidden = this.state === 'idle';
    // A screen reader hears the result, not every photo counted on the way.
    el.setAttribute('aria-busy', String(this.state === 'running'));
    el.classList.toggle('has-flags', this.state === 'done' && this.flags.length > 0);
    el.textContent =
      this.state === 'running'
        ? this.progress.done
          ? t('photo_check.checking_progress', { done: this.progress.done, total: this.progress.total })
          : t('photo_check.checking')
        : this.state === 'done'
          ? summaryText(this.flags)
          : this.state === 'error'
            ? t('photo_check.failed', { reason: this.error })
            : '';
    this.deps.photos.setFlags(this.state === 'done' ? flagsByPhoto(this.flags) : new Map());
  }
}
