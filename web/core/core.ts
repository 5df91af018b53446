// The core's operations (operations.ts), implemented once against the
// WebAssembly bindings. Every thread that runs the core runs this: the
// app's workers, the command line's workers, and the library in-process.
import { loadWasm, type Bindings } from './wasm.js';
import { fromCore, TomolimbError } from './errors.js';
import { release } from './release.js';
import type { CoreOps } from './operations.js';
import type { PhotoInfo, PhotoSource, Prepared } from './types.js';
import type { PreparedPhoto, Reconstruction } from '../../wasm-core/pkg/tomolimb_bindings.js';

/** Run a call into the core, turning what it throws into a TomolimbError. */
function guard<T>(f: () => T): T {
  try {
    return f();
  } catch (e) {
    throw fromCore(e);
  }
}

/** A photo's bytes from wherever it is. */
export async function readPhoto(photo: PhotoSource, name: string): Promise<Uint8Array> {
  if (photo instanceof Uint8Array) return photo;
  try {
    if ('path' in photo) {
      const { readFile } = await import('node:fs/promises');
      return new Uint8Array(await readFile(photo.path));
    }
    return new Uint8Array(await photo.arrayBuffer());
  } catch (e) {
    throw new TomolimbError('input', `cannot be read (${(e as Error).message})`, { photo: name, key: 'error.photo_unreadable', values: { detail: (e as Error).message } });
  }
}

/** Per-vertex normals (area-weighted), for the 3D view. */
export function vertexNormals(pos: Float32Array, idx: Uint32Array): Float32Array {
  const n = new Float32Array(pos.length);
  for (let t = 0; t < idx.length; t += 3) {
    const a = idx[t] * 3, b = idx[t + 1] * 3, c = idx[t + 2] * 3;
    const ux = pos[b] - pos[a], uy = pos[b + 1] - pos[a + 1], uz = pos[b + 2] - pos[a + 2];
    const vx = pos[c] - pos[a], vy = pos[c + 1] - pos[a + 1], vz = pos[c + 2] - pos[a + 2];
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    for (const k of [a, b, c]) {
      n[k] += nx;
      n[k + 1] += ny;
      n[k + 2] += nz;
    }
  }
  for (let i = 0; i < n.length; i += 3) {
    const l = Math.hypot(n[i], n[i + 1], n[i + 2]) || 1;
    n[i] /= l;
    n[i + 1] /= l;
    n[i + 2] /= l;
  }
  return n;
}

/** The silhouette of a prepared photo, as plain values. */
function takePrepared(p: PreparedPhoto, info: PhotoInfo, keepGrey: boolean, ms: { decode_segment: number }): Prepared {
  const discPoints = p.discPoints();
  return {
    info,
    silhouette: p.silhouette(),
    mask: p.mask(),
    sdf: p.sdf(),
    grey: keepGrey ? (p.grey() ?? undefined) : undefined,
    discPoints: discPoints ?? undefined,
    measures: p.measures(),
    ms,
  };
}

export interface CoreOptions {
  /**
   * The arguments are this core's own (they came by message, into a
   * worker): their buffers are freed as soon as the core has copied them
   * (release.ts), not when the call ends. In-process, the caller's arrays
   * are left alone; only what the core read itself (a photo's bytes from a
   * file) is freed.
   */
  ownsArguments?: boolean;
}

export function createCore(b: Bindings, options: CoreOptions = {}): CoreOps {
  // The last reconstruction, when kept for its slices.
  let kept: Reconstruction | null = null;
  const own = !!options.ownsArguments;
  /** Free an argument's buffer once the core holds its copy, when the argument is this core's. */
  const done = (a: ArrayBufferView | null | undefined) => {
    if (own) release(a);
  };
  /** A photo's bytes, once in the core: read here from a file (ours), or given (ours in a worker). */
  const photoDone = (photo: PhotoSource, bytes: Uint8Array) => {
    if (own || bytes !== photo) release(bytes);
  };
  return {
    check: ({ settings, photoCount }) =>
      guard(() => {
        if (photoCount !== undefined) b.checkPhotoCount(photoCount);
        b.checkSettings(settings);
      }),

    async probe({ photo, name, first }) {
      const bytes = await readPhoto(photo, name);
      return guard(() => {
        const info = b.probePhoto(bytes, name);
        photoDone(photo, bytes);
        if (first) b.checkSameSize(first.name, first.info, name, info);
        return info;
      });
    },

    plan: ({ info, settings }) => guard(() => b.planDecode(info, settings)),

    checkPhotos: ({ measures }) => guard(() => b.checkPhotos(measures)),

    exifFocalPx: ({ info }) => guard(() => b.exifFocalPx(info) ?? null),

    async prepare({ photo, name, plan, threshold, keepGrey }) {
      const bytes = await readPhoto(photo, name);
      const t0 = performance.now();
      const p = guard(() => b.preparePhoto(bytes, name, plan, threshold, keepGrey));
      photoDone(photo, bytes);
      try {
        return guard(() => {
          const info = p.info();
          const error = p.error();
          const ms = { decode_segment: performance.now() - t0 };
          const thumb = { data: p.thumbnail() ?? new Uint8Array(0), width: p.thumbnailWidth(), height: p.thumbnailHeight(), factor: p.thumbnailFactor() };
          if (error) return { info, error: fromCore(error).toWire(), thumb, ms };
          return { info, prepared: takePrepared(p, info, keepGrey, ms), thumb, ms };
        });
      } finally {
        p.free();
      }
    },

    learnBackground: ({ thumbs, factor, names }) =>
      guard(() => {
        const { width, height } = thumbs[0];
        const all = new Uint8Array(width * height * 3 * thumbs.length);
        thumbs.forEach((t, i) => {
          all.set(t.data, i * width * height * 3);
          done(t.data);
        });
        const bg = b.learnBackground(all, width, height, factor, names);
        release(all);
        try {
          return { meta: bg.meta(), rgb: bg.rgb(), model: bg.model(), edges: bg.edges() };
        } finally {
          bg.free();
        }
      }),

    async prepareOn({ photo, name, plan, keepGrey, background, view }) {
      const bytes = await readPhoto(photo, name);
      const t0 = performance.now();
      const bg = guard(() => b.Background.fromParts(background.meta, background.rgb, background.model, background.edges));
      try {
        const p = guard(() => b.preparePhotoOn(bytes, name, plan, keepGrey, bg, view));
        photoDone(photo, bytes);
        try {
          return guard(() => {
            const info = p.info();
            const error = p.error();
            if (error) throw error;
            return takePrepared(p, info, keepGrey, { decode_segment: performance.now() - t0 });
          });
        } finally {
          p.free();
        }
      } finally {
        bg.free();
      }
    },

    iradonStack: ({ sinograms, nSlices, nDetectors, thetas, filter, interpolation, circle, outputSize }) =>
      guard(() => {
        const out = b.iradonStack(sinograms, nSlices, nDetectors, thetas, filter, interpolation, circle, outputSize);
        done(sinograms);
        return out;
      }),

    segment: ({ grey, width, height, name, threshold }) =>
      guard(() => {
        const s = b.segmentGrey(grey, width, height, name, threshold);
        done(grey);
        try {
          return { silhouette: s.silhouette(), mask: s.mask() };
        } finally {
          s.free();
        }
      }),

    reconstruct: ({ silhouettes, turntable, info, plan, settings, keep, photoCheck }) =>
      guard(() => {
        kept?.free();
        kept = null;
        const job = new b.Job();
        try {
          // Each silhouette's arrays go as soon as the job has its copy: the
          // reconstruction needs several copies of them at once in the core.
          for (const s of silhouettes) {
            job.addSilhouette(s.silhouette, s.mask, s.sdf);
            done(s.mask);
            done(s.sdf);
          }
          if (turntable) {
            const n = turntable.points.reduce((a, p) => a + p.length, 0);
            const all = new Float64Array(n);
            let at = 0;
            for (const p of turntable.points) {
              all.set(p, at);
              at += p.length;
            }
            job.setTurntable(turntable.edges, all, turntable.points.length);
            release(all);
            for (const p of turntable.points) done(p);
          }
          if (photoCheck) job.setPhotoCheck(photoCheck);
          const rec = job.reconstruct(info, plan, settings);
          try {
            const positions = rec.positions();
            const indices = rec.indices();
            return {
              report: rec.report(),
              stl: rec.stl(),
              positions,
              indices,
              normals: vertexNormals(positions, indices),
              outlines: rec.outlines(),
              sliceGrid: rec.sliceGrid(),
              overlays: rec.overlays(),
            };
          } finally {
            if (keep) kept = rec;
            else rec.free();
          }
        } finally {
          job.free();
        }
      }),

    slice({ iy }) {
      if (!kept) throw new TomolimbError('internal', 'no model has been built yet');
      const rec = kept;
      return guard(() => rec.slice(iy));
    },

    remeasure({ settings }) {
      if (!kept) throw new TomolimbError('internal', 'no model has been built yet');
      const rec = kept;
      return guard(() => {
        rec.remeasure(settings);
        return { report: rec.report(), outlines: rec.outlines() };
      });
    },

    aop({ settings }) {
      if (!kept) throw new TomolimbError('internal', 'no model has been built yet');
      const rec = kept;
      return guard(() => rec.aop(settings));
    },

    compare: ({ earlier, earlierName, current, currentName, points, levels }) =>
      guard(() => {
        const c = b.compareMapped(earlier, earlierName, current, currentName, points, levels ? Float64Array.from(levels) : undefined);
        done(earlier);
        done(current);
        done(points);
        try {
          return { comparison: c.comparison(), radial: c.radial() };
        } finally {
          c.free();
        }
      }),
  };
}

let here: { from: Promise<Bindings>; core: Promise<CoreOps> } | null = null;

/** The operations in this realm, on its one instance of the core (a new one after `setWasmSource`). */
export function localCore(): Promise<CoreOps> {
  const from = loadWasm();
  if (here?.from !== from) here = { from, core: from.then(createCore) };
  return here.core;
}
