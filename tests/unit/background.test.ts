// "What the app saw": the learned background's picture and what it says.
import { describe, expect, it } from 'vitest';
import '../../web/i18n/catalogue.js';
import { backgroundPixels, backgroundSummary } from '../../web/app/background.js';
import { has } from '../../web/i18n/index.js';
import type { LearnedBackground } from '../../web/core/types.js';

function learned(over: Partial<LearnedBackground['meta']> = {}, edges: LearnedBackground['edges'] = null): LearnedBackground {
  const w = 4, h = 3;
  const rgb = new Float32Array(w * h * 3).fill(150);
  const model = new Uint8Array(w * h);
  model[5] = 1;
  return {
    meta: { width: w, height: h, factor: 7, gains: [[1, 1, 1], [1.1, 1.1, 1.1]], dark: false, noise: 0.5, model_contrast: 60, texture: 1, shadow_from_row: null, turntable_rgb: null, marks: [], ...over },
    rgb, model, edges,
  };
}

describe('learned background', () => {
  it('says what was learned, and warns of a low contrast, a busy background, changing exposure', () => {
    expect(backgroundSummary(undefined).map((s) => s.key)).toEqual(['background.none']);
    expect(backgroundSummary(learned({ dark: true })).map((s) => s.key)).toEqual(['background.dark']);
    const plain = backgroundSummary(learned());
    expect(plain.map((s) => s.key)).toEqual(['background.learned', 'background.contrast', 'background.exposure']);
    expect(plain[0].values).toEqual({ views: 2 });
    expect(plain[2].values).toEqual({ pct: 10 });
    const hard = backgroundSummary(learned({ model_contrast: 30, texture: 12, gains: [[1, 1, 1]], turntable_rgb: [115, 80, 46] }, { upper: [], lower: [[10, 10]], side: [], bottom: [] }));
    expect(hard.map((s) => s.key)).toEqual(['background.learned', 'background.contrast.low', 'background.busy', 'background.turntable', 'background.shadow']);
    for (const s of [...plain, ...hard]) expect(has(s.key)).toBe(true);
  });
  it('draws the background, the model’s place tinted and the turntable’s edge marked', () => {
    const { width, height, rgba } = backgroundPixels(learned({}, { upper: [[7 * 2 + 3, 7 * 2 + 3]], lower: [], side: [], bottom: [] }));
    expect([width, height, rgba.length]).toEqual([4, 3, 48]);
    expect([...rgba.slice(0, 4)]).toEqual([150, 150, 150, 255]);
    const tinted = [...rgba.slice(5 * 4, 5 * 4 + 3)];
    expect(tinted[2]).toBeGreaterThan(tinted[0]);
    expect([...rgba.slice((2 * 4 + 2) * 4, (2 * 4 + 2) * 4 + 4)]).toEqual([255, 214, 0, 255]);
  });
});
