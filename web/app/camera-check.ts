// "What the app saw" about the camera and the turntable: each quantity as
// it was given (typed, or from the saved set-up) next to what the build
// used and how that was decided, and each photo's turn against an even
// step. The words are for a prosthetist; a source the core adds later is
// shown in its own words rather than hidden.
import type { Report, Rig, Settings } from '../core/types.js';
import { language, num, t, tn } from '../i18n/index.js';
import { warningTexts } from './core-text.js';
import { fromMm, length, type Unit } from './units.js';

/** Views further than this from an even step are flagged, degrees (recon's calibrate FAR_OFF_DEG, which names them in a warning). */
export const FAR_OFF_DEG = 3;
/** A camera height corrected by more than this is flagged, mm (recon's HEIGHT_NOTE_MM, which warns of it). */
export const HEIGHT_NOTE_MM = 3;

export interface CameraRow {
  what: string;
  /** As typed or from the saved set-up; '–' when not given. */
  given: string;
  used: string;
  how: string;
  /** Worth a look: the photos disagree with what was given, or a value was only assumed. */
  flag: boolean;
}

/** Where a value came from, as the core names it (report.json), to its message key. */
const SOURCES: Record<string, string> = {
  user: 'camera.source.user',
  given: 'camera.source.given',
  rig: 'camera.source.rig',
  exif: 'camera.source.exif',
  none: 'camera.source.none',
  auto: 'camera.source.auto',
  assumed: 'camera.source.assumed',
  'refined from the base': 'camera.source.refined_from_base',
  'estimated from the base': 'camera.source.estimated_from_base',
  estimated: 'camera.source.estimated',
  'from the base row': 'camera.source.base_row',
  'from the base': 'camera.source.from_base',
  'from the turntable': 'camera.source.from_turntable',
  'assumed level': 'camera.source.assumed_level',
  'level (the base shows no pitch)': 'camera.source.level_base',
  'none assumed': 'camera.source.none_assumed',
  'one turn': 'camera.source.one_turn',
  'from the silhouettes': 'camera.source.from_silhouettes',
  'even steps': 'camera.source.even_steps',
};
/** A source in the user's words; one the core adds later is shown as it is. */
export const how = (source: string) => (SOURCES[source] ? t(SOURCES[source]) : source);

const fixed = (v: number, d: number) => (Number.isFinite(v) ? num(v, d) : '–');
/** "± σ" with enough digits to show it (one significant, at least `d` decimals). */
const pm = (sigma: number | null | undefined, d: number, unit: string) =>
  sigma != null && Number.isFinite(sigma) && sigma > 0 ? ` ± ${num(sigma, Math.max(d, Math.min(3, -Math.floor(Math.log10(sigma)))))}${unit}` : '';

/** A given value: the build's own, or the saved set-up's (said so). */
function given(settings: Settings, key: keyof Settings & keyof Rig, fmt: (v: number) => string): string {
  const own = settings[key];
  if (typeof own === 'number') return fmt(own);
  const rig = settings.rig?.[key];
  if (typeof rig === 'number') return t('camera.saved_setup', { value: fmt(rig) });
  return '–';
}

/** A turning direction in words. */
export function directionText(d: string): string {
  return d === 'ccw' || d === 'cw' || d === 'auto' ? t(`camera.direction.${d}`) : d;
}

/** The warning about the turn's direction, if the core gave one (in the user's language). */
export function directionWarning(rep: Report): string | undefined {
  const texts = warningTexts(rep);
  const i = rep.warnings.findIndex((w) => /which way the turntable turned|fit the turntable turning/.test(w));
  return i >= 0 ? texts[i] : undefined;
}

/** The camera and turntable as given and as used, row by row; lengths in `u`. */
export function cameraRows(rep: Report, settings: Settings, rimsFound = 0, u: Unit = 'mm'): CameraRow[] {
  const c = rep.camera;
  const pinhole = c.model === 'pinhole';
  const rows: CameraRow[] = [];
  const mm = (v: number) => length(v, u);
  const deg = (v: number) => `${fixed(v, 1)}°`;
  const notUsed = t('camera.not_used');
  rows.push({
    what: t('camera.distance'),
    given: given(settings, 'distance_mm', mm),
    used: pinhole && c.distance_mm != null ? mm(c.distance_mm) : notUsed,
    how: pinhole ? t('camera.distance_how') : t('camera.distance_how_ortho'),
    flag: false,
  });
  const typedHeight = c.camera_height_given_mm ?? settings.camera_height_mm ?? settings.rig?.camera_height_mm;
  rows.push({
    what: t('camera.height'),
    given: c.camera_height_given_mm != null ? mm(c.camera_height_given_mm) : given(settings, 'camera_height_mm', mm),
    used: pinhole ? `${mm(c.camera_height_mm)}${pm(c.camera_height_sigma_mm == null ? null : fromMm(c.camera_height_sigma_mm, u), u === 'mm' ? 1 : 2, ` ${u}`)}` : notUsed,
    how: how(c.camera_height_source),
    flag: pinhole && typedHeight != null && Math.abs(c.camera_height_mm - typedHeight) > HEIGHT_NOTE_MM,
  });
  if (pinhole) {
    rows.push({
      what: t('camera.focal'),
      // The set-up's focal length is for its photo size (the core scales it).
      given:
        settings.focal_px != null
          ? `${fixed(settings.focal_px, 1)} px`
          : settings.rig?.focal_px != null
            ? t('camera.focal_for_photos', { px: fixed(settings.rig.focal_px, 1), width: String(settings.rig.focal_photo_width ?? '?'), height: String(settings.rig.focal_photo_height ?? '?') })
            : '–',
      used: c.focal_px != null ? `${fixed(c.focal_px, 1)} px` : '–',
      how: how(c.focal_source),
      flag: false,
    });
  }
  rows.push({
    what: t('camera.pitch'),
    given: given(settings, 'pitch_deg', deg),
    used: `${fixed(c.pitch_deg, 2)}°${pm(c.pitch_sigma_deg, 2, '°')}`,
    how: how(c.pitch_source),
    flag: pinhole && c.pitch_source === 'assumed level',
  });
  rows.push({
    what: t('camera.roll'),
    given: given(settings, 'roll_deg', deg),
    used: `${fixed(c.roll_deg, 2)}°`,
    how: how(c.roll_source),
    flag: false,
  });
  // Distortion coefficients are small: four significant digits, in the language's way.
  const sig = (v: number) => new Intl.NumberFormat(language(), { maximumSignificantDigits: 4 }).format(v);
  const dist = (k1?: number, k2?: number) => `k1 ${sig(k1 ?? 0)}, k2 ${sig(k2 ?? 0)}`;
  const k1 = settings.k1 ?? settings.rig?.k1, k2 = settings.k2 ?? settings.rig?.k2;
  rows.push({
    what: t('camera.distortion'),
    given: k1 != null || k2 != null ? (settings.k1 == null && settings.k2 == null ? t('camera.saved_setup', { value: dist(k1, k2) }) : dist(k1, k2)) : '–',
    used: c.k1 === 0 && c.k2 === 0 ? t('camera.source.none') : dist(Number(c.k1.toPrecision(4)), Number(c.k2.toPrecision(4))),
    how: how(c.distortion_source),
    flag: false,
  });
  rows.push({
    what: t('camera.step'),
    given: given(settings, 'step_deg', (v) => `${fixed(v, 2)}°`),
    used: t('camera.step_used', { step: fixed(rep.step_deg, 2), total: fixed(rep.step_deg * rep.views, 0) }),
    how: how(rep.step_source),
    flag: rep.step_source === 'from the silhouettes',
  });
  const dirGiven = settings.direction ?? settings.rig?.direction;
  rows.push({
    what: t('camera.turning_direction'),
    given: dirGiven ? (settings.direction == null ? t('camera.saved_setup', { value: directionText(dirGiven) }) : directionText(dirGiven)) : directionText('auto'),
    used: directionText(rep.direction),
    how: directionWarning(rep) ?? how(rep.direction_source),
    flag: !!directionWarning(rep),
  });
  const diameter = settings.turntable_diameter_mm ?? settings.rig?.turntable_diameter_mm;
  if (diameter != null) {
    rows.push({
      what: t('camera.diameter'),
      given: given(settings, 'turntable_diameter_mm', mm),
      used: rimsFound > 0 ? mm(diameter) : notUsed,
      how: rimsFound > 0 ? t('camera.rims_found', { found: rimsFound, views: rep.views }) : t('camera.rims_not_found'),
      flag: rimsFound === 0,
    });
  }
  return rows;
}

export interface ViewTurn {
  index: number;
  name: string;
  /** Degrees from an even step (the way it turned), as used. */
  offsetDeg: number;
  /** One standard error from the outlines, degrees; null where they could not tell. */
  sigmaDeg: number | null;
  far: boolean;
}

/** Each view's turn against an even step: view k is k steps on, give or take its offset. */
export function viewTurns(rep: Report): ViewTurn[] {
  const sign = rep.direction === 'cw' ? -1 : 1;
  return rep.view_angles_deg.map((a, k) => {
    const offset = sign * a - k * rep.step_deg;
    const s = rep.view_angle_sigma_deg[k];
    return { index: k, name: rep.photos[k] ?? t('camera.view', { n: k + 1 }), offsetDeg: offset, sigmaDeg: s != null && s >= 0 ? s : null, far: Math.abs(offset) > FAR_OFF_DEG };
  });
}

/** One line on the turn: the step, the whole turn, and how the angles were found. */
export function turnText(rep: Report): string {
  const turns = viewTurns(rep);
  const far = turns.filter((t) => t.far);
  const measured = rep.view_angles_source === 'from the silhouettes';
  const worst = Math.max(0, ...turns.map((t) => Math.abs(t.offsetDeg)));
  const each = measured
    ? far.length
      ? tn('camera.turn_measured_far', far.length, { worst: fixed(worst, 1), limit: FAR_OFF_DEG })
      : t('camera.turn_measured', { worst: fixed(worst, 1) })
    : t('camera.turn_even');
  return t('camera.turn', { step: fixed(rep.step_deg, 2), total: fixed(rep.step_deg * rep.views, 0), each });
}

export interface TurnChart {
  width: number;
  height: number;
  /** y of zero and of ±FAR_OFF_DEG. */
  zero: number;
  farTop: number;
  farBottom: number;
  /** Largest offset shown, degrees (the scale's end). */
  range: number;
  bars: { x: number; w: number; y: number; h: number; far: boolean; view: ViewTurn; err?: { y0: number; y1: number } }[];
}

/** A bar per view, up for ahead of its even step, with its error and the far-off band. */
export function turnChart(turns: ViewTurn[], width = 600, height = 110): TurnChart {
  const pad = 6;
  const range = Math.max(FAR_OFF_DEG * 1.5, ...turns.map((t) => Math.abs(t.offsetDeg) + (t.sigmaDeg ?? 0)));
  const zero = height / 2;
  const ys = (d: number) => zero - (d / range) * (height / 2 - pad);
  const step = turns.length ? (width - 2 * pad) / turns.length : 0;
  const bars = turns.map((t, i) => {
    const y = ys(Math.max(0, t.offsetDeg));
    const h = Math.abs(ys(t.offsetDeg) - zero);
    const err = t.sigmaDeg != null ? { y0: ys(t.offsetDeg + t.sigmaDeg), y1: ys(t.offsetDeg - t.sigmaDeg) } : undefined;
    return { x: pad + i * step + step * 0.15, w: step * 0.7, y: t.offsetDeg >= 0 ? y : zero, h: Math.max(h, 0.5), far: t.far, view: t, err };
  });
  return { width, height, zero, farTop: ys(FAR_OFF_DEG), farBottom: ys(-FAR_OFF_DEG), range, bars };
}

/** The set-up a build measured, in a sentence (what "Save this set-up" keeps); in mm, as it is saved. */
export function rigSentence(rig: Rig): string {
  const parts: string[] = [];
  if (rig.distance_mm != null) parts.push(t('rigs.part.distance', { mm: num(rig.distance_mm, 0) }));
  if (rig.camera_height_mm != null) parts.push(t('rigs.part.height', { mm: num(rig.camera_height_mm, 1) }));
  if (rig.focal_px != null) parts.push(t('rigs.part.focal', { px: num(rig.focal_px, 1), width: String(rig.focal_photo_width ?? '?'), height: String(rig.focal_photo_height ?? '?') }));
  if (rig.turntable_diameter_mm != null) parts.push(t('rigs.part.diameter', { mm: num(rig.turntable_diameter_mm, 0) }));
  if (rig.pitch_deg != null) parts.push(t('rigs.part.pitch', { deg: num(rig.pitch_deg, 1) }));
  if (rig.step_deg != null) parts.push(t('rigs.part.step', { deg: num(rig.step_deg, 2) }));
  if (rig.direction) parts.push(t('rigs.part.direction', { direction: directionText(rig.direction) }));
  return parts.length ? t('rigs.measured', { parts: parts.join(', ') }) : t('rigs.nothing_measured');
}
