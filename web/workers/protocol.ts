// Messages between the page and its core workers. Every request carries an
// id; every reply echoes it with ok and either a result or an error.
import type { DecodePlan, PhotoInfo, Report, Settings, SilhouetteMeta } from '../core/types.js';
import type { ErrorKind } from '../core/errors.js';

export interface SliceGrid {
  nx: number;
  ny: number;
  nz: number;
  spacing: number;
  origin: [number, number, number];
}

export type Request =
  | { type: 'init'; module: WebAssembly.Module }
  | { type: 'prepare'; photo: Blob; name: string; plan: DecodePlan; threshold: string; keepGrey: boolean }
  | { type: 'segment'; grey: Uint8Array; width: number; height: number; name: string; threshold: string }
  | {
      type: 'finish';
      silhouettes: { silhouette: SilhouetteMeta; mask: Uint8Array; sdf: Float32Array }[];
      info: PhotoInfo;
      plan: DecodePlan;
      settings: Settings;
    }
  | { type: 'slice'; iy: number }
  /** For tests: make the worker fail the way a crash does. */
  | { type: 'crash' };

export type Envelope = Request & { id: number };

export interface ErrorReply {
  id: number;
  ok: false;
  kind: ErrorKind;
  message: string;
  /** The core trapped: its state is lost and the worker must be replaced. */
  fatal: boolean;
}

export interface OkReply {
  id: number;
  ok: true;
  [k: string]: unknown;
}

export type Reply = OkReply | ErrorReply;

export interface FinishReply {
  report: Report;
  stl: Uint8Array;
  positions: Float32Array;
  indices: Uint32Array;
  normals: Float32Array;
  outlines: [number, number][][];
  sliceGrid: SliceGrid;
}
