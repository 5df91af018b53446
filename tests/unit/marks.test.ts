// The inspector's marks: background marks hold in every photo, the model's
// in its own; sizes follow the photo; the core gets copies.
import { describe, expect, it } from 'vitest';
import { Marks } from '../../web/app/marks.js';

describe('marks on the photos', () => {
  it('keep background marks for every photo and the model’s for its own', () => {
    const m = new Marks();
    m.add('background', 3, 100, 200, 'medium', 2000);
    m.add('model', 5, 300, 400, 'small', 2000);
    expect(m.length).toBe(2);
    expect(m.on(0).map((x) => x.model)).toEqual([false]);
    expect(m.on(5).map((x) => x.model)).toEqual([false, true]);
    expect(m.all[0].radius_px).toBeCloseTo(50);
    expect(m.all[1].radius_px).toBeCloseTo(20);
    const sent = m.toCore();
    m.remove(0);
    expect(m.length).toBe(1);
    expect(sent.length).toBe(2);
    sent[0].x = -1;
    expect(m.all[0].x).toBe(300);
    m.clear();
    expect(m.on(5)).toEqual([]);
  });
  it('find the mark nearest the keyboard cursor among those drawn on the photo', () => {
    const m = new Marks();
    expect(m.nearest(0, 10, 10)).toBe(-1);
    m.add('background', 0, 100, 100, 'medium', 1000);
    m.add('model', 2, 12, 12, 'medium', 1000);
    m.add('model', 1, 50, 50, 'medium', 1000);
    // The model mark of photo 2 is not on photo 1: the background mark and photo 1's own are.
    expect(m.nearest(1, 10, 10)).toBe(2);
    expect(m.nearest(2, 10, 10)).toBe(1);
    expect(m.nearest(0, 90, 90)).toBe(0);
    // Two at the same place: the later goes first.
    m.add('background', 0, 100, 100, 'small', 1000);
    expect(m.nearest(0, 100, 100)).toBe(3);
  });
});
