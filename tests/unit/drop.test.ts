// Dropped folders are walked to their files, with paths, batch by batch.
import { describe, expect, it } from 'vitest';
import { walkEntries, type EntryLike } from '../../web/app/drop.js';

const file = (name: string): EntryLike => ({ isFile: true, isDirectory: false, name, file: (ok) => ok(new File(['x'], name)) });
function dir(name: string, kids: EntryLike[], batch = 2): EntryLike {
  return {
    isFile: false,
    isDirectory: true,
    name,
    createReader() {
      let at = 0;
      return {
        readEntries(ok) {
          ok(kids.slice(at, at + batch));
          at += batch;
        },
      };
    },
  };
}

describe('walkEntries', () => {
  it('walks folders to their files, in batches, keeping the paths', async () => {
    const got = await walkEntries([dir('set', [file('b.jpg'), dir('2', [file('c.jpg')]), file('a.jpg')]), file('top.jpg')]);
    expect(got.map((p) => p.path)).toEqual(['set/b.jpg', 'set/2/c.jpg', 'set/a.jpg', 'top.jpg']);
    expect(got[1].name).toBe('c.jpg');
  });
  it('passes on a file that cannot be read', async () => {
    const bad: EntryLike = { isFile: true, isDirectory: false, name: 'x.jpg', file: (_, fail) => fail(new Error('gone')) };
    await expect(walkEntries([bad])).rejects.toThrow('gone');
  });
});
