// Report helpers shared by the command line and the app: the CSV table and
// the one-line summary.
import type { Report } from './types.js';

const fmt = (v: number | null | undefined, d: number) => (typeof v === 'number' && Number.isFinite(v) ? v.toFixed(d) : '');

/** A CSV field: quoted when it holds a comma, a quote or a line end. */
const field = (s: string) => (/[",\r\n]/.test(s) ? `"${s.replaceAll('"', '""')}"` : s);

/**
 * report.csv: the model's numbers, a blank line, then one row per level
 * (with a reference level, its distance below it first; the tape's
 * circumference, what a tape pulled round reads, before the outline's,
 * which follows concavities in), and with a reference the bands between
 * levels after another blank line.
 */
export function reportCsv(r: Report): string {
  const withRef = typeof r.reference_mm === 'number';
  const lines = [`height_mm,${fmt(r.height_mm, 1)}`, `volume_ml,${fmt(r.volume_ml, 1)}`];
  // Older reports have no distal end.
  if (r.distal_end) lines.push(`distal_end,${r.distal_end}`);
  if (withRef) {
    lines.push(
      `reference,${field(r.reference_name ?? 'MPT')}`,
      `reference_mm,${fmt(r.reference_mm, 1)}`,
      `length_mm,${fmt(r.length_mm, 1)}`,
      `volume_below_reference_ml,${fmt(r.volume_below_reference_ml, 1)}`,
    );
  }
  lines.push('', `level_mm,${withRef ? 'below_reference_mm,percent_of_length,' : ''}tape_circumference_mm,outline_circumference_mm,area_mm2,width_a_mm,width_b_mm`);
  for (const l of r.levels) {
    const ref = withRef ? [fmt(l.below_reference_mm, 1), fmt(l.percent_of_length, 0)] : [];
    lines.push([fmt(l.height_mm, 1), ...ref, fmt(l.tape_circumference_mm, 1), fmt(l.circumference_mm, 1), fmt(l.area_mm2, 0), fmt(l.width_a_mm, 1), fmt(l.width_b_mm, 1)].join(','));
  }
  if (withRef && r.bands?.length) {
    lines.push('', 'band_from_below_reference_mm,band_to_below_reference_mm,volume_ml');
    for (const b of r.bands) lines.push([fmt(b.from_below_reference_mm, 1), fmt(b.to_below_reference_mm, 1), fmt(b.volume_ml, 1)].join(','));
  }
  return lines.join('\n') + '\n';
}

export function summaryLine(r: Report, stlPath?: string): string {
  const w = r.warnings.length ? `, ${r.warnings.length} warning${r.warnings.length > 1 ? 's' : ''}` : '';
  const to = stlPath ? ` -> ${stlPath}` : '';
  const ref = typeof r.reference_mm === 'number' && typeof r.length_mm === 'number' ? `, ${r.reference_name ?? 'MPT'} to distal end ${fmt(r.length_mm, 1)} mm` : '';
  return `tomolimb: ${r.views} views, ${r.method}, height ${fmt(r.height_mm, 1)} mm, volume ${fmt(r.volume_ml, 1)} ml${ref}, ${r.levels.length} levels${w}${to}`;
}
