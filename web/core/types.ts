// The shapes that cross between the app, the command line and the core.
// Settings and Report mirror wasm-core/recon/src/settings.rs and report.rs.

export interface Settings {
  distance_mm?: number;
  camera_height_mm?: number;
  /** Focal length in pixels of the original photo (EXIF gives it otherwise). */
  focal_px?: number;
  /** Measured height of the object: scale for the orthographic camera. */
  reference_height_mm?: number;
  views?: number;
  direction?: 'ccw' | 'cw' | 'auto';
  method?: 'hull' | 'fbp';
  voxel_mm?: number;
  levels_mm?: number[];
  /** 'auto' (default, robust to shading), 'otsu', or a grey level 0-255. */
  threshold?: string;
  /** Reduce photos to exactly this width (the thesis used 309). */
  working_width?: number;
  working_mm_per_px?: number;
  filter?: string;
  smoothing?: number;
}

export interface Level {
  height_mm: number;
  circumference_mm: number;
  area_mm2: number;
  width_a_mm: number;
  width_b_mm: number;
}

export interface Report {
  tomolimb: string;
  method: 'hull' | 'fbp';
  views: number;
  direction: 'ccw' | 'cw';
  direction_source: string;
  height_mm: number;
  volume_ml: number;
  levels: Level[];
  axis: { column: number; tilt_deg: number; offset_mm: number; residual_px: number };
  mm_per_px: number;
  voxel_mm: number;
  threshold_mode: string;
  thresholds: number[];
  photos: string[];
  camera: {
    model: 'pinhole' | 'orthographic';
    distance_mm: number | null;
    camera_height_mm: number;
    /** "user", "refined from the base", "estimated from the base", "estimated" or "from the base row" (orthographic). */
    camera_height_source: string;
    /** The height typed in, when the photos corrected it. */
    camera_height_given_mm?: number | null;
    focal_px: number | null;
    focal_source: string;
    photo_width: number;
    photo_height: number;
    working_width: number;
    working_height: number;
  };
  mesh: { vertices: number; triangles: number; closed: boolean };
  warnings: string[];
  timings_ms: Record<string, number>;
}

export interface PhotoInfo {
  format: 'jpeg' | 'png';
  width: number;
  height: number;
  orientation: number;
  focal_35mm: number | null;
}

export interface DecodePlan {
  factor: number;
  exact_width: number | null;
}

export interface SilhouetteMeta {
  name: string;
  width: number;
  height: number;
  x0: number;
  y0: number;
  w: number;
  h: number;
  threshold: number;
  low_threshold: number | null;
  touches_edge: boolean;
  area_px: number;
}

/** A photo to reconstruct from: its name and a way to get its bytes. */
export interface PhotoInput {
  name: string;
  load(): Promise<Uint8Array>;
  /** A file path, when the photo is on disk (the command line's workers read it themselves). */
  path?: string;
}

/** One photo after decoding and segmentation. */
export interface Prepared {
  info: PhotoInfo;
  silhouette: SilhouetteMeta;
  mask: Uint8Array;
  sdf: Float32Array;
  /** Working grey image, when asked for (the app's previews). */
  grey?: Uint8Array;
  ms: { decode_segment: number };
}
