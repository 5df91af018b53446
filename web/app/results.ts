// What the results screen shows, computed from the report: table rows,
// the circumference plot, and the files to download (the same bytes the
// command line writes).
import type { Report } from '../core/types.js';
import { reportCsv } from '../core/report.js';
import { turnText } from './camera-check.js';
import { num, percent, t } from '../i18n/index.js';
import { MM_PER, areaNumber, length, lengthNumber, type Unit } from './units.js';

export interface Row {
  height: string;
  /** The distance below the reference level, towards the distal end ('–' without one). */
  below: string;
  /** What a tape pulled round reads (the convex hull's perimeter). */
  tape: string;
  /** The outline's perimeter, concavities followed in. */
  circumference: string;
  area: string;
  widthA: string;
  widthB: string;
}


/** The table's rows in `u` (lengths; areas in its square), numbers written the language's way. */
export function levelRows(r: Report, u: Unit = 'mm'): Row[] {
  // Levels at tenths of a length are not whole millimetres.
  const d = (v: number) => (u !== 'mm' ? undefined : Math.abs(v - Math.round(v)) < 0.05 ? 0 : 1);
  return r.levels.map((l) => ({
    height: lengthNumber(l.height_mm, u, d(l.height_mm)),
    below: typeof l.below_reference_mm === 'number' ? lengthNumber(l.below_reference_mm, u, d(l.below_reference_mm)) + (typeof l.percent_of_length === 'number' ? ` (${percent(l.percent_of_length)})` : '') : '–',
    tape: lengthNumber(l.tape_circumference_mm, u),
    circumference: lengthNumber(l.circumference_mm, u),
    area: areaNumber(l.area_mm2, u),
    widthA: lengthNumber(l.width_a_mm, u),
    widthB: lengthNumber(l.width_b_mm, u),
  }));
}

/** report.json exactly as the command line writes it. */
export function reportJson(r: Report): string {
  return JSON.stringify(r, null, 2) + '\n';
}

/** report.csv in the unit the page shows (the command line's, in mm, when `u` is mm). */
export function reportCsvText(r: Report, u: Unit = 'mm'): string {
  return reportCsv(r, u);
}

/** Round numbers for axis ticks: about `count` steps of 1, 2 or 5 x 10^k. */
export function niceTicks(lo: number, hi: number, count = 5): number[] {
  if (!(hi > lo)) return [lo];
  const raw = (hi - lo) / count;
  const p = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * p).find((s) => s >= raw) ?? 10 * p;
  const out: number[] = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-9; v += step) out.push(+v.toFixed(10));
  return out;
}

export interface Plot {
  width: number;
  height: number;
  /** Plot area in SVG units. */
  left: number;
  top: number;
  right: number;
  bottom: number;
  points: { x: number; y: number; level: number }[];
  /** The outline's circumference through the points. */
  path: string;
  /** The tape's circumference (empty for older reports without it). */
  tapePath: string;
  xTicks: { v: number; x: number }[];
  yTicks: { v: number; y: number }[];
}

/** Circumference (x) against height above the turntable (y), both in `u`. */
export function circumferencePlot(r: Report, width = 360, height = 260, u: Unit = 'mm'): Plot {
  const left = 48, right = width - 12, top = 12, bottom = height - 40;
  const k = MM_PER[u];
  const levels = r.levels.map((l) => ({ ...l, height_mm: l.height_mm / k, circumference_mm: l.circumference_mm / k, tape_circumference_mm: l.tape_circumference_mm / k }));
  const ls = levels.filter((l) => Number.isFinite(l.circumference_mm));
  const tapes = ls.filter((l) => typeof l.tape_circumference_mm === 'number' && Number.isFinite(l.tape_circumference_mm));
  const cs = [...ls.map((l) => l.circumference_mm), ...tapes.map((l) => l.tape_circumference_mm)];
  let cLo = Math.min(...cs), cHi = Math.max(...cs);
  if (!ls.length) {
    cLo = 0;
    cHi = 1;
  }
  const pad = Math.max(5 / k, (cHi - cLo) * 0.1);
  cLo = Math.max(0, cLo - pad);
  cHi += pad;
  const hHi = Math.max(r.height_mm / k, ...ls.map((l) => l.height_mm), 1 / k);
  const xs = (c: number) => left + ((c - cLo) / (cHi - cLo)) * (right - left);
  const ys = (h: number) => bottom - (h / hHi) * (bottom - top);
  const points = ls.map((l) => ({ x: xs(l.circumference_mm), y: ys(l.height_mm), level: levels.indexOf(l) }));
  // Levels from a reference come in order down the limb, not by height.
  const line = (pts: { x: number; y: number }[]) =>
    [...pts].sort((a, b) => b.y - a.y).map((p, i) => `${i ? 'L' : 'M'}${p.x.toFixed(1)},${p.y.toFixed(1)}`).join(' ');
  const path = line(points);
  const tapePath = line(tapes.map((l) => ({ x: xs(l.tape_circumference_mm), y: ys(l.height_mm) })));
  return {
    width,
    height,
    left,
    top,
    right,
    bottom,
    points,
    path,
    tapePath,
    xTicks: niceTicks(cLo, cHi, 4).map((v) => ({ v, x: xs(v) })),
    yTicks: niceTicks(0, hHi, 5).map((v) => ({ v, y: ys(v) })),
  };
}

/** The camera height used, and where it came from (typed, or corrected from the base). */
export function cameraHeightText(c: Report['camera'], u: Unit = 'mm'): string {
  const h = length(c.camera_height_mm, u);
  if (c.camera_height_source === 'refined from the base' && c.camera_height_given_mm != null) {
    return t('results.height_corrected', { height: h, typed: length(c.camera_height_given_mm, u) });
  }
  if (c.camera_height_source === 'estimated from the base') return t('results.height_found', { height: h });
  return c.model === 'orthographic' ? t('results.height_not_used') : h;
}

/** The camera's pitch as used, and whether the photos measured it. */
export function pitchText(c: Report['camera']): string {
  const sigma = c.pitch_sigma_deg != null ? ` ± ${num(c.pitch_sigma_deg, 2)}°` : '';
  const deg = `${num(Math.abs(c.pitch_deg), 2)}°${sigma}`;
  const p = Math.abs(c.pitch_deg) < 0.005 ? t('results.pitch_level') : t(c.pitch_deg > 0 ? 'results.pitch_down' : 'results.pitch_up', { deg });
  const sources: Record<string, string> = { 'from the base': 'results.pitch_from_base', 'level (the base shows no pitch)': 'results.pitch_no_tilt', given: 'results.pitch_given', 'assumed level': 'results.pitch_assumed' };
  const from = sources[c.pitch_source] ? t(sources[c.pitch_source]) : c.pitch_source;
  return `${p} (${from})`;
}

/**
 * What the table's circumferences are, when they are not what a tape reads:
 * the thesis method's slices have ragged, streaky outlines whose perimeter
 * is far longer than the limb's (areas and widths are not inflated so).
 */
export function circumferenceNote(rep: Report): string | null {
  if (rep.method !== 'fbp') return null;
  return t('results.fbp_note');
}

/** The model line: its triangles, and how many the 3D view draws when it draws a lighter copy. */
export function modelText(rep: Report, shownTriangles?: number): string {
  const full = t(rep.mesh.closed ? 'results.model_closed' : 'results.model_open', { triangles: num(rep.mesh.triangles, 0) });
  if (shownTriangles === undefined || shownTriangles >= rep.mesh.triangles) return full;
  return t('results.model_lighter', { model: full, shown: num(shownTriangles, 0) });
}

/** The summary beside the table: label and value, in order; lengths in `u`. */
export function summaryItems(rep: Report, shownTriangles?: number, u: Unit = 'mm'): [string, string][] {
  const turning = t(rep.direction === 'ccw' ? 'results.turning_ccw' : 'results.turning_cw');
  return [
    [t('results.length'), length(rep.height_mm, u)],
    [t('results.volume'), `${num(rep.volume_ml, 0)} ml`],
    ...referenceItems(rep, u),
    [t('results.views'), t(rep.direction_source === 'auto' ? 'results.views_found' : 'results.views_value', { views: rep.views, turning })],
    [t('results.camera_height'), cameraHeightText(rep.camera, u)],
    // Older reports (and the orthographic camera) have no pitch to speak of.
    ...(typeof rep.camera.pitch_deg === 'number' && rep.camera.model === 'pinhole' ? [[t('results.camera_tilt'), pitchText(rep.camera)] as [string, string]] : []),
    ...(Array.isArray(rep.view_angles_deg) && rep.view_angles_deg.length ? [[t('results.turn'), turnText(rep)] as [string, string]] : []),
    [t('results.method'), t(rep.method === 'hull' ? 'results.method_hull' : 'results.method_fbp')],
    [t('results.photo_scale'), t('results.photo_scale_value', { scale: num(rep.mm_per_px, 3) })],
    [t('results.model'), modelText(rep, shownTriangles)],
  ];
}

/** With a reference level: where it is, the residual limb length and the volume below it; and which end is distal. */
export function referenceItems(rep: Report, u: Unit = 'mm'): [string, string][] {
  const out: [string, string][] = [];
  if (typeof rep.reference_mm === 'number') {
    const name = rep.reference_name ?? 'MPT';
    out.push([t('results.reference', { name }), t('results.reference_value', { height: length(rep.reference_mm, u) })]);
    if (typeof rep.length_mm === 'number') out.push([t('results.limb_length', { name }), length(rep.length_mm, u)]);
    if (typeof rep.volume_below_reference_ml === 'number') out.push([t('results.volume_below', { name }), `${num(rep.volume_below_reference_ml, 0)} ml`]);
  }
  if (rep.distal_end) {
    const where = t(rep.distal_end === 'top' ? 'results.distal_top' : 'results.distal_bottom');
    out.push([t('results.distal_end'), rep.distal_end_source === 'from the shape' ? t('results.distal_found', { where }) : where]);
  }
  return out;
}
