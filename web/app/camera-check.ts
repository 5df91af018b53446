// "What the app saw" about the camera and the turntable: each quantity as
// it was given (typed, or from the saved set-up) next to what the build
// used and how that was decided, and each photo's turn against an even
// step. The words are for a prosthetist; a source the core adds later is
// shown in its own words rather than hidden.
import type { Report, Rig, Settings } from '../core/types.js';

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

const SOURCES: Record<string, string> = {
  user: 'as typed',
  given: 'as given',
  rig: 'from the saved set-up',
  exif: "from the photos' EXIF (often up to 2% off)",
  none: 'none',
  auto: 'found from the photos',
  assumed: 'assumed (the photos cannot tell)',
  'refined from the base': "corrected from the model's base in the photos",
  'estimated from the base': "found from the model's base in the photos",
  estimated: 'estimated roughly from the base (type the measured height)',
  'from the base row': 'from the lowest row of the model (no camera distance)',
  'from the base': "measured from the model's base",
  'from the turntable': 'measured from the turntable',
  'assumed level': 'assumed level (not measured)',
  'level (the base shows no pitch)': 'level: the base shows no tilt',
  'none assumed': 'none assumed (not measured)',
  'one turn': 'one full turn over the photos',
  'from the silhouettes': 'measured from the outlines',
  'even steps': 'even steps',
};
const how = (source: string) => SOURCES[source] ?? source;

const num = (v: number, d: number) => (Number.isFinite(v) ? v.toFixed(d) : '–');
/** "± σ" with enough digits to show it (one significant, at least `d` decimals). */
const pm = (sigma: number | null | undefined, d: number, unit: string) =>
  sigma != null && Number.isFinite(sigma) && sigma > 0 ? ` ± ${sigma.toFixed(Math.max(d, Math.min(3, -Math.floor(Math.log10(sigma)))))}${unit}` : '';

/** A given value: the build's own, or the saved set-up's (said so). */
function given(settings: Settings, key: keyof Settings & keyof Rig, fmt: (v: number) => string): string {
  const own = settings[key];
  if (typeof own === 'number') return fmt(own);
  const rig = settings.rig?.[key];
  if (typeof rig === 'number') return `${fmt(rig)} (saved set-up)`;
  return '–';
}

const DIRECTION = { ccw: 'anticlockwise', cw: 'clockwise', auto: 'find out from the photos' } as Record<string, string>;

/** The warning about the turn's direction, if the core gave one. */
export function directionWarning(rep: Report): string | undefined {
  return rep.warnings.find((w) => /which way the turntable turned|fit the turntable turning/.test(w));
}

/** The camera and turntable as given and as used, row by row. */
export function cameraRows(rep: Report, settings: Settings, rimsFound = 0): CameraRow[] {
  const c = rep.camera;
  const pinhole = c.model === 'pinhole';
  const rows: CameraRow[] = [];
  const mm = (v: number) => `${num(v, 1)} mm`;
  const deg = (v: number) => `${num(v, 1)}°`;
  rows.push({
    what: 'Camera distance',
    given: given(settings, 'distance_mm', mm),
    used: pinhole && c.distance_mm != null ? mm(c.distance_mm) : 'not used',
    how: pinhole ? 'as given (the photos cannot check it: measure it well)' : 'no distance: the measured height of the model gives the scale',
    flag: false,
  });
  const typedHeight = c.camera_height_given_mm ?? settings.camera_height_mm ?? settings.rig?.camera_height_mm;
  rows.push({
    what: 'Camera height',
    given: c.camera_height_given_mm != null ? mm(c.camera_height_given_mm) : given(settings, 'camera_height_mm', mm),
    used: pinhole ? `${mm(c.camera_height_mm)}${pm(c.camera_height_sigma_mm, 1, ' mm')}` : 'not used',
    how: how(c.camera_height_source),
    flag: pinhole && typedHeight != null && Math.abs(c.camera_height_mm - typedHeight) > HEIGHT_NOTE_MM,
  });
  if (pinhole) {
    rows.push({
      what: 'Focal length',
      // The set-up's focal length is for its photo size (the core scales it).
      given:
        settings.focal_px != null
          ? `${num(settings.focal_px, 1)} px`
          : settings.rig?.focal_px != null
            ? `${num(settings.rig.focal_px, 1)} px for ${settings.rig.focal_photo_width} x ${settings.rig.focal_photo_height} photos (saved set-up)`
            : '–',
      used: c.focal_px != null ? `${num(c.focal_px, 1)} px` : '–',
      how: how(c.focal_source),
      flag: false,
    });
  }
  rows.push({
    what: 'Camera looking down (pitch)',
    given: given(settings, 'pitch_deg', deg),
    used: `${num(c.pitch_deg, 2)}°${pm(c.pitch_sigma_deg, 2, '°')}`,
    how: how(c.pitch_source),
    flag: pinhole && c.pitch_source === 'assumed level',
  });
  rows.push({
    what: 'Camera leaning sideways (roll)',
    given: given(settings, 'roll_deg', deg),
    used: `${num(c.roll_deg, 2)}°`,
    how: how(c.roll_source),
    flag: false,
  });
  const dist = (k1?: number, k2?: number) => `k1 ${k1 ?? 0}, k2 ${k2 ?? 0}`;
  const k1 = settings.k1 ?? settings.rig?.k1, k2 = settings.k2 ?? settings.rig?.k2;
  rows.push({
    what: 'Lens distortion',
    given: k1 != null || k2 != null ? dist(k1, k2) + (settings.k1 == null && settings.k2 == null ? ' (saved set-up)' : '') : '–',
    used: c.k1 === 0 && c.k2 === 0 ? 'none' : dist(Number(c.k1.toPrecision(4)), Number(c.k2.toPrecision(4))),
    how: how(c.distortion_source),
    flag: false,
  });
  rows.push({
    what: 'Turn between photos',
    given: given(settings, 'step_deg', (v) => `${num(v, 2)}°`),
    used: `${num(rep.step_deg, 2)}° (${num(rep.step_deg * rep.views, 0)}° in all)`,
    how: how(rep.step_source),
    flag: rep.step_source === 'from the silhouettes',
  });
  const dirGiven = settings.direction ?? settings.rig?.direction;
  rows.push({
    what: 'Turning direction',
    given: dirGiven ? (DIRECTION[dirGiven] ?? dirGiven) + (settings.direction == null ? ' (saved set-up)' : '') : DIRECTION.auto,
    used: DIRECTION[rep.direction] ?? rep.direction,
    how: directionWarning(rep) ?? how(rep.direction_source),
    flag: !!directionWarning(rep),
  });
  const diameter = settings.turntable_diameter_mm ?? settings.rig?.turntable_diameter_mm;
  if (diameter != null) {
    rows.push({
      what: 'Turntable diameter',
      given: given(settings, 'turntable_diameter_mm', mm),
      used: rimsFound > 0 ? mm(diameter) : 'not used',
      how: rimsFound > 0 ? `its edge was found in ${rimsFound} of ${rep.views} photos` : "its edge was not found in the photos (keep the whole turntable top in view)",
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
    return { index: k, name: rep.photos[k] ?? `view ${k + 1}`, offsetDeg: offset, sigmaDeg: s != null && s >= 0 ? s : null, far: Math.abs(offset) > FAR_OFF_DEG };
  });
}

/** One line on the turn: the step, the whole turn, and how the angles were found. */
export function turnText(rep: Report): string {
  const turns = viewTurns(rep);
  const far = turns.filter((t) => t.far);
  const measured = rep.view_angles_source === 'from the silhouettes';
  const worst = Math.max(0, ...turns.map((t) => Math.abs(t.offsetDeg)));
  const each = measured
    ? `each photo's angle measured from the outlines (at most ${worst.toFixed(1)}° off an even step${far.length ? `; ${far.length} photo${far.length > 1 ? 's' : ''} more than ${FAR_OFF_DEG}° off` : ''})`
    : 'even steps (no photo stood out from them)';
  return `${num(rep.step_deg, 2)}° between photos, ${num(rep.step_deg * rep.views, 0)}° in all; ${each}`;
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

/** The set-up a build measured, in a sentence (what "Save this set-up" keeps). */
export function rigSentence(rig: Rig): string {
  const parts: string[] = [];
  if (rig.distance_mm != null) parts.push(`camera ${num(rig.distance_mm, 0)} mm from the turntable's centre`);
  if (rig.camera_height_mm != null) parts.push(`${num(rig.camera_height_mm, 1)} mm above its top`);
  if (rig.focal_px != null) parts.push(`focal length ${num(rig.focal_px, 1)} px for ${rig.focal_photo_width} x ${rig.focal_photo_height} photos`);
  if (rig.turntable_diameter_mm != null) parts.push(`turntable ${num(rig.turntable_diameter_mm, 0)} mm across`);
  if (rig.pitch_deg != null) parts.push(`looking down ${num(rig.pitch_deg, 1)}°`);
  if (rig.step_deg != null) parts.push(`${num(rig.step_deg, 2)}° between photos`);
  if (rig.direction) parts.push(`turning ${DIRECTION[rig.direction] ?? rig.direction}`);
  return parts.length ? `As the photos measured it: ${parts.join(', ')}.` : 'The photos gave no set-up to keep.';
}
