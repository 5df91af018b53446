// The photo set as the user sees it: natural filename order by default,
// reorderable, with files the app cannot read named and explained.
import { naturalCompare, looksLikePhoto } from '../core/order.js';
import { t, tn } from '../i18n/index.js';

export interface PhotoEntry {
  id: number;
  /** File name (without folders). */
  name: string;
  /** Path inside a dropped folder, when known. */
  path: string;
  file: Blob;
}

export interface Rejected {
  name: string;
  message: string;
}

export interface AddResult {
  added: number;
  rejected: Rejected[];
  /** Files that are not photos at all (notes, hidden files): skipped quietly. */
  ignored: number;
}

const READABLE = /\.(jpe?g|png)$/i;

/** Why a file cannot be used, in words for the user, or null if it can. */
export function unsupportedReason(name: string): string | null {
  if (READABLE.test(name)) return null;
  const ext = (name.match(/\.([^.]+)$/)?.[1] ?? '').toLowerCase();
  if (ext === 'heic' || ext === 'heif') {
    return t('photos.heic', { name });
  }
  const label: Record<string, string> = { tif: 'TIFF', tiff: 'TIFF', webp: 'WebP', bmp: 'BMP', gif: 'GIF', avif: 'AVIF', dng: 'RAW', cr2: 'RAW', nef: 'RAW', arw: 'RAW' };
  const kind = label[ext] ?? (ext ? ext.toUpperCase() : '');
  return kind ? t('photos.unreadable', { name, kind }) : t('photos.unreadable_unknown', { name });
}

export class PhotoList {
  items: PhotoEntry[] = [];
  private nextId = 1;

  /** Replace the set with these files, in natural filename order. */
  set(files: { name: string; path?: string; file: Blob }[]): AddResult {
    this.items = [];
    return this.add(files);
  }

  add(files: { name: string; path?: string; file: Blob }[]): AddResult {
    const rejected: Rejected[] = [];
    let ignored = 0;
    const fresh: PhotoEntry[] = [];
    for (const f of files) {
      const name = f.name.split(/[\\/]/).pop() ?? f.name;
      if (!looksLikePhoto(name)) {
        ignored++;
        continue;
      }
      const why = unsupportedReason(name);
      if (why) {
        rejected.push({ name, message: why });
        continue;
      }
      fresh.push({ id: this.nextId++, name, path: f.path ?? name, file: f.file });
    }
    this.items = [...this.items, ...fresh];
    this.sortByName();
    return { added: fresh.length, rejected, ignored };
  }

  sortByName() {
    this.items.sort((a, b) => naturalCompare(a.path, b.path));
  }

  /** Whether the current order is the natural filename order. */
  isNaturalOrder(): boolean {
    for (let i = 1; i < this.items.length; i++) {
      if (naturalCompare(this.items[i - 1].path, this.items[i].path) > 0) return false;
    }
    return true;
  }

  move(index: number, delta: number): number {
    const to = index + delta;
    if (index < 0 || index >= this.items.length || to < 0 || to >= this.items.length) return index;
    const [it] = this.items.splice(index, 1);
    this.items.splice(to, 0, it);
    return to;
  }

  remove(index: number) {
    this.items.splice(index, 1);
  }

  reverse() {
    this.items.reverse();
  }

  /** Rotate so that the photo at `index` becomes the first view. */
  startAt(index: number) {
    if (index <= 0 || index >= this.items.length) return;
    this.items = [...this.items.slice(index), ...this.items.slice(0, index)];
  }

  clear() {
    this.items = [];
  }

  get length() {
    return this.items.length;
  }
}

/** Where photos were taken from: the message key of the words for it. */
export type PhotoSource = 'files' | 'folder' | 'drop' | 'sample' | 'case';

/** What the page says after photos were taken from `source`. */
export function loadMessage(r: AddResult, source: PhotoSource): string {
  const from = t(`photos.source.${source}`);
  const bits: string[] = [];
  if (r.added) bits.push(tn('photos.loaded', r.added, { source: from }));
  else bits.push(t('photos.none_found', { source: from }));
  if (r.ignored) bits.push(tn('photos.skipped', r.ignored));
  return bits.join(' ');
}

/** One message for the files that cannot be read, or null when all can. */
export function rejectedMessage(rejected: Rejected[]): string | null {
  const n = rejected.length;
  if (n === 0) return null;
  const first = rejected[0];
  if (n === 1) return first.message;
  const names = rejected.slice(0, 3).map((x) => x.name).join(', ') + (n > 3 ? ', …' : '');
  return t('photos.cannot_read_many', { count: n, names, first: first.message });
}

/** "36 photos", noting an order changed by hand. */
export function countText(list: PhotoList): string {
  const n = list.length;
  const count = tn('photos.count', n);
  return n && !list.isNaturalOrder() ? t('photos.count_reordered', { count }) : count;
}

/** The turntable angle of view i of n, as the list shows it. */
export function angleText(i: number, n: number): string {
  return `${Math.round((i * 360) / n)}°`;
}
