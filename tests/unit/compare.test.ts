import { beforeAll, describe, expect, it } from 'vitest';
import { BLUE, colourOf, compareErrorText, compareRows, compareSummary, legend, NO_VALUE, RED, scaleLimit, SIDE_NORMAL_Y, sideOnly, signed, vertexColours, WHITE } from '../../web/app/compare.js';
import type { CoreOps } from '../../web/core/operations.js';
import type { Comparison } from '../../web/core/types.js';
import { TomolimbError } from '../../web/core/errors.js';
import { coreHere } from './core-here.js';

const comparison: Comparison = {
  volume_a_ml: 1000,
  volume_b_ml: 1052.5,
  volume_change_ml: 52.5,
  volume_change_pct: 5.25,
  height_a_mm: 200,
  height_b_mm: 201.5,
  rotation_deg: -12.34,
  shift_mm: [1.25, -0.5],
  mean_mm: 2.01,
  min_mm: 1.5,
  max_mm: 2.6,
  radial_from_mm: 20,
  radial_to_mm: 180,
  levels: [
    {
      height_mm: 20,
      tape_circumference_a_mm: 300,
      tape_circumference_b_mm: 312.5,
      tape_circumference_change_mm: 12.5,
      area_a_mm2: 7000,
      area_b_mm2: 7400,
      area_change_mm2: 400,
      radial_mean_mm: 2,
    },
    {
      height_mm: 40,
      tape_circumference_a_mm: 290,
      tape_circumference_b_mm: 288,
      tape_circumference_change_mm: -2,
      area_a_mm2: 6600,
      area_b_mm2: 6500,
      area_change_mm2: -100,
      radial_mean_mm: -0.32,
    },
  ],
};

describe('the colour map', () => {
  it('is white at no change, blue smaller, red larger, saturating at the scale end, grey without a number', () => {
    expect(colourOf(0, 2)).toEqual(WHITE);
    expect(colourOf(-2, 2)).toEqual(BLUE);
    expect(colourOf(-7, 2)).toEqual(BLUE);
    expect(colourOf(2, 2)).toEqual(RED);
    expect(colourOf(50, 2)).toEqual(RED);
    expect(colourOf(NaN, 2)).toEqual(NO_VALUE);
    // Halfway: halfway between white and red, channel by channel.
    const half = colourOf(1, 2);
    for (let k = 0; k < 3; k++) expect(half[k]).toBeCloseTo((WHITE[k] + RED[k]) / 2, 10);
    // Larger is redder: the red channel over the blue one grows with the difference.
    const redness = (d: number) => colourOf(d, 3)[0] - colourOf(d, 3)[2];
    expect(redness(-1)).toBeLessThan(redness(0));
    expect(redness(0)).toBeLessThan(redness(1));
    expect(Array.from(vertexColours([0, NaN, 2], 2))).toEqual([...WHITE, ...NO_VALUE, ...RED].map(Math.fround));
  });

  it('colours only the side wall: where the normal leans more than 53° from horizontal (a flat base, a distal cap) is not compared', () => {
    const radial = new Float32Array([1, 2, 3, 4, 5]);
    // Horizontal, 45° up, 60° down, straight up, and a zero normal.
    const s = Math.SQRT1_2, c60 = Math.sin(Math.PI / 3);
    const normals = [1, 0, 0, s, s, 0, 0, -c60, 0.5, 0, 2, 0, 0, 0, 0];
    expect(Array.from(sideOnly(radial, normals))).toEqual([1, 2, NaN, NaN, NaN]);
    expect(SIDE_NORMAL_Y).toBeGreaterThan(s);
    expect(SIDE_NORMAL_Y).toBeLessThan(c60);
    // The map given is not changed; normals of another mesh are not used.
    expect(Array.from(radial)).toEqual([1, 2, 3, 4, 5]);
    expect(Array.from(sideOnly(radial, [0, 1, 0]))).toEqual([1, 2, 3, 4, 5]);
  });

  it('scales to a round number holding 95% of the differences, one spike not counted', () => {
    const grown = Array.from({ length: 1000 }, (_, i) => 2 + 0.1 * Math.sin(i));
    expect(scaleLimit(grown)).toBe(3);
    // 2% of the vertices far off (a trimmed end) do not wash the map out.
    expect(scaleLimit([...grown.slice(0, 980), ...Array(20).fill(40)])).toBe(3);
    expect(scaleLimit([0.001, -0.002, NaN])).toBe(1);
    expect(scaleLimit([])).toBe(1);
    expect(scaleLimit(Array(10).fill(-12))).toBe(15);
    expect(scaleLimit(Array(10).fill(900))).toBe(50);
  });

  it('has a legend from -limit (blue) through 0 (white) to +limit (red), in mm', () => {
    const l = legend(3);
    expect(l.ticks.map((t) => t.label)).toEqual(['−3', '−1.5', '0', '+1.5', '+3']);
    expect(l.ticks.map((t) => t.at)).toEqual([0, 0.25, 0.5, 0.75, 1]);
    expect(l.gradient).toBe('linear-gradient(to right, rgb(33 89 204), rgb(245 245 245), rgb(204 31 26))');
    expect(legend(2).ticks.map((t) => t.label)).toEqual(['−2', '−1', '0', '+1', '+2']);
  });
});

describe('the comparison in words', () => {
  it('signs every change, and shows no sign on zero', () => {
    expect(signed(2.04, 1)).toBe('+2.0');
    expect(signed(-0.32, 1)).toBe('−0.3');
    expect(signed(-0.04, 1)).toBe('0.0');
    expect(signed(NaN, 1)).toBe('–');
  });

  it('lists the volume change in ml and %, both heights, the alignment and the radial difference', () => {
    const s = Object.fromEntries(compareSummary(comparison, 'mm'));
    expect(s['Volume change']).toBe('+52.5 ml (+5.3%)');
    expect(s['Volume, earlier and now']).toBe('1000.0 ml, 1052.5 ml');
    expect(s['Height, earlier and now']).toBe('200.0 mm, 201.5 mm');
    expect(s['Alignment found']).toBe('turned −12.3° about the vertical axis, moved +1.3 mm left–right and −0.5 mm front–back');
    expect(s['Radial difference']).toBe('+2.0 mm on average (+1.5 mm to +2.6 mm), from 20.0 mm to 180.0 mm above the turntable');
    // The unit switch: lengths in cm, volumes still in ml.
    const cm = Object.fromEntries(compareSummary(comparison, 'cm'));
    expect(cm['Height, earlier and now']).toBe('20.00 cm, 20.15 cm');
    expect(cm['Volume change']).toBe('+52.5 ml (+5.3%)');
  });

  it('gives a row per level in the unit shown (areas in its square)', () => {
    expect(compareRows(comparison, 'mm')).toEqual([
      { height: '20.0', tapeEarlier: '300.0', tapeNow: '312.5', tapeChange: '+12.5', areaChange: '+400', radial: '+2.0' },
      { height: '40.0', tapeEarlier: '290.0', tapeNow: '288.0', tapeChange: '−2.0', areaChange: '−100', radial: '−0.3' },
    ]);
    expect(compareRows(comparison, 'cm')[0]).toEqual({ height: '2.00', tapeEarlier: '30.00', tapeNow: '31.25', tapeChange: '+1.25', areaChange: '+4.00', radial: '+0.20' });
    expect(compareRows(comparison, 'in')[1].tapeChange).toBe('−0.08');
  });
});

/** A closed box standing on y = 0 as binary STL, optionally without its last triangle (open). */
function boxStl(w: number, h: number, open = false): Uint8Array {
  const v = (i: number) => [(i & 1 ? w : 0) - w / 2, i & 2 ? h : 0, (i & 4 ? w : 0) - w / 2];
  // Outward, counter-clockwise seen from outside.
  const faces = [
    [4, 6, 2, 0], [3, 7, 5, 1], [1, 5, 4, 0], [6, 7, 3, 2], [2, 3, 1, 0], [5, 7, 6, 4],
  ];
  const tris = faces.flatMap(([a, b, c, d]) => [[a, b, c], [a, c, d]]);
  if (open) tris.pop();
  const out = new DataView(new ArrayBuffer(84 + 50 * tris.length));
  out.setUint32(80, tris.length, true);
  tris.forEach((t, k) => t.forEach((i, j) => v(i).forEach((x, c) => out.setFloat32(84 + 50 * k + 12 + 12 * j + 4 * c, x, true))));
  return new Uint8Array(out.buffer);
}

describe('comparing in the core, and what the page says when it cannot', () => {
  let core: CoreOps;
  beforeAll(async () => {
    core = await coreHere();
  });
  const current = boxStl(60, 100);
  const points = new Float32Array([30, 50, 0, 0, 50, 30, 0, 150, 0]);
  const run = (earlier: Uint8Array, earlierName: string) => core.compare({ earlier, earlierName, current, currentName: 'model.stl', points });
  const sentence = (earlier: Uint8Array, name: string) => {
    try {
      run(earlier, name);
    } catch (e) {
      return compareErrorText(e as TomolimbError, name);
    }
    return 'compared';
  };

  it('maps a box against one 2 mm smaller all round as 2 mm larger, and nothing above the earlier top', () => {
    const r = run(boxStl(56, 100), 'earlier.stl');
    expect(r.comparison.volume_change_pct).toBeCloseTo(100 * (60 * 60 / (56 * 56) - 1), 6);
    // On a face's middle, along the spoke from the axis: 30 - 28 mm.
    expect(r.radial[0]).toBeCloseTo(2, 3);
    expect(r.radial[1]).toBeCloseTo(2, 3);
    expect(r.radial[2]).toBeNaN();
  });

  it('names the file in one sentence: not a model, open, empty', () => {
    expect(sentence(new TextEncoder().encode('{"not": "a model"}'), 'notes.json')).toBe('notes.json cannot be compared: it is not an STL or AOP file that tomolimb can read.');
    expect(sentence(boxStl(60, 100, true), 'open.stl')).toBe('open.stl cannot be compared: it is not a closed surface (it has holes), so it has no volume to compare.');
    expect(sentence(boxStl(60, 100).slice(0, 84), 'empty.stl')).toBe('empty.stl cannot be compared: it is not an STL or AOP file that tomolimb can read.');
    // Another problem: the core's own words after the file's name.
    const other = new TomolimbError('reconstruction', 'the models cannot be compared: a model has no volume (is it closed and facing outwards?)', { key: 'core.error.models_no_volume', values: {} });
    expect(compareErrorText(other, 'inside-out.stl')).toBe('inside-out.stl: the models cannot be compared: a model has no volume (is it closed and facing outwards?).');
  });
});
