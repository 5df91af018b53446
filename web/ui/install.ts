// Installing tomolimb. The hosted edition is a PWA (manifest, service
// worker): where the browser offers to install it, it fires
// `beforeinstallprompt`, and the page shows its own "Install tomolimb"
// button, which asks the browser's prompt; after the install
// (`appinstalled`) the button goes. The one-file edition cannot be
// installed, and says instead how to run it from a USB stick.
import '../i18n/catalogue.js';
import { onLanguageChange, t } from '../i18n/index.js';
import { $ } from './dom.js';

/** Chromium's event (not in TypeScript's DOM library). */
interface InstallPrompt extends Event {
  prompt(): Promise<unknown>;
}

export function setUpInstall(edition: 'hosted' | 'single') {
  const button = $<HTMLButtonElement>('install');
  const note = $('install-note');
  const usb = $('usb-note');
  let installed = false;
  const words = () => {
    button.textContent = t('install.button');
    button.title = t('install.help');
    usb.textContent = t('install.usb');
    if (installed) note.textContent = t('install.done');
  };
  words();
  onLanguageChange(words);
  if (edition === 'single') {
    usb.hidden = false;
    return;
  }
  let offer: InstallPrompt | null = null;
  window.addEventListener('beforeinstallprompt', (e) => {
    // The page's own button instead of the browser's mini-infobar.
    e.preventDefault();
    offer = e as InstallPrompt;
    button.hidden = false;
  });
  button.addEventListener('click', async () => {
    const o = offer;
    if (!o) return;
    // A prompt can be shown once: a new offer comes as a new event.
    offer = null;
    button.hidden = true;
    try {
      await o.prompt();
    } catch {
      // The browser refused (already shown): nothing to do.
    }
  });
  window.addEventListener('appinstalled', () => {
    offer = null;
    installed = true;
    button.hidden = true;
    note.textContent = t('install.done');
    note.hidden = false;
  });
}
