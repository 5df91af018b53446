// Saved set-ups (rig profiles) on this device, and how a picked one meets
// the form. A profile fills the form's set-up fields (those whose setting a
// rig holds), so the user sees every value a build will use and may change
// it; the profile sent with the build (settings.rig) then carries only what
// the form does not show, such as its focal length measured for a photo
// size, which the core scales to the photos (and prefers to EXIF).
import { RIG_KEYS, type Rig, type SettingKey } from '../core/types.js';
import { RIG_FORMAT, savedRig } from '../core/rig.js';
import type { FieldSpec, FormValues } from './calibration.js';
import { t, type Values } from '../i18n/index.js';

export const RIGS_KEY = 'tomolimb.rigs.v1';

export interface SavedRig {
  id: string;
  /** The profile as it would be exported; `rig.name` is its name. */
  rig: Rig;
}

interface StorageLike {
  getItem(k: string): string | null;
  setItem(k: string, v: string): void;
}

/** Names are compared as people read them: case and spacing aside. */
const sameName = (a: string, b: string) => a.trim().replace(/\s+/g, ' ').toLowerCase() === b.trim().replace(/\s+/g, ' ').toLowerCase();

/** A problem with a name or a profile, in one plain sentence for the page (in its language). */
export class RigError extends Error {
  constructor(key: string, values?: Values) {
    super(t(key, values));
  }
}

/** The saved set-ups, kept in the browser's storage (this device only). */
export class RigStore {
  private rigs: SavedRig[] = [];

  constructor(private storage: StorageLike | undefined) {
    this.rigs = this.load();
  }

  private load(): SavedRig[] {
    try {
      const raw = this.storage?.getItem(RIGS_KEY);
      const parsed: unknown = raw ? JSON.parse(raw) : [];
      if (!Array.isArray(parsed)) return [];
      // Keep what can still be used; an entry damaged by hand is dropped.
      return parsed.filter(
        (r): r is SavedRig => typeof r?.id === 'string' && typeof r?.rig === 'object' && r.rig !== null && typeof r.rig.name === 'string' && r.rig.name.trim() !== '',
      );
    } catch {
      return [];
    }
  }

  private persist() {
    try {
      this.storage?.setItem(RIGS_KEY, JSON.stringify(this.rigs));
    } catch {
      throw new RigError('rigs.error.storage');
    }
  }

  /** By name, as the picker lists them. */
  list(): SavedRig[] {
    return [...this.rigs].sort((a, b) => a.rig.name!.localeCompare(b.rig.name!, undefined, { numeric: true, sensitivity: 'base' }));
  }

  get(id: string): SavedRig | undefined {
    return this.rigs.find((r) => r.id === id);
  }

  private checkName(name: string): string {
    const n = name.trim().replace(/\s+/g, ' ');
    if (!n) throw new RigError('rigs.error.no_name');
    if (n.length > 80) throw new RigError('rigs.error.long_name');
    return n;
  }

  /**
   * Keep a profile under `name`; one of the same name is replaced (saving a
   * room's set-up again updates it). Returns its id and whether it replaced one.
   */
  save(rig: Rig, name: string): { id: string; replaced: boolean } {
    const n = this.checkName(name);
    const profile = savedRig(rig, n);
    const old = this.rigs.find((r) => sameName(r.rig.name!, n));
    if (old) old.rig = profile;
    const id = old?.id ?? String(1 + Math.max(0, ...this.rigs.map((r) => Number(r.id) || 0)));
    if (!old) this.rigs.push({ id, rig: profile });
    this.persist();
    return { id, replaced: !!old };
  }

  rename(id: string, name: string) {
    const r = this.get(id);
    if (!r) throw new RigError('rigs.error.gone');
    const n = this.checkName(name);
    if (this.rigs.some((o) => o !== r && sameName(o.rig.name!, n))) throw new RigError('rigs.error.name_taken', { name: n });
    r.rig = { ...r.rig, name: n };
    this.persist();
  }

  remove(id: string) {
    this.rigs = this.rigs.filter((r) => r.id !== id);
    this.persist();
  }
}

/** The name an imported file's profile is kept under: its own, or the file's. */
export function importName(rig: Rig, fileName: string): string {
  return rig.name?.trim() || fileName.replace(/\.json$/i, '').replace(/[_-]+/g, ' ').trim() || t('rigs.imported_name');
}

/** A file name for exporting a profile (`room-2-lazy-susan.tomolimb-rig.json`). */
export function exportName(rig: Rig): string {
  const slug = (rig.name ?? 'set-up').toLowerCase().normalize('NFKD').replace(/[^\p{L}\p{N}]+/gu, '-').replace(/^-|-$/g, '') || 'set-up';
  return `${slug}.tomolimb-rig.json`;
}

/** Settings a saved set-up can hold, except the focal length (the rig's is for one photo size: the core scales it). */
const RIG_SETTINGS = new Set<string>(RIG_KEYS.filter((k) => k !== 'focal_px'));

/** The form's fields a profile fills. */
export function setupFields(fields: FieldSpec[]): FieldSpec[] {
  return fields.filter((f) => f.key && RIG_SETTINGS.has(f.key));
}

/** A number as the form shows it: no float noise (197.87507618809101 is 197.875), six significant digits. */
function numberText(v: number): string {
  return String(Number(v.toPrecision(6)));
}

/**
 * The form's set-up fields as the profile gives them: each field the
 * profile holds takes its value, the others are emptied (the set-up is the
 * profile's, not a mix with the last one's); a select it does not hold
 * goes back to its first choice (the direction: found from the photos).
 */
export function formFromRig(rig: Rig, fields: FieldSpec[]): FormValues {
  const out: FormValues = {};
  for (const f of setupFields(fields)) {
    const v = (rig as Record<string, unknown>)[f.key as string];
    if (typeof v === 'number' && Number.isFinite(v)) out[f.id] = numberText(v);
    else if (typeof v === 'string' && (!f.choices || f.choices.includes(v))) out[f.id] = v;
    else out[f.id] = f.choices?.[0] ?? '';
  }
  return out;
}

/** The profile to send with a build: what the form's set-up fields do not already say. */
export function rigForRun(rig: Rig, fields: FieldSpec[]): Rig {
  const shown = new Set(setupFields(fields).map((f) => f.key as SettingKey as string));
  const out: Record<string, unknown> = { tomolimb_rig: RIG_FORMAT };
  for (const [k, v] of Object.entries(rig)) if (!shown.has(k) && v != null) out[k] = v;
  return out as Rig;
}

/** Whether the form's set-up fields still say what the profile says (the picker notes "changed" otherwise). */
export function formMatchesRig(rig: Rig, fields: FieldSpec[], v: FormValues): boolean {
  const want = formFromRig(rig, fields);
  return Object.entries(want).every(([id, text]) => {
    const have = (v[id] ?? '').trim();
    const a = Number(have.replace(',', '.')), b = Number(text);
    return have === text || (have !== '' && text !== '' && Number.isFinite(a) && a === b);
  });
}
