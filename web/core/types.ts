// The shapes that cross between the app, the command line and the core.
// Those the core defines (settings, report, photo info, silhouettes,
// errors) are generated from the Rust types into ./generated/ and only
// re-exported here: edit the Rust, then `npm run generate:types`.
import type { BackgroundMeta, DiscEdges, Outlines, Overlays, PhotoInfo, PhotoMeasures, RawSettings, Report, SilhouetteMeta, SliceGrid } from './generated/index.js';
import type { WireError } from './errors.js';

export type * from './generated/index.js';
export { SETTING_KINDS, RIG_KEYS } from './generated/index.js';

/** What the user asks for: recon's RawSettings (snake_case, as report.json). */
export type Settings = RawSettings;
/** A setting's name, as the core's errors give it (`distance_mm`). */
export type SettingKey = keyof RawSettings;

/** A photo's bytes, or what a worker can read them from by itself: a File in the browser, a path in Node. */
export type PhotoSource = Uint8Array | Blob | { path: string };

/** A photo to reconstruct from: its name and a way to get its bytes. */
export interface PhotoInput {
  name: string;
  load(): Promise<Uint8Array>;
  /** Handed to a worker instead of the bytes, so the page never holds them. */
  source?: Blob | { path: string };
}

/** A colour thumbnail (RGB, interleaved) for learning the background. */
export interface Thumbnail {
  data: Uint8Array;
  width: number;
  height: number;
  /** Working pixels per thumbnail pixel. */
  factor: number;
}

/** The first pass over a photo: its segmentation against a dark background (or why it failed), and its thumbnail. */
export interface FirstPass {
  info: PhotoInfo;
  /** The silhouette, when the grey segmentation worked. */
  prepared?: Prepared;
  /** Why it did not (expected on a coloured background: the second pass counts). */
  error?: WireError;
  thumb: Thumbnail;
  ms: { decode_segment: number };
}

/** The learned background, in parts that cross to the workers. */
export interface LearnedBackground {
  meta: BackgroundMeta;
  rgb: Float32Array;
  model: Uint8Array;
  edges: DiscEdges | null;
}

/** One photo after decoding and segmentation. */
export interface Prepared {
  info: PhotoInfo;
  silhouette: SilhouetteMeta;
  mask: Uint8Array;
  sdf: Float32Array;
  /** Working grey image, when asked for (the app's previews): the difference from the background on a coloured one. */
  grey?: Uint8Array;
  /** Where this photo shows the turntable's edges (u, v per edge point, NaN where not). */
  discPoints?: Float64Array;
  /** What the photo check measured in it (recon's photo_check::measure). */
  measures: PhotoMeasures | null;
  ms: { decode_segment: number };
}

/** A finished reconstruction, as plain values. */
export interface Model {
  report: Report;
  /** Binary STL, millimetres. */
  stl: Uint8Array;
  positions: Float32Array;
  indices: Uint32Array;
  normals: Float32Array;
  outlines: Outlines;
  sliceGrid: SliceGrid;
  /** Lines to draw on each photo (base line, turntable rim), in photo pixels. */
  overlays: Overlays;
}
