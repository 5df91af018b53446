// Report helpers shared by the command line and the app: the CSV table and
// the one-line summary.
import type { Report } from './types.js';

const fmt = (v: number, d: number) => (Number.isFinite(v) ? v.toFixed(d) : '');

/** report.csv: height and volume, a blank line, then one row per level. */
export function reportCsv(r: Report): string {
  const lines = [
    `height_mm,${fmt(r.height_mm, 1)}`,
    `volume_ml,${fmt(r.volume_ml, 1)}`,
    '',
    'level_mm,circumference_mm,area_mm2,width_a_mm,width_b_mm',
  ];
  for (const l of r.levels) {
    lines.push([fmt(l.height_mm, 1), fmt(l.circumference_mm, 1), fmt(l.area_mm2, 0), fmt(l.width_a_mm, 1), fmt(l.width_b_mm, 1)].join(','));
  }
  return lines.join('\n') + '\n';
}

export function summaryLine(r: Report, stlPath?: string): string {
  const w = r.warnings.length ? `, ${r.warnings.length} warning${r.warnings.length > 1 ? 's' : ''}` : '';
  const to = stlPath ? ` -> ${stlPath}` : '';
  return `tomolimb: ${r.views} views, ${r.method}, height ${fmt(r.height_mm, 1)} mm, volume ${fmt(r.volume_ml, 1)} ml, ${r.levels.length} levels${w}${to}`;
}
