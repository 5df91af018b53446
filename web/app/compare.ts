// A comparison of an earlier model with the current one, for the page: the
// colour map's scale (blue smaller, white unchanged, red larger) and its
// legend, the summary and the per-level rows in the page's unit, and the
// errors as one sentence naming the earlier file. The numbers come from
// recon's compare (every change is current minus earlier: positive grew).
import type { Comparison } from '../core/types.js';
import type { TomolimbError } from '../core/errors.js';
import { num, t } from '../i18n/index.js';
import { AREA_DIGITS, areaFromMm2, fromMm, LENGTH_DIGITS, length, type Unit } from './units.js';
import { problemText } from './core-text.js';

export type Rgb = [number, number, number];

/** The colour of no change, of the scale's smaller end, of its larger end, and where there is no number. */
export const WHITE: Rgb = [0.96, 0.96, 0.96];
export const BLUE: Rgb = [0.13, 0.35, 0.8];
export const RED: Rgb = [0.8, 0.12, 0.1];
export const NO_VALUE: Rgb = [0.6, 0.6, 0.6];

/** Round scale ends, mm: a sock ply is 1 to 2 mm, a volume change of a few percent a few mm. */
const LIMITS_MM = [1, 2, 3, 5, 10, 15, 20, 30, 50];

/**
 * The scale's end (the same both ways, mm): the smallest round number
 * holding 95% of the map's differences, so one spike (the trimmed end of a
 * scan) does not wash the rest out to white.
 */
export function scaleLimit(radial: ArrayLike<number>): number {
  const abs: number[] = [];
  for (let i = 0; i < radial.length; i++) if (Number.isFinite(radial[i])) abs.push(Math.abs(radial[i]));
  if (!abs.length) return LIMITS_MM[0];
  abs.sort((a, b) => a - b);
  const p95 = abs[Math.min(abs.length - 1, Math.floor(0.95 * abs.length))];
  return LIMITS_MM.find((l) => l >= p95) ?? LIMITS_MM[LIMITS_MM.length - 1];
}

/** A difference's colour: white at 0, blue at -limit and below, red at +limit and above, grey where there is none. */
export function colourOf(d: number, limit: number): Rgb {
  if (!Number.isFinite(d)) return NO_VALUE;
  const s = Math.max(-1, Math.min(1, d / limit));
  const to = s < 0 ? BLUE : RED;
  const w = Math.abs(s);
  // Weighted so that the ends are the colours themselves (white at 0, blue or red at the limit).
  return [(1 - w) * WHITE[0] + w * to[0], (1 - w) * WHITE[1] + w * to[1], (1 - w) * WHITE[2] + w * to[2]];
}

/**
 * How far from horizontal a vertex's normal may lean (its |y| at most this)
 * for the map to colour it: the difference is measured along a horizontal
 * spoke, which on a surface leaning further (a flat base, the cap of the
 * distal end) says little (at 0.8, 53° from horizontal, it reads a normal
 * offset about 1.7 times over; on a flat cap it is the distance to the rim).
 */
export const SIDE_NORMAL_Y = 0.8;

/** The map with NaN (grey, not compared) where the surface faces up or down more than SIDE_NORMAL_Y allows. */
export function sideOnly(radial: Float32Array, normals: ArrayLike<number>): Float32Array {
  const out = radial.slice();
  if (normals.length !== 3 * radial.length) return out;
  for (let i = 0; i < out.length; i++) {
    const [x, y, z] = [normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]];
    const len = Math.hypot(x, y, z);
    if (!(len > 0) || Math.abs(y) > SIDE_NORMAL_Y * len) out[i] = NaN;
  }
  return out;
}

/** r g b per vertex (0-1), for the 3D view's vertex colours. */
export function vertexColours(radial: ArrayLike<number>, limit: number): Float32Array {
  const out = new Float32Array(radial.length * 3);
  for (let i = 0; i < radial.length; i++) out.set(colourOf(radial[i], limit), 3 * i);
  return out;
}

/** The legend: a CSS gradient from -limit to +limit, and its ticks (mm, signed, in the language's numbers). */
export function legend(limit: number): { gradient: string; ticks: { at: number; label: string }[] } {
  const css = (c: Rgb) => `rgb(${c.map((v) => Math.round(v * 255)).join(' ')})`;
  const ticks = [-1, -0.5, 0, 0.5, 1].map((f) => ({ at: (f + 1) / 2, label: signed(f * limit, f * limit === Math.round(f * limit) ? 0 : 1) }));
  return { gradient: `linear-gradient(to right, ${css(BLUE)}, ${css(WHITE)}, ${css(RED)})`, ticks };
}

/** A change with its sign ("+2.0", "−1.5", "0.0"), in the language's numbers. */
export function signed(v: number, digits: number): string {
  if (!Number.isFinite(v)) return '–';
  const s = num(Math.abs(v), digits);
  const zero = Number(Math.abs(v).toFixed(digits)) === 0;
  return zero ? s : `${v > 0 ? '+' : '−'}${s}`;
}

/** A signed length change in `unit`, with the unit. */
export function lengthChange(mm: number, unit: Unit): string {
  const s = signed(fromMm(mm, unit), LENGTH_DIGITS[unit]);
  return s === '–' ? s : `${s} ${unit}`;
}

/** The comparison's summary, label and value, as the page lists it. */
export function compareSummary(c: Comparison, unit: Unit): [string, string][] {
  return [
    [t('compare.volume_change'), t('compare.volume_change_value', { ml: signed(c.volume_change_ml, 1), pct: signed(c.volume_change_pct, 1) })],
    [t('compare.volumes'), t('compare.volumes_value', { earlier: num(c.volume_a_ml, 1), now: num(c.volume_b_ml, 1) })],
    [t('compare.heights'), t('compare.heights_value', { earlier: length(c.height_a_mm, unit), now: length(c.height_b_mm, unit) })],
    [t('compare.alignment'), t('compare.alignment_value', { deg: signed(c.rotation_deg, 1), x: lengthChange(c.shift_mm[0], unit), z: lengthChange(c.shift_mm[1], unit) })],
    [
      t('compare.radial'),
      t('compare.radial_value', {
        mean: lengthChange(c.mean_mm, unit),
        min: lengthChange(c.min_mm, unit),
        max: lengthChange(c.max_mm, unit),
        from: length(c.radial_from_mm, unit),
        to: length(c.radial_to_mm, unit),
      }),
    ],
  ];
}

export interface CompareRow {
  height: string;
  tapeEarlier: string;
  tapeNow: string;
  tapeChange: string;
  areaChange: string;
  radial: string;
}

/** One row per level: the numbers only, in `unit` (the table's headers name the unit). */
export function compareRows(c: Comparison, unit: Unit): CompareRow[] {
  const len = (mm: number) => (Number.isFinite(mm) ? num(fromMm(mm, unit), LENGTH_DIGITS[unit]) : '–');
  return c.levels.map((l) => ({
    height: len(l.height_mm),
    tapeEarlier: len(l.tape_circumference_a_mm),
    tapeNow: len(l.tape_circumference_b_mm),
    tapeChange: signed(fromMm(l.tape_circumference_change_mm, unit), LENGTH_DIGITS[unit]),
    areaChange: signed(areaFromMm2(l.area_change_mm2, unit), AREA_DIGITS[unit]),
    radial: signed(fromMm(l.radial_mean_mm, unit), LENGTH_DIGITS[unit]),
  }));
}

/** Why the earlier file could not be compared, in one sentence naming it. */
export function compareErrorText(e: Pick<TomolimbError, 'key' | 'values' | 'problem' | 'photo'>, file: string): string {
  if (e.key === 'core.error.model_not_closed') return t('compare.error_open', { file });
  if (e.key === 'core.error.models_do_not_overlap' || e.key === 'core.error.models_no_spoke') return t('compare.error_overlap', { file });
  // The STL and AOP readers' sentences have no keys of their own yet.
  if (e.photo === file && (!e.key || e.key === 'core.sentence')) return t('compare.error_unreadable', { file });
  return t('compare.error_other', { file, problem: problemText(e) });
}
