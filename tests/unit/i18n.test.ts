// The message catalogues: every language has every key, with the same
// placeholders; numbers and plurals follow the language.
import { describe, expect, it } from 'vitest';
import '../../web/i18n/catalogue.js';
import { LANGUAGES, dateTime, has, num, percent, pickLanguage, placeholders, registeredSections, t, tm, tn } from '../../web/i18n/index.js';
import { CORE_MESSAGES } from '../../web/core/generated/coreMessages.js';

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
          else if (!msgs[k].trim() && section.en[k].trim()) problems.push(`${lang}: ${k} is empty`);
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
    expect(num(1234.5, 1, 'en')).toBe('1234.5');
    expect(num(12345.5, 1, 'en')).toBe('12,345.5');
    expect(num(12345.5, 1, 'fr').replace(/\s/g, ' ')).toBe('12 345,5');
    expect(num(1234.5, 1, 'fr')).toBe('1234,5');
    expect(num(2.25, 2, 'es')).toBe('2,25');
    expect(num(2.25, 2, 'ms')).toBe('2.25');
  });
  it('start in the stored language, else the browser’s', () => {
    expect(pickLanguage('fr', ['en-GB'])).toBe('fr');
    expect(pickLanguage(null, ['de-DE', 'es-MX', 'en'])).toBe('es');
    expect(pickLanguage('xx', ['ms-MY'])).toBe('ms');
    expect(pickLanguage(undefined, ['de'])).toBe('en');
  });
  it('have every message the core sends, with its placeholders', () => {
    // The core's keys and placeholders come from recon's messages.rs (generated).
    const problems: string[] = [];
    for (const [key, m] of Object.entries(CORE_MESSAGES)) {
      if (!has(key)) problems.push(`${key} is not in the catalogue`);
      for (const lang of LANGUAGES) {
        const text = t(key, undefined, lang);
        if (placeholders(text).join() !== [...m.placeholders].sort().join()) problems.push(`${lang}: ${key} has placeholders ${placeholders(text)}, the core sends ${m.placeholders}`);
      }
    }
    expect(problems).toEqual([]);
    expect(Object.keys(CORE_MESSAGES).length).toBeGreaterThan(50);
  });
  it('say the core\'s messages with their numbers and parts in each language', () => {
    const m = { key: 'core.warning.camera_height_corrected', values: { height_mm: 121.44, typed_mm: 118 } };
    expect(tm(m, 'en')).toBe('the base of the object puts the camera 121.4 mm above the turntable, not 118.0 mm as typed; 121.4 mm is used (check the tape measurement)');
    expect(tm(m, 'fr')).toContain('121,4 mm');
    expect(tm(m, 'es')).toContain('118,0 mm');
    const nested = { key: 'core.warning.base_unclear', values: { what: { key: 'core.part.level', values: {} }, level_cost: { key: 'core.part.nothing', values: {} } } };
    expect(tm(nested, 'en')).toBe('the base of the object is not flat or not clear in the photos, so the camera is taken as level');
    expect(tm(nested, 'fr')).toBe("la base de l'objet n'est pas plane ou pas nette sur les photos, donc la caméra est supposée de niveau");
  });
  it('list levels with the language\'s decimals and separator', () => {
    const m = { key: 'core.warning.levels_unseen', values: { levels: [120.5, 140] } };
    expect(tm(m, 'en')).toBe('levels 120.5, 140 mm are in the top part no photo sees and were not measured');
    expect(tm(m, 'fr').replace(/\s/g, ' ')).toMatch(/^les niveaux 120,5 ; 140 mm /);
    expect(tm(m, 'es')).toMatch(/^los niveles 120,5; 140 mm /);
  });
  it('write percentages and dates the language\'s way', () => {
    expect(percent(10, 0, 'en')).toBe('10%');
    expect(percent(10, 0, 'fr').replace(/\s/g, ' ')).toBe('10 %');
    const d = new Date(2026, 0, 15, 9, 5);
    expect(dateTime(d, 'en')).toMatch(/January 15, 2026/);
    expect(dateTime(d, 'fr')).toMatch(/15 janvier 2026/);
    expect(dateTime(d, 'es')).toMatch(/15 de enero de 2026/);
    expect(dateTime(d, 'ms')).toMatch(/15 Januari 2026/);
  });
  it('fill placeholders and choose plurals', () => {
    expect(t('app.language', undefined, 'fr')).toBe('Langue');
    expect(t('no.such.key')).toBe('no.such.key');
    expect(tn('missing', 1)).toBe('missing.one');
  });
});
