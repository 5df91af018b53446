/* tslint:disable */
/* eslint-disable */

/**
 * The silhouettes of one reconstruction, added one by one as the photo
 * workers finish, then reconstructed.
 */
export class Job {
    free(): void;
    [Symbol.dispose](): void;
    /**
     * Add the silhouette of the next photo (in photo order).
     */
    addSilhouette(meta_json: string, mask: Uint8Array | number[], sdf: Float32Array | number[]): void;
    constructor();
    reconstruct(info_json: string, plan_json: string, settings_json: string): Reconstruction;
}

/**
 * One photo, decoded, reduced, segmented: its silhouette (and optionally
 * the working grey image for the app's preview).
 */
export class PreparedPhoto {
    private constructor();
    free(): void;
    [Symbol.dispose](): void;
    /**
     * Working grey image (width x height of the silhouette), if asked for.
     */
    grey(): Uint8Array | undefined;
    /**
     * Cropped mask, w x h, 0/1.
     */
    mask(): Uint8Array;
    /**
     * JSON: { info, silhouette } (silhouette without its pixels).
     */
    metaJson(): string;
    /**
     * Cropped signed distance, w x h, pixels, positive inside.
     */
    sdf(): Float32Array;
}

export class PreparedPhotoSilhouette {
    private constructor();
    free(): void;
    [Symbol.dispose](): void;
    mask(): Uint8Array;
    metaJson(): string;
    sdf(): Float32Array;
}

/**
 * A finished reconstruction: mesh, report, outlines, slices.
 */
export class Reconstruction {
    private constructor();
    free(): void;
    [Symbol.dispose](): void;
    /**
     * Triangle vertex indices, counter-clockwise seen from outside.
     */
    indices(): Uint32Array;
    /**
     * Section outlines at the report's levels: JSON [[[x, z], ...], ...].
     */
    outlinesJson(): string;
    /**
     * Vertex positions, x y z per vertex, mm.
     */
    positions(): Float32Array;
    reportJson(): string;
    /**
     * Number of horizontal slices of the reconstructed field.
     */
    sliceCount(): number;
    /**
     * JSON { nx, nz, spacing, origin } of the slice grid.
     */
    sliceGridJson(): string;
    /**
     * Slice iy of the field (nx x nz, row = z index), mm, positive inside.
     */
    slice(iy: number): Float32Array;
    /**
     * Binary STL in millimetres.
     */
    stl(): Uint8Array;
}

export class StlMesh {
    private constructor();
    free(): void;
    [Symbol.dispose](): void;
    indices(): Uint32Array;
    positions(): Float32Array;
    readonly closed: boolean;
    readonly volumeMl: number;
}

/**
 * scikit-image's iradon. `output_size` 0 means scikit-image's default.
 */
export function iradon(sinogram: Float64Array | number[], n_det: number, thetas_deg: Float64Array | number[], filter: string, interpolation: string, circle: boolean, output_size: number): Float64Array;

/**
 * A stack of slices with one geometry (the thesis's 232 rows): sinograms
 * n_slices x n_det x n_angles in, slices n_slices x size x size out, one
 * filter and FFT plan for all. f32, like the reconstruction itself.
 */
export function iradonStack(sinograms: Float32Array | number[], n_slices: number, n_det: number, thetas_deg: Float64Array | number[], filter: string): Float32Array;

/**
 * scikit-image's threshold_otsu on 8-bit grey values.
 */
export function otsuThreshold(grey: Uint8Array | number[]): number;

/**
 * The working resolution for a set whose first photo has `info_json`.
 */
export function planDecode(info_json: string, settings_json: string): string;

export function preparePhoto(bytes: Uint8Array | number[], name: string, plan_json: string, threshold: string, keep_grey: boolean): PreparedPhoto;

/**
 * Headers only: size after orientation, orientation, 35 mm focal length.
 */
export function probePhoto(bytes: Uint8Array | number[], name: string): string;

/**
 * scikit-image's radon: image size x size (row-major) to a sinogram of
 * n_det x n_angles (one row per detector).
 */
export function radon(image: Float64Array | number[], size: number, thetas_deg: Float64Array | number[], circle: boolean): Float64Array;

/**
 * Read an STL (binary or ASCII) into positions + indices, for the app's
 * viewer of the bundled sample's truth and for tests.
 */
export function readStl(bytes: Uint8Array | number[], name: string): StlMesh;

/**
 * Re-segment a working grey image (the app's live threshold preview).
 */
export function segmentGrey(grey: Uint8Array | number[], width: number, height: number, name: string, threshold: string): PreparedPhotoSilhouette;

export type InitInput = RequestInfo | URL | Response | BufferSource | WebAssembly.Module;

export interface InitOutput {
    readonly memory: WebAssembly.Memory;
    readonly __wbg_job_free: (a: number, b: number) => void;
    readonly __wbg_preparedphoto_free: (a: number, b: number) => void;
    readonly __wbg_preparedphotosilhouette_free: (a: number, b: number) => void;
    readonly __wbg_reconstruction_free: (a: number, b: number) => void;
    readonly __wbg_stlmesh_free: (a: number, b: number) => void;
    readonly iradon: (a: number, b: number, c: number, d: number, e: number, f: number, g: number, h: number, i: number, j: number, k: number) => [number, number, number, number];
    readonly iradonStack: (a: number, b: number, c: number, d: number, e: number, f: number, g: number, h: number) => [number, number, number, number];
    readonly job_addSilhouette: (a: number, b: number, c: number, d: number, e: number, f: number, g: number) => [number, number];
    readonly job_new: () => number;
    readonly job_reconstruct: (a: number, b: number, c: number, d: number, e: number, f: number, g: number) => [number, number, number];
    readonly otsuThreshold: (a: number, b: number) => number;
    readonly planDecode: (a: number, b: number, c: number, d: number) => [number, number, number, number];
    readonly preparePhoto: (a: number, b: number, c: number, d: number, e: number, f: number, g: number, h: number, i: number) => [number, number, number];
    readonly preparedphoto_grey: (a: number) => [number, number];
    readonly preparedphoto_mask: (a: number) => [number, number];
    readonly preparedphoto_metaJson: (a: number) => [number, number, number, number];
    readonly preparedphoto_sdf: (a: number) => [number, number];
    readonly preparedphotosilhouette_mask: (a: number) => [number, number];
    readonly preparedphotosilhouette_metaJson: (a: number) => [number, number, number, number];
    readonly preparedphotosilhouette_sdf: (a: number) => [number, number];
    readonly probePhoto: (a: number, b: number, c: number, d: number) => [number, number, number, number];
    readonly radon: (a: number, b: number, c: number, d: number, e: number, f: number) => [number, number, number, number];
    readonly readStl: (a: number, b: number, c: number, d: number) => [number, number, number];
    readonly reconstruction_indices: (a: number) => [number, number];
    readonly reconstruction_outlinesJson: (a: number) => [number, number, number, number];
    readonly reconstruction_positions: (a: number) => [number, number];
    readonly reconstruction_reportJson: (a: number) => [number, number, number, number];
    readonly reconstruction_slice: (a: number, b: number) => [number, number];
    readonly reconstruction_sliceCount: (a: number) => number;
    readonly reconstruction_sliceGridJson: (a: number) => [number, number];
    readonly reconstruction_stl: (a: number) => [number, number];
    readonly segmentGrey: (a: number, b: number, c: number, d: number, e: number, f: number, g: number, h: number) => [number, number, number];
    readonly stlmesh_closed: (a: number) => number;
    readonly stlmesh_indices: (a: number) => [number, number];
    readonly stlmesh_positions: (a: number) => [number, number];
    readonly stlmesh_volumeMl: (a: number) => number;
    readonly __wbindgen_externrefs: WebAssembly.Table;
    readonly __wbindgen_malloc: (a: number, b: number) => number;
    readonly __wbindgen_free: (a: number, b: number, c: number) => void;
    readonly __wbindgen_realloc: (a: number, b: number, c: number, d: number) => number;
    readonly __externref_table_dealloc: (a: number) => void;
    readonly __wbindgen_start: () => void;
}

export type SyncInitInput = BufferSource | WebAssembly.Module;

/**
 * Instantiates the given `module`, which can either be bytes or
 * a precompiled `WebAssembly.Module`.
 *
 * @param {{ module: SyncInitInput }} module - Passing `SyncInitInput` directly is deprecated.
 *
 * @returns {InitOutput}
 */
export function initSync(module: { module: SyncInitInput } | SyncInitInput): InitOutput;

/**
 * If `module_or_path` is {RequestInfo} or {URL}, makes a request and
 * for everything else, calls `WebAssembly.instantiate` directly.
 *
 * @param {{ module_or_path: InitInput | Promise<InitInput> }} module_or_path - Passing `InitInput` directly is deprecated.
 *
 * @returns {Promise<InitOutput>}
 */
export default function __wbg_init (module_or_path?: { module_or_path: InitInput | Promise<InitInput> } | InitInput | Promise<InitInput>): Promise<InitOutput>;
