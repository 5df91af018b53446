// "Load sample": the bundled OpenLimbTT photo set and its calibration.
import type { CalibrationForm } from './calibration-form.js';
import type { PhotoListView } from './photo-list.js';
import { $ } from './dom.js';

export async function loadSample(photos: PhotoListView, form: CalibrationForm) {
  const btn = $<HTMLButtonElement>('load-sample');
  btn.disabled = true;
  $('photos-msg').textContent = 'Loading the sample…';
  try {
    const meta = await (await fetch('./sample/sample.json')).json();
    const n = meta.calibration.views as number;
    const names = Array.from({ length: n }, (_, i) => `view_${String(i).padStart(3, '0')}.jpg`);
    const files = await Promise.all(
      names.map(async (name) => {
        const res = await fetch(`./sample/${name}`);
        if (!res.ok) throw new Error(`${name} is missing (${res.status})`);
        return { name, path: name, file: new File([await res.blob()], name, { type: 'image/jpeg' }) };
      }),
    );
    form.applySample(meta.calibration);
    await photos.take(files, 'the sample');
    form.settleSampleFocal();
    $('attribution').textContent = meta.attribution ?? '';
  } catch (e) {
    photos.showError(`The sample could not be loaded (${(e as Error).message}).`);
    $('photos-msg').textContent = '';
  } finally {
    btn.disabled = false;
  }
}
