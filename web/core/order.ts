// Natural filename order: IMG_2.jpg before IMG_10.jpg, case-insensitive,
// so photos numbered by the camera come in the order they were taken.
const collator = new Intl.Collator('en', { numeric: true, sensitivity: 'base' });

export function naturalCompare(a: string, b: string): number {
  return collator.compare(a, b) || (a < b ? -1 : a > b ? 1 : 0);
}

export function naturalSort<T>(items: T[], name: (t: T) => string): T[] {
  return [...items].sort((x, y) => naturalCompare(name(x), name(y)));
}

const PHOTO_EXT = /\.(jpe?g|png|heic|heif|tiff?|webp|bmp|gif|avif|dng|cr2|nef|arw)$/i;

/** Whether a file in a dropped or named folder looks like a photo. */
export function looksLikePhoto(name: string): boolean {
  const base = name.split(/[\\/]/).pop() ?? name;
  return !base.startsWith('.') && PHOTO_EXT.test(base);
}
