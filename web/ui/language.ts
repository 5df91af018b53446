// The language and unit switches at the top of the page, and the page's own
// words: every element marked `data-i18n="key"` gets the message as its
// text, `data-i18n-attr="placeholder=key;aria-label=key"` its attributes,
// and `data-unit="length|area"` the unit chosen. Both choices are kept on
// this device; the language is otherwise the browser's. The rest of the app
// listens to onLanguageChange / onUnitChange and renders its own words again.
import { LANGUAGES, LANGUAGE_NAMES, isLanguage, language, onLanguageChange, pickLanguage, setLanguage, t } from '../i18n/index.js';
import { AREA_UNIT, UNITS, UNITS_STORAGE_KEY, isUnit, onUnitChange, pickUnit, setUnit, unit } from '../app/units.js';
import { $ } from './dom.js';

export const LANGUAGE_STORAGE_KEY = 'tomolimb.language';

interface StorageLike {
  getItem(k: string): string | null;
  setItem(k: string, v: string): void;
}

function read(storage: StorageLike | undefined, key: string): string | null {
  try {
    return storage?.getItem(key) ?? null;
  } catch {
    return null;
  }
}

function write(storage: StorageLike | undefined, key: string, value: string) {
  try {
    storage?.setItem(key, value);
  } catch {
    // Private windows may refuse storage: the choice lasts for this visit.
  }
}

/** The page's marked words in the current language, and its units. */
export function renderPage(root: ParentNode = document) {
  for (const el of root.querySelectorAll<HTMLElement>('[data-i18n]')) el.textContent = t(el.dataset.i18n!);
  for (const el of root.querySelectorAll<HTMLElement>('[data-i18n-attr]')) {
    for (const pair of el.dataset.i18nAttr!.split(';')) {
      const [attr, key] = pair.split('=');
      if (attr && key) el.setAttribute(attr, t(key));
    }
  }
  for (const el of root.querySelectorAll<HTMLElement>('[data-unit]')) el.textContent = el.dataset.unit === 'area' ? AREA_UNIT[unit()] : unit();
  document.documentElement.lang = language();
  // The install dialog's words: the manifest written for this language
  // (vite.config.ts writeManifests); the one-file edition has no manifest.
  const manifest = document.querySelector<HTMLLinkElement>('link[rel=manifest]');
  if (manifest) manifest.setAttribute('href', manifestHref(language()));
}

/** The web app manifest of a language (English is the plain one). */
export function manifestHref(lang: string): string {
  return lang === 'en' ? './manifest.webmanifest' : `./manifest.${lang}.webmanifest`;
}

/** The unit select's options, in the current language. */
function renderUnitOptions(select: HTMLSelectElement) {
  select.replaceChildren(...UNITS.map((u) => Object.assign(document.createElement('option'), { value: u, textContent: t(`units.${u}`), selected: u === unit() })));
}

/**
 * Starts the page in the stored language (else the browser's) and unit, and
 * wires the two switches. Call it before the rest of the page renders, so
 * that its listener renders the marked words before theirs.
 */
export function setUpLanguage(storage: StorageLike | undefined, preferred: readonly string[]) {
  setLanguage(pickLanguage(read(storage, LANGUAGE_STORAGE_KEY), preferred));
  setUnit(pickUnit(read(storage, UNITS_STORAGE_KEY)));
  const lang = $<HTMLSelectElement>('language');
  // Each language's name in itself, marked with its language for screen readers.
  lang.replaceChildren(...LANGUAGES.map((l) => Object.assign(document.createElement('option'), { value: l, textContent: LANGUAGE_NAMES[l], lang: l })));
  lang.value = language();
  lang.addEventListener('change', () => {
    if (!isLanguage(lang.value)) return;
    write(storage, LANGUAGE_STORAGE_KEY, lang.value);
    setLanguage(lang.value);
  });
  const units = $<HTMLSelectElement>('units');
  renderUnitOptions(units);
  units.addEventListener('change', () => {
    if (!isUnit(units.value)) return;
    write(storage, UNITS_STORAGE_KEY, units.value);
    setUnit(units.value);
  });
  onLanguageChange(() => {
    renderPage();
    renderUnitOptions(units);
  });
  onUnitChange(() => renderPage());
  renderPage();
}
