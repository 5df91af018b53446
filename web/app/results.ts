// What the results screen shows, computed from the report: table rows,
// the circumference plot, and the files to download (the same bytes the
// command line writes).
import type { Report } from '../core/types.js';
import { reportCsv } from '../core/report.js';
import { turnText } from './camera-check.js';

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

const f = (v: number, d: number) => (Number.isFinite(v) ? v.toFixed(d) : '–');

const g = (v: number | null | undefined, d: number) => (typeof v === 'number' ? f(v, d) : '–');

export function levelRows(r: Report): Row[] {
  // Levels at tenths of a length are not whole millimetres.
  const d = (v: number) => (Math.abs(v - Math.round(v)) < 0.05 ? 0 : 1);
  return r.levels.map((l) => ({
    height: f(l.height_mm, d(l.height_mm)),
    below: typeof l.below_reference_mm === 'number' ? f(l.below_reference_mm, d(l.below_reference_mm)) + (typeof l.percent_of_length === 'number' ? ` (${l.percent_of_length.toFixed(0)}%)` : '') : '–',
    tape: g(l.tape_circumference_mm, 1),
    circumference: f(l.circumference_mm, 1),
    area: f(l.area_mm2 / 100, 1),
    widthA: f(l.width_a_mm, 1),
    widthB: f(l.width_b_mm, 1),
  }));
}

/** report.json exactly as the command line writes it. */
export function reportJson(r: Report): string {
  return JSON.stringify(r, null, 2) + '\n';
}

export function reportCsvText(r: Report): string {
  return reportCsv(r);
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

/** Circumference (x, mm) against height above the turntable (y, mm). */
export function circumferencePlot(r: Report, width = 360, height = 260): Plot {
  const left = 48, right = width - 12, top = 12, bottom = height - 40;
  const ls = r.levels.filter((l) => Number.isFinite(l.circumference_mm));
  const tapes = ls.filter((l) => typeof l.tape_circumference_mm === 'number' && Number.isFinite(l.tape_circumference_mm));
  const cs = [...ls.map((l) => l.circumference_mm), ...tapes.map((l) => l.tape_circumference_mm)];
  let cLo = Math.min(...cs), cHi = Math.max(...cs);
  if (!ls.length) {
    cLo = 0;
    cHi = 1;
  }
  const pad = Math.max(5, (cHi - cLo) * 0.1);
  cLo = Math.max(0, cLo - pad);
  cHi += pad;
  const hHi = Math.max(r.height_mm, ...ls.map((l) => l.height_mm), 1);
  const xs = (c: number) => left + ((c - cLo) / (cHi - cLo)) * (right - left);
  const ys = (h: number) => bottom - (h / hHi) * (bottom - top);
  const points = ls.map((l) => ({ x: xs(l.circumference_mm), y: ys(l.height_mm), level: r.levels.indexOf(l) }));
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
export function cameraHeightText(c: Report['camera']): string {
  const h = `${c.camera_height_mm.toFixed(1)} mm`;
  if (c.camera_height_source === 'refined from the base' && c.camera_height_given_mm != null) {
    return `${h} (typed ${c.camera_height_given_mm} mm, corrected from the base in the photos)`;
  }
  if (c.camera_height_source === 'estimated from the base') return `${h} (found from the base in the photos)`;
  return c.model === 'orthographic' ? 'not used (orthographic)' : h;
}

/** The camera's pitch as used, and whether the photos measured it. */
export function pitchText(c: Report['camera']): string {
  const sigma = c.pitch_sigma_deg != null ? ` ± ${c.pitch_sigma_deg.toFixed(2)}°` : '';
  const p = Math.abs(c.pitch_deg) < 0.005 ? 'level' : `looking ${c.pitch_deg > 0 ? 'down' : 'up'} ${Math.abs(c.pitch_deg).toFixed(2)}°${sigma}`;
  const from = { 'from the base': 'measured from the base', 'level (the base shows no pitch)': 'the base shows no tilt', given: 'as given', 'assumed level': 'assumed, not measured' }[c.pitch_source] ?? c.pitch_source;
  return `${p} (${from})`;
}

/**
 * What the table's circumferences are, when they are not what a tape reads:
 * the thesis method's slices have ragged, streaky outlines whose perimeter
 * is far longer than the limb's (areas and widths are not inflated so).
 */
export function circumferenceNote(rep: Report): string | null {
  if (rep.method !== 'fbp') return null;
  return 'Circumferences here are the perimeters of the Radon-transform slices\' outlines, which are ragged and streaky: they read longer than a tape around the limb, often by half or more. Areas, widths, length and volume are not inflated that way. For circumferences a tape would give, build with the default method (outline carving).';
}

/** The model line: its triangles, and how many the 3D view draws when it draws a lighter copy. */
export function modelText(rep: Report, shownTriangles?: number): string {
  const full = `${rep.mesh.triangles.toLocaleString('en')} triangles, ${rep.mesh.closed ? 'closed' : 'NOT closed'}`;
  if (shownTriangles === undefined || shownTriangles >= rep.mesh.triangles) return full;
  return `${full} (the 3D view draws a lighter copy of ${shownTriangles.toLocaleString('en')}; the STL is the full model)`;
}

/** The summary beside the table: label and value, in order. */
export function summaryItems(rep: Report, shownTriangles?: number): [string, string][] {
  return [
    ['Length (height)', `${rep.height_mm.toFixed(1)} mm`],
    ['Volume', `${rep.volume_ml.toFixed(0)} ml`],
    ...referenceItems(rep),
    ['Views', `${rep.views}, turning ${rep.direction === 'ccw' ? 'anticlockwise' : 'clockwise'}${rep.direction_source === 'auto' ? ' (found from the photos)' : ''}`],
    ['Camera height', cameraHeightText(rep.camera)],
    // Older reports (and the orthographic camera) have no pitch to speak of.
    ...(typeof rep.camera.pitch_deg === 'number' && rep.camera.model === 'pinhole' ? [['Camera tilt', pitchText(rep.camera)] as [string, string]] : []),
    ...(Array.isArray(rep.view_angles_deg) && rep.view_angles_deg.length ? [['Turn', turnText(rep)] as [string, string]] : []),
    ['Method', rep.method === 'hull' ? 'outline carving' : 'Radon transform (thesis)'],
    ['Photo scale', `${rep.mm_per_px.toFixed(3)} mm per pixel at the axis`],
    ['Model', modelText(rep, shownTriangles)],
  ];
}

/** With a reference level: where it is, the residual limb length and the volume below it; and which end is distal. */
export function referenceItems(rep: Report): [string, string][] {
  const out: [string, string][] = [];
  if (typeof rep.reference_mm === 'number') {
    const name = rep.reference_name ?? 'MPT';
    out.push([`Reference (${name})`, `${rep.reference_mm.toFixed(1)} mm above the turntable`]);
    if (typeof rep.length_mm === 'number') out.push([`Residual limb length (${name} to distal end)`, `${rep.length_mm.toFixed(1)} mm`]);
    if (typeof rep.volume_below_reference_ml === 'number') out.push([`Volume below ${name}`, `${rep.volume_below_reference_ml.toFixed(0)} ml`]);
  }
  if (rep.distal_end) {
    const where = rep.distal_end === 'top' ? 'at the top (the model stood on its proximal cut)' : 'at the bottom (the model stood on its distal end)';
    out.push(['Distal end', `${where}${rep.distal_end_source === 'from the shape' ? ', found from the shape' : ''}`]);
  }
  return out;
}
