// The core's operations, listed once: what each takes, what it gives, and
// which buffers move (are transferred, not copied) between threads. One
// implementation (core.ts) runs behind this list in the app's workers, the
// command line's workers and in-process in the library, so the sequence of
// core calls is written once (after Squoosh's worker bridge).
import type { Comparison, DecodePlan, DiscEdges, FirstPass, LearnedBackground, Model, Outlines, PhotoFlag, PhotoInfo, PhotoMeasures, PhotoSource, Prepared, Report, Settings, SilhouetteMeta, Thumbnail } from './types.js';

export interface PrepareArgs {
  photo: PhotoSource;
  name: string;
  plan: DecodePlan;
  threshold: string;
  /** Keep the working grey image (the inspector's picture). */
  keepGrey: boolean;
}

export interface PrepareOnArgs {
  photo: PhotoSource;
  name: string;
  plan: DecodePlan;
  keepGrey: boolean;
  background: LearnedBackground;
  /** The photo's place in the set (its exposure gain). */
  view: number;
}

export interface LearnArgs {
  thumbs: Thumbnail[];
  /** Working pixels per thumbnail pixel. */
  factor: number;
  names: string[];
}

export interface SegmentArgs {
  grey: Uint8Array;
  width: number;
  height: number;
  name: string;
  threshold: string;
}

export interface SilhouetteData {
  silhouette: SilhouetteMeta;
  mask: Uint8Array;
  sdf: Float32Array;
}

/** The turntable's edges in the background, and where each photo placed them. */
export interface TurntableData {
  edges: DiscEdges;
  /** Per photo, u and v per edge point (NaN where not shown). */
  points: Float64Array[];
}

export interface ReconstructArgs {
  silhouettes: SilhouetteData[];
  turntable?: TurntableData;
  info: PhotoInfo;
  plan: DecodePlan;
  settings: Settings;
  /** Keep the reconstruction for `slice` (the app's model worker). */
  keep?: boolean;
  /** The photo check's flags, carried into the report. */
  photoCheck?: PhotoFlag[];
}

export interface IradonStackArgs {
  /** nSlices sinograms of nDetectors x thetas.length, one after the other. */
  sinograms: Float32Array;
  nSlices: number;
  nDetectors: number;
  thetas: Float64Array;
  filter: string;
  interpolation: string;
  circle: boolean;
  /** 0: scikit-image's default. */
  outputSize: number;
}

/** Two models to compare: the earlier (an STL or AOP file) and the current (STL), and where to read the map. */
export interface CompareArgs {
  earlier: Uint8Array;
  earlierName: string;
  current: Uint8Array;
  currentName: string;
  /** x y z per point, in the current model's frame (the vertices the 3D view draws). */
  points: Float32Array;
  levels?: number[];
}

/** compare.json's object, and per point the radial difference (current minus earlier, mm; NaN where there is none). */
export interface Compared {
  comparison: Comparison;
  radial: Float32Array;
}

export interface CoreOps {
  /** The settings and (when given) the photo count, before any photo is read. */
  check(a: { settings: Settings; photoCount?: number }): void;
  /** A photo's headers; with `first`, also that it has the first photo's size. */
  probe(a: { photo: PhotoSource; name: string; first?: { name: string; info: PhotoInfo } }): Promise<PhotoInfo>;
  /** The working resolution for a set whose first photo is `info`. */
  plan(a: { info: PhotoInfo; settings: Settings }): DecodePlan;
  /** The photo check over a set: each photo's measures in order (null where the model was not found), the flags. */
  checkPhotos(a: { measures: (PhotoMeasures | null)[] }): PhotoFlag[];
  /** Focal length in pixels from the photo's EXIF 35 mm equivalent, if it has one. */
  exifFocalPx(a: { info: PhotoInfo }): number | null;
  /** Decode, reduce and segment one photo as against a dark background; keep its thumbnail. */
  prepare(a: PrepareArgs): Promise<FirstPass>;
  /** Learn the background from every photo's thumbnail. */
  learnBackground(a: LearnArgs): LearnedBackground;
  /** Segment one photo against the learned background, and find the turntable in it. */
  prepareOn(a: PrepareOnArgs): Promise<Prepared>;
  /** Segment a working grey image again (the live threshold preview). */
  segment(a: SegmentArgs): { silhouette: SilhouetteMeta; mask: Uint8Array };
  /** Silhouettes to a measured model. */
  reconstruct(a: ReconstructArgs): Model;
  /** Horizontal slice `iy` of the kept reconstruction's field (nx x nz). */
  slice(a: { iy: number }): Float32Array;
  /** Filtered back-projection of a stack of sinograms with one geometry (f32). */
  iradonStack(a: IradonStackArgs): Float32Array;
  /** Measure the kept model again with other measuring settings (a reference level, the distal end, the step). */
  remeasure(a: { settings: Settings }): Remeasured;
  /** The kept model as an AOP file (AAOP1) for CAD/CAM, as the settings ask (side, spokes, slice spacing). */
  aop(a: { settings: Settings }): string;
  /** An earlier model against the current one: aligned, compared level by level, and the radial map at the points. */
  compare(a: CompareArgs): Compared;
}

/** The kept model's measurements again: the report with its levels replaced, and their outlines. */
export interface Remeasured {
  report: Report;
  outlines: Outlines;
}

export type OpName = keyof CoreOps;
export type OpArgs<K extends OpName> = Parameters<CoreOps[K]>[0];
export type OpResult<K extends OpName> = Awaited<ReturnType<CoreOps[K]>>;

interface Moves<K extends OpName> {
  /** Buffers of the arguments handed over to the worker. */
  args?: (a: OpArgs<K>) => Transferable[];
  /** Buffers of the result handed back. */
  result?: (r: OpResult<K>) => Transferable[];
}

const buffer = (a: ArrayBufferView) => a.buffer as ArrayBuffer;
const preparedBuffers = (r: Prepared) => [buffer(r.mask), buffer(r.sdf), ...(r.grey ? [buffer(r.grey)] : []), ...(r.discPoints ? [buffer(r.discPoints)] : [])];

export const OPERATIONS: { [K in OpName]: Moves<K> } = {
  check: {},
  probe: {},
  plan: {},
  checkPhotos: {},
  exifFocalPx: {},
  prepare: {
    args: (a) => (a.photo instanceof Uint8Array ? [buffer(a.photo)] : []),
    result: (r) => [buffer(r.thumb.data), ...(r.prepared ? preparedBuffers(r.prepared) : [])],
  },
  // The thumbnails stay with the caller (small); the background moves back.
  learnBackground: { result: (r) => [buffer(r.rgb), buffer(r.model)] },
  // The background is copied to every worker: it is small, and shared.
  prepareOn: {
    args: (a) => (a.photo instanceof Uint8Array ? [buffer(a.photo)] : []),
    result: (r) => preparedBuffers(r),
  },
  // The grey image stays with the caller: the inspector keeps it for the next cut.
  segment: { result: (r) => [buffer(r.mask)] },
  // The masks stay (the inspector draws them); the distance maps move.
  reconstruct: {
    args: (a) => [...a.silhouettes.map((s) => buffer(s.sdf)), ...(a.turntable?.points.map(buffer) ?? [])],
    result: (r) => [buffer(r.stl), buffer(r.positions), buffer(r.indices), buffer(r.normals)],
  },
  slice: { result: (r) => [buffer(r)] },
  iradonStack: { args: (a) => [buffer(a.sinograms)], result: (r) => [buffer(r)] },
  remeasure: {},
  aop: {},
  // The models are copied (the page keeps the current one); the map moves back.
  compare: { result: (r) => [buffer(r.radial)] },
};

/** Runs operations somewhere: in this realm, or in a worker or a pool of them. */
export interface Runner {
  call<K extends OpName>(op: K, args: OpArgs<K>, what?: string): Promise<OpResult<K>>;
  /** How many operations it runs at once. */
  readonly concurrency: number;
  /**
   * Nothing more to do for a while (a photo set is decoded): let go of the
   * memory held for the work done. Work asked for later starts as usual.
   */
  rest?(): void;
}

/** Operations in this realm, one at a time. */
export function localRunner(core: CoreOps): Runner {
  return {
    concurrency: 1,
    call: async (op, args) => (core[op] as (a: typeof args) => unknown)(args) as never,
  };
}
