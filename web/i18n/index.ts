// The app's words in each language: one catalogue per language, made of
// sections (web/i18n/messages/*.ts, one per part of the app) registered in
// catalogue.ts. A message is plain text with {name} placeholders; numbers
// passed as values are formatted for the language (decimal comma in French
// and Spanish). Plurals are two keys, `<key>.one` and `<key>.other`, chosen by
// Intl.PluralRules (Malay uses `.other` only, but keeps both keys so that every
// language has the same keys: tests/unit/i18n.test.ts checks that).

export const LANGUAGES = ['en', 'ms', 'fr', 'es'] as const;
export type Language = (typeof LANGUAGES)[number];

/** Each language's name in itself, for the language switch. */
export const LANGUAGE_NAMES: Record<Language, string> = {
  en: 'English',
  ms: 'Bahasa Melayu',
  fr: 'Français',
  es: 'Español',
};

export type Messages = Record<string, string>;
/** One part of the app's messages, in every language. */
export type Section = Record<Language, Messages>;
/** A message as the core sends it: a key and its values, which may be messages themselves. */
export interface KeyedMessage {
  key: string;
  values: Values;
}
export type Values = Record<string, string | number | number[] | KeyedMessage>;

const catalogue: Record<Language, Messages> = { en: {}, ms: {}, fr: {}, es: {} };
const sections: Section[] = [];
let current: Language = 'en';
const listeners = new Set<(lang: Language) => void>();

/** Adds a section to every language's catalogue; a key given twice is a bug. */
export function register(section: Section): void {
  for (const lang of LANGUAGES) {
    for (const [k, v] of Object.entries(section[lang])) {
      if (lang === 'en' && k in catalogue.en) throw new Error(`i18n: the key ${k} is registered twice`);
      catalogue[lang][k] = v;
    }
  }
  sections.push(section);
}

/** Every registered section (for the catalogue's tests). */
export function registeredSections(): readonly Section[] {
  return sections;
}

export function isLanguage(x: unknown): x is Language {
  return typeof x === 'string' && (LANGUAGES as readonly string[]).includes(x);
}

/** The language to start in: the one chosen before, else the browser's first supported one, else English. */
export function pickLanguage(stored: string | null | undefined, preferred: readonly string[]): Language {
  if (isLanguage(stored)) return stored;
  for (const p of preferred) {
    const base = p.toLowerCase().split('-')[0];
    if (isLanguage(base)) return base;
  }
  return 'en';
}

export function language(): Language {
  return current;
}

/** Switches the language and tells whoever listens (the page re-renders its words). */
export function setLanguage(lang: Language): void {
  if (lang === current) return;
  current = lang;
  for (const f of listeners) f(lang);
}

export function onLanguageChange(f: (lang: Language) => void): () => void {
  listeners.add(f);
  return () => listeners.delete(f);
}

const numberFormats = new Map<string, Intl.NumberFormat>();

/**
 * A number in the current language, with exactly `digits` decimals (or up to
 * 2 when not given). Thousands are grouped from five digits on ("12,345",
 * "12 345", but "1830 ml", "1294.3 px"), as clinical forms and SI style write them.
 */
export function num(x: number, digits?: number, lang: Language = current): string {
  const key = `${lang}:${digits ?? 'auto'}`;
  let f = numberFormats.get(key);
  if (!f) {
    // 'min2' is ES2023's; TypeScript's ES2022 library does not name it yet.
    const grouping = { useGrouping: 'min2' } as unknown as Intl.NumberFormatOptions;
    f = new Intl.NumberFormat(lang, { ...grouping, ...(digits === undefined ? { maximumFractionDigits: 2 } : { minimumFractionDigits: digits, maximumFractionDigits: digits }) });
    numberFormats.set(key, f);
  }
  return f.format(x);
}

// `{name}` or `{name:2}` (a number with exactly that many decimals).
const PLACEHOLDER = /\{(\w+)(?::(\d))?\}/g;

/** A percentage (given as 0-100) as the language writes it: "10%" in English, "10 %" in French. */
export function percent(x: number, digits = 0, lang: Language = current): string {
  return new Intl.NumberFormat(lang, { style: 'percent', minimumFractionDigits: digits, maximumFractionDigits: digits }).format(x / 100);
}

/** The names of a message's placeholders, sorted, each with its `:digits` when it has them. */
export function placeholders(message: string): string[] {
  return [...new Set([...message.matchAll(PLACEHOLDER)].map((m) => (m[2] === undefined ? m[1] : `${m[1]}:${m[2]}`)))].sort();
}

function fill(message: string, values: Values | undefined, lang: Language): string {
  if (!values) return message;
  return message.replace(PLACEHOLDER, (whole, name: string, digits?: string) => {
    const v = values[name];
    if (v === undefined) return whole;
    const d = digits === undefined ? undefined : Number(digits);
    if (typeof v === 'number') return num(v, d, lang);
    // A list of numbers (levels): each the language's way, separated as the language lists them.
    if (Array.isArray(v)) return v.map((x) => num(x, d, lang)).join(t('app.list_separator', undefined, lang));
    if (typeof v === 'object') return t(v.key, v.values, lang);
    return v;
  });
}

/** The message `key` in the current language (English if this language lacks it, the key itself if none has it). */
export function t(key: string, values?: Values, lang: Language = current): string {
  const m = catalogue[lang][key] ?? catalogue.en[key];
  return m === undefined ? key : fill(m, values, lang);
}

/** A message from the core (a warning, an error's problem): its key and values, in the current language. */
export function tm(m: KeyedMessage, lang: Language = current): string {
  return t(m.key, m.values, lang);
}

/** A date and time as people write them in the current language. */
export function dateTime(d: Date, lang: Language = current): string {
  return new Intl.DateTimeFormat(lang, { dateStyle: 'long', timeStyle: 'short' }).format(d);
}

/** The plural message `key` for `count`: `<key>.one` or `<key>.other`, with {count} among its values. */
export function tn(key: string, count: number, values?: Values, lang: Language = current): string {
  const form = new Intl.PluralRules(lang).select(count) === 'one' ? 'one' : 'other';
  return t(`${key}.${form}`, { count, ...values }, lang);
}

/** Whether `key` is in the English catalogue. */
export function has(key: string): boolean {
  return key in catalogue.en;
}
