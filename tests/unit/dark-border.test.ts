// The grey pass's fallback (web/core/pipeline.ts): when is a frame's border a
// dark cloth?
import { describe, it, expect } from 'vitest';
import { darkBorder } from '../../web/core/pipeline.js';

function thumb(width: number, height: number, colour: (x: number, y: number) => [number, number, number]) {
  const data = new Uint8Array(width * height * 3);
  for (let y = 0; y < height; y++) for (let x = 0; x < width; x++) data.set(colour(x, y), (y * width + x) * 3);
  return { data, width, height, factor: 4 };
}

describe('darkBorder', () => {
  it('a black cloth is dark, a grey wall is not', () => {
    expect(darkBorder([thumb(80, 60, () => [12, 10, 14])])).toBe(true);
    expect(darkBorder([thumb(80, 60, () => [150, 150, 148])])).toBe(false);
  });
  it('a model cut by both sides of the frame still leaves the cloth dark', () => {
    const wide = thumb(80, 60, (_x, y) => (y > 20 && y < 45 ? [230, 220, 200] : [8, 8, 8]));
    expect(darkBorder([wide])).toBe(true);
  });
  it('a bright wall above a black table is not a dark cloth', () => {
    const wall = thumb(80, 60, (_x, y) => (y < 40 ? [200, 195, 190] : [10, 10, 10]));
    expect(darkBorder([wall])).toBe(false);
  });
  it('no photos, no verdict', () => {
    expect(darkBorder([])).toBe(false);
  });
});
