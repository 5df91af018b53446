// "What the app saw": the background learned from the photos, drawn with the
// model's usual place and the turntable's edge, and what it says in words
// (web/app/background.ts), in the page's language.
import type { LearnedBackground } from '../core/types.js';
import { backgroundPixels, backgroundSummary } from '../app/background.js';
import { onLanguageChange, t } from '../i18n/index.js';

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;

export class BackgroundView {
  private bg: LearnedBackground | undefined;
  private shown = false;

  constructor() {
    onLanguageChange(() => {
      if (this.shown) this.words();
    });
  }

  show(bg: LearnedBackground | undefined) {
    this.bg = bg;
    this.shown = true;
    const canvas = $<HTMLCanvasElement>('background-canvas');
    const usable = !!bg && !bg.meta.dark;
    canvas.hidden = !usable;
    if (usable && bg) {
      const { width, height, rgba } = backgroundPixels(bg);
      canvas.width = width;
      canvas.height = height;
      const ctx = canvas.getContext('2d');
      if (ctx) ctx.putImageData(new ImageData(rgba, width, height), 0, 0);
    }
    this.words();
  }

  private words() {
    $('background-title').textContent = t('background.title');
    $('background-caption').textContent = t('background.caption');
    $('background-caption').hidden = $<HTMLCanvasElement>('background-canvas').hidden;
    $('background-canvas').setAttribute('aria-label', t('background.alt'));
    const list = $('background-said');
    list.replaceChildren(
      ...backgroundSummary(this.bg).map((s) => {
        const li = document.createElement('li');
        li.textContent = t(s.key, s.values);
        return li;
      }),
    );
  }
}
