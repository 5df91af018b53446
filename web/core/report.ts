// Report helpers shared by the command line and the app: the CSV table and
// the one-line summary.
import type { Report } from './types.js';

/** The units report.csv can be written in (the app's choice; the command line writes mm). */
export type CsvUnit = 'mm' | 'cm' | 'in';
const CSV_MM_PER: Record<CsvUnit, number> = { mm: 1, cm: 10, in: 25.4 };

const fmt = (v: number | null | undefined, d: number) => (typeof v === 'number' && Number.isFinite(v) ? v.toFixed(d) : '');

/** A CSV field: quoted when it holds a comma, a quote or a line end. */
const field = (s: string) => (/[",\r\n]/.test(s) ? `"${s.replaceAll('"', '""')}"` : s);

/**
 * report.csv: the model's numbers, a blank line, then one row per level
 * (with a reference level, its distance below it first; the tape's
 * circumference, what a tape pulled round reads, before the outline's,
 * which follows concavities in), and with a reference the bands between
 * levels after another blank line. Lengths are in `unit` (millimetres unless
 * the app asks for another), and each column's name says which.
 */
export function reportCsv(r: Report, unit: CsvUnit = 'mm'): string {
  const withRef = typeof r.reference_mm === 'number';
  // Lengths in the unit the app shows (its name in each column's), areas in its square; volumes in ml.
  const per = CSV_MM_PER[unit];
  const d = unit === 'mm' ? 1 : 2;
  const len = (v: number | null | undefined) => fmt(typeof v === 'number' ? v / per : v, d);
  const area = (v: number | null | undefined) => fmt(typeof v === 'number' ? v / (per * per) : v, unit === 'mm' ? 0 : 2);
  const u = unit, a = `${unit}2`;
  const lines = [`height_${u},${len(r.height_mm)}`, `volume_ml,${fmt(r.volume_ml, 1)}`];
  // Older reports have no distal end.
  if (r.distal_end) lines.push(`distal_end,${r.distal_end}`);
  if (withRef) {
    lines.push(
      `reference,${field(r.reference_name ?? 'MPT')}`,
      `reference_${u},${len(r.reference_mm)}`,
      `length_${u},${len(r.length_mm)}`,
      `volume_below_reference_ml,${fmt(r.volume_below_reference_ml, 1)}`,
    );
  }
  lines.push('', `level_${u},${withRef ? `below_reference_${u},percent_of_length,` : ''}tape_circumference_${u},outline_circumference_${u},area_${a},width_a_${u},width_b_${u}`);
  for (const l of r.levels) {
    const ref = withRef ? [len(l.below_reference_mm), fmt(l.percent_of_length, 0)] : [];
    lines.push([len(l.height_mm), ...ref, len(l.tape_circumference_mm), len(l.circumference_mm), area(l.area_mm2), len(l.width_a_mm), len(l.width_b_mm)].join(','));
  }
  if (withRef && r.bands?.length) {
    lines.push('', `band_from_below_reference_${u},band_to_below_reference_${u},volume_ml`);
    for (const b of r.bands) lines.push([len(b.from_below_reference_mm), len(b.to_below_reference_mm), fmt(b.volume_ml, 1)].join(','));
  }
  return lines.join('\n') + '\n';
}

export function summaryLine(r: Report, stlPath?: string): string {
  const w = r.warnings.length ? `, ${r.warnings.length} warning${r.warnings.length > 1 ? 's' : ''}` : '';
  const to = stlPath ? ` -> ${stlPath}` : '';
  const ref = typeof r.reference_mm === 'number' && typeof r.length_mm === 'number' ? `, ${r.reference_name ?? 'MPT'} to distal end ${fmt(r.length_mm, 1)} mm` : '';
  return `tomolimb: ${r.views} views, ${r.method}, height ${fmt(r.height_mm, 1)} mm, volume ${fmt(r.volume_ml, 1)} ml${ref}, ${r.levels.length} levels${w}${to}`;
}
