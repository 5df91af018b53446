// Bad input gets one plain line naming the file or flag and the problem,
// exit 3 (usage errors exit 2), no stack trace, and nothing written.
import { describe, it, expect, beforeAll } from 'vitest';
import { copyFileSync, existsSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { render, tomolimb, tempDir } from './helpers.js';

const SMALL = ['--views', '12', '--distance-mm', '700', '--focal-35mm', '50', '--width', '240', '--height', '400', '--camera-height-mm', '60'];
let good: string;

beforeAll(() => {
  good = render(['--shape', 'cylinder:r=30,h=80', ...SMALL]).dir;
});

function photos(dir: string) {
  return readdirSync(dir).filter((f) => f.endsWith('.jpg')).sort();
}

/** A copy of the good set, changed by `edit`. */
function variant(edit: (dir: string, files: string[]) => void): string {
  const dir = tempDir('bad');
  for (const f of photos(good)) copyFileSync(join(good, f), join(dir, f));
  edit(dir, photos(dir));
  return dir;
}

function expectFailure(args: string[], code: number, pattern: RegExp) {
  const out = tempDir('out');
  const r = tomolimb(['reconstruct', ...args, '--out', out]);
  const lines = r.stderr.trim().split('\n');
  expect(r.status, r.stderr).toBe(code);
  expect(lines, r.stderr).toHaveLength(1);
  expect(lines[0]).toMatch(pattern);
  expect(r.stderr).not.toMatch(/\bat .+:\d+:\d+|panicked|RuntimeError|unreachable/);
  expect(r.stdout).toBe('');
  expect(existsSync(join(out, 'model.stl')) || existsSync(join(out, 'report.json'))).toBe(false);
}

const CAL = ['--distance-mm', '700', '--camera-height-mm', '60'];

describe('unusable input exits 3 with one line', () => {
  it('an empty folder', () => {
    const dir = tempDir('empty');
    expectFailure([dir, ...CAL], 3, /empty.*holds no photos/);
  });
  it('fewer than 8 photos', () => {
    const six = photos(good).slice(0, 6).map((f) => join(good, f));
    expectFailure([...six, ...CAL], 3, /only 6 photos/);
  });
  it('photos of different sizes', () => {
    const other = render(['--shape', 'cylinder:r=30,h=80', ...SMALL.slice(0, 6), '--width', '260', '--height', '400', '--camera-height-mm', '60']).dir;
    const dir = variant((d) => copyFileSync(join(other, 'view_005.jpg'), join(d, 'view_005.jpg')));
    expectFailure([dir, ...CAL], 3, /view_005\.jpg: is 260 x 400 pixels, unlike the first photo/);
  });
  it('a file that is not an image', () => {
    const dir = variant((d) => writeFileSync(join(d, 'view_004.jpg'), 'these are my notes, not a photo\n'));
    expectFailure([dir, ...CAL], 3, /view_004\.jpg: is not a JPEG or PNG image/);
  });
  it('a truncated JPEG', () => {
    const dir = variant((d) => {
      const b = readFileSync(join(d, 'view_007.jpg'));
      writeFileSync(join(d, 'view_007.jpg'), b.subarray(0, Math.floor(b.length * 0.6)));
    });
    expectFailure([dir, ...CAL], 3, /view_007\.jpg: .*(truncated|damaged)/);
  });
  it('a photo with no object (all dark)', () => {
    const dark = render(['--shape', 'cylinder:r=30,h=80', ...SMALL, '--albedo', '0', '--ambient', '0']).dir;
    const dir = variant((d) => copyFileSync(join(dark, 'view_003.jpg'), join(d, 'view_003.jpg')));
    expectFailure([dir, ...CAL], 3, /view_003\.jpg: .*no object/);
  });
  it('an object touching the frame edge', () => {
    const big = render(['--shape', 'cylinder:r=180,h=80', ...SMALL]).dir;
    expectFailure([big, ...CAL], 3, /view_\d+\.jpg: the object touches the (left|right) edge/);
  });
  it('a distance without any focal length', () => {
    // Strip the EXIF block (APP1) so no focal length is known.
    const dir = variant((d, files) => {
      for (const f of files) {
        const b = readFileSync(join(d, f));
        let i = 2;
        const parts = [b.subarray(0, 2)];
        while (b[i] === 0xff && b[i + 1] !== 0xda) {
          const len = b.readUInt16BE(i + 2);
          if (b[i + 1] !== 0xe1) parts.push(b.subarray(i, i + 2 + len));
          i += 2 + len;
        }
        parts.push(b.subarray(i));
        writeFileSync(join(d, f), Buffer.concat(parts));
      }
    });
    expectFailure([dir, ...CAL], 2, /--focal-px: is needed with --distance-mm/);
  });
  it('a path that does not exist', () => {
    expectFailure(['/nonexistent/photos', ...CAL], 3, /\/nonexistent\/photos: no such file or folder/);
  });
});

describe('usage errors exit 2 with one line', () => {
  it('a negative distance', () => expectFailure([good, '--distance-mm', '-700', '--camera-height-mm', '60'], 2, /--distance-mm: must be a positive/));
  it('a zero distance', () => expectFailure([good, '--distance-mm', '0', '--camera-height-mm', '60'], 2, /--distance-mm: must be a positive/));
  it('a zero camera height', () => expectFailure([good, '--distance-mm', '700', '--camera-height-mm', '0'], 2, /--camera-height-mm: must be a positive/));
  it('a zero view count', () => expectFailure([good, ...CAL, '--views', '0'], 2, /--views: must be a whole number/));
  it('a negative view count', () => expectFailure([good, ...CAL, '--views', '-36'], 2, /--views: must be a whole number/));
  it('a view count unlike the photos', () => expectFailure([good, ...CAL, '--views', '36'], 2, /--views: says 36 views but 12 photos/));
  it('a distance that is not a number', () => expectFailure([good, '--distance-mm', 'far'], 2, /--distance-mm: 'far' is not a number/));
  it('an unknown option', () => expectFailure([good, ...CAL, '--colour', 'red'], 2, /unknown option --colour/));
  it('an unknown method', () => expectFailure([good, ...CAL, '--method', 'magic'], 2, /--method: must be hull or fbp/));
  it('no --out', () => {
    const r = tomolimb(['reconstruct', good, ...CAL]);
    expect(r.status).toBe(2);
    expect(r.stderr.trim().split('\n')).toHaveLength(1);
    expect(r.stderr).toMatch(/--out/);
  });
  it('neither a distance nor a reference height', () => expectFailure([good], 2, /--distance-mm: is needed .* --reference-height-mm/));
});

describe('results are replaced whole', () => {
  it('a failed run leaves an earlier result untouched', () => {
    const out = tempDir('keep');
    const ok = tomolimb(['reconstruct', good, ...CAL, '--out', out]);
    expect(ok.status, ok.stderr).toBe(0);
    const before = readFileSync(join(out, 'report.json'), 'utf8');
    const bad = tomolimb(['reconstruct', good, '--distance-mm', '-1', '--out', out]);
    expect(bad.status).toBe(2);
    expect(readFileSync(join(out, 'report.json'), 'utf8')).toBe(before);
  });
});
