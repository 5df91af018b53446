// The core's words (its warnings, its errors' problems) in the user's
// language: each comes as a message key with values (recon's messages.rs),
// translated by web/i18n/messages/core.ts. A message without a key (an
// older report, an error made in TypeScript) is shown as it came.
import type { Report } from '../core/types.js';
import type { TomolimbError } from '../core/errors.js';
import { t, type Values } from '../i18n/index.js';

/** An error's problem (the sentence without its subject) in the user's language. */
export function problemText(err: Pick<TomolimbError, 'key' | 'values' | 'problem'>): string {
  return err.key ? t(err.key, err.values as Values) : err.problem;
}

/** An error's whole sentence: the photo (or setting key) it concerns, then its problem. */
export function errorText(err: Pick<TomolimbError, 'key' | 'values' | 'problem' | 'photo' | 'setting' | 'message'>): string {
  if (!err.key) return err.message;
  const subject = err.setting ?? err.photo;
  return subject ? t('app.subject_problem', { subject, problem: problemText(err) }) : problemText(err);
}

/** The report's warnings in the user's language, index for index with report.json's English ones. */
export function warningTexts(rep: Report): string[] {
  const keyed = Array.isArray(rep.messages) && rep.messages.length === rep.warnings.length ? rep.messages : null;
  return rep.warnings.map((w, i) => (keyed ? t(keyed[i].key, keyed[i].values as Values) : w));
}
