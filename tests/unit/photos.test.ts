import { describe, expect, it } from 'vitest';
import { PhotoList, unsupportedReason } from '../../web/app/photos.js';

const f = (name: string, path?: string) => ({ name, path, file: new Blob([name]) });

describe('PhotoList', () => {
  it('orders photos by natural filename order, case-insensitive', () => {
    const l = new PhotoList();
    const r = l.set([f('IMG_10.jpg'), f('img_2.JPG'), f('IMG_1.jpeg'), f('IMG_100.png')]);
    expect(r.added).toBe(4);
    expect(l.items.map((p) => p.name)).toEqual(['IMG_1.jpeg', 'img_2.JPG', 'IMG_10.jpg', 'IMG_100.png']);
    expect(l.isNaturalOrder()).toBe(true);
  });

  it('orders by folder path, then name, for dropped folders', () => {
    const l = new PhotoList();
    l.set([f('b.jpg', 'set/2/b.jpg'), f('a.jpg', 'set/10/a.jpg'), f('c.jpg', 'set/2/c.jpg')]);
    expect(l.items.map((p) => p.path)).toEqual(['set/2/b.jpg', 'set/2/c.jpg', 'set/10/a.jpg']);
  });

  it('skips files that are not photos and explains the ones it cannot read', () => {
    const l = new PhotoList();
    const r = l.set([f('notes.txt'), f('.DS_Store'), f('a.jpg'), f('IMG_0001.HEIC'), f('scan.tiff')]);
    expect(r.added).toBe(1);
    expect(r.ignored).toBe(2);
    expect(r.rejected.map((x) => x.name)).toEqual(['IMG_0001.HEIC', 'scan.tiff']);
    expect(r.rejected[0].message).toMatch(/HEIC/);
    expect(r.rejected[0].message).toMatch(/export the photos as JPEG/i);
    expect(r.rejected[1].message).toMatch(/TIFF/);
  });

  it('moves, reverses, rotates and removes, and can be put back in name order', () => {
    const l = new PhotoList();
    l.set(['v1.jpg', 'v2.jpg', 'v3.jpg', 'v4.jpg'].map((n) => f(n)));
    expect(l.move(0, -1)).toBe(0); // no move before the first
    expect(l.move(3, 1)).toBe(3); // nor after the last
    expect(l.move(1, 1)).toBe(2);
    expect(l.items.map((p) => p.name)).toEqual(['v1.jpg', 'v3.jpg', 'v2.jpg', 'v4.jpg']);
    expect(l.isNaturalOrder()).toBe(false);
    l.sortByName();
    expect(l.isNaturalOrder()).toBe(true);
    l.reverse();
    expect(l.items[0].name).toBe('v4.jpg');
    l.sortByName();
    l.startAt(2);
    expect(l.items.map((p) => p.name)).toEqual(['v3.jpg', 'v4.jpg', 'v1.jpg', 'v2.jpg']);
    l.remove(0);
    expect(l.length).toBe(3);
  });

  it('set replaces, add appends and keeps order', () => {
    const l = new PhotoList();
    l.set([f('a2.jpg')]);
    l.add([f('a1.jpg')]);
    expect(l.items.map((p) => p.name)).toEqual(['a1.jpg', 'a2.jpg']);
    l.set([f('b.jpg')]);
    expect(l.items.map((p) => p.name)).toEqual(['b.jpg']);
  });

  it('accepts JPEG and PNG only', () => {
    expect(unsupportedReason('x.JPG')).toBeNull();
    expect(unsupportedReason('x.png')).toBeNull();
    expect(unsupportedReason('x.webp')).toMatch(/WebP/);
    expect(unsupportedReason('x.dng')).toMatch(/RAW/);
  });
});
