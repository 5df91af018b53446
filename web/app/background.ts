// The background the app learned from the photos, for "What the app saw":
// its picture (the colour at every thumbnail pixel, the model's usual place
// tinted, the turntable's edges marked) and what it says in words.
import type { LearnedBackground } from '../core/types.js';
import type { Values } from '../i18n/index.js';

/** One line about the learned background: a message key and its values. */
export interface Said {
  key: string;
  values?: Values;
}

/** What the learned background tells the user, in order. */
export function backgroundSummary(bg: LearnedBackground | undefined): Said[] {
  if (!bg) return [{ key: 'background.none' }];
  const m = bg.meta;
  if (m.dark) return [{ key: 'background.dark' }];
  const out: Said[] = [{ key: 'background.learned', values: { views: m.gains.length } }];
  // The model's contrast against the background and the background's own
  // texture, as the learner measured them (colour distance, 0-441).
  const contrast = Math.round(m.model_contrast);
  out.push({ key: contrast < 45 ? 'background.contrast.low' : 'background.contrast', values: { contrast } });
  if (m.texture > 0.25 * m.model_contrast) out.push({ key: 'background.busy' });
  if (bg.edges) out.push({ key: 'background.turntable' });
  if (m.turntable_rgb) out.push({ key: 'background.shadow' });
  const gains = m.gains.map((g) => (g[0] + g[1] + g[2]) / 3);
  const spread = gains.length ? Math.max(...gains) / Math.min(...gains) - 1 : 0;
  if (spread > 0.02) out.push({ key: 'background.exposure', values: { pct: Math.round(spread * 100) } });
  return out;
}

/**
 * The learned background as RGBA pixels (thumbnail size): its colours, the
 * model's usual place tinted blue, and the turntable's edges (working
 * pixels, scaled down by the thumbnail's factor) in yellow.
 */
export function backgroundPixels(bg: LearnedBackground): { width: number; height: number; rgba: Uint8ClampedArray<ArrayBuffer> } {
  const { width: w, height: h, factor } = bg.meta;
  const rgba = new Uint8ClampedArray(new ArrayBuffer(w * h * 4));
  for (let p = 0; p < w * h; p++) {
    let r = bg.rgb[p * 3], g = bg.rgb[p * 3 + 1], b = bg.rgb[p * 3 + 2];
    if (bg.model[p]) {
      r = 0.6 * r + 0.4 * 40;
      g = 0.6 * g + 0.4 * 110;
      b = 0.6 * b + 0.4 * 220;
    }
    rgba.set([r, g, b, 255], p * 4);
  }
  const e = bg.edges;
  if (e) {
    for (const [x, y] of [...e.upper, ...e.lower, ...e.side, ...(e.bottom ?? [])]) {
      const tx = Math.round(x / factor - 0.5), ty = Math.round(y / factor - 0.5);
      if (tx >= 0 && ty >= 0 && tx < w && ty < h) rgba.set([255, 214, 0, 255], (ty * w + tx) * 4);
    }
  }
  return { width: w, height: h, rgba };
}
