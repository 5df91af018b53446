// "How to take the photos": the photo guide, a modal dialog reachable from
// beside the drop zone before any photo is taken. A native <dialog> opened
// with showModal(): keyboard focus stays inside, Escape closes it, and
// focus goes back to the button that opened it. Its drawings are inline
// SVG (guide-pictures.ts) and its words the catalogue's (web/i18n
// messages/guide.ts), redrawn when the language changes.
import '../i18n/catalogue.js';
import { onLanguageChange, t } from '../i18n/index.js';
import { PICTURES, STEPS } from './guide-pictures.js';
import { $ } from './dom.js';

export function setUpGuide() {
  const open = $<HTMLButtonElement>('guide-open');
  const dialog = $<HTMLDialogElement>('guide');
  const fill = () => {
    open.textContent = t('guide.open');
    const title = document.createElement('h2');
    title.id = 'guide-title';
    title.textContent = t('guide.title');
    const intro = document.createElement('p');
    intro.textContent = t('guide.intro');
    const steps = document.createElement('ol');
    steps.className = 'guide-steps';
    for (const step of STEPS) {
      const li = document.createElement('li');
      li.dataset.step = step;
      const pic = document.createElement('div');
      pic.className = 'guide-pic';
      pic.innerHTML = PICTURES[step];
      const h = document.createElement('h3');
      h.textContent = t(`guide.${step}.title`);
      const p = document.createElement('p');
      p.textContent = t(`guide.${step}.text`);
      const words = document.createElement('div');
      words.append(h, p);
      li.append(pic, words);
      steps.append(li);
    }
    const close = document.createElement('button');
    close.type = 'button';
    close.className = 'guide-close';
    close.dataset.testid = 'guide-close';
    close.textContent = t('guide.close');
    close.addEventListener('click', () => dialog.close());
    dialog.replaceChildren(title, intro, steps, close);
  };
  fill();
  onLanguageChange(fill);
  open.addEventListener('click', () => {
    if (!dialog.open) dialog.showModal();
    dialog.querySelector<HTMLButtonElement>('.guide-close')?.focus();
  });
  // A click on the backdrop (outside the dialog's box) closes it too.
  dialog.addEventListener('click', (e) => {
    if (e.target === dialog) {
      const r = dialog.getBoundingClientRect();
      const inside = e.clientX >= r.left && e.clientX <= r.right && e.clientY >= r.top && e.clientY <= r.bottom;
      if (!inside) dialog.close();
    }
  });
  dialog.addEventListener('close', () => open.focus());
}
