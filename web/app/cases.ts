// Saved cases on this device: a build kept under the name the user typed
// (the printed report's case name) with its date, its set-up (the settings
// it was built with), report.json, the model (the STL bytes and the mesh the
// 3D view shows, so a reopened case looks exactly as after the build without
// building again) and, when asked, its photos. Kept in IndexedDB
// (web/app/case-db.ts) behind the small CaseStorage interface; moved between
// devices as one file (web/app/case-file.ts).
import type { Model, Report, Settings } from '../core/types.js';
import { t, tn, type Values } from '../i18n/index.js';

/** What the results view shows: a build's model, or a reopened case's. */
export type ShownModel = Pick<Model, 'report' | 'stl' | 'positions' | 'indices' | 'normals' | 'outlines'>;

/** One photo kept with a case: its file name, type and bytes. */
export interface CasePhoto {
  name: string;
  type: string;
  data: Blob;
}

/** A saved case, as stored and as exported (case-file.ts). */
export interface CaseRecord {
  /** Made when first saved; kept through export and import (the same case is not imported twice). */
  id: string;
  name: string;
  /** When it was saved, ISO 8601. */
  saved_at: string;
  /** The tomolimb that built it. */
  app_version: string;
  settings: Settings;
  report: Report;
  model: Omit<ShownModel, 'report'>;
  /** Empty unless the user asked to keep the photos. */
  photos: CasePhoto[];
}

/** What the list shows of a case, stored apart so that listing reads no model or photo. */
export interface CaseSummary {
  id: string;
  name: string;
  saved_at: string;
  /** Bytes of its model, photos and report (what it adds to the device's storage, about). */
  bytes: number;
  photos: number;
  height_mm: number;
  volume_ml: number;
}

/**
 * Where cases are kept. `put` writes the case and its summary in one
 * transaction: all or nothing (a full disk leaves the store as it was).
 */
export interface CaseStorage {
  list(): Promise<CaseSummary[]>;
  get(id: string): Promise<CaseRecord | undefined>;
  put(rec: CaseRecord, summary: CaseSummary): Promise<void>;
  delete(id: string): Promise<void>;
}

/** A problem with a case, in one plain sentence for the page (in its language when made). */
export class CaseError extends Error {
  constructor(
    readonly key: string,
    readonly values: Values = {},
  ) {
    super(t(key, values));
  }
  /** The sentence in the language shown now. */
  text(): string {
    return t(this.key, this.values);
  }
}

export const CASE_NAME_MAX = 80;

/** Names are compared as people read them: case and spacing aside. */
export const sameName = (a: string, b: string) => tidyName(a).toLowerCase() === tidyName(b).toLowerCase();
const tidyName = (n: string) => n.trim().replace(/\s+/g, ' ');

/** The name a case is saved under, or why it cannot be. */
export function checkCaseName(name: string): string {
  const n = tidyName(name);
  if (!n) throw new CaseError('cases.error.no_name');
  if (n.length > CASE_NAME_MAX) throw new CaseError('cases.error.long_name', { max: CASE_NAME_MAX });
  return n;
}

/** Whether an error is the browser saying its storage is full. */
export function isQuotaError(e: unknown): boolean {
  const name = (e as { name?: unknown } | null)?.name;
  // Firefox once named it NS_ERROR_DOM_QUOTA_REACHED.
  return name === 'QuotaExceededError' || name === 'NS_ERROR_DOM_QUOTA_REACHED';
}

/** Bytes a case takes, about: its binary parts, photos and the report and settings as JSON. */
export function caseBytes(rec: CaseRecord): number {
  const m = rec.model;
  const json = JSON.stringify({ s: rec.settings, r: rec.report, o: m.outlines }).length;
  return m.stl.byteLength + m.positions.byteLength + m.indices.byteLength + m.normals.byteLength + json + rec.photos.reduce((n, p) => n + p.data.size, 0);
}

export function summaryOf(rec: CaseRecord): CaseSummary {
  return { id: rec.id, name: rec.name, saved_at: rec.saved_at, bytes: caseBytes(rec), photos: rec.photos.length, height_mm: rec.report.height_mm, volume_ml: rec.report.volume_ml };
}

/** What is saved from a build or from a case shown again. */
export interface CaseInput {
  name: string;
  settings: Settings;
  model: ShownModel;
  /** The photos to keep with it (empty: the box was not ticked). */
  photos?: CasePhoto[];
  version: string;
  at?: Date;
}

/** A new id: random, so that cases made on two devices do not meet by chance. */
export function newCaseId(): string {
  return globalThis.crypto?.randomUUID?.() ?? `${Date.now().toString(36)}-${Math.random().toString(36).slice(2)}`;
}

/**
 * An array with a buffer of its own: storing a view keeps its whole buffer
 * (a view into a larger one would take its size on the disk).
 */
function own<T extends Uint8Array | Float32Array | Uint32Array>(a: T): T {
  return a.byteOffset === 0 && a.byteLength === a.buffer.byteLength ? a : (a.slice() as T);
}

export function makeCase(input: CaseInput, name: string, id = newCaseId()): CaseRecord {
  const { report, outlines } = input.model;
  const [stl, positions, indices, normals] = [own(input.model.stl), own(input.model.positions), own(input.model.indices), own(input.model.normals)];
  return {
    id,
    name,
    saved_at: (input.at ?? new Date()).toISOString(),
    app_version: input.version,
    settings: input.settings,
    report,
    model: { stl, positions, indices, normals, outlines },
    photos: input.photos ?? [],
  };
}

/** A saved case as the results view takes it. */
export function shownModel(rec: CaseRecord): ShownModel {
  return { report: rec.report, ...rec.model };
}

/** The cases on this device: saved, listed newest first, opened, deleted and put back, imported. */
export class CaseStore {
  constructor(private storage: CaseStorage) {}

  /** The storage's list, a failure said plainly. */
  private async all(): Promise<CaseSummary[]> {
    try {
      return await this.storage.list();
    } catch {
      throw new CaseError('cases.error.list');
    }
  }

  async list(): Promise<CaseSummary[]> {
    const all = await this.all();
    return all.sort((a, b) => b.saved_at.localeCompare(a.saved_at) || a.name.localeCompare(b.name, undefined, { numeric: true, sensitivity: 'base' }));
  }

  async open(id: string): Promise<CaseRecord> {
    let rec: CaseRecord | undefined;
    try {
      rec = await this.storage.get(id);
    } catch {
      throw new CaseError('cases.error.list');
    }
    if (!rec) throw new CaseError('cases.error.gone');
    return rec;
  }

  /** The storage's write, with a full disk said plainly (the store is as it was: one transaction). */
  private async put(rec: CaseRecord): Promise<void> {
    try {
      await this.storage.put(rec, summaryOf(rec));
    } catch (e) {
      if (isQuotaError(e)) throw new CaseError(rec.photos.length ? 'cases.error.quota_photos' : 'cases.error.quota', { name: rec.name });
      throw new CaseError('cases.error.storage', { name: rec.name });
    }
  }

  /** Save a build as a new case. A name already used is refused: two patients' cases must not be confused. */
  async save(input: CaseInput): Promise<CaseRecord> {
    const name = checkCaseName(input.name);
    const taken = (await this.all()).find((c) => sameName(c.name, name));
    if (taken) throw new CaseError('cases.error.name_taken', { name: taken.name });
    const rec = makeCase(input, name);
    await this.put(rec);
    return rec;
  }

  /** Delete a case; the record comes back for Undo. */
  async remove(id: string): Promise<CaseRecord> {
    const rec = await this.open(id);
    try {
      await this.storage.delete(id);
    } catch {
      throw new CaseError('cases.error.delete', { name: rec.name });
    }
    return rec;
  }

  /** Put a deleted case back as it was (Undo). */
  async restore(rec: CaseRecord): Promise<void> {
    await this.put(rec);
  }

  /**
   * Keep a case read from a file. The same case (its id) already here is
   * not saved twice; a different case under a name in use gets "(2)".
   * Nothing already saved is changed.
   */
  async importCase(rec: CaseRecord): Promise<{ rec: CaseRecord; already: boolean }> {
    const all = await this.all();
    const same = all.find((c) => c.id === rec.id);
    if (same) return { rec: { ...rec, name: same.name }, already: true };
    let name = checkCaseName(rec.name);
    for (let k = 2; all.some((c) => sameName(c.name, name)); k++) name = `${checkCaseName(rec.name).slice(0, CASE_NAME_MAX - 5)} (${k})`;
    const kept = { ...rec, name };
    await this.put(kept);
    return { rec: kept, already: false };
  }
}

/**
 * A saved case's model as STL bytes and its name: what the scan-to-scan
 * comparison takes as "an earlier model".
 */
export async function caseModelStl(store: CaseStore, id: string): Promise<{ name: string; stl: Uint8Array; savedAt: Date }> {
  const rec = await store.open(id);
  return { name: rec.name, stl: rec.model.stl, savedAt: new Date(rec.saved_at) };
}

/** A size in the language's words (kB, MB, GB; ko, Mo, Go in French). */
export function sizeText(bytes: number): string {
  if (bytes < 1e6) return t('cases.size_kb', { n: Math.max(1, Math.round(bytes / 1e3)) });
  if (bytes < 1e9) return t('cases.size_mb', { n: Math.round(bytes / 1e5) / 10 });
  return t('cases.size_gb', { n: Math.round(bytes / 1e8) / 10 });
}

/** What the storage line says: the cases' own size and, when the browser tells, how much room is left. */
export function storageText(cases: CaseSummary[], estimate?: { usage?: number; quota?: number } | null, persisted?: boolean | null): string {
  const own = cases.reduce((n, c) => n + c.bytes, 0);
  const parts = [cases.length ? tn('cases.storage_used', cases.length, { size: sizeText(own) }) : t('cases.storage_none')];
  if (estimate && typeof estimate.quota === 'number' && typeof estimate.usage === 'number') parts.push(t('cases.storage_left', { size: sizeText(Math.max(0, estimate.quota - estimate.usage)) }));
  if (persisted === false && cases.length) parts.push(t('cases.storage_not_persisted'));
  return parts.join(' ');
}

/** A file name for exporting a case (`smith-j-2026-12-22.tomolimb-case`). */
export function caseFileName(rec: Pick<CaseRecord, 'name' | 'saved_at'>): string {
  const slug = rec.name.toLowerCase().normalize('NFKD').replace(/[^\p{L}\p{N}]+/gu, '-').replace(/^-|-$/g, '') || 'case';
  return `${slug}-${rec.saved_at.slice(0, 10)}.tomolimb-case`;
}
