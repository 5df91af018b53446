// What the page says: photo messages, progress and status lines, the
// results summary, and the update flow.
import { describe, expect, it } from 'vitest';
import { PhotoList, angleText, countText, loadMessage, rejectedMessage } from '../../web/app/photos.js';
import { doneStatus, stageStatus, stageText } from '../../web/app/progress.js';
import { cameraHeightText, summaryItems } from '../../web/app/results.js';
import { watchForUpdates, type RegistrationLike, type WorkerLike } from '../../web/app/updates.js';
import type { Report } from '../../web/core/types.js';

describe('photo messages', () => {
  it('says how many were loaded, skipped and cannot be read', () => {
    expect(loadMessage({ added: 36, rejected: [], ignored: 2 }, 'drop')).toBe('36 photos loaded from the drop, in filename order. 2 other files were skipped.');
    expect(loadMessage({ added: 0, rejected: [], ignored: 1 }, 'folder')).toBe('No photos found in the folder. 1 other file was skipped.');
    expect(rejectedMessage([])).toBeNull();
    const r = [1, 2, 3, 4].map((i) => ({ name: `IMG_${i}.HEIC`, message: `IMG_${i}.HEIC is an HEIC photo, which tomolimb cannot read.` }));
    expect(rejectedMessage(r.slice(0, 1))).toBe(r[0].message);
    expect(rejectedMessage(r)).toBe('4 files cannot be read: IMG_1.HEIC, IMG_2.HEIC, IMG_3.HEIC, …. The first: IMG_1.HEIC is an HEIC photo, which tomolimb cannot read.');
  });
  it('counts, notes a hand-made order, gives each view its angle', () => {
    const l = new PhotoList();
    l.set(['a.jpg', 'b.jpg'].map((name) => ({ name, file: new Blob([]) })));
    expect(countText(l)).toBe('2 photos');
    l.reverse();
    expect(countText(l)).toBe('2 photos (order changed by hand)');
    expect(angleText(9, 36)).toBe('90°');
  });
});

const report = {
  height_mm: 245.44, volume_ml: 2012.7, views: 36, direction: 'ccw', direction_source: 'auto', method: 'hull', mm_per_px: 0.5123,
  mesh: { triangles: 12345, vertices: 6000, closed: true }, warnings: ['a', 'b'], levels: [],
  camera: { model: 'pinhole', camera_height_mm: 121.04, camera_height_source: 'refined from the base', camera_height_given_mm: 118 },
} as unknown as Report;

describe('progress and status', () => {
  it('says what each stage is doing and how long it took', () => {
    expect(stageStatus({ stage: 'prepare', done: 3, total: 36 })).toBe('Finding the model in photo 3 of 36…');
    expect(stageText({ stage: 'read', done: 36, total: 36 }, 1.234)).toBe('36/36 · 1.2 s');
    expect(stageText({ stage: 'read', done: 3, total: 36 }, 1.234)).toBe('3/36');
    expect(doneStatus(report, 4.56)).toBe('Done in 4.6 s: length 245.4 mm, volume 2013 ml, 2 warnings below.');
  });
});

describe('results summary', () => {
  it('lists the numbers and how the camera height was found', () => {
    const items = Object.fromEntries(summaryItems(report));
    expect(items['Views']).toBe('36, turning anticlockwise (found from the photos)');
    expect(items['Camera height']).toBe('121.0 mm (typed 118.0 mm, corrected from the base in the photos)');
    expect(items['Model']).toBe('12,345 triangles, closed');
    expect(cameraHeightText({ ...report.camera, model: 'orthographic', camera_height_source: 'from the base row' })).toBe('not used (orthographic)');
  });
});

class FakeWorker implements WorkerLike {
  state = 'installing';
  sent: unknown[] = [];
  private fns: (() => void)[] = [];
  postMessage(m: unknown) {
    this.sent.push(m);
  }
  addEventListener(_: 'statechange', fn: () => void) {
    this.fns.push(fn);
  }
  become(s: string) {
    this.state = s;
    this.fns.forEach((f) => f());
  }
}

describe('update flow', () => {
  it('offers a waiting version only to a controlled page, and takes it on request', () => {
    const w = new FakeWorker();
    let found: (() => void) | null = null;
    const reg: RegistrationLike = { waiting: null, installing: null, addEventListener: (_, fn) => (found = fn) };
    const offers: (() => void)[] = [];
    watchForUpdates(reg, () => true, (take) => offers.push(take));
    expect(offers).toHaveLength(0);
    reg.installing = w;
    found!();
    w.become('installed');
    expect(offers).toHaveLength(1);
    offers[0]();
    expect(w.sent).toEqual(['skip-waiting']);
    // The first install (no older version running the page) is not an update.
    const first = new FakeWorker();
    const none: (() => void)[] = [];
    watchForUpdates({ waiting: first, installing: null, addEventListener: () => {} }, () => false, (t) => none.push(t));
    expect(none).toHaveLength(0);
  });
});
