// What the build says while it runs and when it is done, in the user's language.
import type { Progress, Stage } from '../core/pipeline.js';
import type { Report } from '../core/types.js';
import { num, t, tn } from '../i18n/index.js';
import { length, unit } from './units.js';

export const STAGES: Stage[] = ['read', 'prepare', 'reconstruct'];

/** The status line for a progress step. */
export function stageStatus(p: Progress): string {
  if (p.stage === 'read') return t('build.reading');
  if (p.stage === 'prepare') return t('build.finding', { done: p.done, total: p.total });
  return t('build.building');
}

/** The text beside a stage's bar: done of total, and its time once finished. */
export function stageText(p: Progress, seconds: number): string {
  return p.done === p.total ? t('build.stage_done', { done: p.done, total: p.total, seconds: num(seconds, 1) }) : t('build.stage', { done: p.done, total: p.total });
}

/** The status line when the model is built. */
export function doneStatus(rep: Report, seconds: number): string {
  const w = rep.warnings.length;
  const values = { seconds: num(seconds, 1), length: length(rep.height_mm, unit()), volume: num(rep.volume_ml, 0) };
  return w ? tn('build.done_warnings', w, values) : t('build.done', values);
}

export const CANCELLED = 'build.cancelled';
export const NO_PHOTOS = 'build.no_photos';
