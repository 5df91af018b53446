// The reconstruction as the command line and the app run it: probe every
// photo's headers, choose the working resolution, decode and segment the
// photos (in parallel, in workers when given a pool), then reconstruct,
// mesh and measure in the core.
import { loadWasm } from './wasm.js';
import { fromCore, TomolimbError } from './errors.js';
import { reportCsv } from './report.js';
import type { DecodePlan, PhotoInfo, PhotoInput, Prepared, Report, Settings } from './types.js';

/** Decodes and segments photos; the app and the command line give pools. */
export interface PhotoProcessor {
  prepare(photo: PhotoInput, plan: DecodePlan, threshold: string, keepGrey: boolean): Promise<Prepared>;
  /** How many photos it works on at once. */
  readonly concurrency: number;
}

export type Stage = 'read' | 'prepare' | 'reconstruct';
export interface Progress {
  stage: Stage;
  done: number;
  total: number;
}

export interface ReconstructOptions {
  processor?: PhotoProcessor;
  onProgress?: (p: Progress) => void;
  signal?: AbortSignal;
  /** Keep each photo's working grey image in the result (app previews). */
  keepGrey?: boolean;
  /** Runs the final stage (default: here, in this realm's core). */
  finish?: (job: FinishJob) => Promise<FinishResult>;
}

export interface FinishJob {
  prepared: Prepared[];
  info: PhotoInfo;
  plan: DecodePlan;
  settings: Settings;
}

export interface FinishResult {
  report: Report;
  stl: Uint8Array;
  positions: Float32Array;
  indices: Uint32Array;
  outlines: [number, number][][];
}

export interface Result extends FinishResult {
  csv: string;
  prepared: Prepared[];
  plan: DecodePlan;
}

/** Decode and segment in this realm (no workers). */
export async function localProcessor(): Promise<PhotoProcessor> {
  const core = await loadWasm();
  return {
    concurrency: 1,
    async prepare(photo, plan, threshold, keepGrey) {
      const bytes = await photo.load();
      const name = photo.name;
      const t0 = performance.now();
      let p;
      try {
        p = core.preparePhoto(bytes, name, JSON.stringify(plan), threshold, keepGrey);
      } catch (e) {
        throw fromCore(e);
      }
      try {
        const meta = JSON.parse(p.metaJson());
        return { info: meta.info, silhouette: meta.silhouette, mask: p.mask(), sdf: p.sdf(), grey: keepGrey ? p.grey() ?? undefined : undefined, ms: { decode_segment: performance.now() - t0 } };
      } finally {
        p.free();
      }
    },
  };
}

/** The final stage in this realm: silhouettes to mesh, report and STL. */
export async function finishLocal(job: FinishJob): Promise<FinishResult> {
  const core = await loadWasm();
  const j = new core.Job();
  try {
    for (const p of job.prepared) {
      j.addSilhouette(JSON.stringify(p.silhouette), p.mask, p.sdf);
    }
    const rec = j.reconstruct(JSON.stringify(job.info), JSON.stringify(job.plan), JSON.stringify(job.settings));
    try {
      return {
        report: JSON.parse(rec.reportJson()) as Report,
        stl: rec.stl(),
        positions: rec.positions(),
        indices: rec.indices(),
        outlines: JSON.parse(rec.outlinesJson()),
      };
    } finally {
      rec.free();
    }
  } catch (e) {
    throw fromCore(e);
  } finally {
    j.free();
  }
}

function checkAborted(signal?: AbortSignal) {
  if (signal?.aborted) throw new TomolimbError('cancelled', 'cancelled');
}

const MIN_PHOTOS = 8;

/** Photos in, measured model out. */
export async function reconstruct(photos: PhotoInput[], settings: Settings = {}, opts: ReconstructOptions = {}): Promise<Result> {
  const core = await loadWasm();
  const progress = opts.onProgress ?? (() => {});
  const timings: Record<string, number> = {};
  if (photos.length === 0) throw new TomolimbError('input', 'no photos were given');
  if (photos.length < MIN_PHOTOS) {
    throw new TomolimbError('input', `only ${photos.length} photos were given; tomolimb needs at least ${MIN_PHOTOS} views of a full turn (36 at 10 degree steps is best)`);
  }
  // Settings errors first, before any work.
  let t = performance.now();
  // Headers of every photo: sizes must agree before anything is decoded.
  const infos: PhotoInfo[] = [];
  for (let i = 0; i < photos.length; i++) {
    checkAborted(opts.signal);
    const bytes = await photos[i].load();
    try {
      infos.push(JSON.parse(core.probePhoto(bytes, photos[i].name)));
    } catch (e) {
      throw fromCore(e);
    }
    const a = infos[0];
    const b = infos[i];
    if (a.width !== b.width || a.height !== b.height) {
      throw new TomolimbError('input', `${photos[i].name}: is ${b.width} x ${b.height} pixels, unlike the first photo ${photos[0].name} (${a.width} x ${a.height}); all photos must be the same size and orientation`);
    }
    progress({ stage: 'read', done: i + 1, total: photos.length });
  }
  const info = infos[0];
  let plan: DecodePlan;
  try {
    plan = JSON.parse(core.planDecode(JSON.stringify(info), JSON.stringify(settings)));
  } catch (e) {
    throw fromCore(e);
  }
  timings.read = performance.now() - t;

  // Decode and segment, a few at a time, keeping photo order.
  t = performance.now();
  const processor = opts.processor ?? (await localProcessor());
  const threshold = settings.threshold ?? 'auto';
  const prepared: Prepared[] = new Array(photos.length);
  let next = 0;
  let done = 0;
  const lane = async () => {
    while (next < photos.length) {
      const i = next++;
      checkAborted(opts.signal);
      prepared[i] = await processor.prepare(photos[i], plan, threshold, !!opts.keepGrey);
      done++;
      progress({ stage: 'prepare', done, total: photos.length });
    }
  };
  await Promise.all(Array.from({ length: Math.max(1, Math.min(processor.concurrency, photos.length)) }, lane));
  timings.decode_segment = performance.now() - t;
  timings.decode_segment_cpu = prepared.reduce((s, p) => s + p.ms.decode_segment, 0);
  checkAborted(opts.signal);

  t = performance.now();
  progress({ stage: 'reconstruct', done: 0, total: 1 });
  const finish = opts.finish ?? finishLocal;
  const out = await finish({ prepared, info, plan, settings });
  progress({ stage: 'reconstruct', done: 1, total: 1 });
  timings.reconstruct_total = performance.now() - t;
  out.report.timings_ms = { ...timings, ...out.report.timings_ms };
  return { ...out, csv: reportCsv(out.report), prepared, plan };
}
