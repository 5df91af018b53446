// Step 1 on the page: photos chosen, dropped (folders walked) or loaded as
// the sample; the list with thumbnails, turntable angles, reordering by
// keyboard, and each photo's error next to it.
import { PhotoList, angleText, countText, loadMessage, rejectedMessage, unsupportedReason, type PhotoEntry, type PhotoSource } from '../app/photos.js';
import { onLanguageChange, t } from '../i18n/index.js';
import { filesFromDrop, type Picked } from '../app/drop.js';
import { $ } from './dom.js';
import type { PhotoFlag, Thumbnail } from '../core/types.js';
import { flagText } from '../app/photo-check.js';

export interface PhotoListDeps {
  /** A build is running: the list is frozen. */
  busy(): boolean;
  /** A new set was taken (read its EXIF, start the workers). */
  onTaken(): Promise<void>;
  /** The user asked what the app saw in this photo. */
  onInspect(name: string): void;
  /** The photos' order changed (sorted, reversed, moved, removed). */
  onReorder?(): void;
}

const THUMB_WIDTH = 96;

/** Where a core thumbnail is put before it is scaled into the list (one for all). */
let scratch: HTMLCanvasElement | null = null;

export class PhotoListView {
  readonly list = new PhotoList();
  private thumbs = new Map<number, HTMLCanvasElement>();
  private photoErrors = new Map<string, () => string>();
  /** The error about the photo set, as the function that says it. */
  private setError: (() => string) | null = null;
  /** The photo check's flags by photo name. */
  private flags = new Map<string, PhotoFlag[]>();
  private order = '';
  private thumbQueue: PhotoEntry[] = [];
  private thumbBusy = false;
  /** What the last load said, to say it again in another language. */
  private loaded: (() => string) | null = null;

  constructor(private deps: PhotoListDeps) {
    onLanguageChange(() => {
      if (this.loaded) $('photos-msg').textContent = this.loaded();
      if (this.setError) $('photos-error').textContent = this.setError();
      this.render();
    });
    const picked = (input: HTMLInputElement, path: (f: File) => string, source: PhotoSource) =>
      input.addEventListener('change', () => {
        const files = [...(input.files ?? [])].map((f) => ({ name: f.name, path: path(f), file: f }));
        void this.take(files, source);
        input.value = '';
      });
    picked($<HTMLInputElement>('photos-input'), (f) => f.name, 'files');
    picked($<HTMLInputElement>('folder-input'), (f) => f.webkitRelativePath || f.name, 'folder');
    const drop = $('drop');
    for (const ev of ['dragenter', 'dragover']) {
      document.addEventListener(ev, (e) => {
        e.preventDefault();
        drop.classList.add('over');
      });
    }
    document.addEventListener('dragleave', (e) => {
      if (!(e as DragEvent).relatedTarget) drop.classList.remove('over');
    });
    document.addEventListener('drop', async (e) => {
      e.preventDefault();
      drop.classList.remove('over');
      const dt = (e as DragEvent).dataTransfer;
      if (dt) void this.take(await filesFromDrop(dt), 'drop');
    });
    // Past the list to the set-up: its heading takes the focus, so the next Tab is the set-up's first field.
    $('skip-photos').addEventListener('click', (e) => {
      e.preventDefault();
      $('h-cal').focus();
    });
    $('sort-name').addEventListener('click', () => (this.list.sortByName(), this.render()));
    $('reverse').addEventListener('click', () => (this.list.reverse(), this.render()));
    $('clear-photos').addEventListener('click', () => {
      this.list.clear();
      this.thumbs.clear();
      this.flags = new Map();
      $('photos-msg').textContent = '';
      this.loaded = null;
      this.render();
    });
  }

  /** A note under the drop zone (loading the sample), said again in another language. */
  note(text: (() => string) | null) {
    this.loaded = text;
    $('photos-msg').textContent = text?.() ?? '';
  }

  /** Replace the set with these files. */
  async take(files: Picked[], source: PhotoSource) {
    if (this.deps.busy()) return;
    const r = this.list.set(files);
    // A new set: its check starts afresh (not as a new order of the last one).
    this.order = '';
    this.flags = new Map();
    this.clearErrors();
    this.thumbs.clear();
    this.note(() => loadMessage(r, source));
    this.showError(r.rejected.length ? () => rejectedMessage(r.rejected.map((x) => ({ ...x, message: unsupportedReason(x.name) ?? x.message }))) ?? '' : null);
    this.render();
    // The thumbnails come from the photo check (drawThumbnail): the photo
    // workers make a small colour picture of every photo as they decode it.
    // fillThumbnails draws the rest once it has ended.
    await this.deps.onTaken();
  }

  /** The error about the photo set, under the drop zone (a function: said again in another language). */
  showError(error: string | (() => string) | null) {
    const el = $('photos-error');
    this.setError = typeof error === 'function' ? error : error === null ? null : () => error;
    const text = this.setError?.() ?? '';
    el.textContent = text;
    el.hidden = !text;
  }

  /** The photo check's flags, shown under each photo. */
  setFlags(flags: Map<string, PhotoFlag[]>) {
    const same = (a: Map<string, PhotoFlag[]>, b: Map<string, PhotoFlag[]>) => JSON.stringify([...a]) === JSON.stringify([...b]);
    if (same(flags, this.flags)) return;
    this.flags = flags;
    // The list is drawn again: keep the keyboard focus on the same control.
    const active = document.activeElement as HTMLElement | null;
    const li = active?.closest<HTMLLIElement>('#photo-list li');
    const at = li ? [...li.querySelectorAll('button')].indexOf(active as HTMLButtonElement) : -1;
    this.render();
    if (li && at >= 0) $('photo-list').querySelectorAll<HTMLLIElement>(`li[data-id="${li.dataset.id}"]`)[0]?.querySelectorAll('button')[at]?.focus();
  }

  /** An error next to one photo. */
  setPhotoError(name: string, error: string | (() => string)) {
    this.photoErrors.set(name, typeof error === 'function' ? error : () => error);
    this.render();
  }

  clearErrors() {
    this.showError(null);
    this.photoErrors.clear();
    this.render();
  }

  setBusy(busy: boolean) {
    for (const id of ['photos-input', 'folder-input', 'sort-name', 'reverse', 'clear-photos']) $<HTMLInputElement>(id).disabled = busy;
    this.render();
    if (!busy) void this.pumpThumbnails();
  }

  render() {
    const n = this.list.length;
    $('photo-tools').hidden = n === 0;
    $('photo-count').textContent = countText(this.list);
    $('photo-list').replaceChildren(...this.list.items.map((p, i) => this.item(p, i, n)));
    const order = this.list.items.map((p) => p.id).join(',');
    if (order !== this.order) {
      const taken = this.order === '';
      this.order = order;
      if (!taken && n) this.deps.onReorder?.();
    }
  }

  private item(p: PhotoEntry, i: number, n: number): HTMLLIElement {
    const li = document.createElement('li');
    li.dataset.id = String(p.id);
    let c = this.thumbs.get(p.id);
    if (!c) {
      c = document.createElement('canvas');
      c.width = THUMB_WIDTH;
      c.height = 72;
      c.className = 'thumb';
      c.setAttribute('aria-hidden', 'true');
      this.thumbs.set(p.id, c);
    }
    const label = document.createElement('button');
    label.type = 'button';
    label.className = 'pname linkish';
    label.textContent = `${i + 1}. ${p.name}`;
    label.title = t('photos.show_seen', { path: p.path });
    label.addEventListener('click', () => this.deps.onInspect(p.name));
    const angle = document.createElement('span');
    angle.className = 'angle';
    angle.textContent = angleText(i, n);
    const tools = document.createElement('span');
    tools.className = 'ptools';
    const btn = (text: string, aria: string, fn: () => void, disabled = false) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = text;
      b.setAttribute('aria-label', aria);
      b.title = aria;
      b.disabled = disabled || this.deps.busy();
      b.addEventListener('click', fn);
      return b;
    };
    // Focus stays on the moved photo's button (or its first one at an end).
    const refocus = (id: number, which: number) => {
      this.render();
      const el = $('photo-list').querySelector(`li[data-id="${id}"] .ptools button:nth-child(${which})`) as HTMLButtonElement | null;
      (el && !el.disabled ? el : ($('photo-list').querySelector(`li[data-id="${id}"] button`) as HTMLButtonElement | null))?.focus();
    };
    tools.append(
      btn('↑', t('photos.move_earlier', { name: p.name }), () => (this.list.move(i, -1), refocus(p.id, 1)), i === 0),
      btn('↓', t('photos.move_later', { name: p.name }), () => (this.list.move(i, 1), refocus(p.id, 2)), i === n - 1),
      btn('✕', t('photos.remove', { name: p.name }), () => {
        this.list.remove(i);
        this.render();
        const next = $('photo-list').querySelectorAll('li')[Math.min(i, this.list.length - 1)]?.querySelector('button') as HTMLButtonElement | undefined;
        (next ?? ($('photos-input').previousElementSibling as HTMLElement))?.focus();
      }),
    );
    li.append(c, label, angle, tools);
    const flags = this.flags.get(p.name) ?? [];
    if (flags.length) {
      li.classList.add('has-flag');
      for (const f of flags) {
        const e = document.createElement('p');
        e.className = 'photo-flag';
        e.dataset.testid = 'photo-flag';
        e.dataset.flag = f.key;
        e.textContent = flagText(f);
        li.append(e);
      }
    }
    const err = this.photoErrors.get(p.name);
    if (err) {
      li.classList.add('has-error');
      const e = document.createElement('p');
      e.className = 'field-error';
      e.textContent = err();
      li.append(e);
    }
    return li;
  }

  /**
   * Photo `id`'s thumbnail from the core's colour thumbnail (RGB, made as
   * the photo was decoded), unless it has one: no second decoding of the
   * whole photo by the browser (a 12 MP photo is 48 MB of pixels).
   */
  drawThumbnail(id: number, thumb: Thumbnail) {
    const c = this.thumbs.get(id);
    const { width, height, data } = thumb;
    if (!c || c.dataset.done || !width || !height || data.length < width * height * 3) return;
    const img = new ImageData(width, height);
    const d = img.data;
    for (let i = 0, o = 0; o < d.length; i += 3, o += 4) {
      d[o] = data[i];
      d[o + 1] = data[i + 1];
      d[o + 2] = data[i + 2];
      d[o + 3] = 255;
    }
    scratch ??= document.createElement('canvas');
    scratch.width = width;
    scratch.height = height;
    const from = scratch.getContext('2d');
    if (!from) return;
    from.putImageData(img, 0, 0);
    c.height = Math.max(1, Math.round((height * THUMB_WIDTH) / width));
    const to = c.getContext('2d');
    if (!to) return;
    to.drawImage(scratch, 0, 0, c.width, c.height);
    c.dataset.done = '1';
  }

  /** The photos still without a thumbnail (the check did not reach them): decoded here, one at a time. */
  fillThumbnails() {
    this.thumbQueue = this.list.items.filter((p) => !this.thumbs.get(p.id)?.dataset.done);
    if (!this.thumbBusy) void this.pumpThumbnails();
  }

  /** Thumbnails one at a time, paused while a build runs. */
  private async pumpThumbnails() {
    if (this.thumbBusy) return;
    this.thumbBusy = true;
    while (this.thumbQueue.length && !this.deps.busy()) {
      const p = this.thumbQueue.shift()!;
      const c = this.thumbs.get(p.id);
      if (!c || c.dataset.done || !('createImageBitmap' in window)) continue;
      try {
        const bmp = await createImageBitmap(p.file, { resizeWidth: THUMB_WIDTH, resizeQuality: 'low' });
        c.height = Math.max(1, Math.round((bmp.height * THUMB_WIDTH) / bmp.width));
        c.getContext('2d')!.drawImage(bmp, 0, 0, c.width, c.height);
        c.dataset.done = '1';
        bmp.close();
      } catch {
        // Unreadable here too: the build will say why.
      }
    }
    this.thumbBusy = false;
  }
}
