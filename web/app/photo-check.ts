// The photo check's words and bookkeeping, without the DOM: each flag in the
// user's language (recon gives a message key and values, web/i18n words it),
// the flags by photo, and the summary line.
import '../i18n/catalogue.js';
import { t, tn, type Values } from '../i18n/index.js';
import type { PhotoFlag } from '../core/types.js';

/** A flag in the current language. */
export function flagText(f: PhotoFlag): string {
  return t(f.key, f.values as Values);
}

/** The flags of each photo, by file name, in the order they came. */
export function flagsByPhoto(flags: readonly PhotoFlag[]): Map<string, PhotoFlag[]> {
  const out = new Map<string, PhotoFlag[]>();
  for (const f of flags) {
    const list = out.get(f.photo) ?? [];
    list.push(f);
    out.set(f.photo, list);
  }
  return out;
}

/** The line above the list once the check is done. */
export function summaryText(flags: readonly PhotoFlag[]): string {
  return flags.length ? tn('photo_check.found', flags.length) : t('photo_check.all_good');
}
