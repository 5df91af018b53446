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
});
