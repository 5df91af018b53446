// The message catalogues: every language has every key, with the same
// placeholders; numbers and plurals follow the language.
import { describe, expect, it } from 'vitest';
import '../../web/i18n/catalogue.js';
import { LANGUAGES, num, pickLanguage, placeholders, registeredSections, t, tn } from '../../web/i18n/index.js';

describe('message catalogues', () => {
  it('have the same keys and placeholders in every language', () => {
    const problems: string[] = [];
    for (const section of registeredSections()) {
      const keys = Object.keys(section.en);
      for (const lang of LANGUAGES) {
        const msgs = section[lang];
        for (const k of keys) {
          if (!(k in msgs)) problems.push(`${lang}: ${k} is missing`);
          else if (placeholders(msgs[k]).join() !== placeholders(section.en[k]).join()) problems.push(`${lang}: ${k} has placeholders ${placeholders(msgs[k])}, English has ${placeholders(section.en[k])}`);
          else if (!msgs[k].trim()) problems.push(`${lang}: ${k} is empty`);
        }
        for (const k of Object.keys(msgs)) if (!(k in section.en)) problems.push(`${lang}: ${k} is not in English`);
      }
      for (const k of keys) {
        const base = k.replace(/\.(one|other)$/, '');
        if (base !== k && !(`${base}.one` in section.en && `${base}.other` in section.en)) problems.push(`en: ${base} needs both .one and .other`);
      }
    }
    expect(problems).toEqual([]);
  });
  it('format numbers for the language', () => {
    expect(num(1234.5, 1, 'en')).toBe('1,234.5');
    expect(num(1234.5, 1, 'fr').replace(/\s/g, ' ')).toBe('1 234,5');
    expect(num(2.25, 2, 'es')).toBe('2,25');
    expect(num(2.25, 2, 'ms')).toBe('2.25');
  });
  it('start in the stored language, else the browser’s', () => {
    expect(pickLanguage('fr', ['en-GB'])).toBe('fr');
    expect(pickLanguage(null, ['de-DE', 'es-MX', 'en'])).toBe('es');
    expect(pickLanguage('xx', ['ms-MY'])).toBe('ms');
    expect(pickLanguage(undefined, ['de'])).toBe('en');
  });
  it('fill placeholders and choose plurals', () => {
    expect(t('app.language', undefined, 'fr')).toBe('Langue');
    expect(t('no.such.key')).toBe('no.such.key');
    expect(tn('missing', 1)).toBe('missing.one');
  });
});
