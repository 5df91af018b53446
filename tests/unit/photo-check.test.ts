// The photo check's words: each core flag (a key and values) in every
// language, with its numbers formatted for it, grouped by photo, and the
// summary line.
import { describe, expect, it, afterEach } from 'vitest';
import { flagText, flagsByPhoto, summaryText } from '../../web/app/photo-check.js';
import { has, setLanguage, LANGUAGES } from '../../web/i18n/index.js';
import type { PhotoFlag } from '../../web/core/types.js';

const flag = (photo: string, view: number, key: string, values: Record<string, number | string> = {}): PhotoFlag => ({ photo, view, key: `photo_check.${key}`, values: { number: view + 1, ...values } });

// Every flag the core gives (recon/src/photo_check), with its values.
const ALL: PhotoFlag[] = [
  flag('a.jpg', 0, 'blurred', { edge_px: 7.3, typical_px: 3.2 }),
  flag('a.jpg', 0, 'too_dark', { level: 41, typical: 190 }),
  flag('b.jpg', 1, 'burnt_out', { percent: 35 }),
  flag('b.jpg', 1, 'cut_left'),
  flag('c.jpg', 2, 'cut_right'),
  flag('c.jpg', 2, 'cut_top'),
  flag('d.jpg', 3, 'base_not_in_view'),
  flag('d.jpg', 3, 'background_busy', { percent: 8 }),
  flag('e.jpg', 4, 'repeats', { other: 4, other_name: 'd.jpg' }),
  flag('f.jpg', 5, 'skips', { other: 5, other_name: 'e.jpg' }),
  flag('g.jpg', 6, 'other_size', { width: 4000, height: 3000, set_width: 3000, set_height: 4000 }),
  flag('h.jpg', 7, 'other_camera', { camera: 'Phone B', set_camera: 'Phone A' }),
  flag('i.jpg', 8, 'other_zoom', { focal_mm: 52, set_focal_mm: 26 }),
];

afterEach(() => setLanguage('en'));

describe('photo check words', () => {
  it('has every flag in every language, each with its values filled in', () => {
    for (const lang of LANGUAGES) {
      setLanguage(lang);
      for (const f of ALL) {
        expect(has(f.key), f.key).toBe(true);
        const text = flagText(f);
        expect(text, `${lang} ${f.key}`).not.toMatch(/\{\w+\}/);
        expect(text, `${lang} ${f.key}`).toContain(String(f.values.number));
      }
    }
  });

  it('says what to do, with the numbers in the language', () => {
    expect(flagText(ALL[0])).toBe('Retake photo 1: it is blurred (its outline is 7.3 px soft, the others 3.2 px). Hold the camera still, use the timer, and let it focus on the model.');
    setLanguage('fr');
    expect(flagText(ALL[0])).toMatch(/^Refaites la photo 1 : elle est floue \(son contour est flou sur 7,3 px/);
    expect(flagText(ALL[10])).toContain('4000 × 3000'); // grouped from five digits only, as the app writes 1830 ml
  });

  it('groups the flags by photo, in order, and counts them', () => {
    const by = flagsByPhoto(ALL);
    expect([...by.keys()]).toEqual(['a.jpg', 'b.jpg', 'c.jpg', 'd.jpg', 'e.jpg', 'f.jpg', 'g.jpg', 'h.jpg', 'i.jpg']);
    expect(by.get('a.jpg')!.map((f) => f.key)).toEqual(['photo_check.blurred', 'photo_check.too_dark']);
    expect(summaryText([])).toBe('Photo check: nothing to retake.');
    expect(summaryText(ALL.slice(0, 1))).toMatch(/^Photo check: 1 problem to look at/);
    expect(summaryText(ALL)).toMatch(/^Photo check: 13 problems to look at/);
  });
});
