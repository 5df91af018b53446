// A saved case as ONE file, to move it between devices on a USB stick
// (`.tomolimb-case`, format 1). No zip: a fixed start, a JSON header, then
// the binary parts back to back.
//
//   bytes 0-13   "tomolimb-case\n" (ASCII)
//   bytes 14-17  the header's length H, unsigned 32-bit little-endian
//   next H bytes the header, UTF-8 JSON:
//                { "tomolimb_case": 1, "app_version", "id", "name", "saved_at",
//                  "settings", "report" (report.json as saved), "outlines",
//                  "parts": [{ "kind", "bytes", "crc32", "name"?, "type"? }] }
//   then         each part's bytes in the order of "parts": kind "stl" (the
//                binary STL, mm), "positions" and "normals" (float32 x, y, z
//                per vertex), "indices" (uint32, three per triangle), all
//                little-endian, and one "photo" per photo kept (its file's
//                bytes, with its name and type).
//
// Each part carries its CRC-32 (IEEE, as zip and PNG), so a file damaged on
// the stick is refused with a sentence rather than opened with wrong numbers.
// A reader refuses a format newer than its own; a newer tomolimb reads this one.
import type { Report, Settings } from '../core/types.js';
import { CaseError, type CasePhoto, type CaseRecord } from './cases.js';

export const CASE_FORMAT = 1;
const MAGIC = 'tomolimb-case\n';
const START = MAGIC.length + 4;

type PartKind = 'stl' | 'positions' | 'normals' | 'indices' | 'photo';
interface PartHeader {
  kind: PartKind;
  bytes: number;
  crc32: string;
  name?: string;
  type?: string;
}
interface Header {
  tomolimb_case: number;
  app_version: string;
  id: string;
  name: string;
  saved_at: string;
  settings: Settings;
  report: Report;
  outlines: CaseRecord['model']['outlines'];
  parts: PartHeader[];
}

let table: Uint32Array | null = null;
/** CRC-32 (IEEE 802.3, reflected, as zip), over several chunks. */
export function crc32(data: Uint8Array, crc = 0): number {
  if (!table) {
    table = new Uint32Array(256);
    for (let n = 0; n < 256; n++) {
      let c = n;
      for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
      table[n] = c >>> 0;
    }
  }
  let c = ~crc >>> 0;
  for (let i = 0; i < data.length; i++) c = table[(c ^ data[i]) & 0xff] ^ (c >>> 8);
  return ~c >>> 0;
}
const hex = (n: number) => n.toString(16).padStart(8, '0');

/** A typed array's bytes as they lie in memory (little-endian on every platform the app runs on). */
const bytesOf = (a: ArrayBufferView) => new Uint8Array(a.buffer, a.byteOffset, a.byteLength);

/** The case as one file's bytes (the photos are read here). */
export async function caseFile(rec: CaseRecord): Promise<Blob> {
  const m = rec.model;
  const parts: { head: PartHeader; data: Uint8Array }[] = [];
  const add = (kind: PartKind, data: Uint8Array, extra: Partial<PartHeader> = {}) => parts.push({ head: { kind, bytes: data.byteLength, crc32: hex(crc32(data)), ...extra }, data });
  add('stl', m.stl);
  add('positions', bytesOf(m.positions));
  add('normals', bytesOf(m.normals));
  add('indices', bytesOf(m.indices));
  for (const p of rec.photos) add('photo', new Uint8Array(await p.data.arrayBuffer()), { name: p.name, type: p.type });
  const header: Header = {
    tomolimb_case: CASE_FORMAT,
    app_version: rec.app_version,
    id: rec.id,
    name: rec.name,
    saved_at: rec.saved_at,
    settings: rec.settings,
    report: rec.report,
    outlines: m.outlines,
    parts: parts.map((p) => p.head),
  };
  const json = new TextEncoder().encode(JSON.stringify(header));
  const start = new Uint8Array(START);
  start.set(new TextEncoder().encode(MAGIC));
  new DataView(start.buffer).setUint32(MAGIC.length, json.byteLength, true);
  return new Blob([start, json, ...parts.map((p) => p.data as Uint8Array<ArrayBuffer>)], { type: 'application/octet-stream' });
}

const isObject = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null && !Array.isArray(v);
const isNum = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);

/**
 * A case read back from a file's bytes, or a CaseError whose sentence names
 * `fileName` and what is wrong with it. Reads only; saves nothing.
 */
export function readCaseFile(bytes: Uint8Array, fileName: string): CaseRecord {
  const file = fileName;
  // Which part is damaged, in words: the header, the report, the model, the STL, a photo (named), extra bytes.
  const damaged = (part: 'header' | 'report' | 'model' | 'stl' | 'photo' | 'end', photo = '') => new CaseError(`cases.file.damaged_${part}`, part === 'photo' ? { file, photo } : { file });
  if (bytes.byteLength < START || new TextDecoder().decode(bytes.subarray(0, MAGIC.length)) !== MAGIC) {
    // A set-up (.json) or an STL chosen by mistake is the likely case: say what is wanted.
    throw new CaseError('cases.file.not_case', { file });
  }
  const headerBytes = new DataView(bytes.buffer, bytes.byteOffset).getUint32(MAGIC.length, true);
  if (START + headerBytes > bytes.byteLength) throw new CaseError('cases.file.cut', { file });
  let header: unknown;
  try {
    header = JSON.parse(new TextDecoder('utf-8', { fatal: true }).decode(bytes.subarray(START, START + headerBytes)));
  } catch {
    throw damaged('header');
  }
  if (!isObject(header)) throw damaged('header');
  const format = header.tomolimb_case;
  if (!isNum(format)) throw damaged('header');
  if (format > CASE_FORMAT) throw new CaseError('cases.file.newer', { file, format });
  const { id, name, saved_at, app_version, settings, report, outlines, parts } = header;
  if (typeof id !== 'string' || !id || typeof name !== 'string' || !name.trim() || typeof saved_at !== 'string' || Number.isNaN(Date.parse(saved_at))) throw damaged('header');
  if (!isObject(settings) || !Array.isArray(outlines) || !Array.isArray(parts)) throw damaged('header');
  if (!isObject(report) || !isNum(report.height_mm) || !isNum(report.volume_ml) || !Array.isArray(report.levels) || !Array.isArray(report.warnings)) throw damaged('report');
  // Each level's numbers are numbers (null where report.json writes a measure that could not be made).
  const measure = (v: unknown) => v === undefined || v === null || isNum(v);
  const LEVEL_NUMBERS = ['circumference_mm', 'tape_circumference_mm', 'area_mm2', 'width_a_mm', 'width_b_mm', 'below_reference_mm', 'percent_of_length'];
  if (!report.levels.every((l) => isObject(l) && isNum(l.height_mm) && LEVEL_NUMBERS.every((k) => measure(l[k])))) throw damaged('report');
  // The parts: each where the header says, of its size and check sum.
  let at = START + headerBytes;
  const got = new Map<PartKind, Uint8Array>();
  const photos: CasePhoto[] = [];
  for (const p of parts) {
    if (!isObject(p) || !isNum(p.bytes) || !Number.isInteger(p.bytes) || p.bytes < 0 || typeof p.crc32 !== 'string' || typeof p.kind !== 'string') throw damaged('header');
    const kind = p.kind as PartKind;
    const size = p.bytes;
    if (at + size > bytes.byteLength) throw new CaseError('cases.file.cut', { file });
    // A copy: the typed arrays need their own aligned buffers.
    const data = bytes.slice(at, at + size);
    at += size;
    if (hex(crc32(data)) !== p.crc32.toLowerCase()) throw kind === 'photo' ? damaged('photo', String(p.name ?? '')) : damaged(kind === 'stl' ? 'stl' : 'model');
    if (kind === 'photo') {
      if (typeof p.name !== 'string' || !p.name) throw damaged('header');
      const type = typeof p.type === 'string' ? p.type : '';
      photos.push({ name: p.name, type, data: new Blob([data], { type }) });
    } else if (kind === 'stl' || kind === 'positions' || kind === 'normals' || kind === 'indices') got.set(kind, data);
    // A part of a kind this version does not know (a newer minor addition) is skipped.
  }
  if (at !== bytes.byteLength) throw damaged('end');
  const stl = got.get('stl');
  const pos = got.get('positions'), nor = got.get('normals'), idx = got.get('indices');
  if (!stl || !pos || !nor || !idx) throw damaged('model');
  if (pos.byteLength % 12 || nor.byteLength !== pos.byteLength || idx.byteLength % 12) throw damaged('model');
  const positions = new Float32Array(pos.buffer), normals = new Float32Array(nor.buffer), indices = new Uint32Array(idx.buffer);
  const vertices = positions.length / 3;
  for (let i = 0; i < indices.length; i++) if (indices[i] >= vertices) throw damaged('model');
  if (stl.byteLength < 84 || stl.byteLength !== 84 + 50 * new DataView(stl.buffer).getUint32(80, true)) throw damaged('stl');
  return {
    id,
    name: name.trim(),
    saved_at,
    app_version: typeof app_version === 'string' ? app_version : '',
    settings: settings as Settings,
    report: report as unknown as Report,
    model: { stl, positions, normals, indices, outlines: outlines as CaseRecord['model']['outlines'] },
    photos,
  };
}
