// What the build says while it runs and when it is done.
import type { Progress, Stage } from '../core/pipeline.js';
import type { Report } from '../core/types.js';

export const STAGES: Stage[] = ['read', 'prepare', 'reconstruct'];

/** The status line for a progress step. */
export function stageStatus(p: Progress): string {
  if (p.stage === 'read') return 'Reading the photos…';
  if (p.stage === 'prepare') return `Finding the model in photo ${p.done} of ${p.total}…`;
  return 'Building and measuring the 3D model…';
}

/** The text beside a stage's bar: done of total, and its time once finished. */
export function stageText(p: Progress, seconds: number): string {
  return `${p.done}/${p.total}${p.done === p.total ? ` · ${seconds.toFixed(1)} s` : ''}`;
}

/** The status line when the model is built. */
export function doneStatus(rep: Report, seconds: number): string {
  const w = rep.warnings.length;
  return `Done in ${seconds.toFixed(1)} s: length ${rep.height_mm.toFixed(1)} mm, volume ${rep.volume_ml.toFixed(0)} ml${w ? `, ${w} warning${w > 1 ? 's' : ''} below` : ''}.`;
}

export const CANCELLED = 'Cancelled. The photos and settings are kept: build again when ready.';
export const NO_PHOTOS = 'Load the photos first: drop them here or choose them.';
