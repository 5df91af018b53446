// "Load sample": the bundled OpenLimbTT photo set and its calibration.
import type { CalibrationForm } from './calibration-form.js';
import type { PhotoListView } from './photo-list.js';
import { t } from '../i18n/index.js';
import { $ } from './dom.js';

export async function loadSample(photos: PhotoListView, form: CalibrationForm) {
  const btn = $<HTMLButtonElement>('load-sample');
  btn.disabled = true;
  photos.note(() => t('photos.loading_sample'));
  try {
    const meta = await (await fetch('./sample/sample.json')).json();
    const n = meta.calibration.views as number;
    const names = Array.from({ length: n }, (_, i) => `view_${String(i).padStart(3, '0')}.jpg`);
    const files = await Promise.all(
      names.map(async (name) => {
        const res = await fetch(`./sample/${name}`);
        if (!res.ok) throw new Error(t('photos.sample_missing', { name, status: String(res.status) }));
        return { name, path: name, file: new File([await res.blob()], name, { type: 'image/jpeg' }) };
      }),
    );
    form.applySample(meta.calibration);
    await photos.take(files, 'sample');
    form.settleSampleFocal();
    $('attribution').textContent = meta.attribution ?? '';
  } catch (e) {
    const detail = (e as Error).message;
    photos.showError(() => t('photos.sample_failed', { detail }));
    photos.note(null);
  } finally {
    btn.disabled = false;
  }
}
