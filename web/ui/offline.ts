// The edition line, and for the hosted edition the service worker: the app
// works offline after one visit, and a new version waits until the user
// presses "Update now" (web/app/updates.ts holds the flow).
import { watchForUpdates } from '../app/updates.js';
import { onLanguageChange, t } from '../i18n/index.js';
import { $ } from './dom.js';

export function setUpEdition(edition: 'hosted' | 'single') {
  const say = () => ($('edition').textContent = t(edition === 'single' ? 'offline.single' : 'offline.hosted'));
  say();
  onLanguageChange(say);
  // The one-file edition has no server to load the sample from.
  if (edition === 'single') $('load-sample').hidden = true;
  else $('single-link').hidden = false;
}

export function registerServiceWorker() {
  if (!('serviceWorker' in navigator) || location.protocol === 'file:') return;
  let reloading = false;
  navigator.serviceWorker.addEventListener('controllerchange', () => {
    if (reloading) location.reload();
  });
  navigator.serviceWorker
    .register('./sw.js')
    .then((reg) => {
      watchForUpdates(
        reg,
        () => !!navigator.serviceWorker.controller,
        (take) => {
          $('update').hidden = false;
          $('update-now').onclick = () => {
            reloading = true;
            take();
          };
        },
      );
      // Look for a new version now and then while the page stays open.
      setInterval(() => void reg.update().catch(() => {}), 60 * 60 * 1000);
    })
    .catch(() => {});
}
