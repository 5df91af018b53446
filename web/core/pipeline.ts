// The reconstruction as the command line and the app run it: check the
// photo count and settings, probe every photo's headers, choose the working
// resolution, decode and segment the photos (in parallel, in workers when
// given a pool), then reconstruct, mesh and measure. Every step is one of
// the core's operations (operations.ts), run here or by the given runners.
import { localCore } from './core.js';
import { TomolimbError } from './errors.js';
import { localRunner, type Runner, type TurntableData } from './operations.js';
import { release } from './release.js';
import { reportCsv } from './report.js';
import type { DecodePlan, LearnedBackground, Model, PhotoFlag, PhotoInfo, PhotoInput, Prepared, SegmentMark, Settings, Thumbnail } from './types.js';


export type Stage = 'read' | 'prepare' | 'reconstruct';
export interface Progress {
  stage: Stage;
  done: number;
  total: number;
}

export interface ReconstructOptions {
  /** Decodes and segments the photos (the app's and the command line's worker pools). Default: here. */
  photos?: Runner;
  /** Builds the model (the app's model worker, which keeps it for slices). Default: here. */
  model?: Runner;
  /** Keep the reconstruction in the model runner for `slice`. */
  keepModel?: boolean;
  onProgress?: (p: Progress) => void;
  signal?: AbortSignal;
  /** Keep each photo's working grey image in the result (app previews). */
  keepGrey?: boolean;
  /** Keep the working grey image of this one photo (see SegmentOptions). */
  greyOf?: number;
  /** The user's corrections of the outline (the inspector's marks): they go with the learned background. */
  marks?: SegmentMark[];
  /** Each photo's colour thumbnail from the first pass, as it comes (see SegmentOptions). */
  onThumbnail?: (index: number, thumb: Thumbnail) => void;
  /**
   * Photos decoded and segmented before (the app's photo check): asked for
   * once the plan is known, used when made at the same plan, threshold and
   * photo order (their distance maps then move to the model runner).
   */
  segmented?: (plan: DecodePlan, threshold: string, names: string[]) => Promise<Segmented | undefined>;
}

export interface Result extends Model {
  csv: string;
  prepared: Prepared[];
  plan: DecodePlan;
  /** The background learned from the photos (unless a threshold was given). */
  background?: LearnedBackground;
  /** The photos were decoded and segmented before the build (`options.segmented`). */
  segmentedEarlier: boolean;
}

/** Luma at or below which a frame's border is a dark cloth (as the core's background learner, DARK_LUMA). */
const DARK_BORDER_LUMA = 45;
/** The share of the frame's width and height that makes its border. */
const BORDER = 0.06;

/**
 * Whether the photos' border is dark: a black cloth behind the model, where
 * the first, grey pass is the segmentation. A model that looks the same from
 * every side (a cylinder, a phantom) gives the learner nothing that moves, so
 * learning from the photos cannot find it; on a dark cloth the grey pass can.
 */
export function darkBorder(thumbs: Thumbnail[]): boolean {
  // A histogram, not a sort: this runs on the main thread between stages.
  const hist = new Uint32Array(256);
  let total = 0;
  for (const t of thumbs) {
    const bx = Math.max(1, Math.round(BORDER * t.width));
    const by = Math.max(1, Math.round(BORDER * t.height));
    for (let y = 0; y < t.height; y++) {
      const band = y < by || y >= t.height - by;
      for (let x = 0; x < t.width; x++) {
        if (!band && x >= bx && x < t.width - bx) {
          x = t.width - bx - 1;
          continue;
        }
        const i = (y * t.width + x) * 3;
        hist[Math.min(255, Math.round(0.299 * t.data[i] + 0.587 * t.data[i + 1] + 0.114 * t.data[i + 2]))]++;
        total++;
      }
    }
  }
  if (!total) return false;
  // Half the border: a model cut by the frame (an error the grey pass
  // names) can cover much of its sides. Only a failure of the learned
  // background turns to the grey pass, so a dark wall taken for a cloth
  // changes no more than which error is shown.
  let seen = 0;
  for (let v = 0; v < 256; v++) {
    seen += hist[v];
    if (seen > total * 0.5) return v <= DARK_BORDER_LUMA;
  }
  return false;
}

function checkAborted(signal?: AbortSignal) {
  if (signal?.aborted) throw new TomolimbError('cancelled', 'cancelled');
}

/** The photos decoded and segmented for a plan: what the reconstruction takes, and the photo check's flags. */
export interface Segmented {
  plan: DecodePlan;
  threshold: string;
  names: string[];
  prepared: Prepared[];
  turntable?: TurntableData;
  background?: LearnedBackground;
  /** recon's photo check over the photos' measures. */
  photoCheck: PhotoFlag[];
  timings: Record<string, number>;
  /** Decode and segment time summed over the photos. */
  cpuMs: number;
}

function sameSegmentation(s: Segmented, plan: DecodePlan, threshold: string, names: string[]): boolean {
  return s.threshold === threshold && s.plan.factor === plan.factor && (s.plan.exact_width ?? null) === (plan.exact_width ?? null) && s.names.length === names.length && s.names.every((n, i) => n === names[i]);
}

export interface SegmentOptions {
  photos?: Runner;
  model?: Runner;
  onProgress?: (p: Progress) => void;
  signal?: AbortSignal;
  keepGrey?: boolean;
  /**
   * Keep the working grey image of this one photo: the one the app's
   * inspector shows first, so that showing it needs no second decoding
   * (and no photo worker) once the model is built.
   */
  greyOf?: number;
  /** The user's corrections of the outline, painted on each photo's difference from the learned background. */
  marks?: SegmentMark[];
  /**
   * Each photo's colour thumbnail from the first pass, as it comes (the
   * app's photo list draws it, rather than decoding the whole photo again).
   * Its pixels are freed when the stage ends: read them during the call.
   */
  onThumbnail?: (index: number, thumb: Thumbnail) => void;
}

/**
 * Decode and segment every photo at `plan`, in photo order, and check them
 * (recon's photo check): the stages before the reconstruction, which the
 * app also runs as soon as the photos are dropped.
 */
export async function segmentPhotos(photos: PhotoInput[], plan: DecodePlan, threshold: string, opts: SegmentOptions = {}): Promise<Segmented> {
  const here = localRunner(await localCore());
  const progress = opts.onProgress ?? (() => {});
  const timings: Record<string, number> = {};
  let t: number;
  // Decode and segment, a few at a time, keeping photo order. The first
  // pass segments as against a dark background and keeps a thumbnail of
  // each photo; unless the background then proves dark and plain, a
  // second pass segments every photo against the background learned from
  // all the thumbnails.
  t = performance.now();
  const runner = opts.photos ?? here;
  // The first failure ends the stage: no lane takes another photo or
  // reports progress after it (the caller stops the work in flight).
  const lanes = async <T>(stage: Stage, work: (i: number) => Promise<T>): Promise<T[]> => {
    const out: T[] = new Array(photos.length);
    let next = 0;
    let done = 0;
    let failed = false;
    const lane = async () => {
      while (next < photos.length && !failed) {
        const i = next++;
        checkAborted(opts.signal);
        try {
          out[i] = await work(i);
        } catch (e) {
          failed = true;
          throw e;
        }
        if (failed || opts.signal?.aborted) return;
        done++;
        progress({ stage, done, total: photos.length });
      }
    };
    await Promise.all(Array.from({ length: Math.max(1, Math.min(runner.concurrency, photos.length)) }, lane));
    return out;
  };
  const source = async (i: number) => photos[i].source ?? (await photos[i].load());
  const keepGrey = (i: number) => !!opts.keepGrey || i === opts.greyOf;
  const first = await lanes('prepare', async (i) => {
    const r = await runner.call('prepare', { photo: await source(i), name: photos[i].name, plan, threshold, keepGrey: keepGrey(i) }, photos[i].name);
    if (!opts.signal?.aborted) opts.onThumbnail?.(i, r.thumb);
    return r;
  });
  timings.decode_segment = performance.now() - t;
  timings.decode_segment_cpu = first.reduce((s, p) => s + p.ms.decode_segment, 0);
  checkAborted(opts.signal);
  let prepared: Prepared[];
  let turntable: TurntableData | undefined;
  // A threshold other than the default is the thesis's grey method: no learning.
  const learn = threshold === 'auto';
  let background: LearnedBackground | undefined;
  // On a dark cloth the grey pass stands when learning cannot: a model the
  // same from every side is static, and the learner would take it for the
  // background.
  const dark = () => learn && darkBorder(first.map((f) => f.thumb));
  const firstPass = () => {
    // The photos as the first pass segmented them; the first failure is the error.
    const failed = first.find((f) => !f.prepared);
    if (failed?.error) throw TomolimbError.fromWire(failed.error);
    return first.map((f) => f.prepared!);
  };
  if (learn) {
    t = performance.now();
    try {
      background = await (opts.model ?? here).call('learnBackground', { thumbs: first.map((f) => f.thumb), factor: first[0].thumb.factor, names: photos.map((p) => p.name) });
    } catch (e) {
      if (opts.signal?.aborted || !dark()) throw e;
      background = undefined;
    }
    timings.learn_background = performance.now() - t;
  }
  if (!background || background.meta.dark) {
    prepared = firstPass();
  } else {
    t = performance.now();
    if (opts.marks?.length) background.meta.marks = opts.marks;
    const bg = background;
    try {
      prepared = await lanes('prepare', async (i) =>
        runner.call('prepareOn', { photo: await source(i), name: photos[i].name, plan, keepGrey: keepGrey(i), background: bg, view: i }, photos[i].name),
      );
      timings.decode_segment_cpu += prepared.reduce((s, p) => s + p.ms.decode_segment, 0);
      if (bg.edges) turntable = { edges: bg.edges, points: prepared.map((p) => p.discPoints ?? new Float64Array(0)) };
    } catch (e) {
      // Against a dark cloth where every photo's grey pass found the model,
      // a background that lost it in some photo was learned wrong.
      if (opts.signal?.aborted || !first.every((f) => f.prepared) || !(e instanceof TomolimbError) || e.kind !== 'input' || !dark()) throw e;
      prepared = firstPass();
      background = undefined;
    }
    timings.segment_on_background = performance.now() - t;
  }
  checkAborted(opts.signal);

  // The photos are done with: the thumbnails (the learner had its copy)
  // and the first pass's silhouettes where the second pass replaced them
  // go now, and the photo runner may let go of what its workers hold (a
  // worker's WebAssembly memory keeps the size of its largest photo) while
  // the model is built.
  const kept = new Set(prepared);
  for (const f of first) {
    release(f.thumb.data);
    if (f.prepared && !kept.has(f.prepared)) for (const a of [f.prepared.mask, f.prepared.sdf, f.prepared.grey, f.prepared.discPoints]) release(a);
  }
  runner.rest?.();
  // The check judges the photos as segmented for the model: the second
  // pass where there was one. A photo the model was not found in has no
  // measures (its error is the build's).
  const photoCheck = await here.call('checkPhotos', { measures: prepared.map((p) => p.measures) });
  return { plan, threshold, names: photos.map((p) => p.name), prepared, turntable, background, photoCheck, timings, cpuMs: timings.decode_segment_cpu };
}

/** Longest side of the working image when the set-up does not give a plan (recon's plan_decode without a distance). */
const CHECK_SIDE_PX = 1600;

/**
 * The working resolution for checking photos before the camera set-up is
 * known: recon's plan_decode without a distance (the longer side to about
 * 1600 px). With the set-up typed, the build's own plan is used instead,
 * so that the build can take the checked photos as they are.
 */
export function checkPlan(info: PhotoInfo): DecodePlan {
  return { factor: Math.max(1, Math.ceil(Math.max(info.width, info.height) / CHECK_SIDE_PX)), exact_width: null };
}

/**
 * The photo check alone (the command line's `check`): every photo's
 * headers, then each decoded and segmented at the build's plan for these
 * settings (or the check's own when they do not give one), judged together.
 * Photos of different sizes cannot be segmented as one set: each is then
 * measured alone, to name the odd ones.
 */
export async function checkPhotoSet(photos: PhotoInput[], settings: Settings = {}, opts: SegmentOptions = {}): Promise<PhotoFlag[]> {
  const here = localRunner(await localCore());
  const runner = opts.photos ?? here;
  const infos: PhotoInfo[] = [];
  for (const p of photos) {
    checkAborted(opts.signal);
    infos.push(await here.call('probe', { photo: await p.load(), name: p.name }));
  }
  if (!infos.length) return [];
  let plan: DecodePlan;
  try {
    plan = await here.call('plan', { info: infos[0], settings });
  } catch {
    plan = checkPlan(infos[0]);
  }
  const threshold = settings.threshold ?? 'auto';
  if (infos.every((i) => i.width === infos[0].width && i.height === infos[0].height)) {
    return (await segmentPhotos(photos, plan, threshold, opts)).photoCheck;
  }
  const measures = await Promise.all(
    photos.map(async (p) => (await runner.call('prepare', { photo: p.source ?? (await p.load()), name: p.name, plan, threshold, keepGrey: false }, p.name)).prepared?.measures ?? null),
  );
  return here.call('checkPhotos', { measures });
}

/** Photos in, measured model out. */
export async function reconstruct(photos: PhotoInput[], settings: Settings = {}, opts: ReconstructOptions = {}): Promise<Result> {
  const here = localRunner(await localCore());
  const progress = opts.onProgress ?? (() => {});
  const timings: Record<string, number> = {};
  // The photo count and the settings first, before any work.
  await here.call('check', { settings, photoCount: photos.length });

  // Headers of every photo: sizes must agree before anything is decoded.
  let t = performance.now();
  const infos: PhotoInfo[] = [];
  for (const [i, photo] of photos.entries()) {
    checkAborted(opts.signal);
    const first = i > 0 ? { name: photos[0].name, info: infos[0] } : undefined;
    // From the file where there is one: the core reads it and frees the bytes once read.
    infos.push(await here.call('probe', { photo: photo.source ?? (await photo.load()), name: photo.name, first }));
    progress({ stage: 'read', done: i + 1, total: photos.length });
  }
  const info = infos[0];
  const plan = await here.call('plan', { info, settings });
  timings.read = performance.now() - t;
  checkAborted(opts.signal);

  // The photos decoded and segmented already (the app's photo check, when
  // it was made at this plan), or now.
  const threshold = settings.threshold ?? 'auto';
  const names = photos.map((p) => p.name);
  const earlier = await opts.segmented?.(plan, threshold, names);
  // The user's marks change the segmentation: the photos are segmented again with them.
  const seg = earlier && !opts.marks?.length && sameSegmentation(earlier, plan, threshold, names) ? earlier : await segmentPhotos(photos, plan, threshold, opts);
  // Decoded earlier (while the user typed): nothing more to do for this
  // stage; its timings are those of that work, under the same names.
  if (seg === earlier) progress({ stage: 'prepare', done: photos.length, total: photos.length });
  Object.assign(timings, seg.timings);
  const { prepared, turntable, background, photoCheck } = seg;
  checkAborted(opts.signal);

  t = performance.now();
  progress({ stage: 'reconstruct', done: 0, total: 1 });
  const silhouettes = prepared.map((p) => ({ silhouette: p.silhouette, mask: p.mask, sdf: p.sdf }));
  // The turntable's points move to the model's worker: keep a copy for the result.
  const tt = turntable && { edges: turntable.edges, points: turntable.points.map((p) => p.slice()) };
  const out = await (opts.model ?? here).call('reconstruct', { silhouettes, turntable: tt, info, plan, settings, keep: opts.keepModel, photoCheck });
  progress({ stage: 'reconstruct', done: 1, total: 1 });
  timings.reconstruct_total = performance.now() - t;
  out.report.timings_ms = { ...timings, ...out.report.timings_ms };
  return { ...out, csv: reportCsv(out.report), prepared, plan, background, segmentedEarlier: seg === earlier };
}
